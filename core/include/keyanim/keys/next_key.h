// The next key: which frame, added to the current keys, would help the
// prediction most, judged from the images alone (the user has no ground truth).
//
// Measure: the weights W (n x K) an estimator gives for the keys
// (weights/weight_estimator.h) blend the key frames' silhouette coordinates as
// they blend the key poses, P̂ = W P_K (P the n x p PCA projections, P_K the
// keys' rows). Under the study's premise that pose and image vary together
// linearly, a frame whose own coordinates the blend cannot reproduce is a
// frame whose pose the blend cannot reproduce either. So
//   residual_f(K) = ‖p_f − p̂_f‖   (PCA units: the image distance within the
//                                   kept components, the basis is orthonormal)
// is the per-frame doubt ("frames to check"), zero at the keys, and the
// suggested frame is the candidate c ∉ K whose addition lowers the clip's mean
// residual the most: argmin_c mean_f residual_f(K ∪ {c}), ties to the smaller
// frame. A look-ahead rather than argmax_f residual_f(K): a key fixes its
// neighbourhood too, and the estimators interpolate differently (the affine
// key model fits the first K − 1 components exactly, the phase estimator
// follows the gait's phase), so each is asked what the extra key would do.
//
// For the phase estimator the gait phase does not depend on the keys and is
// estimated once; every other estimator is refitted per candidate (n fits).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/weights/weight_estimator.h"

namespace keyanim {

struct NextKeyOptions {
  WeightEstimatorOptions estimator;  // the estimator the prediction will use
  Status Validate() const { return estimator.Validate(); }
};

struct NextKeySuggestion {
  int frame = -1;                  // the suggested key, 0-based, not among the keys
  double mean_residual = 0;        // mean_f residual_f(K), PCA units
  double mean_residual_after = 0;  // mean_f residual_f(K ∪ {frame})
  Eigen::VectorXd residual;        // n: residual_f(K); 0 at the keys
  // n: mean_f residual_f(K ∪ {c}) per candidate c; +inf at the keys and for
  // a candidate the estimator refuses (e.g. a singular key set).
  Eigen::VectorXd mean_residual_with;
  WeightEstimator used = WeightEstimator::kPhase;  // after a phase fallback, kAffine
};

// Per-frame residuals of `keys` (K >= 1 distinct frames of the n x p `coords`)
// under `options.estimator`. Errors: EstimateWeights' for the keys;
// FailedPrecondition when no frame is left to add or every candidate fails.
Result<NextKeySuggestion> SuggestNextKey(const Eigen::MatrixXd& coords,
                                         const std::vector<int>& keys,
                                         const NextKeyOptions& options = {});

// residual_f = ‖p_f − (W P_K)_f‖ for given weights (n x K); the measure above.
Eigen::VectorXd BlendResiduals(const Eigen::MatrixXd& coords, const std::vector<int>& keys,
                               const Eigen::MatrixXd& weights);

}  // namespace keyanim
