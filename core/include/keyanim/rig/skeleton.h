// The joint hierarchy of a rig.
//
// Coordinate frame ("keyanim model space"): right-handed, +Y up, the animal faces
// +Z, its left side is +X; lengths in the rig's own units (glTF metres or game
// units; FBX centimetre scale is removed on import so an FBX and a glb of one rig
// agree). Joint transforms are local to the parent joint; a root joint's are in
// model space.
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/base/transform.h"

namespace keyanim {

struct Skeleton {
  // One entry per joint; parents[i] < i is not required but parents[i] != i.
  std::vector<std::string> names;
  std::vector<int> parents;          // -1 for a root joint
  std::vector<Transform> rest_local;  // rest (bind) pose, local to the parent

  int num_joints() const { return static_cast<int>(names.size()); }
  // Index of the joint named `name`, or -1.
  int Find(const std::string& name) const;
  std::vector<int> Roots() const;
  std::vector<int> Children(int joint) const;
  // Joints ordered so that every parent precedes its children (stable: by index).
  std::vector<int> TopologicalOrder() const;

  // Model-space matrices of the joints from local transforms (one per joint).
  std::vector<Eigen::Matrix4d> ModelMatrices(const std::vector<Transform>& local) const;
  std::vector<Eigen::Matrix4d> RestModelMatrices() const { return ModelMatrices(rest_local); }

  // Sizes agree, names unique and non-empty, parents in range and acyclic,
  // transforms finite. The message names the offending joint.
  Status Validate() const;
};

}  // namespace keyanim
