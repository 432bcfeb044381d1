#include "keyanim/keys/condition.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

namespace keyanim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A partial or full set is pruned only when its lower bound exceeds the
// incumbent by this relative slack, so exact ties survive to the tie-break.
constexpr double kPruneSlack = 1e-9;

// The incumbent shared by the worker threads: the best eigenvalue ratio
// (cond²) and its key set, lexicographically smallest among ties.
class Incumbent {
 public:
  explicit Incumbent(int k) : keys_(k, -1) {}
  double ratio() const { return ratio_.load(std::memory_order_relaxed); }
  void Offer(double r, const int* keys, int k) {
    std::lock_guard<std::mutex> lock(mu_);
    const double cur = ratio_.load(std::memory_order_relaxed);
    const bool tie = std::isfinite(cur) && std::abs(r - cur) <= 1e-12 * std::max(r, cur);
    if (!tie && r > cur) return;
    if (tie && !std::lexicographical_compare(keys, keys + k, keys_.begin(), keys_.end())) return;
    std::copy(keys, keys + k, keys_.begin());
    ratio_.store(std::min(r, cur), std::memory_order_relaxed);
  }
  std::vector<int> keys() const { return keys_; }

 private:
  std::atomic<double> ratio_{kInf};
  std::mutex mu_;
  std::vector<int> keys_;
};

// The extreme roots of the characteristic polynomial of a symmetric positive
// semi-definite k x k matrix (k = 3 or 4), λ^k − c1 λ^(k−1) + c2 λ^(k−2) − …,
// by Newton's method, which converges monotonically from outside the root
// range of a real-rooted polynomial: from the Frobenius norm (≥ λmax) down to
// λmax, and from 0 up to λmin.
struct CharPoly {
  int k;
  double c1, c2, c3, c4;  // c4 unused for k = 3
  double Eval(double x, double* deriv) const {
    if (k == 3) {
      *deriv = (3 * x - 2 * c1) * x + c2;
      return ((x - c1) * x + c2) * x - c3;
    }
    *deriv = ((4 * x - 3 * c1) * x + 2 * c2) * x - c3;
    return (((x - c1) * x + c2) * x - c3) * x + c4;
  }
  double Newton(double x) const {
    for (int it = 0; it < 100; ++it) {
      double d;
      const double f = Eval(x, &d);
      if (d == 0.0 || !std::isfinite(f)) break;
      const double step = f / d;
      x -= step;
      if (std::abs(step) <= 1e-15 * std::abs(x)) break;
    }
    return x;
  }
  double MaxRoot() const {
    const double frob2 = c1 * c1 - 2 * c2;
    return Newton(frob2 > 0 ? std::sqrt(frob2) : c1);
  }
  double MinRoot() const { return Newton(0.0); }
};

// nc = 4: M = Q Qᵀ (n x n) is precomputed; the coefficients of a key set's
// 4 x 4 Gram block are built from those of its leading 3 x 3 block.
struct Search4 {
  int n;
  const double* m;  // n x n, symmetric
  Incumbent* best;
  std::atomic<int>* next_i;
  std::int64_t exact = 0;

  double M(int a, int b) const { return m[static_cast<size_t>(a) * n + b]; }

  void Run() {
    for (int i = next_i->fetch_add(1); i < n - 3; i = next_i->fetch_add(1))
      for (int j = i + 1; j < n - 2; ++j) Pair(i, j);
  }

  void Pair(int i, int j) {
    const double a = M(i, i), b = M(i, j), d = M(j, j);
    const double det2 = a * d - b * b;
    if (!(det2 > 0)) return;  // singular pair: every completion is singular too
    const double half = 0.5 * (a + d), disc = std::sqrt(std::max(0.0, half * half - det2));
    if ((half + disc) > best->ratio() * (1 + kPruneSlack) * (half - disc)) return;
    for (int k = j + 1; k < n - 1; ++k) Triple(i, j, k);
  }

