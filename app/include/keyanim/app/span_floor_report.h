// The achieved error of a prediction against the span floor of its keys
// (weights/span_floor.h, docs/weights.md): per clip and per moving joint, what
// the best per-frame blend of the same key poses, its weights chosen with the
// ground truth, would reach. error / floor near 1 says the weights are as good
// as any can be and only more (or other) keys help; well above 1, that the
// weight estimator loses what the key poses could give. `keyanim evaluate
// --keys` and `keyanim study` report it.
#pragma once

#include <string>
#include <vector>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/skeleton.h"

namespace keyanim::app {

struct JointFloor {
  std::string name;
  double error_deg = 0;  // the achieved mean angle error over frames
  double floor_deg = 0;  // the span floor's
  double ratio() const;  // error / floor; +inf when the floor is 0 and the error not
};

struct SpanFloorComparison {
  std::vector<int> keys;  // the key frames (0-based), as given
  BlendSpace blend = BlendSpace::kQuaternion;
  double error_deg = 0;            // achieved mean_joint_error_deg
  double floor_deg = 0;            // the plain span floor (SpanFloor::floor_deg)
  double ratio() const;            // error / floor (as JointFloor)
  std::vector<JointFloor> joints;  // the moving joints, in skeleton order
};

// The span floor of `keys` (poses on `skeleton`, pelvis = Rig::PelvisJoint(),
// rig_size = Rig::Size()) against `truth` in `blend`, scored with the same
// `evaluate` options as `achieved` (the report of the prediction against the
// same truth frames), so the moving joints agree. Errors: ComputeSpanFloor's;
// InvalidArgument when `achieved` has other joints than the skeleton.
Result<SpanFloorComparison> CompareToSpanFloor(const Skeleton& skeleton, int pelvis,
                                               double rig_size, const KeyPoses& keys,
                                               const Clip& truth, const EvaluationReport& achieved,
                                               BlendSpace blend, const EvaluateOptions& evaluate);

// As `keyanim evaluate --keys` prints it after the report:
//   span_floor_keys {k1, k2, ...} (<blend> blend)
//   span_floor_deg F
//   error_to_floor R
//   <joint table: joint, error, floor, ratio>
// Ratios "inf" when the floor is 0. Ends with a newline.
std::string SpanFloorText(const SpanFloorComparison& c);

// {"keys": [...], "blend": "...", "floor_deg": F, "error_deg": E,
//  "error_to_floor": R, "joints": [{"name", "error_deg", "floor_deg",
//  "error_to_floor"}, ...]}, a ratio null when the floor is 0 (JSON text).
std::string SpanFloorJson(const SpanFloorComparison& c);

}  // namespace keyanim::app
