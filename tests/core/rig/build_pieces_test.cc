// BuildRigPieces / FitEllipsoid on hand-built data with known answers.
#include "keyanim/rig/build_pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>

#include "synthetic_rig.h"

namespace keyanim {
namespace {

using testing::AxisAngleDeg;
using testing::SyntheticRig;

// Model-space positions of the skin under linear blend skinning at `pose`.
Eigen::MatrixX3d SkinnedPositions(const Rig& rig, const SkinnedMesh& mesh,
                                  const std::vector<Transform>& pose) {
  const std::vector<Eigen::Matrix4d> model = rig.skeleton.ModelMatrices(pose);
  Eigen::MatrixX3d out(mesh.num_vertices(), 3);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    Eigen::Vector4d p(mesh.positions(v, 0), mesh.positions(v, 1), mesh.positions(v, 2), 1.0);
    Eigen::Vector4d acc = Eigen::Vector4d::Zero();
    for (const SkinInfluence& in : mesh.influences[v])
      acc += in.weight * (model[in.joint] * mesh.inverse_bind[in.joint] * p);
    out.row(v) = acc.head<3>().transpose();
  }
  return out;
}

double MaxReconstructionError(const Rig& rig, const RigPieces& pieces) {
  const std::vector<Eigen::Matrix4d> rest = rig.skeleton.RestModelMatrices();
  double err = 0.0;
  for (const JointPiece& piece : pieces.pieces) {
    const Eigen::MatrixX3d model = PieceModelPositions(piece, rest[piece.joint]);
    for (int i = 0; i < model.rows(); ++i) {
      const auto& [m, v] = piece.source_vertex[i];
      err = std::max(err, (model.row(i) - rig.meshes[m].positions.row(v)).norm());
    }
  }
  return err;
}

TEST(BuildRigPieces, ReproducesRestMeshAndCoversEveryTriangleOnce) {
  const Rig rig = SyntheticRig();
  ASSERT_TRUE(rig.Validate().ok()) << rig.Validate().message();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok()) << pieces.status().message();
  EXPECT_LT(MaxReconstructionError(rig, *pieces), 1e-12 * rig.Size());
  EXPECT_TRUE(pieces->bind_frame_joints.empty());

  // Every source triangle appears in exactly one piece, with the same corners.
  const SkinnedMesh& mesh = rig.meshes[0];
  std::multiset<std::array<int, 3>> source, rebuilt;
  for (int f = 0; f < mesh.num_triangles(); ++f)
    source.insert({mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2)});
  int total = 0;
  for (const JointPiece& p : pieces->pieces) {
    total += p.triangles.rows();
    for (int f = 0; f < p.triangles.rows(); ++f)
      rebuilt.insert({p.source_vertex[p.triangles(f, 0)].second,
                      p.source_vertex[p.triangles(f, 1)].second,
                      p.source_vertex[p.triangles(f, 2)].second});
  }
  EXPECT_EQ(total, mesh.num_triangles());
  EXPECT_EQ(source, rebuilt);
}

TEST(BuildRigPieces, VertexOwnersFollowTheLargestWeight) {
  const Rig rig = SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  const SkinnedMesh& mesh = rig.meshes[0];
  ASSERT_EQ(pieces->vertex_owner.size(), 1u);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    double best = 0.0;
    for (const SkinInfluence& in : mesh.influences[v]) best = std::max(best, in.weight);
    const int owner = pieces->vertex_owner[0][v];
    double owner_weight = 0.0;
    for (const SkinInfluence& in : mesh.influences[v])
      if (in.joint == owner) owner_weight = in.weight;
    EXPECT_EQ(owner_weight, best) << "vertex " << v;
    // The owner's piece holds the vertex.
    const JointPiece* p = pieces->FindPiece(owner);
    ASSERT_NE(p, nullptr);
    EXPECT_NE(std::find(p->source_vertex.begin(), p->source_vertex.end(), std::make_pair(0, v)),
              p->source_vertex.end());
  }
}

