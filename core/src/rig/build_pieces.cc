#include "keyanim/rig/build_pieces.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace keyanim {

namespace {

using Matrix4dVector = std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>>;
using VertexRef = std::pair<int, int>;  // (mesh, vertex)

int VertexOwner(const std::vector<SkinInfluence>& influences) {
  int best = -1;
  double best_weight = -1.0;
  // Not relying on the influences being sorted: the rule must hold for any
  // valid SkinnedMesh.
  for (const SkinInfluence& in : influences)
    if (in.weight > best_weight || (in.weight == best_weight && in.joint < best))
      best = in.joint, best_weight = in.weight;
  return best;
}

double WeightOf(const std::vector<SkinInfluence>& influences, int joint) {
  for (const SkinInfluence& in : influences)
    if (in.joint == joint) return in.weight;
  return 0.0;
}

int TriangleOwner(const SkinnedMesh& mesh, const std::vector<int>& owner, int f) {
  const std::array<int, 3> o = {owner[mesh.triangles(f, 0)], owner[mesh.triangles(f, 1)],
                                owner[mesh.triangles(f, 2)]};
  if (o[0] == o[1] || o[0] == o[2]) return o[0];
  if (o[1] == o[2]) return o[1];
  int best = -1;
  double best_sum = -1.0;
  for (int candidate : o) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += WeightOf(mesh.influences[mesh.triangles(f, k)], candidate);
    if (sum > best_sum || (sum == best_sum && candidate < best)) best = candidate, best_sum = sum;
  }
  return best;
}

// Area-weighted vertex normals, for meshes imported without normals.
Eigen::MatrixX3d FaceWeightedNormals(const SkinnedMesh& mesh) {
  Eigen::MatrixX3d normals = Eigen::MatrixX3d::Zero(mesh.num_vertices(), 3);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.positions.row(mesh.triangles(f, 0));
    const Eigen::Vector3d b = mesh.positions.row(mesh.triangles(f, 1));
    const Eigen::Vector3d c = mesh.positions.row(mesh.triangles(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();  // length = 2 * area
    for (int k = 0; k < 3; ++k) normals.row(mesh.triangles(f, k)) += n;
  }
  for (int v = 0; v < normals.rows(); ++v) {
    const double len = normals.row(v).norm();
    normals.row(v) =
        len > 0 ? Eigen::RowVector3d(normals.row(v) / len) : Eigen::RowVector3d(0.0, 1.0, 0.0);
  }
  return normals;
}

// How far `inverse_bind * rest_model` is from the identity, translations
// measured relative to the model size.
double BindRestDisagreement(const Eigen::Matrix4d& inverse_bind, const Eigen::Matrix4d& rest_model,
                            double size) {
  const Eigen::Matrix4d d = inverse_bind * rest_model - Eigen::Matrix4d::Identity();
  const double linear = d.topLeftCorner<3, 3>().cwiseAbs().maxCoeff();
  const double translation = d.topRightCorner<3, 1>().cwiseAbs().maxCoeff() / size;
  return std::max(linear, translation);
}

struct Frames {
  // local_from_model[m][j]: takes mesh m's vertices to joint j's piece frame.
  std::vector<Matrix4dVector> local_from_model;
  std::vector<int> bind_frame_joints;
};

Frames PieceFrames(const Rig& rig, const std::vector<bool>& weighted, double tolerance) {
  const int nj = rig.skeleton.num_joints();
  const std::vector<Eigen::Matrix4d> rest = rig.skeleton.RestModelMatrices();
  const double size = rig.Size() > 0 ? rig.Size() : 1.0;
  Frames frames;
  std::vector<bool> uses_bind(nj, false);
  for (const SkinnedMesh& mesh : rig.meshes) {
    Matrix4dVector local(nj);
    for (int j = 0; j < nj; ++j) {
      local[j] = rest[j].inverse();
      if (weighted[j] && BindRestDisagreement(mesh.inverse_bind[j], rest[j], size) > tolerance) {
        local[j] = mesh.inverse_bind[j];
        uses_bind[j] = true;
      }
    }
    frames.local_from_model.push_back(std::move(local));
  }
  for (int j = 0; j < nj; ++j)
    if (uses_bind[j]) frames.bind_frame_joints.push_back(j);
  return frames;
}

// Per joint: the (mesh, vertex) pairs of its piece and the (mesh, triangle)
// pairs it owns.
struct Assignment {
  std::vector<std::vector<int>> vertex_owner;
  std::vector<std::vector<VertexRef>> vertices;
  std::vector<std::vector<VertexRef>> triangles;
};

Assignment AssignToJoints(const Rig& rig) {
  const int nj = rig.skeleton.num_joints();
  Assignment a;
  a.vertices.resize(nj);
  a.triangles.resize(nj);
  for (int m = 0; m < static_cast<int>(rig.meshes.size()); ++m) {
    const SkinnedMesh& mesh = rig.meshes[m];
    std::vector<int> owner(mesh.num_vertices());
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      owner[v] = VertexOwner(mesh.influences[v]);
      a.vertices[owner[v]].push_back({m, v});
    }
    for (int f = 0; f < mesh.num_triangles(); ++f) {
      const int j = TriangleOwner(mesh, owner, f);
      a.triangles[j].push_back({m, f});
      for (int k = 0; k < 3; ++k) a.vertices[j].push_back({m, mesh.triangles(f, k)});
    }
    a.vertex_owner.push_back(std::move(owner));
  }
  for (auto& list : a.vertices) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return a;
}

