// Blender's FBX and COLLADA exports of the rigs against their glb: same joints,
// same joint world (model-space) positions at every frame, after the documented
// axis and unit conversion (docs/rig_import.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "import_support.h"
#include "keyanim/exporter/rig_import.h"
#include "test_data.h"

namespace keyanim {
namespace {

using testing::DataPath;

class CrossFormatTest : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> SortedNames(const Skeleton& s) {
  std::vector<std::string> names = s.names;
  std::sort(names.begin(), names.end());
  return names;
}

void ExpectSameHierarchy(const Rig& glb, const Rig& other) {
  EXPECT_EQ(SortedNames(other.skeleton), SortedNames(glb.skeleton)) << other.source_path;
  for (int j = 0; j < glb.skeleton.num_joints(); ++j) {
    const int k = other.skeleton.Find(glb.skeleton.names[j]);
    if (k < 0) continue;
    const int p = glb.skeleton.parents[j];
    const int q = other.skeleton.parents[k];
    EXPECT_EQ(p < 0 ? std::string("-") : glb.skeleton.names[p],
              q < 0 ? std::string("-") : other.skeleton.names[q])
        << other.source_path << ": parent of " << glb.skeleton.names[j];
  }
}

// Rest pose (bind) joint positions agree too.
double RestError(const Rig& glb, const Rig& other) {
  const auto a = glb.skeleton.RestModelMatrices();
  const auto b = other.skeleton.RestModelMatrices();
  double worst = 0.0;
  for (int j = 0; j < glb.skeleton.num_joints(); ++j) {
    const int k = other.skeleton.Find(glb.skeleton.names[j]);
    if (k < 0) continue;
    worst = std::max(worst, (a[j].topRightCorner<3, 1>() - b[k].topRightCorner<3, 1>()).norm());
  }
  return worst / glb.Size();
}

TEST_P(CrossFormatTest, FbxMatchesGlb) {
  const std::string animal = GetParam();
  KEYANIM_REQUIRE_DATA("fbx/" + animal + ".fbx");
  KEYANIM_REQUIRE_DATA("rigs/" + animal + "/" + animal + ".glb");
  auto glb = ImportRig(DataPath("rigs/" + animal + "/" + animal + ".glb"));
  auto fbx = ImportRig(DataPath("fbx/" + animal + ".fbx"));
  ASSERT_TRUE(glb.ok()) << glb.status().message();
  ASSERT_TRUE(fbx.ok()) << fbx.status().message();
  EXPECT_EQ(fbx->source_format, "fbx");
  EXPECT_EQ(fbx->source_up_axis, "+Y");
  EXPECT_EQ(fbx->source_forward_axis, "+Z");
  EXPECT_DOUBLE_EQ(fbx->unit_scale_applied, 0.01);
  ExpectSameHierarchy(*glb, *fbx);
  const double size = glb->Size();
  EXPECT_NEAR(fbx->Size() / size, 1.0, 1e-4);
  EXPECT_EQ(fbx->meshes.size(), glb->meshes.size());
  EXPECT_EQ(fbx->meshes[0].num_triangles(), glb->meshes[0].num_triangles());
  const double rest = RestError(*glb, *fbx);
  EXPECT_LT(rest, 1e-4);
  ASSERT_EQ(fbx->clips.size(), glb->clips.size());
  double worst = 0.0;
  for (const Clip& clip : glb->clips) {
    const Clip* other = fbx->FindClip(clip.name);
    ASSERT_NE(other, nullptr) << clip.name;
    EXPECT_EQ(other->num_frames(), clip.num_frames()) << clip.name;
    EXPECT_DOUBLE_EQ(other->fps, clip.fps);
    const double err = testing::MaxWorldPositionError(*glb, clip, *fbx, *other, size);
    EXPECT_GE(err, 0.0) << clip.name;
    EXPECT_LT(err, 1e-4) << clip.name;
    worst = std::max(worst, err);
  }
  std::cout << "[figures] " << animal << ": FBX-vs-glb max joint position error " << worst
            << " of model size (rest " << rest << ")" << std::endl;
  RecordProperty("fbx_vs_glb_rel", std::to_string(worst));
}

TEST_P(CrossFormatTest, ColladaMatchesGlb) {
  const std::string animal = GetParam();
  KEYANIM_REQUIRE_DATA("dae/" + animal + ".dae");
  KEYANIM_REQUIRE_DATA("rigs/" + animal + "/" + animal + ".glb");
  auto glb = ImportRig(DataPath("rigs/" + animal + "/" + animal + ".glb"));
  auto dae = ImportRig(DataPath("dae/" + animal + ".dae"));
  ASSERT_TRUE(glb.ok()) << glb.status().message();
  ASSERT_TRUE(dae.ok()) << dae.status().message();
  EXPECT_EQ(dae->source_format, "collada");
  EXPECT_EQ(dae->source_up_axis, "+Z");
  EXPECT_EQ(dae->source_forward_axis, "-Y");
  ExpectSameHierarchy(*glb, *dae);
  const double size = glb->Size();
  EXPECT_NEAR(dae->Size() / size, 1.0, 1e-4);
  const double rest = RestError(*glb, *dae);
  EXPECT_LT(rest, 1e-4);
  // One animation: the first cycle of the glb (data/README.md).
  ASSERT_EQ(dae->clips.size(), 1u);
  const Clip& clip = dae->clips[0];
  EXPECT_EQ(clip.name, glb->clips[0].name);
  const Clip* ref = glb->FindClip(clip.name);
  ASSERT_NE(ref, nullptr) << clip.name;
  EXPECT_EQ(clip.num_frames(), ref->num_frames());
  EXPECT_DOUBLE_EQ(clip.fps, ref->fps);
  const double err = testing::MaxWorldPositionError(*glb, *ref, *dae, clip, size);
  EXPECT_GE(err, 0.0);
  EXPECT_LT(err, 1e-4);
  std::cout << "[figures] " << animal << ": DAE-vs-glb max joint position error " << err
            << " of model size (rest " << rest << ")" << std::endl;
  RecordProperty("dae_vs_glb_rel", std::to_string(err));
}

INSTANTIATE_TEST_SUITE_P(Rigs, CrossFormatTest, ::testing::ValuesIn(testing::ExportedAnimals()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace keyanim
