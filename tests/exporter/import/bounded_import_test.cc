// The bounded import (a forked child that hands the Rig back through shared
// memory, exporter/src/rig_wire.h) gives the same Rig, bit for bit, and the same
// warnings as the import run in-process (timeout_s = 0).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "keyanim/exporter/rig_import.h"
#include "test_data.h"

namespace keyanim {
namespace {

using testing::DataPath;

// Bitwise: the wire must restore every double exactly, not approximately.
template <typename T>
bool SameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool SamePose(const Transform& a, const Transform& b) {
  for (int i = 0; i < 3; ++i)
    if (!SameBits(a.translation[i], b.translation[i]) || !SameBits(a.scale[i], b.scale[i]))
      return false;
  for (int i = 0; i < 4; ++i)
    if (!SameBits(a.rotation.coeffs()[i], b.rotation.coeffs()[i])) return false;
  return true;
}

template <typename Matrix>
bool SameMatrix(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(typename Matrix::Scalar) * a.size()) == 0;
}

void ExpectSameMesh(const SkinnedMesh& a, const SkinnedMesh& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_TRUE(SameMatrix(a.positions, b.positions)) << a.name;
  EXPECT_TRUE(SameMatrix(a.normals, b.normals)) << a.name;
  EXPECT_TRUE(SameMatrix(a.uvs, b.uvs)) << a.name;
  EXPECT_TRUE(SameMatrix(a.triangles, b.triangles)) << a.name;
  ASSERT_EQ(a.influences.size(), b.influences.size());
  for (size_t v = 0; v < a.influences.size(); ++v) {
    ASSERT_EQ(a.influences[v].size(), b.influences[v].size()) << "vertex " << v;
    for (size_t i = 0; i < a.influences[v].size(); ++i) {
      EXPECT_EQ(a.influences[v][i].joint, b.influences[v][i].joint);
      EXPECT_TRUE(SameBits(a.influences[v][i].weight, b.influences[v][i].weight));
    }
  }
  ASSERT_EQ(a.inverse_bind.size(), b.inverse_bind.size());
  for (size_t j = 0; j < a.inverse_bind.size(); ++j)
    EXPECT_TRUE(SameMatrix(a.inverse_bind[j], b.inverse_bind[j])) << "joint " << j;
}

void ExpectSameClip(const Clip& a, const Clip& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_TRUE(SameBits(a.fps, b.fps)) << a.name;
  EXPECT_EQ(a.has_translation, b.has_translation) << a.name;
  ASSERT_EQ(a.frames.size(), b.frames.size()) << a.name;
  for (size_t f = 0; f < a.frames.size(); ++f) {
    ASSERT_EQ(a.frames[f].size(), b.frames[f].size());
    for (size_t j = 0; j < a.frames[f].size(); ++j)
      EXPECT_TRUE(SamePose(a.frames[f][j], b.frames[f][j])) << a.name << " frame " << f;
  }
}

// *warnings (when set): the bounded import's warning count, so a caller can
// require one to have crossed.
void ExpectSameImport(const std::string& rel, RigImportOptions options,
                      size_t* warnings = nullptr) {
  SCOPED_TRACE(rel);
  const std::string path = DataPath(rel);
  RigImportReport in_report, bounded_report;
  options.timeout_s = 0;
  const auto in_process = ImportRig(path, options, &in_report);
  options.timeout_s = 60;
  const auto bounded = ImportRig(path, options, &bounded_report);
  ASSERT_TRUE(in_process.ok()) << in_process.status().message();
  ASSERT_TRUE(bounded.ok()) << bounded.status().message();
  const Rig& a = *in_process;
  const Rig& b = *bounded;
  EXPECT_EQ(a.source_path, b.source_path);
  EXPECT_EQ(a.source_format, b.source_format);
  EXPECT_EQ(a.source_up_axis, b.source_up_axis);
  EXPECT_EQ(a.source_forward_axis, b.source_forward_axis);
  EXPECT_TRUE(SameBits(a.unit_scale_applied, b.unit_scale_applied));
  EXPECT_EQ(a.skeleton.names, b.skeleton.names);
  EXPECT_EQ(a.skeleton.parents, b.skeleton.parents);
  ASSERT_EQ(a.skeleton.rest_local.size(), b.skeleton.rest_local.size());
  for (size_t j = 0; j < a.skeleton.rest_local.size(); ++j)
    EXPECT_TRUE(SamePose(a.skeleton.rest_local[j], b.skeleton.rest_local[j])) << "joint " << j;
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) ExpectSameMesh(a.meshes[m], b.meshes[m]);
  ASSERT_EQ(a.clips.size(), b.clips.size());
  for (size_t c = 0; c < a.clips.size(); ++c) ExpectSameClip(a.clips[c], b.clips[c]);
  EXPECT_EQ(in_report.warnings, bounded_report.warnings);
  if (warnings) *warnings = bounded_report.warnings.size();
}

TEST(BoundedImportTest, GlbArrivesBitForBitWithItsWarnings) {
  KEYANIM_REQUIRE_DATA("rigs/horse_breed/horse_breed.glb");
  RigImportOptions options;
  options.max_influences = 1;  // a warning to carry across
  size_t warnings = 0;
  ExpectSameImport("rigs/horse_breed/horse_breed.glb", options, &warnings);
  EXPECT_GT(warnings, 0u);
}

TEST(BoundedImportTest, FbxAndColladaArriveBitForBit) {
  KEYANIM_REQUIRE_DATA("fbx/fox.fbx");
  KEYANIM_REQUIRE_DATA("dae/fox.dae");
  ExpectSameImport("fbx/fox.fbx", {});
  ExpectSameImport("dae/fox.dae", {});
}

}  // namespace
}  // namespace keyanim
