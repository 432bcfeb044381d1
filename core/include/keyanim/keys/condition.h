// Key selection by the condition number (method.md section 5; study 4.3.2):
// the exhaustive minimum, over every combination K of nc frames out of n, of
// cond(Q_K) = σ_max / σ_min, Q the key model's design matrix (model/key_model.h:
// the first nc components for kLinear, nc - 1 components and a ones column for
// kAffine). Needs the images only, no poses.
//
// Exact but pruned: cond(Q_K)² is the eigenvalue ratio of the nc x nc Gram
// block (Q Qᵀ)_KK, whose leading principal blocks interlace with it, so a
// partial key set already worse than the incumbent prunes all its completions.
// For nc = 4 the Gram eigenvalues come from the characteristic polynomial
// (coefficients built incrementally, cheap bounds first, Newton for the exact
// extreme roots); other nc use Eigen's eigensolver per partial set.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/model/key_model.h"

namespace keyanim {

struct ConditionSearchOptions {
  KeyModelOptions model;  // the variant (and m = num_columns, default nc)
  int num_threads = 2;    // >= 1
  Status Validate() const;
};

struct ConditionSearchResult {
  std::vector<int>
      keys;  // 0-based frames, increasing; ties broken by the lexicographically smallest set
  double condition = 0.0;              // cond(Q_K), recomputed with JacobiSVD
  std::int64_t combinations = 0;       // C(n, nc)
  std::int64_t exact_evaluations = 0;  // full key sets whose eigenvalues were computed exactly
};

// `projections` is n x nv (rows = frames). Errors: InvalidArgument for
// num_keys < 1 or > n, bad options; FailedPrecondition for too few components
// or when every combination is singular (cond > options.model.max_condition).
Result<ConditionSearchResult> SelectKeysByCondition(const Eigen::MatrixXd& projections,
                                                    int num_keys,
                                                    const ConditionSearchOptions& options = {});

// C(n, k) (saturates at INT64_MAX).
std::int64_t Binomial(int n, int k);

}  // namespace keyanim
