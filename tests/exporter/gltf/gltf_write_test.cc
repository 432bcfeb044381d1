// WriteRigGltf: export -> ImportRig keeps the hierarchy, rest pose and every
// frame of every animation; Assimp itself reads the file; the pieces and
// ellipsoids in the file sit where the rest mesh is.
#include "keyanim/exporter/gltf_write.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "keyanim/exporter/rig_import.h"
#include "keyanim/rig/build_pieces.h"
#include "synthetic_rig.h"
#include "test_data.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;

struct RoundTripError {
  double rest = 0;       // rest translation (/ size) and rotation (quaternion components)
  double animation = 0;  // same, over every frame of every clip
};

double QuatDiff(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Vector4d x = a.normalized().coeffs(), y = b.normalized().coeffs();
  return std::min((x - y).cwiseAbs().maxCoeff(), (x + y).cwiseAbs().maxCoeff());
}

// Rotation (quaternion components) and translation (/ model size). Scale is
// checked apart, looser: joint frames carry no scale (rig_import.h), but the
// FBX import leaves up to ~1e-5 of decomposition noise around 1 in them.
double TransformDiff(const Transform& a, const Transform& b, double size) {
  EXPECT_LT((a.scale - b.scale).cwiseAbs().maxCoeff(), 1e-4);
  return std::max(QuatDiff(a.rotation, b.rotation),
                  (a.translation - b.translation).cwiseAbs().maxCoeff() / size);
}

// Compares `back` with `rig` joint by name: same joint set, same parents
// (by name), rest transforms and clips. Fails the test on structural mismatch.
RoundTripError CompareRigs(const Rig& rig, const Rig& back) {
  RoundTripError err;
  const Skeleton& s = rig.skeleton;
  EXPECT_EQ(back.skeleton.num_joints(), s.num_joints());
  std::vector<int> map(s.num_joints(), -1);
  for (int j = 0; j < s.num_joints(); ++j) {
    map[j] = back.skeleton.Find(s.names[j]);
    EXPECT_GE(map[j], 0) << "joint " << s.names[j] << " lost";
    if (map[j] < 0) return {1e9, 1e9};
  }
  const double size = rig.Size();
  for (int j = 0; j < s.num_joints(); ++j) {
    const int p = back.skeleton.parents[map[j]];
    EXPECT_EQ(p < 0 ? std::string("-") : back.skeleton.names[p],
              s.parents[j] < 0 ? std::string("-") : s.names[s.parents[j]])
        << "parent of " << s.names[j];
    err.rest =
        std::max(err.rest, TransformDiff(s.rest_local[j], back.skeleton.rest_local[map[j]], size));
  }
  EXPECT_EQ(back.clips.size(), rig.clips.size());
  for (const Clip& clip : rig.clips) {
    const Clip* other = back.FindClip(clip.name);
    EXPECT_NE(other, nullptr) << "clip " << clip.name << " lost";
    if (other == nullptr) return {err.rest, 1e9};
    EXPECT_EQ(other->num_frames(), clip.num_frames()) << clip.name;
    EXPECT_NEAR(other->fps, clip.fps, 1e-9) << clip.name;
    const int nf = std::min(other->num_frames(), clip.num_frames());
    for (int f = 0; f < nf; ++f)
      for (int j = 0; j < s.num_joints(); ++j)
        err.animation = std::max(err.animation,
                                 TransformDiff(clip.frames[f][j], other->frames[f][map[j]], size));
  }
  return err;
}

std::string Tmp(const std::string& test, const std::string& file) {
  return testing::TempDir(test) + "/" + file;
}