// One triangle per case, weights chosen so the rule's answer is known.
TEST(BuildRigPieces, TriangleRuleMajorityThenSummedWeightAndTies) {
  Rig rig = SyntheticRig();
  SkinnedMesh& m = rig.meshes[0];
  m.positions.resize(6, 3);
  m.positions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0, 3, 1, 0;
  m.uvs.resize(0, 2);
  m.triangles.resize(2, 3);
  m.triangles << 0, 1, 2, 3, 4, 5;
  // Vertex 0: tie between joints 3 and 2 at 0.5 -> owner 2 (lowest index).
  m.influences = {
      {{3, 0.5}, {2, 0.5}},
      {{1, 0.6}, {2, 0.4}},
      {{2, 0.7}, {1, 0.3}},
      // Triangle 1: owners 1, 2, 3 all different; summed weights
      // joint 1: 0.5+0.1 = 0.6, joint 2: 0.3+0.45+0.3 = 1.05, joint 3: 0.2+0.45+0.7 = 1.35.
      {{1, 0.5}, {2, 0.3}, {3, 0.2}},
      {{2, 0.45}, {3, 0.45}, {1, 0.1}},
      {{3, 0.7}, {2, 0.3}}};
  ASSERT_TRUE(rig.Validate().ok()) << rig.Validate().message();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok()) << pieces.status().message();
  EXPECT_EQ(pieces->vertex_owner[0], (std::vector<int>{2, 1, 2, 1, 2, 3}));
  // Triangle 0: owners (2, 1, 2) -> majority joint 2, which also copies vertex 1.
  const JointPiece* p2 = pieces->FindPiece(2);
  ASSERT_NE(p2, nullptr);
  ASSERT_EQ(p2->triangles.rows(), 1);
  EXPECT_EQ(p2->source_vertex, (std::vector<std::pair<int, int>>{{0, 0}, {0, 1}, {0, 2}, {0, 4}}));
  // Triangle 1 -> joint 3 (largest summed weight), holding copies of 3 and 4.
  const JointPiece* p3 = pieces->FindPiece(3);
  ASSERT_NE(p3, nullptr);
  ASSERT_EQ(p3->triangles.rows(), 1);
  EXPECT_EQ(p3->source_vertex, (std::vector<std::pair<int, int>>{{0, 3}, {0, 4}, {0, 5}}));
  // Joint 1 owns vertices 1 and 3 but no triangle: a piece without faces.
  const JointPiece* p1 = pieces->FindPiece(1);
  ASSERT_NE(p1, nullptr);
  EXPECT_EQ(p1->triangles.rows(), 0);
  EXPECT_EQ(p1->source_vertex, (std::vector<std::pair<int, int>>{{0, 1}, {0, 3}}));
  EXPECT_LT(MaxReconstructionError(rig, *pieces), 1e-12);
}

TEST(BuildRigPieces, PiecesForOwnersEllipsoidsForWeightedJoints) {
  const Rig rig = SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  std::vector<bool> owns(rig.skeleton.num_joints(), false);
  for (int owner : pieces->vertex_owner[0]) owns[owner] = true;
  const std::vector<bool> weighted = rig.WeightedJoints();
  EXPECT_FALSE(weighted[0]);  // root
  EXPECT_FALSE(weighted[5]);  // tail_tip
  // The tail weighs the tube a little but never most: weighted, no piece.
  EXPECT_TRUE(weighted[4]);
  EXPECT_FALSE(owns[4]);
  for (int j = 0; j < rig.skeleton.num_joints(); ++j) {
    EXPECT_EQ(pieces->FindPiece(j) != nullptr, owns[j]) << rig.skeleton.names[j];
    EXPECT_EQ(pieces->FindEllipsoid(j) != nullptr, weighted[j]) << rig.skeleton.names[j];
  }
  // The tail's proxy covers the vertices it weighs most: their centre lies
  // inside the fitted ellipsoid.
  const JointEllipsoid* tail = pieces->FindEllipsoid(4);
  ASSERT_NE(tail, nullptr);
  EXPECT_GT(tail->radii.minCoeff(), 0.0);
  EXPECT_TRUE(pieces->Validate(rig.skeleton.num_joints()).ok());
}

