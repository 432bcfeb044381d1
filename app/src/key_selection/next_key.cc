#include "keyanim/app/next_key.h"

#include <algorithm>

namespace keyanim::app {

WeightEstimator EstimatorOf(WeightSource source, KeyModelVariant variant) {
  if (source == WeightSource::kRbf) return WeightEstimator::kRbf;
  // The render estimator starts from the phase weights: the images'
  // residual measures that start.
  if (source == WeightSource::kPhase || source == WeightSource::kRender)
    return WeightEstimator::kPhase;
  return variant == KeyModelVariant::kLinear ? WeightEstimator::kLinear : WeightEstimator::kAffine;
}

const char* WeightsName(WeightSource source, KeyModelVariant variant) {
  if (source != WeightSource::kKeyModel) return WeightSourceName(source);
  return variant == KeyModelVariant::kLinear ? "linear key model" : "affine key model";
}

const char* WeightsName(WeightEstimator used) {
  switch (used) {
    case WeightEstimator::kLinear:
      return "linear key model";
    case WeightEstimator::kAffine:
      return "affine key model";
    case WeightEstimator::kRbf:
      return "rbf";
    case WeightEstimator::kPhase:
      break;
  }
  return "phase";
}

Result<NextKeySuggestion> SuggestNextKeyFor(const Eigen::MatrixXd& projections,
                                            const std::vector<int>& keys, WeightSource source,
                                            KeyModelVariant variant) {
  NextKeyOptions o;
  o.estimator.estimator = EstimatorOf(source, variant);
  return SuggestNextKey(projections, keys, o);
}

std::vector<int> FramesToCheck(const NextKeySuggestion& s, const std::vector<int>& keys,
                               int count) {
  const int n = static_cast<int>(s.residual.size());
  std::vector<char> is_key(n, 0);
  for (int k : keys)
    if (k >= 0 && k < n) is_key[k] = 1;
  // Keys are left out by name, not by their residual: a solved key row is
  // zero only up to rounding, and a held frame can tie it.
  std::vector<int> order;
  for (int f = 0; f < n; ++f)
    if (!is_key[f]) order.push_back(f);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return s.residual[a] > s.residual[b]; });
  if (static_cast<int>(order.size()) > count) order.resize(std::max(0, count));
  return order;
}

}  // namespace keyanim::app
