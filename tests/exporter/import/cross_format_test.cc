// Blender's FBX and COLLADA exports of the rigs against their glb: same joints,
// same joint world (model-space) positions at every frame, after the documented
// axis and unit conversion (docs/rig_import.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// Two defects of Blender's FBX files themselves (not of the import; the raw
// FBX curves were checked against Assimp's keys), found from the data:
//  - stale location: a joint whose translation channel exists in another clip of
//    the glb but not in this one keeps, in Blender, the location last set by the
//    other action, and the baked FBX carries that constant offset (fox walk,
//    deer walk_01): flagged when the FBX clip translates the joint and the glb
//    clip does not;
//  - gimbal lock: FBX stores Euler XYZ; where a bone's Y angle is within 0.1 deg
//    of +-90, Blender's float32 decomposition loses X and Z by degrees (deer
//    run_01, r_clavicle at Y = -89.9999).
// Joints below either (in the same frame) are checked to a loose bound; all
// others to 1e-4 of the model size.
struct FbxDefects {
  std::vector<std::vector<bool>> suspect;  // [frame][glb joint]
  int count = 0;
};

FbxDefects FindFbxDefects(const Rig& glb, const Clip& clip, const Rig& fbx, const Clip& fbx_clip) {
  const Skeleton& s = glb.skeleton;
  // Stale location: the FBX translates a joint the glb clip does not, although
  // another glb clip does.
  std::vector<bool> stale(s.num_joints(), false);
  for (const Clip& other : glb.clips)
    for (int j = 0; j < s.num_joints(); ++j) {
      const int k = fbx.skeleton.Find(s.names[j]);
      if (k >= 0 && other.has_translation[j] && !clip.has_translation[j] &&
          fbx_clip.has_translation[k])
        stale[j] = true;
    }
  FbxDefects d;
  d.suspect.assign(clip.num_frames(), std::vector<bool>(s.num_joints(), false));
  for (int f = 0; f < clip.num_frames() && f < fbx_clip.num_frames(); ++f)
    for (int j : s.TopologicalOrder()) {
      const int k = fbx.skeleton.Find(s.names[j]);
      const bool locked =
          k >= 0 && fbx.skeleton.parents[k] >= 0 &&
          std::abs(std::abs(ToEulerXyzDeg(fbx_clip.frames[f][k].rotation).y()) - 90.0) < 0.1;
      const bool parent = s.parents[j] >= 0 && d.suspect[f][s.parents[j]];
      d.suspect[f][j] = stale[j] || locked || parent;
      d.count += d.suspect[f][j];
    }
  return d;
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
  ASSERT_EQ(fbx->meshes.size(), glb->meshes.size());
  EXPECT_EQ(fbx->meshes[0].num_triangles(), glb->meshes[0].num_triangles());
  const double rest = RestError(*glb, *fbx);
  EXPECT_LT(rest, 1e-4);
  ASSERT_EQ(fbx->clips.size(), glb->clips.size());
  double worst = 0.0, worst_clean = 0.0, worst_suspect = 0.0;
  int suspects = 0, checked = 0;
  for (const Clip& clip : glb->clips) {
    const Clip* other = fbx->FindClip(clip.name);
    ASSERT_NE(other, nullptr) << clip.name;
    ASSERT_EQ(other->num_frames(), clip.num_frames()) << clip.name;
    EXPECT_DOUBLE_EQ(other->fps, clip.fps);
    const FbxDefects defects = FindFbxDefects(*glb, clip, *fbx, *other);
    suspects += defects.count;
    for (int f = 0; f < clip.num_frames(); ++f) {
      const auto ma = glb->skeleton.ModelMatrices(clip.frames[f]);
      const auto mb = fbx->skeleton.ModelMatrices(other->frames[f]);
      for (int j = 0; j < glb->skeleton.num_joints(); ++j) {
        const int k = fbx->skeleton.Find(glb->skeleton.names[j]);
        ASSERT_GE(k, 0);
        const double err =
            (ma[j].topRightCorner<3, 1>() - mb[k].topRightCorner<3, 1>()).norm() / size;
        ++checked;
        worst = std::max(worst, err);
        if (defects.suspect[f][j]) {
          worst_suspect = std::max(worst_suspect, err);
          EXPECT_LT(err, 0.05) << clip.name << " frame " << f << " " << glb->skeleton.names[j];
        } else {
          worst_clean = std::max(worst_clean, err);
          EXPECT_LT(err, 1e-4) << clip.name << " frame " << f << " " << glb->skeleton.names[j];
        }
      }
    }
  }
  // Most of each rig is held to the strict bound.
  EXPECT_LT(suspects, checked / 2);
  std::cout << "[figures] " << animal << ": FBX-vs-glb max joint position error " << worst
            << " of model size; " << worst_clean << " on the " << checked - suspects
            << " (frame, joint) pairs clear of Blender's FBX defects, " << worst_suspect
            << " on the " << suspects << " below a stale-location or gimbal-locked joint (rest "
            << rest << ")" << std::endl;
  RecordProperty("fbx_vs_glb_rel", std::to_string(worst));
  RecordProperty("fbx_vs_glb_clean_rel", std::to_string(worst_clean));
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