  void Triple(int i, int j, int k) {
    const double a = M(i, i), b = M(i, j), c = M(i, k), d = M(j, j), e = M(j, k), f = M(k, k);
    const double adj00 = d * f - e * e, adj11 = a * f - c * c, adj22 = a * d - b * b;
    const double adj01 = c * e - b * f, adj02 = b * e - c * d, adj12 = b * c - a * e;
    const CharPoly p3{3, a + d + f, adj00 + adj11 + adj22, a * adj00 + b * adj01 + c * adj02, 0};
    if (!(p3.c3 > 0)) return;
    double bound = best->ratio() * (1 + kPruneSlack);
    // Cheap bounds first: λmax ≥ trace/3 and ≥ max diagonal, λmin ≤ 3·det/c2 and ≤ min diagonal.
    const double lo_max = std::max({p3.c1 / 3, a, d, f});
    const double hi_min = std::min({3 * p3.c3 / p3.c2, a, d, f});
    if (lo_max > bound * hi_min) return;
    const double max3 = p3.MaxRoot(), min3 = p3.MinRoot();
    if (!(min3 > 0) || max3 > bound * min3) return;
    const double* ri = m + static_cast<size_t>(i) * n;
    const double* rj = m + static_cast<size_t>(j) * n;
    const double* rk = m + static_cast<size_t>(k) * n;
    for (int l = k + 1; l < n; ++l) {
      const double u = ri[l], v = rj[l], w = rk[l], z = M(l, l);
      const double quad = adj00 * u * u + adj11 * v * v + adj22 * w * w +
                          2 * (adj01 * u * v + adj02 * u * w + adj12 * v * w);
      const double c4 = p3.c3 * z - quad;  // Schur complement: det of the 4 x 4 block
      if (!(c4 > 0)) continue;
      const double c3 = p3.c3 + z * p3.c2 -
                        ((d + f) * u * u + (a + f) * v * v + (a + d) * w * w -
                         2 * (b * u * v + c * u * w + e * v * w));
      const double c2 = p3.c2 + z * p3.c1 - (u * u + v * v + w * w);
      const double c1 = p3.c1 + z;
      // Interlacing: λmax ≥ the 3 x 3 block's, λmin ≤ its; plus z and the trace bounds.
      const double lo = std::max({max3, z, c1 / 4});
      const double hi = std::min({min3, z, 4 * c4 / c3});
      if (lo > bound * hi) continue;
      const CharPoly p4{4, c1, c2, c3, c4};
      ++exact;
      const double lmax = p4.MaxRoot(), lmin = p4.MinRoot();
      if (!(lmin > 0)) continue;
      const double ratio = lmax / lmin;
      if (ratio <= bound) {
        const int keys[4] = {i, j, k, l};
        best->Offer(ratio, keys, 4);
        bound = best->ratio() * (1 + kPruneSlack);
        if (max3 > bound * min3) return;
      }
    }
  }
};

// Any nc: depth-first over increasing frames with the interlacing prune,
// eigenvalues of each partial Gram block from Eigen.
struct SearchAny {
  int n, nc;
  const Eigen::MatrixXd* m;
  Incumbent* best;
  std::atomic<int>* next_i;
  std::int64_t exact = 0;
  std::vector<int> keys;
  Eigen::MatrixXd block;

  double Ratio(int size) {
    for (int a = 0; a < size; ++a)
      for (int b = 0; b <= a; ++b) block(a, b) = block(b, a) = (*m)(keys[a], keys[b]);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(block.topLeftCorner(size, size),
                                                      Eigen::EigenvaluesOnly);
    const double lmin = es.eigenvalues()(0), lmax = es.eigenvalues()(size - 1);
    return lmin > 0 ? lmax / lmin : kInf;
  }