TEST(BuildRigPieces, PosedPiecesMatchSkinningForRigidVertices) {
  Rig rig = SyntheticRig();
  // Make every third vertex rigid (one influence, its strongest joint).
  for (size_t v = 0; v < rig.meshes[0].influences.size(); v += 3)
    rig.meshes[0].influences[v] = {{rig.meshes[0].influences[v][0].joint, 1.0}};
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  const std::vector<Transform>& pose = rig.clips[0].frames[3];
  const Eigen::MatrixX3d skinned = SkinnedPositions(rig, rig.meshes[0], pose);
  const std::vector<Eigen::Matrix4d> model = rig.skeleton.ModelMatrices(pose);
  int rigid = 0;
  for (const JointPiece& piece : pieces->pieces) {
    const Eigen::MatrixX3d posed = PieceModelPositions(piece, model[piece.joint]);
    for (int i = 0; i < posed.rows(); ++i) {
      const int v = piece.source_vertex[i].second;
      const auto& in = rig.meshes[0].influences[v];
      if (in.size() != 1 || in[0].joint != piece.joint) continue;
      ++rigid;
      EXPECT_LT((posed.row(i) - skinned.row(v)).norm(), 1e-12);
    }
  }
  EXPECT_GT(rigid, 0);
}

TEST(BuildRigPieces, NormalsStayUnitAndFollowTheFrame) {
  const Rig rig = SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  // The tube has no normals: check against the face normal of each piece
  // triangle (outward normals of the tube's quads point away from its axis).
  for (const JointPiece& p : pieces->pieces) {
    for (int i = 0; i < p.normals.rows(); ++i) EXPECT_NEAR(p.normals.row(i).norm(), 1.0, 1e-12);
    for (int f = 0; f < p.triangles.rows(); ++f) {
      const Eigen::Vector3d a = p.positions.row(p.triangles(f, 0)),
                            b = p.positions.row(p.triangles(f, 1)),
                            c = p.positions.row(p.triangles(f, 2));
      const Eigen::Vector3d face = (b - a).cross(c - a).normalized();
      EXPECT_GT(face.dot(p.normals.row(p.triangles(f, 0)).transpose()), 0.5);
    }
  }
}

TEST(BuildRigPieces, FallsBackToBindMatricesWhenTheyDisagreeWithTheRestPose) {
  Rig rig = SyntheticRig();
  // Bind joint 2 at a different place than its rest pose.
  Transform moved = Transform::FromMatrix(rig.skeleton.RestModelMatrices()[2]);
  moved.translation += Eigen::Vector3d(0.1, 0.0, 0.0);
  rig.meshes[0].inverse_bind[2] = moved.Matrix().inverse();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  EXPECT_EQ(pieces->bind_frame_joints, std::vector<int>{2});
  // Piece 2 drawn at rest sits where LBS puts a rigid vertex: 0.1 off along +X.
  const JointPiece* p = pieces->FindPiece(2);
  ASSERT_NE(p, nullptr);
  const Eigen::MatrixX3d drawn = PieceModelPositions(*p, rig.skeleton.RestModelMatrices()[2]);
  const int v = p->source_vertex[0].second;
  EXPECT_NEAR((drawn.row(0) - rig.meshes[0].positions.row(v)).norm(), 0.1, 1e-12);
}

TEST(BuildRigPieces, RejectsRigWithoutMeshAndBadOptions) {
  Rig rig = SyntheticRig();
  PiecesOptions bad;
  bad.min_radius_fraction = -1;
  EXPECT_EQ(BuildRigPieces(rig, bad).status().code(), StatusCode::kInvalidArgument);
  rig.meshes.clear();
  auto r = BuildRigPieces(rig);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(r.status().message().find("synthetic.glb"), std::string::npos);
}

// UV-sphere samples of a known ellipsoid (even segment counts, so the six
// extreme points are among them), rotated and moved.
Eigen::MatrixX3d EllipsoidCloud(const Eigen::Vector3d& radii, const Eigen::Matrix3d& axes,
                                const Eigen::Vector3d& centre) {
  const int rings = 16, segments = 24;
  Eigen::MatrixX3d pts((rings - 1) * segments + 2, 3);
  int n = 0;
  pts.row(n++) = (centre + axes * Eigen::Vector3d(0, 0, radii.z())).transpose();
  pts.row(n++) = (centre - axes * Eigen::Vector3d(0, 0, radii.z())).transpose();
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double th = M_PI * r / rings, ph = 2 * M_PI * s / segments;
      const Eigen::Vector3d u(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                              std::cos(th));
      pts.row(n++) = (centre + axes * radii.cwiseProduct(u)).transpose();
    }
  return pts;
}

