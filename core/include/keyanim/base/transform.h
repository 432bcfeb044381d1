// Rigid-plus-scale transforms of joints. All maths in double precision.
// Convention: column vectors, M = T * R * S (glTF's TRS), quaternions (w, x, y, z)
// in Eigen's storage, unit length, hemisphere not normalised (compare with |dot|).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace keyanim {

struct Transform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();

  // 4x4 homogeneous matrix T * R * S.
  Eigen::Matrix4d Matrix() const;
  // Decomposes an affine matrix with positive scale (no shear) into TRS.
  static Transform FromMatrix(const Eigen::Matrix4d& m);
  bool AllFinite() const;
};

// Angle in degrees between two rotations, sign-insensitive (q and -q are equal).
double AngleBetweenDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// Extrinsic XYZ Euler angles in degrees: R = Rz(z) Ry(y) Rx(x) (Blender "XYZ",
// scipy as_euler("xyz")), y in [-90, 90]. Same convention as the rigs' gt.csv.
Eigen::Vector3d ToEulerXyzDeg(const Eigen::Quaterniond& q);
Eigen::Quaterniond FromEulerXyzDeg(const Eigen::Vector3d& euler_deg);

}  // namespace keyanim
