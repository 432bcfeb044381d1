// `keyanim predict`: key poses + an analysis model -> the rig's animation for
// every video frame, written as glTF, BVH and the study's 10-parameter form
// (prediction_files.h).
#pragma once

#include <string>
#include <vector>

#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_poses.h"
#include "keyanim/app/messages.h"
#include "keyanim/base/status.h"
#include "keyanim/exporter/bvh_write.h"

namespace keyanim::app {

struct PredictOptions {
  std::string model;      // analysis model (keyanim analyze) or silhouettes folder
  std::vector<int> keys;  // video frames, 0-based
  KeyPosesSource poses;
  std::string rig;  // the rig to animate
  std::string out;  // prefix: OUT.glb, OUT.bvh, OUT.params.json, OUT.params.csv
  FitOptions fit;
  BvhRotationOrder bvh_order = BvhRotationOrder::kZXY;
  // InvalidArgument for no keys or a single key, no --out, no model, rig or
  // poses. Keys given out of clip order are sorted (and the result says so).
  Status Validate() const;
};

struct PredictResult {
  int frames = 0;
  int keys = 0;
  double condition = 0;
  std::vector<std::string> written;  // the four files
  Messages messages;
};

// Errors name the file: unreadable model, rig or poses, keys out of the
// model's frames, a singular key set; on error no output file is left.
Result<PredictResult> RunPredict(const PredictOptions& options);

}  // namespace keyanim::app
