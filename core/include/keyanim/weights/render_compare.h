// Render-and-compare key weights (docs/weights.md, issue 12 item 2): the
// study's own perspective, an image generator in the loop. The blended pose
// of each frame is rendered with the rig's proxies (proxy_silhouette.h: the
// rigid skin pieces or the ellipsoids) and compared with the observed crop.
//
//  1. The view (orthographic: yaw, pitch, scale) is fitted once per clip at
//     the key frames, where the animator's poses are exact: the mean soft IoU
//     of the rendered key poses against the observed key silhouettes, over a
//     yaw x pitch grid, the scale from the silhouettes' areas, then refined by
//     coordinate search.
//  2. Each non-key frame's weights start from `start` (the phase estimator's,
//     typically) and are moved, along e_a - e_b (so the row sum is kept), to
//     maximise   IoU(render(w) [+ R w, key_residuals], observed)
//              - prior_weight  * |w - start_f|^2
//              - smooth_weight * |(w - start_f) - (w_{f-1} - start_{f-1})|^2
//     by pattern search with halving steps, frames in increasing order (the
//     smoothness term sees the previous frame's result). Key frames keep
//     their one-hot rows exactly. Deterministic: no randomness, fixed order.
//
// Silhouettes alone leave weights ambiguous (legs swap, many blends cast the
// same shadow), hence the prior towards the start. Measured on the shared
// clips (docs/weights.md) this does not beat the phase weights it starts
// from by more than a few tenths of a degree: the proxies match the observed
// silhouettes only to a soft IoU of 0.84-0.93 at the keys.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/anim/key_poses.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/pieces.h"
#include "keyanim/rig/skeleton.h"
#include "keyanim/weights/proxy_silhouette.h"

namespace keyanim {

struct RenderCompareOptions {
  ProxyGeometry geometry = ProxyGeometry::kPieces;
  CropGrid grid;  // must match the observed silhouettes (Silhouettes width, height, blur_sigma)
  BlendSpace blend = BlendSpace::kQuaternion;  // as the prediction blends
  double rig_size = 1;                         // Rig::Size(), for the pose layout
  // View search at the keys: yaw over [0, 360) in yaw_step_deg, pitch over
  // [-max_pitch_deg, max_pitch_deg] in pitch_step_deg, then view_refine_rounds
  // of coordinate search with halving steps on yaw, pitch and scale.
  double yaw_step_deg = 15, max_pitch_deg = 30, pitch_step_deg = 15;
  int view_refine_rounds = 5;
  // Weight search. IoU units per squared weight deviation.
  double prior_weight = 2.0;
  double smooth_weight = 2.0;
  double initial_step = 0.2;  // first step along e_a - e_b
  int step_levels = 4;        // halvings
  int max_sweeps = 3;         // sweeps per step level without improvement ends it
  // Compare render(w) + R w (clamped to [0, 1]) instead of render(w), R the
  // key frames' residuals (observed - rendered key pose, one column per key):
  // the proxies' and the camera's systematic error, exact at the keys.
  bool key_residuals = true;
  // Search along e_a - e_b for every pair of keys, or (false) only for the
  // keys with a non-zero start weight in that frame (the phase spline's
  // neighbourhood: 4 keys, 6 pairs, whatever K).
  bool all_key_pairs = false;
  Status Validate() const;
};

struct ViewFit {
  OrthoView view;
  double key_iou = 0;  // mean soft IoU of the rendered key poses at the keys
};

struct RenderCompareResult {
  Eigen::MatrixXd weights;  // n x K; rows keep the start's sum; one-hot at the key frames
  ViewFit view;
  // n: soft IoU per frame of the start's pose, and of the refined one, each as
  // the search compares it (AddKeyResiduals when options.key_residuals).
  Eigen::VectorXd start_iou;
  Eigen::VectorXd refined_iou;
  long evaluations = 0;  // silhouettes rendered (for the timing)
};

// `pieces` the rig's proxies (rig/build_pieces.h; options.geometry picks
// which are drawn, in joint rest frames), `keys` the key
// poses (one local transform per skeleton joint each), `observed` n x (W*H)
// crops (model/analysis_model.h SilhouetteMatrix: [0, 1], row-major), key
// frames < n. InvalidArgument on mismatched sizes or bad options.
Result<ViewFit> FitViewAtKeys(const Skeleton& skeleton, int pelvis, const RigPieces& pieces,
                              const KeyPoses& keys, const Eigen::MatrixXd& observed,
                              const RenderCompareOptions& options);

// Steps 1 and 2 above; `start` n x K (K = keys.num_keys()), finite, its key
// rows one-hot (EstimateWeights gives such). Cost: about
// n * step_levels * max_sweeps * K (K - 1) silhouettes (K: the keys searched).
Result<RenderCompareResult> RefineWeightsByRendering(const Skeleton& skeleton, int pelvis,
                                                     const RigPieces& pieces, const KeyPoses& keys,
                                                     const Eigen::MatrixXd& observed,
                                                     const Eigen::MatrixXd& start,
                                                     const RenderCompareOptions& options);

// render(w) + R w clamped to [0, 1] (R: n_pixels x K, the key frames'
// observed - rendered crops; options.key_residuals), the image the search and
// the reported agreements compare; `image` unchanged when R is empty.
Eigen::VectorXf AddKeyResiduals(Eigen::VectorXf image, const Eigen::MatrixXf& residuals,
                                const Eigen::VectorXd& weights);

// One silhouette: the key poses blended with `weights` (K) in options.blend,
// posed, projected with `view`, rasterised into options.grid. For tests and
// for confidence maps.
Result<Eigen::VectorXf> RenderBlend(const Skeleton& skeleton, int pelvis, const RigPieces& pieces,
                                    const KeyPoses& keys, const Eigen::VectorXd& weights,
                                    const OrthoView& view, const RenderCompareOptions& options);

}  // namespace keyanim