  void Run() {
    keys.assign(nc, 0);
    block.resize(nc, nc);
    for (int i = next_i->fetch_add(1); i <= n - nc; i = next_i->fetch_add(1)) {
      keys[0] = i;
      if (nc == 1) {
        if ((*m)(i, i) > 0) best->Offer(1.0, keys.data(), 1);
      } else {
        Extend(1);
      }
    }
  }

  void Extend(int depth) {
    for (int f = keys[depth - 1] + 1; f <= n - (nc - depth); ++f) {
      keys[depth] = f;
      const double r = Ratio(depth + 1);
      if (depth + 1 == nc) ++exact;
      if (!(r <= best->ratio() * (1 + kPruneSlack))) continue;
      if (depth + 1 == nc)
        best->Offer(r, keys.data(), nc);
      else
        Extend(depth + 1);
    }
  }
};

// A good first incumbent makes the prune bite from the start: grow the set
// greedily, each step adding the frame that keeps the partial ratio lowest.
void GreedyIncumbent(const Eigen::MatrixXd& m, int nc, Incumbent* best) {
  const int n = static_cast<int>(m.rows());
  std::vector<int> keys;
  Eigen::Index first = 0;
  m.diagonal().maxCoeff(&first);
  keys.push_back(static_cast<int>(first));
  while (static_cast<int>(keys.size()) < nc) {
    double best_r = kInf;
    int best_f = -1;
    for (int f = 0; f < n; ++f) {
      if (std::find(keys.begin(), keys.end(), f) != keys.end()) continue;
      std::vector<int> trial = keys;
      trial.push_back(f);
      Eigen::MatrixXd b(trial.size(), trial.size());
      for (size_t a = 0; a < trial.size(); ++a)
        for (size_t c = 0; c < trial.size(); ++c) b(a, c) = m(trial[a], trial[c]);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(b, Eigen::EigenvaluesOnly);
      const double lmin = es.eigenvalues()(0);
      const double r = lmin > 0 ? es.eigenvalues()(b.rows() - 1) / lmin : kInf;
      if (r < best_r) best_r = r, best_f = f;
    }
    if (best_f < 0) return;  // everything singular from here: no incumbent
    keys.push_back(best_f);
    if (static_cast<int>(keys.size()) == nc) {
      std::sort(keys.begin(), keys.end());
      best->Offer(best_r, keys.data(), nc);
    }
  }
  if (nc == 1 && m(first, first) > 0) best->Offer(1.0, keys.data(), 1);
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
  return Status::Ok();
}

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
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd q,
                           KeyDesignMatrix(projections, num_keys, options.model));
  if (q.cols() != num_keys)
    return InvalidArgument("condition search needs a square Q_K (num_columns = number of keys)");
  // Row-major copy of the n x n Gram matrix: row l of M is contiguous for the inner loop.
  const Eigen::MatrixXd m = q * q.transpose();
  Incumbent best(num_keys);
  GreedyIncumbent(m, num_keys, &best);

  std::atomic<int> next_i{0};
  const int threads = std::min(options.num_threads, std::max(1, n - num_keys + 1));
  std::vector<std::int64_t> exact(threads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      if (num_keys == 4) {
        Search4 s{n, m.data(), &best, &next_i, 0};  // M is symmetric: column-major = row-major
        s.Run();
        exact[t] = s.exact;
      } else {
        SearchAny s{n, num_keys, &m, &best, &next_i, 0, {}, {}};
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
  if (out.keys.empty() || out.keys[0] < 0)
    return FailedPrecondition("condition search: every combination of " + std::to_string(num_keys) +
                              " of " + std::to_string(n) + " frames is singular");
  out.condition = ConditionNumber(SelectRows(q, out.keys));
  if (!(out.condition <= options.model.max_condition))
    return FailedPrecondition("condition search: the best key set " + FormatKeys(out.keys) +
                              " is singular (condition number " + std::to_string(out.condition) +
                              ")");
  return out;
}

}  // namespace keyanim
