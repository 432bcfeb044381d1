#include "keyanim/keys/agreement_next_key.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace keyanim {

namespace {

// Distance of frame c to the nearest key: cyclic in the gait phase (cycles)
// when the estimate has one, else in time as a fraction of the clip.
double GapToKeys(int c, const std::vector<int>& keys, const WeightEstimate& first, int n) {
  double best = 1e300;
  for (int k : keys) {
    double d = std::abs(c - k) / static_cast<double>(n);
    if (first.used == WeightEstimator::kPhase) {
      const double x = first.phase.phase[c] - first.phase.phase[k];
      d = std::abs(x - std::round(x));
    }
    best = std::min(best, d);
  }
  return best;
}

}  // namespace

const char* AgreementKeyRuleName(AgreementKeyRule r) {
  switch (r) {
    case AgreementKeyRule::kLowest:
      return "lowest";
    case AgreementKeyRule::kReach:
      return "reach";
    case AgreementKeyRule::kGap:
      return "gap";
  }
  return "?";
}

Result<AgreementKeySuggestion> SuggestKeyByAgreement(const Eigen::VectorXd& agreement,
                                                     const Eigen::MatrixXd& coords,
                                                     const std::vector<int>& keys,
                                                     const AgreementKeyOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(agreement.size());
  if (!agreement.allFinite()) return InvalidArgument("next key: agreement must be finite");
  if (!std::isfinite(options.reference))
    return InvalidArgument("next key: reference agreement must be finite");
  if (keys.empty()) return InvalidArgument("next key: no keys");
  for (int k : keys)
    if (k < 0 || k >= n)
      return InvalidArgument("next key: key frame " + std::to_string(k) + " outside 0.." +
                             std::to_string(n - 1));
  if (static_cast<int>(keys.size()) >= n)
    return FailedPrecondition("next key: every frame is already a key");
  const bool reach = options.rule == AgreementKeyRule::kReach;
  const bool fit = options.rule != AgreementKeyRule::kLowest;
  if (fit && coords.rows() != n)
    return InvalidArgument("next key: " + std::to_string(coords.rows()) + " coordinate rows for " +
                           std::to_string(n) + " frames");
  AgreementKeySuggestion s;
  s.doubt = (options.reference - agreement.array()).cwiseMax(0.0).cwiseMin(1.0).matrix();
  s.score = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  WeightEstimate first;
  if (fit) {
    KEYANIM_ASSIGN_OR_RETURN(first, EstimateWeights(coords, keys, options.estimator));
    s.used = first.used;
  }
  std::vector<int> with = keys;
  with.push_back(0);
  for (int c = 0; c < n; ++c) {
    if (std::find(keys.begin(), keys.end(), c) != keys.end()) continue;
    if (!fit) {
      s.score[c] = s.doubt[c];
    } else if (!reach) {
      s.score[c] = s.doubt[c] * GapToKeys(c, keys, first, n);
    } else {
      with.back() = c;
      Result<Eigen::MatrixXd> w = ReestimateWeights(coords, with, options.estimator, first);
      if (!w.ok()) continue;
      Eigen::VectorXd reach_c = w->col(static_cast<int>(keys.size())).cwiseMax(0.0).cwiseMin(1.0);
      reach_c[c] = 1.0;  // the key frame itself is reproduced exactly
      for (int k : keys) reach_c[k] = 0.0;
      s.score[c] = s.doubt.dot(reach_c);
    }
    if (s.frame < 0 || s.score[c] > s.score[s.frame]) s.frame = c;
  }
  if (s.frame < 0 || !std::isfinite(s.score[s.frame]))
    return FailedPrecondition("next key: the estimator refuses every added frame");
  return s;
}

}  // namespace keyanim
