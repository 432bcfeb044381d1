// The next key from the rendered agreement (weights/rendered_agreement.h):
// the frame where one more key would help most, judged by how well each
// frame's predicted pose, rendered, matches its silhouette (docs/weights.md
// "The next key"). The per-frame doubt is d_f = reference − agreement_f
// (clamped to [0, 1], reference = options.reference): the part of the
// frame's silhouette the blend of the current key poses does not explain.
//
// Rules:
//  * kLowest: argmax_c d_c over the non-key frames: the frame the prediction
//    explains worst.
//  * kReach: argmax_c Σ_f d_f · clamp(W⁺_{f,c}, 0, 1), W⁺ the estimator's
//    weights with c added to the keys (column c: how much of the
//    new key's pose enters frame f's prediction). A new key can only correct
//    a frame through its weight there, so this is the doubt the key can reach.
//    It is gap-aware without a tuned width: a candidate beside an existing key
//    reaches few frames, one in the middle of a wide gap of the gait's phase
//    reaches that gap in every cycle (the phase estimator's weights span the
//    cycles). W⁺ needs only the images (no pose at c), so the look-ahead is
//    affordable: n weight fits (the phase estimator estimates the gait phase
//    once). Measured, it is the worst of the three (docs/weights.md): the
//    doubt's floor (the proxies' mismatch on every frame) makes the sum count
//    the frames a candidate reaches rather than where the doubt is.
//  * kGap (the default): argmax_c d_c · δ_c, δ_c the distance from c to the
//    nearest key in the gait's phase (cyclic, in cycles, [0, 1/2]; the phase estimator's
//    phase), or in time (|c − k| / n) for the other estimators. The
//    interpolation's error grows away from its knots, while near a key the
//    pose is nearly the key's, so a low agreement there is more likely the
//    proxies' or the segmentation's fault than the pose's.
// Ties go to the smaller frame. Deterministic.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/weights/weight_estimator.h"

namespace keyanim {

enum class AgreementKeyRule { kLowest, kReach, kGap };
const char* AgreementKeyRuleName(AgreementKeyRule r);  // "lowest", "reach", "gap"

struct AgreementKeyOptions {
  // kGap: the best on the tuning clips (docs/weights.md).
  AgreementKeyRule rule = AgreementKeyRule::kGap;
  WeightEstimatorOptions
      estimator;  // for kReach and kGap: the estimator that predicts with the keys
  // The agreement of a frame whose pose is right: doubt_f = clamp(reference −
  // agreement_f, 0, 1). 1 for agreements with the key residuals (a key frame
  // agrees exactly); without them, the mean key IoU (ViewFit::key_iou): the
  // proxies' own mismatch is then not counted as doubt.
  double reference = 1.0;
  Status Validate() const { return estimator.Validate(); }
};

struct AgreementKeySuggestion {
  int frame = -1;         // the suggested key, 0-based, not among the keys
  Eigen::VectorXd doubt;  // n: reference − agreement, clamped to [0, 1]
  // n: the rule's score per candidate (larger is better); −inf at the keys
  // and for a candidate the estimator refuses.
  Eigen::VectorXd score;
  WeightEstimator used = WeightEstimator::kPhase;  // kReach / kGap, after a phase fallback: kAffine
};

// `agreement` n (one per frame, finite), `keys` K >= 1 distinct frames of
// [0, n); `coords` the n x p PCA projections the estimator reads (kReach
// and kGap; kLowest ignores them and may pass an empty matrix). Errors:
// InvalidArgument on sizes; EstimateWeights' for the keys (kReach, kGap);
// FailedPrecondition when no frame is left or every candidate fails.
Result<AgreementKeySuggestion> SuggestKeyByAgreement(const Eigen::VectorXd& agreement,
                                                     const Eigen::MatrixXd& coords,
                                                     const std::vector<int>& keys,
                                                     const AgreementKeyOptions& options = {});

}  // namespace keyanim
