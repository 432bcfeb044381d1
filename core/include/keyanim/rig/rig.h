// A whole rig as imported from a DCC file: skeleton, skins and animations.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "keyanim/anim/clip.h"
#include "keyanim/rig/skeleton.h"
#include "keyanim/rig/skinned_mesh.h"

namespace keyanim {

struct Rig {
  std::string source_path;  // the file it came from (for messages)
  std::string source_format;  // "gltf", "fbx", "collada", ...
  Skeleton skeleton;
  std::vector<SkinnedMesh> meshes;
  std::vector<Clip> clips;
  // What the import did to reach keyanim model space (see skeleton.h), for
  // `rig info`: the source file's up and forward axes ("+Y", "-Z", ...) and
  // the scale applied to its lengths.
  std::string source_up_axis = "+Y";
  std::string source_forward_axis = "+Z";
  double unit_scale_applied = 1.0;

  // Joints weighing at least one vertex of any mesh.
  std::vector<bool> WeightedJoints() const;
  // Root joint: the first root (in index order) with the most descendants.
  int RootJoint() const;
  // Pelvis / body joint: the first joint, walking down from the root, with
  // more than one weighted child subtree (the hips), else the root.
  int PelvisJoint() const;
  // Model-space bounding box of all meshes at rest: min (row 0), max (row 1).
  Eigen::Matrix<double, 2, 3> BoundingBox() const;
  // Length of the bounding box diagonal (the "model size" tolerances scale by).
  double Size() const;
  const Clip* FindClip(const std::string& name) const;

  // Skeleton, every mesh and every clip validate; the message starts with
  // source_path.
  Status Validate() const;
};

}  // namespace keyanim
