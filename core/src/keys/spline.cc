#include "keyanim/keys/spline.h"

#include <algorithm>
#include <limits>
#include <string>

namespace keyanim {

Status SplineKeyOptions::Validate() const {
  if (num_curves < 1) return InvalidArgument("spline keys: num_curves must be >= 1");
  if (!(velocity_weight >= 0.0))
    return InvalidArgument("spline keys: velocity_weight must be >= 0");
  if (max_refine_passes < 0) return InvalidArgument("spline keys: max_refine_passes must be >= 0");
  return Status::Ok();
}

namespace {

Eigen::MatrixXd Velocities(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd v(n, x.cols());
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Index a = std::max<Eigen::Index>(t - 1, 0),
                       b = std::min<Eigen::Index>(t + 1, n - 1);
    v.row(t) = (x.row(b) - x.row(a)) / static_cast<double>(b - a);
  }
  return v;
}

// Error of the Hermite spline through the sorted control frames `ctrl`.
// Scalar loops (no temporaries): this runs n times per added key.
double SplineError(const Eigen::MatrixXd& x, const Eigen::MatrixXd& v, const std::vector<int>& ctrl,
                   double wv) {
  const int n = static_cast<int>(x.rows()), m = static_cast<int>(x.cols());
  double err = 0.0;
  size_t seg = 0;
  for (int t = 0; t < n; ++t) {
    while (seg + 1 < ctrl.size() && t > ctrl[seg + 1]) ++seg;
    const bool outside = t <= ctrl.front() || t >= ctrl.back();
    const int f = t <= ctrl.front() ? ctrl.front() : ctrl.back();
    const int a = ctrl[seg], b = ctrl[std::min(seg + 1, ctrl.size() - 1)];
    const double h = std::max(1, b - a), u = (t - a) / h, u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = (u3 - 2 * u2 + u) * h, h01 = -2 * u3 + 3 * u2,
                 h11 = (u3 - u2) * h;
    const double d00 = (6 * u2 - 6 * u) / h, d10 = 3 * u2 - 4 * u + 1, d11 = 3 * u2 - 2 * u;
    for (int c = 0; c < m; ++c) {
      double s, ds;
      if (outside) {
        s = x(f, c) + (t - f) * v(f, c);
        ds = v(f, c);
      } else {
        s = h00 * x(a, c) + h10 * v(a, c) + h01 * x(b, c) + h11 * v(b, c);
        ds = d00 * (x(a, c) - x(b, c)) + d10 * v(a, c) + d11 * v(b, c);
      }
      const double e = s - x(t, c), de = ds - v(t, c);
      err += e * e + wv * de * de;
    }
  }
  return err;
}

// Local refinement of the greedy choice: the greedy step never revisits a
// control point, and on short clips an early one often sits a frame off the
// extremum once later points are in. Each pass tries, for every control
// point in order, the free neighbour frames t - 1 then t + 1 and keeps the
// first that lowers the spline error. A neighbour move never changes the
// order, so `ctrl` stays sorted; the error falls strictly, so it ends.
double RefineByNeighbours(const Eigen::MatrixXd& x, const Eigen::MatrixXd& v, double wv,
                          int max_passes, std::vector<int>* ctrl) {
  const int n = static_cast<int>(x.rows());
  double cur = SplineError(x, v, *ctrl, wv);
  for (int pass = 0; pass < max_passes; ++pass) {
    bool moved = false;
    for (size_t i = 0; i < ctrl->size(); ++i) {
      for (int d : {-1, 1}) {
        const int f = (*ctrl)[i] + d;
        if (f < 0 || f >= n || std::binary_search(ctrl->begin(), ctrl->end(), f)) continue;
        std::vector<int> trial = *ctrl;
        trial[i] = f;
        const double e = SplineError(x, v, trial, wv);
        if (e < cur - 1e-12 * std::max(1.0, cur)) {
          cur = e, *ctrl = trial, moved = true;
          break;
        }
      }
    }
    if (!moved) break;
  }
  return cur;
}

}  // namespace

