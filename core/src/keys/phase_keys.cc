#include "keyanim/keys/phase_keys.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace keyanim {

namespace {

// Distance between two phases on the unit circle, in cycles, in [0, 0.5].
double CircularGap(double a, double b) {
  const double d = std::fabs(a - b);
  const double w = d - std::floor(d);
  return std::min(w, 1.0 - w);
}

double Median(std::vector<double> v) {
  const size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  if (v.size() % 2) return v[h];
  const double upper = v[h];
  std::nth_element(v.begin(), v.begin() + h - 1, v.end());
  return 0.5 * (v[h - 1] + upper);
}

// a_f: distance to the component-wise median of the frames at the same phase.
Eigen::VectorXd Atypicality(const Eigen::MatrixXd& x, const Eigen::VectorXd& phi, double tol) {
  const int n = static_cast<int>(x.rows());
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
  for (int f = 0; f < n; ++f) {
    std::vector<int> same;
    for (int g = 0; g < n; ++g)
      if (CircularGap(phi(g), phi(f)) <= tol) same.push_back(g);
    if (same.size() < 2) continue;
    Eigen::RowVectorXd median(x.cols());
    std::vector<double> column(same.size());
    for (int c = 0; c < x.cols(); ++c) {
      for (size_t i = 0; i < same.size(); ++i) column[i] = x(same[i], c);
      median(c) = Median(column);
    }
    a(f) = (x.row(f) - median).norm();
  }
  return a;
}

// The keys for offset o: per target phase, the most typical unused frame
// within `tol` of it, else the unused frame nearest in phase.
// Atypicalities closer than `eps` are ties (rounding), broken by the frame.
std::vector<int> KeysForOffset(double o, int count, const Eigen::VectorXd& phi,
                               const Eigen::VectorXd& a, double tol, double eps) {
  const int n = static_cast<int>(phi.size());
  std::vector<bool> used(n, false);
  std::vector<int> keys;
  for (int k = 0; k < count; ++k) {
    const double target = o + static_cast<double>(k) / count;
    int best = -1, nearest = -1;
    double best_a = 0, nearest_gap = 0;
    for (int f = 0; f < n; ++f) {
      if (used[f]) continue;
      const double gap = CircularGap(phi(f), target);
      if (gap <= tol && (best < 0 || a(f) < best_a - eps)) best = f, best_a = a(f);
      if (nearest < 0 || gap < nearest_gap) nearest = f, nearest_gap = gap;
    }
    const int chosen = best >= 0 ? best : nearest;
    used[chosen] = true;
    keys.push_back(chosen);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

double Coverage(const Eigen::MatrixXd& x, const std::vector<int>& keys) {
  double sum = 0;
  for (int f = 0; f < x.rows(); ++f) {
    double d = std::numeric_limits<double>::infinity();
    for (int k : keys) d = std::min(d, (x.row(f) - x.row(k)).norm());
    sum += d;
  }
  return sum / static_cast<double>(x.rows());
}

}  // namespace

Status PhaseKeyOptions::Validate() const {
  if (num_dims < 0) return InvalidArgument("phase keys: num_dims must be >= 0");
  return phase.Validate();
}

Result<PhaseKeyResult> SelectKeysByPhase(const Eigen::MatrixXd& p, int count,
                                         const PhaseKeyOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(p.rows());
  if (count < 1 || count > n)
    return InvalidArgument("phase keys: " + std::to_string(count) + " keys for " +
                           std::to_string(n) + " frames");
  PhaseKeyResult out;
  KEYANIM_ASSIGN_OR_RETURN(out.phase, EstimateGaitPhase(p, options.phase));
  const int dims = options.num_dims > 0
                       ? std::min<int>(options.num_dims, static_cast<int>(p.cols()))
                       : static_cast<int>(p.cols());
  const Eigen::MatrixXd x = p.leftCols(dims);
  Eigen::VectorXd phi(n);
  for (int f = 0; f < n; ++f) phi(f) = out.phase.phase(f) - std::floor(out.phase.phase(f));
  const double tol = 0.5 / out.phase.period;
  const Eigen::VectorXd a = Atypicality(x, phi, tol);
  // Differences below this (PCA units) are rounding: the earlier offset or frame wins.
  const double eps = 1e-9 * (1.0 + x.norm() / std::sqrt(static_cast<double>(n)));

  const double spacing = 1.0 / count;
  std::vector<double> offsets(n);
  for (int f = 0; f < n; ++f) offsets[f] = std::fmod(phi(f), spacing);
  std::sort(offsets.begin(), offsets.end());
  double best_score = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < offsets.size(); ++i) {
    if (i > 0 && offsets[i] - offsets[i - 1] <= 1e-12) continue;
    std::vector<int> keys = KeysForOffset(offsets[i], count, phi, a, tol, eps);
    double atyp = 0;
    for (int k : keys) atyp += a(k) / count;
    const double cover = Coverage(x, keys);
    const double score = cover + atyp;
    out.candidates.push_back(keys);
    if (out.keys.empty() || score < best_score - eps) {
      best_score = score;
      out.keys = std::move(keys);
      out.offset = offsets[i];
      out.coverage = cover;
      out.atypicality = atyp;
    }
  }
  for (int k : out.keys) out.key_phase.push_back(phi(k));
  return out;
}

}  // namespace keyanim
