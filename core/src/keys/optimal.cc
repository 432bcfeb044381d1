#include "keyanim/keys/optimal.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "keyanim/keys/condition.h"

namespace keyanim {

Status ExhaustiveSearchOptions::Validate() const {
  KEYANIM_RETURN_IF_ERROR(model.Validate());
  if (num_ranked < 0) return InvalidArgument("exhaustive search: num_ranked must be >= 0");
  if (max_combinations < 1)
    return InvalidArgument("exhaustive search: max_combinations must be >= 1");
  return Status::Ok();
}

namespace {

bool NextCombination(std::vector<int>& c, int n) {
  const int k = static_cast<int>(c.size());
  int i = k - 1;
  while (i >= 0 && c[i] == n - k + i) --i;
  if (i < 0) return false;
  ++c[i];
  for (int j = i + 1; j < k; ++j) c[j] = c[j - 1] + 1;
  return true;
}

template <typename Less>
std::vector<CombinationScore> TopN(const std::vector<CombinationScore>& all, int count, Less less) {
  std::vector<CombinationScore> v = all;
  const size_t keep = std::min<size_t>(count, v.size());
  std::partial_sort(v.begin(), v.begin() + keep, v.end(), less);
  v.resize(keep);
  return v;
}

}  // namespace

Result<ExhaustiveSearchResult> SearchAllCombinations(const Eigen::MatrixXd& projections,
                                                     const Eigen::MatrixXd& reference, int num_keys,
                                                     const ExhaustiveSearchOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(projections.rows());
  if (reference.rows() != n)
    return InvalidArgument("reference has " + std::to_string(reference.rows()) +
                           " frames, the model " + std::to_string(n));
  if (num_keys < 1 || num_keys > n)
    return InvalidArgument(std::to_string(num_keys) + " keys for " + std::to_string(n) + " frames");
  if (!projections.allFinite() || !reference.allFinite())
    return InvalidArgument("exhaustive search: NaN in the projections or the reference");
  const std::int64_t total = Binomial(n, num_keys);
  if (total > options.max_combinations)
    return InvalidArgument("exhaustive search: C(" + std::to_string(n) + ", " +
                           std::to_string(num_keys) + ") = " + std::to_string(total) +
                           " combinations exceed the limit of " +
                           std::to_string(options.max_combinations));
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd q,
                           KeyDesignMatrix(projections, num_keys, options.model));

  std::vector<CombinationScore> all;
  all.reserve(static_cast<size_t>(total));
  ExhaustiveSearchResult out;
  out.stats.num_keys = num_keys;
  out.stats.combinations = total;
  std::vector<int> keys(num_keys);
  for (int i = 0; i < num_keys; ++i) keys[i] = i;
  do {
    const Eigen::MatrixXd qk = SelectRows(q, keys);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(qk, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double smin = s(s.size() - 1);
    const double cond = smin > 0 ? s(0) / smin : INFINITY;
    if (!(cond <= options.model.max_condition)) {
      ++out.stats.singular;
      continue;
    }
    // Ŷ = Q (Q_K)⁺ Yref_K, with (Q_K)⁺ from the SVD already at hand.
    const Eigen::MatrixXd inv =
        svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
    const Eigen::MatrixXd pred = q * (inv * SelectRows(reference, keys));
    all.push_back({keys, cond, (pred - reference).cwiseAbs().sum()});
  } while (NextCombination(keys, n));
  if (all.empty())
    return FailedPrecondition("every combination of " + std::to_string(num_keys) + " of " +
                              std::to_string(n) + " frames is singular");

  double sum = 0, sum2 = 0;
  out.stats.min = out.stats.max = all[0].error;
  for (const auto& c : all) {
    sum += c.error, sum2 += c.error * c.error;
    out.stats.min = std::min(out.stats.min, c.error);
    out.stats.max = std::max(out.stats.max, c.error);
  }
  const double cnt = static_cast<double>(all.size());
  out.stats.mean = sum / cnt;
  out.stats.stddev = std::sqrt(std::max(0.0, sum2 / cnt - out.stats.mean * out.stats.mean));
  // Ties keep enumeration (lexicographic) order: stable, deterministic tables.
  auto by = [](auto key, bool ascending) {
    return [key, ascending](const CombinationScore& a, const CombinationScore& b) {
      const double ka = key(a), kb = key(b);
      if (ka != kb) return ascending ? ka < kb : ka > kb;
      return a.keys < b.keys;
    };
  };
  auto err = [](const CombinationScore& c) { return c.error; };
  auto cond = [](const CombinationScore& c) { return c.condition; };
  out.best_by_error = TopN(all, options.num_ranked, by(err, true));
  out.best_by_condition = TopN(all, options.num_ranked, by(cond, true));
  out.worst_by_error = TopN(all, options.num_ranked, by(err, false));
  out.worst_by_condition = TopN(all, options.num_ranked, by(cond, false));
  return out;
}

}  // namespace keyanim