TEST(WriteRigGltf, SyntheticRoundTripWithSkin) {
  const Rig rig = testing::SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok()) << pieces.status().message();
  const std::string out = Tmp("synthetic_skin", "synthetic.glb");
  GltfWriteOptions options;
  options.skinned_mesh = true;
  auto summary = WriteRigGltf(out, rig, &*pieces, options);
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_EQ(summary->joints, 6);
  int drawable = 0;
  for (const JointPiece& p : pieces->pieces) drawable += p.triangles.rows() > 0 ? 1 : 0;
  EXPECT_EQ(summary->pieces, drawable);
  EXPECT_EQ(summary->ellipsoids, static_cast<int>(pieces->ellipsoids.size()));
  EXPECT_EQ(summary->animations, 2);
  EXPECT_EQ(summary->bytes, fs::file_size(out));
  auto back = ImportRig(out);
  ASSERT_TRUE(back.ok()) << back.status().message();
  const RoundTripError err = CompareRigs(rig, *back);
  EXPECT_LT(err.rest, 1e-5);
  EXPECT_LT(err.animation, 1e-5);
  // The skinned mesh comes back first, vertex for vertex.
  const SkinnedMesh* found = nullptr;
  for (const SkinnedMesh& mesh : back->meshes)
    if (mesh.name == "tube") found = &mesh;
  ASSERT_NE(found, nullptr);
  const SkinnedMesh& m = *found;
  ASSERT_EQ(m.num_vertices(), rig.meshes[0].num_vertices());
  EXPECT_LT((m.positions - rig.meshes[0].positions).cwiseAbs().maxCoeff(), 1e-5 * rig.Size());
  for (int v = 0; v < m.num_vertices(); ++v) {
    ASSERT_EQ(m.influences[v].size(), rig.meshes[0].influences[v].size()) << v;
    for (size_t k = 0; k < m.influences[v].size(); ++k) {
      EXPECT_EQ(back->skeleton.names[m.influences[v][k].joint],
                rig.skeleton.names[rig.meshes[0].influences[v][k].joint]);
      EXPECT_NEAR(m.influences[v][k].weight, rig.meshes[0].influences[v][k].weight, 1e-6);
    }
  }
}

TEST(WriteRigGltf, SyntheticRoundTripProxiesOnly) {
  const Rig rig = testing::SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  const std::string out = Tmp("synthetic_proxies", "synthetic.glb");
  ASSERT_TRUE(WriteRigGltf(out, rig, &*pieces).ok());
  // No skin: keyanim reads the joints from the animated nodes.
  EXPECT_EQ(ImportRig(out).status().code(), StatusCode::kFailedPrecondition);
  RigImportOptions no_skin;
  no_skin.require_skin = false;
  auto back = ImportRig(out, no_skin);
  ASSERT_TRUE(back.ok()) << back.status().message();
  const RoundTripError err = CompareRigs(rig, *back);
  EXPECT_LT(err.rest, 1e-5);
  EXPECT_LT(err.animation, 1e-5);
}

const aiNode* FindAiNode(const aiNode* n, const std::string& name) {
  if (name == n->mName.C_Str()) return n;
  for (unsigned i = 0; i < n->mNumChildren; ++i)
    if (const aiNode* f = FindAiNode(n->mChildren[i], name)) return f;
  return nullptr;
}

Eigen::Matrix4d AiWorld(const aiNode* n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (; n != nullptr; n = n->mParent) {
    const aiMatrix4x4& a = n->mTransformation;
    Eigen::Matrix4d l;
    l << a.a1, a.a2, a.a3, a.a4, a.b1, a.b2, a.b3, a.b4, a.c1, a.c2, a.c3, a.c4, a.d1, a.d2, a.d3,
        a.d4;
    m = l * m;
  }
  return m;
}

struct AssimpCheck {
  double piece_error = 0;  // max |world(piece node) * vertex - rest vertex| / size
  double key_error = 0;    // max quaternion component error of rotation keys
};