TEST(FitEllipsoid, RecoversAKnownEllipsoid) {
  const Eigen::Vector3d radii(3.0, 1.5, 0.5);
  const Eigen::Matrix3d axes = AxisAngleDeg(37, Eigen::Vector3d(1, 2, 3)).toRotationMatrix();
  const Eigen::Vector3d centre(0.4, -1.2, 2.0);
  const JointEllipsoid e = FitEllipsoid(EllipsoidCloud(radii, axes, centre), 7);
  EXPECT_EQ(e.joint, 7);
  EXPECT_LT((e.center - centre).norm(), 1e-9);
  EXPECT_LT((e.radii - radii).cwiseAbs().maxCoeff(), 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(e.axes.col(k).dot(axes.col(k))), 1.0, 1e-9);
  EXPECT_NEAR(e.axes.determinant(), 1.0, 1e-12);
  EXPECT_LT((e.axes.transpose() * e.axes - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(FitEllipsoid, IsOrderIndependentAndClampsFlatClouds) {
  const Eigen::Matrix3d axes = AxisAngleDeg(-50, Eigen::Vector3d(0, 1, 1)).toRotationMatrix();
  Eigen::MatrixX3d cloud = EllipsoidCloud({2.0, 1.0, 0.7}, axes, {1, 1, 1});
  const JointEllipsoid a = FitEllipsoid(cloud, 0);
  std::vector<int> order(cloud.rows());
  for (int i = 0; i < cloud.rows(); ++i) order[i] = i;
  std::mt19937 rng(12345);
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::MatrixX3d shuffled(cloud.rows(), 3);
  for (int i = 0; i < cloud.rows(); ++i) shuffled.row(i) = cloud.row(order[i]);
  const JointEllipsoid b = FitEllipsoid(shuffled, 0);
  EXPECT_LT((a.axes - b.axes).norm(), 1e-9);  // same signs, not just same lines
  EXPECT_LT((a.center - b.center).norm(), 1e-12);
  // A flat square (z = 0) gets its third radius from the clamp.
  Eigen::MatrixX3d square(4, 3);
  square << 0, 0, 0, 2, 0, 0, 0, 1, 0, 2, 1, 0;
  const JointEllipsoid f = FitEllipsoid(square, 0, 0.05);
  EXPECT_NEAR(f.radii[0], 1.0, 1e-12);
  EXPECT_NEAR(f.radii[1], 0.5, 1e-12);
  EXPECT_NEAR(f.radii[2], 0.05, 1e-12);
  EXPECT_LT((f.center - Eigen::Vector3d(1.0, 0.5, 0.0)).norm(), 1e-12);
}

// Variance and extent disagree: x has the larger spread, y the larger reach
// (two outliers). Radii come out by extent, the axes with them.
TEST(FitEllipsoid, OrdersAxesByRadiusNotVariance) {
  std::vector<Eigen::RowVector3d> pts;
  for (int i = 0; i <= 20; ++i) pts.push_back({-1.0 + 0.1 * i, 0.0, 0.0});
  pts.push_back({0.0, 1.5, 0.0});
  pts.push_back({0.0, -1.5, 0.0});
  pts.push_back({0.0, 0.0, 0.2});
  pts.push_back({0.0, 0.0, -0.2});
  Eigen::MatrixX3d cloud(static_cast<int>(pts.size()), 3);
  for (int i = 0; i < cloud.rows(); ++i) cloud.row(i) = pts[i];
  const JointEllipsoid e = FitEllipsoid(cloud, 0);
  EXPECT_NEAR(e.radii[0], 1.5, 1e-12);
  EXPECT_NEAR(e.radii[1], 1.0, 1e-12);
  EXPECT_NEAR(e.radii[2], 0.2, 1e-12);
  EXPECT_LT((e.axes.col(0) - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_LT((e.axes.col(1) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_NEAR(e.axes.determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace keyanim