JointPiece MakePiece(const Rig& rig, int joint, const std::vector<VertexRef>& vertices,
                     const std::vector<VertexRef>& triangles, const Frames& frames,
                     const std::vector<Eigen::MatrixX3d>& normals) {
  JointPiece piece;
  piece.joint = joint;
  const int n = static_cast<int>(vertices.size());
  piece.positions.resize(n, 3);
  piece.normals.resize(n, 3);
  bool has_uvs = true;
  for (const auto& [m, v] : vertices) has_uvs = has_uvs && rig.meshes[m].uvs.rows() > 0;
  if (has_uvs) piece.uvs.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const auto& [m, v] = vertices[i];
    const Eigen::Matrix4d& l = frames.local_from_model[m][joint];
    const Eigen::Vector3d p = rig.meshes[m].positions.row(v).transpose();
    piece.positions.row(i) = (l.topLeftCorner<3, 3>() * p + l.topRightCorner<3, 1>()).transpose();
    // Normals follow the inverse transpose (exact for scaled joints too).
    const Eigen::Matrix3d normal_matrix = l.topLeftCorner<3, 3>().inverse().transpose();
    Eigen::Vector3d nrm = normal_matrix * normals[m].row(v).transpose();
    piece.normals.row(i) = nrm.normalized().transpose();
    if (has_uvs) piece.uvs.row(i) = rig.meshes[m].uvs.row(v);
  }
  piece.source_vertex = vertices;
  piece.triangles.resize(static_cast<int>(triangles.size()), 3);
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    const auto& [m, f] = triangles[t];
    for (int k = 0; k < 3; ++k) {
      const VertexRef ref{m, rig.meshes[m].triangles(f, k)};
      // `vertices` is sorted and holds every triangle corner (AssignToJoints).
      piece.triangles(t, k) = static_cast<int>(
          std::lower_bound(vertices.begin(), vertices.end(), ref) - vertices.begin());
    }
  }
  return piece;
}

// A weighted joint that owns no vertex: the vertices it weighs with at least
// half of its strongest weight, in its piece frame.
Eigen::MatrixX3d InfluenceRegion(const Rig& rig, const Frames& frames, int joint) {
  double strongest = 0.0;
  for (const SkinnedMesh& mesh : rig.meshes)
    for (const auto& in : mesh.influences) strongest = std::max(strongest, WeightOf(in, joint));
  std::vector<Eigen::RowVector3d> pts;
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    const Eigen::Matrix4d& l = frames.local_from_model[m][joint];
    for (int v = 0; v < rig.meshes[m].num_vertices(); ++v)
      if (WeightOf(rig.meshes[m].influences[v], joint) >= 0.5 * strongest) {
        const Eigen::Vector3d p = rig.meshes[m].positions.row(v).transpose();
        pts.push_back((l.topLeftCorner<3, 3>() * p + l.topRightCorner<3, 1>()).transpose());
      }
  }
  Eigen::MatrixX3d out(static_cast<int>(pts.size()), 3);
  for (int i = 0; i < out.rows(); ++i) out.row(i) = pts[i];
  return out;
}

}  // namespace