// Reads `path` with Assimp alone and checks hierarchy, animations, pieces.
AssimpCheck CheckWithAssimp(const std::string& path, const Rig& rig, const RigPieces& pieces) {
  AssimpCheck check;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  if (scene == nullptr) return {1e9, 1e9};
  const Skeleton& s = rig.skeleton;
  for (int j = 0; j < s.num_joints(); ++j) {
    const aiNode* node = FindAiNode(scene->mRootNode, s.names[j]);
    EXPECT_NE(node, nullptr) << s.names[j];
    if (node == nullptr) return {1e9, 1e9};
    const std::string parent = node->mParent ? node->mParent->mName.C_Str() : "";
    EXPECT_EQ(parent, s.parents[j] < 0 ? std::string("Armature") : s.names[s.parents[j]]);
  }
  const std::vector<Eigen::Matrix4d> rest = s.RestModelMatrices();
  for (const JointPiece& p : pieces.pieces) {
    if (p.triangles.rows() == 0) {  // not written
      EXPECT_EQ(FindAiNode(scene->mRootNode, s.names[p.joint] + ".piece"), nullptr);
      continue;
    }
    const aiNode* node = FindAiNode(scene->mRootNode, s.names[p.joint] + ".piece");
    EXPECT_NE(node, nullptr);
    if (node == nullptr || node->mNumMeshes != 1) return {1e9, 1e9};
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[0]];
    EXPECT_EQ(static_cast<int>(mesh->mNumVertices), p.positions.rows());
    EXPECT_EQ(static_cast<int>(mesh->mNumFaces), p.triangles.rows());
    const Eigen::Matrix4d world = AiWorld(node);
    for (unsigned v = 0; v < mesh->mNumVertices && static_cast<int>(v) < p.positions.rows(); ++v) {
      const aiVector3D& a = mesh->mVertices[v];
      const Eigen::Vector3d model = (world * Eigen::Vector4d(a.x, a.y, a.z, 1.0)).head<3>();
      const auto& [m, sv] = p.source_vertex[v];
      check.piece_error =
          std::max(check.piece_error,
                   (model - rig.meshes[m].positions.row(sv).transpose()).norm() / rig.Size());
    }
  }
  EXPECT_EQ(scene->mNumAnimations, rig.clips.size());
  for (unsigned a = 0; a < scene->mNumAnimations && a < rig.clips.size(); ++a) {
    const aiAnimation* anim = scene->mAnimations[a];
    const Clip* clip = rig.FindClip(anim->mName.C_Str());
    EXPECT_NE(clip, nullptr) << anim->mName.C_Str();
    if (clip == nullptr) continue;
    EXPECT_EQ(static_cast<int>(anim->mNumChannels), s.num_joints());
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      const int j = s.Find(ch->mNodeName.C_Str());
      EXPECT_GE(j, 0) << ch->mNodeName.C_Str();
      if (j < 0) continue;
      EXPECT_EQ(static_cast<int>(ch->mNumRotationKeys), clip->num_frames() + 1);  // + closing key
      for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
        const aiQuaternion& q = ch->mRotationKeys[k].mValue;
        const int f = static_cast<int>(k) < clip->num_frames() ? static_cast<int>(k) : 0;
        check.key_error = std::max(check.key_error, QuatDiff(Eigen::Quaterniond(q.w, q.x, q.y, q.z),
                                                             clip->frames[f][j].rotation));
        EXPECT_NEAR(ch->mRotationKeys[k].mTime / anim->mTicksPerSecond, k / clip->fps, 1e-6);
      }
    }
  }
  return check;
}

TEST(WriteRigGltf, AssimpReadsHierarchyPiecesAndKeys) {
  const Rig rig = testing::SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  const std::string out = Tmp("synthetic_assimp", "synthetic.glb");
  ASSERT_TRUE(WriteRigGltf(out, rig, &*pieces).ok());
  const AssimpCheck check = CheckWithAssimp(out, rig, *pieces);
  EXPECT_LT(check.piece_error, 1e-5);
  EXPECT_LT(check.key_error, 1e-6);
  // Ellipsoid nodes carry (centre, axes, radii) as their TRS.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(out, 0);
  ASSERT_NE(scene, nullptr);
  for (const JointEllipsoid& e : pieces->ellipsoids) {
    const aiNode* node = FindAiNode(scene->mRootNode, rig.skeleton.names[e.joint] + ".ellipsoid");
    ASSERT_NE(node, nullptr);
    aiVector3D scaling, position;
    aiQuaternion rotation;
    node->mTransformation.Decompose(scaling, rotation, position);
    EXPECT_LT((Eigen::Vector3d(position.x, position.y, position.z) - e.center).norm(), 1e-6);
    EXPECT_LT((Eigen::Vector3d(scaling.x, scaling.y, scaling.z) - e.radii).norm(), 1e-5);
    EXPECT_LT(QuatDiff(Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z),
                       Eigen::Quaterniond(e.axes)),
              1e-5);
  }
}

