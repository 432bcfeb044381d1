#include "keyanim/keys/condition.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include "condition_search.h"

namespace keyanim {

namespace {

using condition_search::ColumnBound;
using condition_search::Incumbent;
using condition_search::kInf;
using condition_search::PairGraph;

// The eigenvalue ratio of the Gram block of `keys` (any size), from Eigen.
double BlockRatio(const Eigen::MatrixXd& m, const std::vector<int>& keys) {
  const int k = static_cast<int>(keys.size());
  Eigen::MatrixXd b(k, k);
  for (int a = 0; a < k; ++a)
    for (int c = 0; c < k; ++c) b(a, c) = m(keys[a], keys[c]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(b, Eigen::EigenvaluesOnly);
  const double lmin = es.eigenvalues()(0);
  return lmin > 0 ? es.eigenvalues()(k - 1) / lmin : kInf;
}

// Any nc: depth-first over increasing frames (only frames adjacent in the pair
// graph to every key so far), pruned by interlacing and the column ceiling;
// the eigenvalues of each partial Gram block come from Eigen.
struct SearchAny {
  int n, nc;
  const Eigen::MatrixXd* m;
  const ColumnBound* cols;
  const PairGraph* graph;  // null for nc = 1
  Incumbent* best;
  std::atomic<int>* next_i;
  std::int64_t exact = 0;
  std::vector<int> keys;
  std::vector<double> sums;  // (nc + 1) x cols: column sums of q_rc² over keys[0..depth)
  Eigen::MatrixXd block;

  double Ratio(int size) {
    for (int a = 0; a < size; ++a)
      for (int b = 0; b <= a; ++b) block(a, b) = block(b, a) = (*m)(keys[a], keys[b]);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(block.topLeftCorner(size, size),
                                                      Eigen::EigenvaluesOnly);
    double lmin = es.eigenvalues()(0);
    if (size < nc)  // a full set's ratio stays Eigen's, bit for bit
      lmin =
          std::min(lmin, cols->Ceiling(&sums[size * cols->cols()], nc - size, keys[size - 1] + 1));
    const double lmax = es.eigenvalues()(size - 1);
    return lmin > 0 ? lmax / lmin : kInf;
  }

  bool Compatible(int f, int depth) const {
    if (!graph) return true;
    for (int d = 0; d < depth; ++d)
      if (!(graph->row(keys[d])[f / 64] >> (f % 64) & 1)) return false;
    return true;
  }

  void Push(int depth, int f) {
    keys[depth] = f;
    const int c = cols->cols();
    for (int t = 0; t < c; ++t) sums[(depth + 1) * c + t] = sums[depth * c + t] + cols->col2(f)[t];
  }

  void Run() {
    keys.assign(nc, 0);
    sums.assign(static_cast<size_t>(nc + 1) * cols->cols(), 0.0);
    block.resize(nc, nc);
    for (int i = next_i->fetch_add(1); i <= n - nc; i = next_i->fetch_add(1)) {
      if (graph && !graph->frame_ok(i)) continue;
      Push(0, i);
      if (nc == 1) {
        if ((*m)(i, i) > 0) best->Offer(1.0, keys.data(), 1);
      } else {
        Extend(1);
      }
    }
  }

  void Extend(int depth) {
    for (int f = keys[depth - 1] + 1; f <= n - (nc - depth); ++f) {
      if (!Compatible(f, depth)) continue;
      Push(depth, f);
      const double r = Ratio(depth + 1);
      if (depth + 1 == nc) ++exact;
      if (!(r <= best->threshold())) continue;
      if (depth + 1 == nc)
        best->Offer(r, keys.data(), nc);
      else
        Extend(depth + 1);
    }
  }
};

// A good first incumbent makes the prune bite from the start: grow the set
// greedily, each step adding the frame that keeps the partial ratio lowest,
// then improve it by single swaps (best swap first) until none helps.
void FirstIncumbent(const Eigen::MatrixXd& m, int nc, Incumbent* best) {
  const int n = static_cast<int>(m.rows());
  std::vector<int> keys;
  Eigen::Index first = 0;
  m.diagonal().maxCoeff(&first);
  keys.push_back(static_cast<int>(first));
  double ratio = m(first, first) > 0 ? 1.0 : kInf;
  while (static_cast<int>(keys.size()) < nc) {
    double best_r = kInf;
    int best_f = -1;
    for (int f = 0; f < n; ++f) {
      if (std::find(keys.begin(), keys.end(), f) != keys.end()) continue;
      std::vector<int> trial = keys;
      trial.push_back(f);
      const double r = BlockRatio(m, trial);
      if (r < best_r) best_r = r, best_f = f;
    }
    if (best_f < 0) return;  // everything singular from here: no incumbent
    keys.push_back(best_f);
    ratio = best_r;
  }
  if (!std::isfinite(ratio)) return;
  for (bool improved = nc > 1; improved;) {
    improved = false;
    int best_p = -1, best_f = -1;
    double best_r = ratio * (1 - 1e-12);
    for (int p = 0; p < nc; ++p) {
      std::vector<int> trial = keys;
      for (int f = 0; f < n; ++f) {
        if (std::find(keys.begin(), keys.end(), f) != keys.end()) continue;
        trial[p] = f;
        const double r = BlockRatio(m, trial);
        if (r < best_r) best_r = r, best_p = p, best_f = f;
      }
    }
    if (best_p >= 0) keys[best_p] = best_f, ratio = best_r, improved = true;
  }
  std::sort(keys.begin(), keys.end());
  best->Offer(ratio, keys.data(), nc);
}

}  // namespace

std::int64_t Binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  k = std::min(k, n - k);
  std::int64_t r = 1;
  for (int i = 1; i <= k; ++i) {
    if (r > std::numeric_limits<std::int64_t>::max() / (n - k + i))
      return std::numeric_limits<std::int64_t>::max();
    r = r * (n - k + i) / i;
  }
  return r;
}

Status ConditionSearchOptions::Validate() const {
  KEYANIM_RETURN_IF_ERROR(model.Validate());
  if (num_threads < 1) return InvalidArgument("condition search: num_threads must be >= 1");
  if (max_candidates < 0) return InvalidArgument("condition search: max_candidates must be >= 0");
  return Status::Ok();
}

namespace {

// The frames the search runs over: the first of each set of equal rows, then
// (max_candidates > 0) at most max_candidates of those, evenly spread.
std::vector<int> CandidateFrames(const Eigen::MatrixXd& projections, int max_candidates) {
  std::vector<int> order(projections.rows());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  const auto row_less = [&](int a, int b) {
    for (Eigen::Index c = 0; c < projections.cols(); ++c)
      if (projections(a, c) != projections(b, c)) return projections(a, c) < projections(b, c);
    return a < b;
  };
  std::sort(order.begin(), order.end(), row_less);
  std::vector<int> distinct;
  for (size_t i = 0; i < order.size(); ++i)
    if (i == 0 || projections.row(order[i]) != projections.row(order[i - 1]))
      distinct.push_back(order[i]);
  std::sort(distinct.begin(), distinct.end());
  const int d = static_cast<int>(distinct.size());
  if (max_candidates == 0 || d <= max_candidates) return distinct;
  std::vector<int> spread(max_candidates);
  for (int i = 0; i < max_candidates; ++i)
    spread[i] = distinct[static_cast<int64_t>(i) * d / max_candidates];
  return spread;
}

Result<ConditionSearchResult> SearchAll(const Eigen::MatrixXd& projections, int num_keys,
                                        const ConditionSearchOptions& options);

}  // namespace

Result<ConditionSearchResult> SelectKeysByCondition(const Eigen::MatrixXd& projections,
                                                    int num_keys,
                                                    const ConditionSearchOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(projections.rows());
  if (num_keys < 1) return InvalidArgument("condition search: need at least 1 key");
  if (num_keys > n)
    return InvalidArgument(std::to_string(num_keys) + " keys but only " + std::to_string(n) +
                           " frames");
  if (!projections.allFinite()) return InvalidArgument("condition search: projections contain NaN");
  const std::vector<int> candidates = CandidateFrames(projections, options.max_candidates);
  if (static_cast<int>(candidates.size()) < num_keys)
    return FailedPrecondition("condition search: " + std::to_string(num_keys) + " keys but only " +
                              std::to_string(candidates.size()) + " distinct frames");
  Result<ConditionSearchResult> found =
      static_cast<int>(candidates.size()) == n
          ? SearchAll(projections, num_keys, options)
          : SearchAll(SelectRows(projections, candidates), num_keys, options);
  if (!found.ok()) return found.status();
  ConditionSearchResult out = std::move(*found);
  if (out.keys.empty())
    return FailedPrecondition("condition search: every combination of " + std::to_string(num_keys) +
                              " of " + std::to_string(n) + " frames is singular");
  if (static_cast<int>(candidates.size()) != n)
    for (int& k : out.keys) k = candidates[k];  // candidates increase: so do the keys
  if (!(out.condition <= options.model.max_condition))
    return FailedPrecondition("condition search: the best key set " + FormatKeys(out.keys) +
                              " is singular (condition number " + std::to_string(out.condition) +
                              ")");
  out.combinations = Binomial(n, num_keys);
  out.candidates = static_cast<int>(candidates.size());
  return out;
}

namespace {

Result<ConditionSearchResult> SearchAll(const Eigen::MatrixXd& projections, int num_keys,
                                        const ConditionSearchOptions& options) {
  const int n = static_cast<int>(projections.rows());
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd q,
                           KeyDesignMatrix(projections, num_keys, options.model));
  if (q.cols() != num_keys)
    return InvalidArgument("condition search needs a square Q_K (num_columns = number of keys)");
  // The n x n Gram matrix; symmetric, so column l is also row l (contiguous for the kernels).
  const Eigen::MatrixXd m = q * q.transpose();
  Incumbent best(num_keys);
  FirstIncumbent(m, num_keys, &best);
  const ColumnBound cols(q);
  std::unique_ptr<PairGraph> graph;
  if (num_keys >= 2) graph = std::make_unique<PairGraph>(m, cols, num_keys, best.threshold());

  std::atomic<int> next_i{0};
  const int threads = std::min(options.num_threads, std::max(1, n - num_keys + 1));
  std::vector<std::int64_t> exact(threads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      if (num_keys == 4) {
        exact[t] = condition_search::SearchFour(m, cols, *graph, &best, &next_i);
      } else {
        SearchAny s{n, num_keys, &m, &cols, graph.get(), &best, &next_i, 0, {}, {}, {}};
        s.Run();
        exact[t] = s.exact;
      }
    });
  }
  for (auto& th : pool) th.join();

  ConditionSearchResult out;
  out.keys = best.keys();
  out.combinations = Binomial(n, num_keys);
  for (auto e : exact) out.exact_evaluations += e;
  if (out.keys.empty() || out.keys[0] < 0) {
    out.keys.clear();  // every combination is singular
    return out;
  }
  out.condition = ConditionNumber(SelectRows(q, out.keys));
  return out;
}

}  // namespace

}  // namespace keyanim
