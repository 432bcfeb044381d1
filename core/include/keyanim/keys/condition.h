// Key selection by the condition number (docs/method.md §8; study 4.3.2):
// the exhaustive minimum, over every combination K of nc frames out of n, of
// cond(Q_K) = σ_max / σ_min, Q the key model's design matrix (model/key_model.h:
// the first nc components for kLinear, nc - 1 components and a ones column for
// kAffine). Needs the images only, no poses.
//
// Exact but pruned (branch and bound over increasing frames): cond(Q_K)² is
// the eigenvalue ratio of the nc x nc Gram block (Q Qᵀ)_KK. A partial set is
// dropped when a lower bound on the ratio of all its completions exceeds the
// incumbent (a greedy set improved by single swaps): interlacing of the leading
// blocks, the column sums of Q_K (for kAffine the ones column caps λmin at
// nc·c² for every set), and for nc = 4 the pair graph (every pair of a good set
// is a good pair), Wolkowicz-Styan bounds on triples and a secular-equation
// bound on the fourth key; the survivors' extreme eigenvalues come from the
// characteristic polynomial (Newton). Other nc use Eigen's eigensolver per
// partial set. Memory: the n x n Gram matrix (8 n² bytes) and n² bits.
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
  // The search runs over the clip's distinct frames (a frame whose
  // projections equal an earlier one's cannot improve on it: same answer).
  // 0: over all of them, exact. Else over at most this many of them, evenly
  // spread over the clip: exact over those, no longer over the clip, for
  // clips the exhaustive search cannot cover (C(10000, 4) ≈ 4e14 sets) and
  // whose n x n Gram matrix would not fit (8 n² bytes).
  int max_candidates = 0;
  Status Validate() const;
};

struct ConditionSearchResult {
  std::vector<int>
      keys;  // 0-based frames, increasing; ties broken by the lexicographically smallest set
  double condition = 0.0;              // cond(Q_K), recomputed with JacobiSVD
  std::int64_t combinations = 0;       // C(n, nc)
  int candidates = 0;                  // the frames searched over (<= n)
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