TEST(WriteRigGltf, ProxySelection) {
  const Rig rig = testing::SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  GltfWriteOptions only_ellipsoids;
  only_ellipsoids.pieces = false;
  const std::string out = Tmp("proxy_selection", "e.glb");
  auto summary = WriteRigGltf(out, rig, &*pieces, only_ellipsoids);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary->pieces, 0);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(out, 0);
  ASSERT_NE(scene, nullptr);
  EXPECT_EQ(FindAiNode(scene->mRootNode, "body.piece"), nullptr);
  EXPECT_NE(FindAiNode(scene->mRootNode, "body.ellipsoid"), nullptr);
  EXPECT_EQ(scene->mNumMeshes, 1u);  // the shared unit sphere
}

TEST(WriteRigGltf, ErrorsLeaveNoFile) {
  const Rig rig = testing::SyntheticRig();
  auto pieces = BuildRigPieces(rig);
  ASSERT_TRUE(pieces.ok());
  const std::string dir = testing::TempDir("errors");
  // Missing output folder.
  auto r = WriteRigGltf(dir + "/missing/out.glb", rig, &*pieces);
  EXPECT_EQ(r.status().code(), StatusCode::kIoError);
  EXPECT_NE(r.status().message().find("out.glb"), std::string::npos);
  // Pieces requested but not given.
  EXPECT_EQ(WriteRigGltf(dir + "/a.glb", rig, nullptr).status().code(),
            StatusCode::kInvalidArgument);
  // A rig with a NaN rest transform.
  Rig bad = rig;
  bad.skeleton.rest_local[2].translation.x() = std::nan("");
  auto nan = WriteRigGltf(dir + "/b.glb", bad, &*pieces);
  EXPECT_FALSE(nan.ok());
  EXPECT_NE(nan.status().message().find("neck"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir)) << "a failed write left a file behind";
}

// Every real rig: export (proxies only, and with the skin) -> import.
class RealRigExport : public ::testing::TestWithParam<std::string> {};

TEST_P(RealRigExport, RoundTripsHierarchyAndAnimation) {
  KEYANIM_REQUIRE_DATA(GetParam());
  auto rig = ImportRig(testing::DataPath(GetParam()));
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  auto pieces = BuildRigPieces(*rig);
  ASSERT_TRUE(pieces.ok()) << pieces.status().message();
  const std::string name = fs::path(GetParam()).filename().string();
  const std::string dir = testing::TempDir("real_" + name);
  RigImportOptions no_skin;
  no_skin.require_skin = false;
  ASSERT_TRUE(WriteRigGltf(dir + "/proxies.glb", *rig, &*pieces).ok());
  auto back = ImportRig(dir + "/proxies.glb", no_skin);
  ASSERT_TRUE(back.ok()) << back.status().message();
  const RoundTripError e1 = CompareRigs(*rig, *back);
  GltfWriteOptions with_skin;
  with_skin.skinned_mesh = true;
  ASSERT_TRUE(WriteRigGltf(dir + "/skin.glb", *rig, &*pieces, with_skin).ok());
  auto back_skin = ImportRig(dir + "/skin.glb");
  ASSERT_TRUE(back_skin.ok()) << back_skin.status().message();
  const RoundTripError e2 = CompareRigs(*rig, *back_skin);
  const AssimpCheck a = CheckWithAssimp(dir + "/proxies.glb", *rig, *pieces);
  std::printf(
      "[figure] %s export->import max error: rest %.2e, animation %.2e (with skin: %.2e, %.2e); "
      "pieces in file vs rest mesh %.2e of size\n",
      name.c_str(), e1.rest, e1.animation, e2.rest, e2.animation, a.piece_error);
  EXPECT_LT(std::max(e1.rest, e2.rest), 1e-5);
  EXPECT_LT(std::max(e1.animation, e2.animation), 1e-5);
  EXPECT_LT(a.piece_error, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Data, RealRigExport,
                         ::testing::Values("rigs/horse/horse.glb",
                                           "rigs/horse_breed/horse_breed.glb", "rigs/fox/fox.glb",
                                           "rigs/deer/deer.glb", "rigs/feline/feline.glb",
                                           "rigs/wolf/wolf.glb", "fbx/horse_breed.fbx",
                                           "fbx/fox.fbx", "fbx/deer.fbx", "fbx/feline.fbx",
                                           "fbx/wolf.fbx"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace keyanim
