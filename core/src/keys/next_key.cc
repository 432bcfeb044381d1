#include "keyanim/keys/next_key.h"

#include <algorithm>
#include <limits>

namespace keyanim {

Eigen::VectorXd BlendResiduals(const Eigen::MatrixXd& coords, const std::vector<int>& keys,
                               const Eigen::MatrixXd& weights) {
  Eigen::MatrixXd pk(keys.size(), coords.cols());
  for (size_t i = 0; i < keys.size(); ++i) pk.row(i) = coords.row(keys[i]);
  return (coords - weights * pk).rowwise().norm();
}

Result<NextKeySuggestion> SuggestNextKey(const Eigen::MatrixXd& coords,
                                         const std::vector<int>& keys,
                                         const NextKeyOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(coords.rows());
  if (static_cast<int>(keys.size()) >= n)
    return FailedPrecondition("next key: every frame is already a key");
  KEYANIM_ASSIGN_OR_RETURN(WeightEstimate first, EstimateWeights(coords, keys, options.estimator));
  NextKeySuggestion s;
  s.used = first.used;
  s.residual = BlendResiduals(coords, keys, first.weights);
  s.mean_residual = s.residual.mean();
  s.mean_residual_with = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  std::vector<int> with = keys;
  with.push_back(0);
  for (int c = 0; c < n; ++c) {
    if (std::find(keys.begin(), keys.end(), c) != keys.end()) continue;
    with.back() = c;
    Result<Eigen::MatrixXd> w = ReestimateWeights(coords, with, options.estimator, first);
    if (!w.ok()) continue;
    s.mean_residual_with[c] = BlendResiduals(coords, with, *w).mean();
    if (s.frame < 0 || s.mean_residual_with[c] < s.mean_residual_with[s.frame]) s.frame = c;
  }
  if (s.frame < 0) return FailedPrecondition("next key: the estimator refuses every added frame");
  s.mean_residual_after = s.mean_residual_with[s.frame];
  return s;
}

}  // namespace keyanim
