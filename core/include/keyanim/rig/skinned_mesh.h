// A skinned triangle mesh bound to a Skeleton.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "keyanim/base/status.h"

namespace keyanim {

struct SkinInfluence {
  int joint = -1;      // index into Skeleton::names
  double weight = 0.0;
};

struct SkinnedMesh {
  std::string name;
  // #V by 3, model space, at the bind pose.
  Eigen::MatrixX3d positions;
  // #V by 3, unit normals in model space (may be empty: computed on demand).
  Eigen::MatrixX3d normals;
  // #V by 2 texture coordinates (may be empty).
  Eigen::MatrixX2d uvs;
  // #F by 3 vertex indices, counter-clockwise seen from outside.
  Eigen::MatrixX3i triangles;
  // influences[v]: the joints weighing vertex v, weights > 0, summing to 1,
  // sorted by decreasing weight (ties by joint index).
  std::vector<std::vector<SkinInfluence>> influences;
  // One per skeleton joint: model-space bind matrix inverse (identity for joints
  // the skin does not reference).
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> inverse_bind;

  int num_vertices() const { return static_cast<int>(positions.rows()); }
  int num_triangles() const { return static_cast<int>(triangles.rows()); }

  // Shapes agree with num_joints, indices in range, weights normalised, values
  // finite. The message names the mesh and the first bad vertex.
  Status Validate(int num_joints) const;
};

}  // namespace keyanim
