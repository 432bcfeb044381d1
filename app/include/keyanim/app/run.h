// `keyanim run`: the whole chain in one folder: video -> silhouettes ->
// analysis -> key selection -> (with key poses) the key model fit and the
// prediction, plus the gait cycles and the report. Without key poses it stops
// after the keys and writes DIR/pose_template.glb for the animator.
//
// The folder is staged (base/staged_dir.h): on error nothing of the attempt
// is left and an existing folder is unchanged; on success the run's files
// replace the same-named ones, and an earlier run's cycles sidecar goes when
// this run finds no cycles.
#pragma once

#include <string>
#include <vector>

#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_poses.h"
#include "keyanim/app/key_selection.h"
#include "keyanim/app/messages.h"
#include "keyanim/app/segmentation_hints.h"
#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::app {

struct RunOptions {
  std::string video;     // video file or image folder
  std::string rig;       // the rig to animate
  KeyPosesSource poses;  // empty path: stop after the keys, write the pose template
  std::string out_dir;
  int num_keys = 4;
  KeyCriterion criterion = kDefaultKeyCriterion;  // kPhase or kCondition
  FitOptions fit;
  SilhouetteMethod method = SilhouetteMethod::kAuto;
  SegmentationHints hints;  // a prompt, the user's masks, the learned model
  // InvalidArgument: no video, rig or out_dir, num_keys < 1, a criterion
  // other than condition or phase (the others need keyanim keys), malformed
  // hints.
  Status Validate() const;
};

struct RunResult {
  int frames = 0;
  std::vector<int> keys;  // 0-based video frames
  double condition = 0;
  // From the images alone (app/next_key.h, the fit's weights): the frames
  // whose silhouettes the keys' blend reproduces worst, largest first, and
  // the frame one more key would help most; empty / -1 when not measurable.
  std::vector<int> frames_to_check;
  int suggested_key = -1;
  std::vector<std::string> written;  // the files of the folder, as named after the run
  Messages messages;
};

Result<RunResult> RunRun(const RunOptions& options, const ProgressFn& progress = {});

}  // namespace keyanim::app
