#include "keyanim/rig/skeleton.h"

#include <set>

namespace keyanim {

int Skeleton::Find(const std::string& name) const {
  for (int i = 0; i < num_joints(); ++i)
    if (names[i] == name) return i;
  return -1;
}

std::vector<int> Skeleton::Roots() const {
  std::vector<int> roots;
  for (int i = 0; i < num_joints(); ++i)
    if (parents[i] < 0) roots.push_back(i);
  return roots;
}

std::vector<int> Skeleton::Children(int joint) const {
  std::vector<int> children;
  for (int i = 0; i < num_joints(); ++i)
    if (parents[i] == joint) children.push_back(i);
  return children;
}

std::vector<int> Skeleton::TopologicalOrder() const {
  std::vector<int> order;
  order.reserve(num_joints());
  std::vector<int> stack;
  // Depth-first from each root, children visited in index order, so the order
  // is stable across runs and formats.
  std::vector<int> roots = Roots();
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back(*it);
  while (!stack.empty()) {
    int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    std::vector<int> children = Children(j);
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return order;
}

std::vector<Eigen::Matrix4d> Skeleton::ModelMatrices(const std::vector<Transform>& local) const {
  std::vector<Eigen::Matrix4d> model(num_joints(), Eigen::Matrix4d::Identity());
  for (int j : TopologicalOrder()) {
    const Eigen::Matrix4d m = local[j].Matrix();
    model[j] = parents[j] < 0 ? m : Eigen::Matrix4d(model[parents[j]] * m);
  }
  return model;
}

Status Skeleton::Validate() const {
  const size_t n = names.size();
  if (n == 0) return FailedPrecondition("skeleton has no joints");
  if (parents.size() != n || rest_local.size() != n)
    return Internal("skeleton arrays disagree: " + std::to_string(n) + " names, " +
                    std::to_string(parents.size()) + " parents, " +
                    std::to_string(rest_local.size()) + " rest transforms");
  std::set<std::string> seen;
  for (size_t i = 0; i < n; ++i) {
    if (names[i].empty()) return InvalidArgument("joint " + std::to_string(i) + " has no name");
    if (!seen.insert(names[i]).second) return InvalidArgument("duplicate joint name '" + names[i] + "'");
    if (parents[i] < -1 || parents[i] >= static_cast<int>(n) || parents[i] == static_cast<int>(i))
      return InvalidArgument("joint '" + names[i] + "' has invalid parent " +
                             std::to_string(parents[i]));
    if (!rest_local[i].AllFinite())
      return InvalidArgument("joint '" + names[i] + "' has a non-finite (NaN/inf) rest transform");
  }
  if (TopologicalOrder().size() != n) return InvalidArgument("joint hierarchy has a cycle");
  return Status::Ok();
}

}  // namespace keyanim