Status PiecesOptions::Validate() const {
  if (!(bind_tolerance >= 0) || !std::isfinite(bind_tolerance))
    return InvalidArgument("pieces: bind_tolerance must be >= 0, got " +
                           std::to_string(bind_tolerance));
  if (!(min_radius_fraction >= 0) || !std::isfinite(min_radius_fraction))
    return InvalidArgument("pieces: min_radius_fraction must be >= 0, got " +
                           std::to_string(min_radius_fraction));
  return Status::Ok();
}

JointEllipsoid FitEllipsoid(const Eigen::MatrixX3d& points, int joint, double min_radius) {
  JointEllipsoid e;
  e.joint = joint;
  if (points.rows() == 0) return e;
  const Eigen::RowVector3d mean = points.colwise().mean();
  const Eigen::MatrixX3d centered = points.rowwise() - mean;
  const Eigen::Matrix3d cov = centered.transpose() * centered / static_cast<double>(points.rows());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Eigen::Matrix3d axes;
  for (int k = 0; k < 3; ++k) axes.col(k) = solver.eigenvectors().col(2 - k);  // descending
  const Eigen::MatrixX3d projected = centered * axes;
  const Eigen::RowVector3d lo = projected.colwise().minCoeff();
  const Eigen::RowVector3d hi = projected.colwise().maxCoeff();
  e.center = mean.transpose() + axes * (0.5 * (lo + hi)).transpose();
  // The extents need not follow the variances: order the axes by radius
  // (JointEllipsoid's contract). Eigenvector signs are arbitrary: make the
  // first two axes point along their largest component so fits are
  // reproducible, then close a right-handed frame.
  const Eigen::Vector3d half = (0.5 * (hi - lo)).transpose();
  std::array<int, 3> order = {0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return half[a] > half[b]; });
  for (int k = 0; k < 3; ++k) {
    e.axes.col(k) = axes.col(order[k]);
    e.radii[k] = std::max(half[order[k]], min_radius);
  }
  for (int k = 0; k < 2; ++k) {
    Eigen::Index i;
    e.axes.col(k).cwiseAbs().maxCoeff(&i);
    if (e.axes(i, k) < 0) e.axes.col(k) = -e.axes.col(k);
  }
  e.axes.col(2) = e.axes.col(0).cross(e.axes.col(1)).normalized();
  return e;
}

Eigen::MatrixX3d PieceModelPositions(const JointPiece& piece, const Eigen::Matrix4d& joint_model) {
  Eigen::MatrixX3d out = piece.positions * joint_model.topLeftCorner<3, 3>().transpose();
  out.rowwise() += joint_model.topRightCorner<3, 1>().transpose();
  return out;
}

Result<RigPieces> BuildRigPieces(const Rig& rig, const PiecesOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  KEYANIM_RETURN_IF_ERROR(rig.Validate());
  if (rig.meshes.empty())
    return FailedPrecondition(rig.source_path + ": rig has no skinned mesh to cut into pieces");
  const std::vector<bool> weighted = rig.WeightedJoints();
  const Frames frames = PieceFrames(rig, weighted, options.bind_tolerance);
  Assignment assignment = AssignToJoints(rig);
  std::vector<Eigen::MatrixX3d> normals;
  for (const SkinnedMesh& mesh : rig.meshes)
    normals.push_back(mesh.normals.rows() == mesh.num_vertices() ? mesh.normals
                                                                 : FaceWeightedNormals(mesh));
  RigPieces out;
  out.vertex_owner = std::move(assignment.vertex_owner);
  out.bind_frame_joints = frames.bind_frame_joints;
  const double min_radius = options.min_radius_fraction * rig.Size();
  for (int j = 0; j < rig.skeleton.num_joints(); ++j) {
    if (!assignment.vertices[j].empty()) {
      out.pieces.push_back(
          MakePiece(rig, j, assignment.vertices[j], assignment.triangles[j], frames, normals));
      if (options.ellipsoids)
        out.ellipsoids.push_back(FitEllipsoid(out.pieces.back().positions, j, min_radius));
    } else if (weighted[j] && options.ellipsoids) {
      out.ellipsoids.push_back(FitEllipsoid(InfluenceRegion(rig, frames, j), j, min_radius));
    }
  }
  KEYANIM_RETURN_IF_ERROR(out.Validate(rig.skeleton.num_joints()).WithContext(rig.source_path));
  return out;
}

}  // namespace keyanim
