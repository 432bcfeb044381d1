#include "keyanim/rig/rig.h"

#include <functional>
#include <limits>

namespace keyanim {

std::vector<bool> Rig::WeightedJoints() const {
  std::vector<bool> weighted(skeleton.num_joints(), false);
  for (const SkinnedMesh& mesh : meshes)
    for (const auto& vertex : mesh.influences)
      for (const SkinInfluence& in : vertex)
        if (in.joint >= 0 && in.joint < skeleton.num_joints() && in.weight > 0) weighted[in.joint] = true;
  return weighted;
}

int Rig::RootJoint() const {
  int best = -1, best_count = -1;
  for (int r : skeleton.Roots()) {
    int count = 0;
    std::function<void(int)> walk = [&](int j) {
      ++count;
      for (int c : skeleton.Children(j)) walk(c);
    };
    walk(r);
    if (count > best_count) best = r, best_count = count;
  }
  return best;
}

int Rig::PelvisJoint() const {
  const std::vector<bool> weighted = WeightedJoints();
  // A subtree counts when any joint in it is weighted.
  std::function<bool(int)> has_weight = [&](int j) {
    if (weighted[j]) return true;
    for (int c : skeleton.Children(j))
      if (has_weight(c)) return true;
    return false;
  };
  // Walk down the single weighted chain from the root (e.g. an unweighted
  // "root" above the body); stop at the first weighted joint or branching.
  int j = RootJoint();
  while (j >= 0) {
    if (weighted[j]) return j;
    std::vector<int> live;
    for (int c : skeleton.Children(j))
      if (has_weight(c)) live.push_back(c);
    if (live.size() != 1) return j;
    j = live[0];
  }
  return RootJoint();
}

Eigen::Matrix<double, 2, 3> Rig::BoundingBox() const {
  Eigen::Matrix<double, 2, 3> box;
  box.row(0).setConstant(std::numeric_limits<double>::infinity());
  box.row(1).setConstant(-std::numeric_limits<double>::infinity());
  for (const SkinnedMesh& mesh : meshes) {
    if (mesh.num_vertices() == 0) continue;
    box.row(0) = box.row(0).cwiseMin(mesh.positions.colwise().minCoeff());
    box.row(1) = box.row(1).cwiseMax(mesh.positions.colwise().maxCoeff());
  }
  if (meshes.empty()) box.setZero();
  return box;
}

double Rig::Size() const {
  const auto box = BoundingBox();
  return (box.row(1) - box.row(0)).norm();
}

const Clip* Rig::FindClip(const std::string& name) const {
  for (const Clip& c : clips)
    if (c.name == name) return &c;
  return nullptr;
}

Status Rig::Validate() const {
  KEYANIM_RETURN_IF_ERROR(skeleton.Validate().WithContext(source_path));
  for (const SkinnedMesh& m : meshes)
    KEYANIM_RETURN_IF_ERROR(m.Validate(skeleton.num_joints()).WithContext(source_path));
  for (const Clip& c : clips)
    KEYANIM_RETURN_IF_ERROR(c.Validate(skeleton.num_joints()).WithContext(source_path));
  return Status::Ok();
}

}  // namespace keyanim
