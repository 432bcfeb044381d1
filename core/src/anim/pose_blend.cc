#include "keyanim/anim/pose_blend.h"

#include <cmath>

#include "keyanim/anim/clip.h"

namespace keyanim {

namespace {

constexpr double kDeg = 180.0 / M_PI;

Eigen::Quaterniond ModelRotation(const Eigen::Matrix4d& m) {
  return Transform::FromMatrix(m).rotation;
}

}  // namespace

const char* BlendSpaceName(BlendSpace blend) {
  switch (blend) {
    case BlendSpace::kEuler:
      return "euler";
    case BlendSpace::kQuaternion:
      return "quaternion";
    case BlendSpace::kLogMap:
      return "logmap";
  }
  return "?";
}

Result<BlendSpace> ParseBlendSpace(const std::string& name) {
  if (name == "euler") return BlendSpace::kEuler;
  if (name == "quaternion" || name == "quat") return BlendSpace::kQuaternion;
  if (name == "logmap" || name == "log") return BlendSpace::kLogMap;
  return InvalidArgument("unknown blend '" + name + "' (expected euler, quaternion or logmap)");
}

int PoseLayout::size() const {
  return 3 + num_joints * rotation_width() + 3 * static_cast<int>(translated_joints.size());
}

int PoseLayout::RotationOffset(int joint) const {
  if (joint == pelvis) return 3;
  // Joints before the pelvis keep their index; later ones shift by the pelvis's
  // slot, which sits at the front.
  const int slot = joint < pelvis ? joint + 1 : joint;
  return 3 + slot * rotation_width();
}

int PoseLayout::TranslationOffset(int joint) const {
  for (size_t i = 0; i < translated_joints.size(); ++i)
    if (translated_joints[i] == joint)
      return 3 + num_joints * rotation_width() + 3 * static_cast<int>(i);
  return -1;
}

Result<PoseLayout> MakePoseLayout(const Skeleton& skeleton, int pelvis,
                                  const std::vector<std::vector<Transform>>& poses,
                                  const PoseLayoutOptions& options) {
  const int nj = skeleton.num_joints();
  if (pelvis < 0 || pelvis >= nj)
    return InvalidArgument("pelvis joint " + std::to_string(pelvis) + " out of range (rig has " +
                           std::to_string(nj) + " joints)");
  PoseLayout layout;
  layout.blend = options.blend;
  layout.num_joints = nj;
  layout.pelvis = pelvis;
  const double tol = options.translation_tolerance * options.size;
  for (size_t p = 0; p < poses.size(); ++p)
    if (static_cast<int>(poses[p].size()) != nj)
      return InvalidArgument("pose " + std::to_string(p) + " has " +
                             std::to_string(poses[p].size()) + " joints, the rig has " +
                             std::to_string(nj));
  for (int j = 0; j < nj; ++j) {
    if (j == pelvis) continue;
    for (const auto& pose : poses) {
      if ((pose[j].translation - skeleton.rest_local[j].translation).norm() > tol) {
        layout.translated_joints.push_back(j);
        break;
      }
    }
  }
  return layout;
}

Eigen::VectorXd EncodeRotation(BlendSpace blend, const Eigen::Quaterniond& rest_relative) {
  Eigen::Quaterniond q = rest_relative.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  switch (blend) {
    case BlendSpace::kEuler:
      return ToEulerXyzDeg(q);
    case BlendSpace::kQuaternion: {
      Eigen::VectorXd v(4);
      v << q.x(), q.y(), q.z(), q.w() - 1.0;
      return v;
    }
    case BlendSpace::kLogMap: {
      const Eigen::AngleAxisd aa(q);  // angle in [0, pi] since w >= 0
      return aa.axis() * aa.angle() * kDeg;
    }
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Quaterniond DecodeRotation(BlendSpace blend, const Eigen::VectorXd& v) {
  switch (blend) {
    case BlendSpace::kEuler:
      return FromEulerXyzDeg(v.head<3>());
    case BlendSpace::kQuaternion: {
      Eigen::Quaterniond q(v[3] + 1.0, v[0], v[1], v[2]);
      // A blend whose weights cancel out has no direction: fall back to rest.
      if (q.norm() < 1e-12) return Eigen::Quaterniond::Identity();
      return q.normalized();
    }
    case BlendSpace::kLogMap: {
      const Eigen::Vector3d r = v.head<3>() / kDeg;
      const double angle = r.norm();
      if (angle < 1e-15) return Eigen::Quaterniond::Identity();
      return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
    }
  }
  return Eigen::Quaterniond::Identity();
}

Eigen::RowVectorXd EncodePose(const PoseLayout& layout, const Skeleton& skeleton,
                              const std::vector<Transform>& local) {
  Eigen::RowVectorXd y = Eigen::RowVectorXd::Zero(layout.size());
  const int w = layout.rotation_width();
  const std::vector<Eigen::Matrix4d> model = skeleton.ModelMatrices(local);
  const std::vector<Eigen::Matrix4d> rest = skeleton.RestModelMatrices();
  const int p = layout.pelvis;
  y.head<3>() = (model[p].topRightCorner<3, 1>() - rest[p].topRightCorner<3, 1>()).transpose();
  const Eigen::Quaterniond pelvis_rel =
      ModelRotation(rest[p]).conjugate() * ModelRotation(model[p]);
  y.segment(3, w) = EncodeRotation(layout.blend, pelvis_rel).transpose();
  for (int j = 0; j < layout.num_joints; ++j) {
    if (j == p) continue;
    const Eigen::Quaterniond rel = skeleton.rest_local[j].rotation.conjugate() * local[j].rotation;
    y.segment(layout.RotationOffset(j), w) = EncodeRotation(layout.blend, rel).transpose();
  }
  for (int j : layout.translated_joints)
    y.segment<3>(layout.TranslationOffset(j)) =
        (local[j].translation - skeleton.rest_local[j].translation).transpose();
  return y;
}

std::vector<Transform> DecodePose(const PoseLayout& layout, const Skeleton& skeleton,
                                  const Eigen::RowVectorXd& y) {
  std::vector<Transform> local = skeleton.rest_local;
  const int w = layout.rotation_width();
  for (int j = 0; j < layout.num_joints; ++j) {
    if (j == layout.pelvis) continue;
    const Eigen::VectorXd v = y.segment(layout.RotationOffset(j), w).transpose();
    local[j].rotation = LocalFromRestRelative(skeleton, j, DecodeRotation(layout.blend, v));
  }
  for (int j : layout.translated_joints)
    local[j].translation += y.segment<3>(layout.TranslationOffset(j)).transpose();

  // The pelvis is stored in model space: solve its local transform under its
  // (already decoded) parent chain.
  const int p = layout.pelvis;
  const std::vector<Eigen::Matrix4d> rest = skeleton.RestModelMatrices();
  Transform world;
  world.translation = rest[p].topRightCorner<3, 1>() + y.head<3>().transpose();
  world.rotation =
      (ModelRotation(rest[p]) * DecodeRotation(layout.blend, y.segment(3, w).transpose()))
          .normalized();
  Eigen::Matrix4d parent = Eigen::Matrix4d::Identity();
  if (skeleton.parents[p] >= 0) parent = skeleton.ModelMatrices(local)[skeleton.parents[p]];
  Transform solved = Transform::FromMatrix(parent.inverse() * world.Matrix());
  solved.scale = skeleton.rest_local[p].scale;
  local[p] = solved;
  return local;
}

Eigen::Matrix<double, 1, 6> PelvisSixDof(const Skeleton& skeleton, int pelvis,
                                         const std::vector<Transform>& local) {
  const Eigen::Matrix4d m = skeleton.ModelMatrices(local)[pelvis];
  Eigen::Matrix<double, 1, 6> out;
  out.head<3>() = m.topRightCorner<3, 1>().transpose();
  out.tail<3>() = ToEulerXyzDeg(ModelRotation(m)).transpose();
  return out;
}

}  // namespace keyanim