Result<SplineKeyResult> SelectKeysBySpline(const Eigen::MatrixXd& trajectories, int num_keys,
                                           const SplineKeyOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(trajectories.rows());
  if (num_keys < 1 || num_keys > n)
    return InvalidArgument("spline keys: " + std::to_string(num_keys) + " keys for " +
                           std::to_string(n) + " frames");
  if (trajectories.cols() < 1) return InvalidArgument("spline keys: no trajectories");
  if (!trajectories.allFinite()) return InvalidArgument("spline keys: trajectories contain NaN");
  const int m = std::min<int>(options.num_curves, static_cast<int>(trajectories.cols()));
  const Eigen::MatrixXd x = trajectories.leftCols(m);
  const Eigen::MatrixXd v = Velocities(x);
  SplineKeyResult out;
  std::vector<int> ctrl;
  while (static_cast<int>(ctrl.size()) < num_keys) {
    double best = std::numeric_limits<double>::infinity();
    int best_f = -1;
    for (int f = 0; f < n; ++f) {
      if (std::binary_search(ctrl.begin(), ctrl.end(), f)) continue;
      std::vector<int> trial = ctrl;
      trial.insert(std::upper_bound(trial.begin(), trial.end(), f), f);
      const double e = SplineError(x, v, trial, options.velocity_weight);
      if (e < best) best = e, best_f = f;
    }
    ctrl.insert(std::upper_bound(ctrl.begin(), ctrl.end(), best_f), best_f);
    out.selection_order.push_back(best_f);
    out.error_after_step.push_back(best);
  }
  out.error_before_refinement = out.error_after_step.back();
  out.error = RefineByNeighbours(x, v, options.velocity_weight, options.max_refine_passes, &ctrl);
  out.keys = ctrl;
  return out;
}

// The same Hermite segments as SplineError, at fractional t (kept separate:
// SplineError's scalar loop is the search's hot path).
Result<Eigen::MatrixXd> EvaluateSplineFit(const Eigen::MatrixXd& trajectories,
                                          std::vector<int> ctrl, int samples_per_frame,
                                          const SplineKeyOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(trajectories.rows());
  if (ctrl.empty()) return InvalidArgument("spline fit: no control frame");
  if (samples_per_frame < 1) return InvalidArgument("spline fit: samples per frame must be >= 1");
  std::sort(ctrl.begin(), ctrl.end());
  for (size_t i = 0; i < ctrl.size(); ++i)
    if (ctrl[i] < 0 || ctrl[i] >= n || (i && ctrl[i] == ctrl[i - 1]))
      return InvalidArgument("spline fit: control frame " + std::to_string(ctrl[i]) +
                             " is repeated or outside the " + std::to_string(n) + " frames");
  const int m = std::min<int>(options.num_curves, static_cast<int>(trajectories.cols()));
  const Eigen::MatrixXd x = trajectories.leftCols(m);
  const Eigen::MatrixXd v = Velocities(x);
  const int samples = (n - 1) * samples_per_frame + 1;
  Eigen::MatrixXd out(samples, m);
  size_t seg = 0;
  for (int i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / samples_per_frame;
    while (seg + 1 < ctrl.size() && t > ctrl[seg + 1]) ++seg;
    if (t <= ctrl.front() || t >= ctrl.back()) {
      const int f = t <= ctrl.front() ? ctrl.front() : ctrl.back();
      out.row(i) = x.row(f) + (t - f) * v.row(f);
      continue;
    }
    const int a = ctrl[seg], b = ctrl[seg + 1];
    const double h = std::max(1, b - a), u = (t - a) / h, u2 = u * u, u3 = u2 * u;
    out.row(i) = (2 * u3 - 3 * u2 + 1) * x.row(a) + (u3 - 2 * u2 + u) * h * v.row(a) +
                 (-2 * u3 + 3 * u2) * x.row(b) + (u3 - u2) * h * v.row(b);
  }
  return out;
}

}  // namespace keyanim
