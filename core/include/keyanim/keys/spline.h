// Key selection by extremal points (method.md section 5; study 4.3.3, fig. 4.13):
// splines are fitted to the leading trajectories, all curves at once, adding one
// control point per step at the frame (the same frame for every curve) that
// most reduces the error in position and velocity. The control points are the keys.
//
// The spline (settled here; the study does not say): for each curve, a
// piecewise cubic Hermite spline through the control frames that matches the
// trajectory's position AND velocity there (velocity = central finite
// difference, one-sided at the clip's ends), extended beyond the first and last
// control frame by the tangent line. No anchor points: the clip's endpoints are
// ordinary candidates, and the first control point alone gives a tangent line.
// Error = Σ_frames Σ_curves (s − x)² + velocity_weight · (s′ − v)², in
// trajectory units (per frame for velocities). Ties go to the lowest frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/base/status.h"

namespace keyanim {

struct SplineKeyOptions {
  int num_curves = 4;            // leading trajectories used (clamped to the columns available)
  double velocity_weight = 1.0;  // >= 0
  Status Validate() const;
};

struct SplineKeyResult {
  std::vector<int> keys;                 // 0-based frames, increasing
  std::vector<int> selection_order;      // the same frames in the order they were added
  std::vector<double> error_after_step;  // error after each added control point
};

// `trajectories` is n x m (rows = frames). Errors: InvalidArgument for
// num_keys < 1 or > n, NaN, bad options.
Result<SplineKeyResult> SelectKeysBySpline(const Eigen::MatrixXd& trajectories, int num_keys,
                                           const SplineKeyOptions& options = {});

}  // namespace keyanim
