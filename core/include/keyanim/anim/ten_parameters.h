// The study's 10-parameter rig (docs/method.md §7, study fig. 5.13): per video
// frame, the pelvis's 6 DOF plus the nc key weights over the key poses, as
// `keyanim predict` / `keyanim run` write them in OUT.params.json
// (docs/formats.md "Key model: pose vectors, key poses, predict outputs").
// Loaded here and evaluated live (the viewer, tests) with core's pose codec
// (pose_blend.h), so the evaluation is the one predict baked into OUT.glb.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/anim/key_poses.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/skeleton.h"

namespace keyanim {

// OUT.params.json as written ("format" "keyanim.params", version 1).
struct TenParameters {
  std::string source_path;  // the params file (for messages)
  std::string rig_path;     // "rig": the rig path as given to predict/run
  BlendSpace blend = BlendSpace::kQuaternion;
  double fps = 30.0;
  std::string pelvis_joint;     // joint name
  std::vector<int> key_frames;  // video frames (0-based), the nc keys in column order
  // n x (6 + nc): tx, ty, tz (model space, rig units), rx, ry, rz (absolute
  // model-space XYZ Euler degrees, R = Rz Ry Rx), then the nc key weights.
  Eigen::MatrixXd params;
  std::string key_poses_json;  // the embedded "key_poses" object (key_poses.h JSON)

  int num_frames() const { return static_cast<int>(params.rows()); }
  int num_keys() const { return static_cast<int>(key_frames.size()); }
  // InvalidArgument naming the file: params not n x (6 + nc), non-finite, fps <= 0.
  Status Validate() const;
};

// DataLoss "<file>: ..." when the file is not a keyanim.params JSON or is
// malformed; NotFound when it does not exist.
Result<TenParameters> ReadTenParameters(const std::string& path);

// The "keys" of a keys.json ("keyanim.keys", written by `keyanim run` /
// `keyanim keys`): 0-based video frames. DataLoss "<file>: ..." when malformed.
Result<std::vector<int>> ReadKeyFramesJson(const std::string& path);

// Where a prediction came from, recorded in OUT.params.json as given by the
// user (paths not resolved).
struct TenParametersProvenance {
  std::string rig;               // "rig": the animated rig's file
  std::string source;            // "model": what the projections came from (the analysis
                                 // model, a silhouettes folder, or the video `keyanim run` read)
  std::string key_poses_source;  // "key_poses_source": the key poses' file
  std::string variant;           // "variant": the key model variant's name
  std::string estimator;         // "estimator" (when set): where the weights came from
};

// The text of OUT.params.json ("keyanim.params", version 1, one space
// indent, no final newline) for `prediction` over `keys` on `skeleton`;
// `condition` is the key set's condition number cond(Q_K) for the key model
// (written as null when <= 0: the other estimators have none).
std::string TenParametersJson(const Prediction& prediction, const KeyPoses& keys,
                              const Skeleton& skeleton, const TenParametersProvenance& provenance,
                              double condition);
// OUT.params.csv: a header "frame,tx,ty,tz,rx_deg,ry_deg,rz_deg,w_key<k>..."
// then one row per frame, numbers with 9 significant digits.
std::string TenParametersCsv(const Prediction& prediction, const KeyPoses& keys);

// keys.json ("keyanim.keys", version 1), ending in a newline: the key frames
// chosen by `criterion` for the `variant` key model over `frames` frames.
std::string KeyFramesJson(const std::vector<int>& keys, const std::string& criterion,
                          const std::string& variant, double condition, int frames);

// A params file bound to a skeleton: the pose layout and the key pose vectors
// Y (nc x nr), built exactly as PredictFromWeights builds them.
struct TenParameterRig {
  PoseLayout layout;
  Eigen::MatrixXd key_vectors;  // nc x nr
  KeyPoses keys;
};

struct TenParameterRigOptions {
  double rig_size = 1.0;  // Rig::Size(): the translation-DOF tolerance scale (as predict)
};

// Matches the embedded key poses to `skeleton` by name; InvalidArgument when
// the pelvis joint or a key pose joint is not in the skeleton.
Result<TenParameterRig> MakeTenParameterRig(const TenParameters& params, const Skeleton& skeleton,
                                            const std::string& rig_name,
                                            const TenParameterRigOptions& options = {});

// One frame's local joint transforms (one per skeleton joint) from one row of
// 6 + nc parameters: decode(sum_k w_k y_k) with the pelvis's model-space pose
// replaced by the 6 parameters. `row` must have 6 + nc entries.
std::vector<Transform> EvaluateTenParameters(const TenParameterRig& rig, const Skeleton& skeleton,
                                             const Eigen::RowVectorXd& row);

}  // namespace keyanim
