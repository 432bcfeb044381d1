// Rendered agreement: the per-frame confidence of a prediction (issue 12 item
// 3, docs/weights.md "The next key"). Each frame's predicted blend of the key
// poses is drawn by the proxy-silhouette generator (proxy_silhouette.h) with
// the orthographic view fitted at the key frames (render_compare.h
// FitViewAtKeys) and compared with the observed crop by the soft IoU
// (Σ min / Σ max), as render and compare scores its search. Any estimator's
// weights can be judged: the key poses and the images are all it needs.
//
// With options.key_residuals (RenderCompareOptions' default) the compared
// image is render(w) + R w clamped to [0, 1], R's columns the key frames'
// observed − rendered crops: the proxies' and the view's systematic error at
// the keys, carried to the other frames with the weights. A key frame then
// agrees exactly (1), and what is left measures how far the blend is from
// explaining the frame, not how poor the proxies are. Without it a key frame's
// agreement is its own key IoU (the view fit's criterion, per key).
#pragma once

#include <Eigen/Core>

#include "keyanim/anim/key_poses.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/pieces.h"
#include "keyanim/rig/skeleton.h"
#include "keyanim/weights/render_compare.h"

namespace keyanim {

struct RenderedAgreement {
  ViewFit view;               // fitted at the keys (mean key IoU without residuals)
  Eigen::VectorXd agreement;  // n: soft IoU in [0, 1] of frame f's blend against its crop
};

// `weights` n x K (K = keys.num_keys(), one row per observed frame, finite;
// any estimator's, rows as they are: no normalisation), `observed` n x (W*H)
// crops (model/analysis_model.h SilhouetteMatrix, [0, 1], row-major, the
// options.grid size), key frames < n. Cost: the view fit plus n silhouettes.
// InvalidArgument on mismatched sizes or bad options (FitViewAtKeys').
Result<RenderedAgreement> ComputeRenderedAgreement(const Skeleton& skeleton, int pelvis,
                                                   const RigPieces& pieces, const KeyPoses& keys,
                                                   const Eigen::MatrixXd& observed,
                                                   const Eigen::MatrixXd& weights,
                                                   const RenderCompareOptions& options);

}  // namespace keyanim
