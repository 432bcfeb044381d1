#include "keyanim/anim/evaluate.h"

#include <algorithm>
#include <cmath>

namespace keyanim {

namespace {

double WrapDeg(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

double RotationRangeDeg(const Clip& truth, int joint, int n) {
  double range = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      range = std::max(
          range, AngleBetweenDeg(truth.frames[a][joint].rotation, truth.frames[b][joint].rotation));
  return range;
}

}  // namespace

Result<EvaluationReport> EvaluateAnimation(const Skeleton& skeleton, const Clip& predicted,
                                           const Clip& truth, const EvaluateOptions& options) {
  const int nj = skeleton.num_joints();
  const int n = predicted.num_frames();
  if (n == 0) return InvalidArgument("the predicted animation has no frames");
  if (truth.num_frames() < n)
    return InvalidArgument("the truth has " + std::to_string(truth.num_frames()) +
                           " frames, the animation " + std::to_string(n));
  for (int f = 0; f < n; ++f)
    if (static_cast<int>(predicted.frames[f].size()) != nj ||
        static_cast<int>(truth.frames[f].size()) != nj)
      return InvalidArgument("frame " + std::to_string(f) +
                             ": joint count differs from the rig's " + std::to_string(nj));
  EvaluationReport report;
  report.num_frames = n;
  double angle_sum = 0, euler_sum = 0;
  for (int j = 0; j < nj; ++j) {
    JointError je;
    je.name = skeleton.names[j];
    je.range_deg = RotationRangeDeg(truth, j, n);
    je.moving = je.range_deg > options.moving_threshold_deg;
    const Eigen::Quaterniond rest_inv = skeleton.rest_local[j].rotation.conjugate();
    for (int f = 0; f < n; ++f) {
      const Eigen::Quaterniond& p = predicted.frames[f][j].rotation;
      const Eigen::Quaterniond& t = truth.frames[f][j].rotation;
      const double a = AngleBetweenDeg(p, t);
      je.mean_deg += a;
      je.max_deg = std::max(je.max_deg, a);
      const Eigen::Vector3d ep = ToEulerXyzDeg(rest_inv * p), et = ToEulerXyzDeg(rest_inv * t);
      for (int c = 0; c < 3; ++c) je.euler_abs_deg += std::abs(WrapDeg(ep[c] - et[c]));
    }
    if (je.moving) {
      ++report.num_moving_joints;
      angle_sum += je.mean_deg;
      euler_sum += je.euler_abs_deg;
      report.max_joint_error_deg = std::max(report.max_joint_error_deg, je.max_deg);
    }
    je.mean_deg /= n;
    je.euler_abs_deg /= 3.0 * n;
    report.joints.push_back(je);
  }
  if (report.num_moving_joints == 0)
    return InvalidArgument("no joint of the truth moves by more than " +
                           std::to_string(options.moving_threshold_deg) + " deg");
  report.mean_joint_error_deg = angle_sum / (double(n) * report.num_moving_joints);
  report.euler_abs_error_sum_deg = euler_sum;
  report.euler_abs_error_deg = euler_sum / (3.0 * n * report.num_moving_joints);
  return report;
}

}  // namespace keyanim
