#include "keyanim/base/transform.h"

#include <algorithm>
#include <cmath>

namespace keyanim {

Eigen::Matrix4d Transform::Matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.normalized().toRotationMatrix() * scale.asDiagonal();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Transform Transform::FromMatrix(const Eigen::Matrix4d& m) {
  Transform t;
  t.translation = m.topRightCorner<3, 1>();
  Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  for (int i = 0; i < 3; ++i) t.scale[i] = a.col(i).norm();
  // A mirrored basis has negative determinant: put the sign into one scale axis
  // so the rotation stays proper.
  if (a.determinant() < 0) t.scale[0] = -t.scale[0];
  Eigen::Matrix3d r = a * t.scale.cwiseInverse().asDiagonal();
  t.rotation = Eigen::Quaterniond(r).normalized();
  return t;
}

bool Transform::AllFinite() const {
  return translation.allFinite() && rotation.coeffs().allFinite() && scale.allFinite();
}

double AngleBetweenDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  double d = std::abs(a.normalized().dot(b.normalized()));
  d = std::min(1.0, d);
  return 2.0 * std::acos(d) * 180.0 / M_PI;
}

Eigen::Vector3d ToEulerXyzDeg(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  // R = Rz Ry Rx: r(2,0) = -sin(y).
  const double sy = std::clamp(-r(2, 0), -1.0, 1.0);
  double x, y = std::asin(sy), z;
  if (std::abs(sy) < 1.0 - 1e-12) {
    x = std::atan2(r(2, 1), r(2, 2));
    z = std::atan2(r(1, 0), r(0, 0));
  } else {  // gimbal lock: put everything in x
    z = 0.0;
    x = std::atan2(-r(1, 2), r(1, 1));
  }
  return Eigen::Vector3d(x, y, z) * 180.0 / M_PI;
}

Eigen::Quaterniond FromEulerXyzDeg(const Eigen::Vector3d& e) {
  const Eigen::Vector3d r = e * M_PI / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()));
}

}  // namespace keyanim
