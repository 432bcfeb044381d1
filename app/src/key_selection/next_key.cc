#include "keyanim/app/next_key.h"

#include <algorithm>

namespace keyanim::app {

WeightEstimator EstimatorOf(WeightSource source, KeyModelVariant variant) {
  if (source == WeightSource::kRbf) return WeightEstimator::kRbf;
  if (source == WeightSource::kPhase) return WeightEstimator::kPhase;
  return variant == KeyModelVariant::kLinear ? WeightEstimator::kLinear : WeightEstimator::kAffine;
}

const char* WeightsName(WeightSource source, KeyModelVariant variant) {
  if (source == WeightSource::kRbf) return "rbf";
  if (source == WeightSource::kPhase) return "phase";
  return variant == KeyModelVariant::kLinear ? "linear key model" : "affine key model";
}

Result<NextKeySuggestion> SuggestNextKeyFor(const Eigen::MatrixXd& projections,
                                            const std::vector<int>& keys, WeightSource source,
                                            KeyModelVariant variant) {
  NextKeyOptions o;
  o.estimator.estimator = EstimatorOf(source, variant);
  return SuggestNextKey(projections, keys, o);
}

std::vector<int> FramesToCheck(const NextKeySuggestion& s, int num_keys, int count) {
  const int n = static_cast<int>(s.residual.size());
  std::vector<int> order(n);
  for (int f = 0; f < n; ++f) order[f] = f;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return s.residual[a] > s.residual[b]; });
  order.resize(std::max(0, std::min(count, n - num_keys)));
  return order;
}

}  // namespace keyanim::app
