// The six real glb rigs: hierarchy, mesh and every animation frame against the
// ground truth shipped with them (rigs/README.md, <animal>.json, <anim>.gt.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "import_support.h"
#include "keyanim/exporter/rig_import.h"
#include "test_data.h"

namespace keyanim {
namespace {

using testing::DataPath;

class GlbImportTest : public ::testing::TestWithParam<std::string> {};

// rigs/README.md "Files" table: joints, vertices, triangles, animations (frames).
struct ReadmeRow {
  int joints, vertices, triangles;
  std::map<std::string, int> frames;
};
const std::map<std::string, ReadmeRow>& ReadmeTable() {
  static const std::map<std::string, ReadmeRow> kTable = {
      {"horse", {49, 1013, 1682, {{"gallop", 9}, {"trot", 19}, {"walk", 49}, {"pace", 19}}}},
      {"horse_breed", {49, 1007, 1666, {{"gallop", 30}, {"trot", 24}, {"walk", 49}}}},
      {"fox", {40, 490, 640, {{"run", 24}, {"walk", 24}}}},
      {"deer", {29, 239, 306, {{"run_01", 43}, {"walk_01", 30}}}},
      {"feline", {41, 541, 686, {{"run", 60}, {"walk", 60}}}},
      {"wolf", {32, 564, 696, {{"run", 23}, {"walk", 58}}}},
  };
  return kTable;
}

TEST_P(GlbImportTest, HierarchyAndMeshMatchTheRigTables) {
  const std::string animal = GetParam();
  KEYANIM_REQUIRE_DATA("rigs/" + animal + "/" + animal + ".glb");
  const auto json = testing::ReadJson(DataPath("rigs/" + animal + "/" + animal + ".json"));
  ASSERT_TRUE(json.is_object());
  auto rig = ImportRig(DataPath("rigs/" + animal + "/" + animal + ".glb"));
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  const Skeleton& s = rig->skeleton;
  const ReadmeRow& row = ReadmeTable().at(animal);
  EXPECT_EQ(s.num_joints(), row.joints);
  ASSERT_EQ(s.num_joints(), static_cast<int>(json["joints"].size()));
  for (const auto& j : json["joints"]) {
    const int i = j["index"];
    EXPECT_EQ(s.names[i], j["name"].get<std::string>()) << "joint " << i;
    EXPECT_EQ(s.parents[i], j["parent"].get<int>()) << "joint " << s.names[i];
    // Rest pose = the json's rest TRS (the glb node TRS).
    const auto& q = j["rest_rotation_xyzw"];
    const Eigen::Quaterniond rest(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                  q[2].get<double>());
    EXPECT_LT(AngleBetweenDeg(rest, s.rest_local[i].rotation), 0.01) << s.names[i];
    const auto& t = j["rest_translation"];
    const Eigen::Vector3d rt(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
    EXPECT_LT((rt - s.rest_local[i].translation).norm(), 1e-4) << s.names[i];
  }
  std::vector<std::string> roots;
  for (int r : s.Roots()) roots.push_back(s.names[r]);
  EXPECT_EQ(roots, json["skeleton"]["root_joints"].get<std::vector<std::string>>());
  EXPECT_EQ(s.names[rig->RootJoint()], json["skeleton"]["root_joints"][0].get<std::string>());

  ASSERT_EQ(rig->meshes.size(), 1u);
  const SkinnedMesh& mesh = rig->meshes[0];
  EXPECT_EQ(mesh.num_vertices(), row.vertices);
  EXPECT_EQ(mesh.num_triangles(), row.triangles);
  EXPECT_EQ(mesh.num_vertices(), json["mesh"]["vertices"].get<int>());
  EXPECT_EQ(mesh.normals.rows(), mesh.num_vertices());
  EXPECT_EQ(mesh.uvs.rows(), mesh.num_vertices());
  // Bounding box as in the README (4 decimals).
  const auto box = rig->BoundingBox();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(box(0, k), json["mesh"]["bbox_min"][k].get<double>(), 6e-5);
    EXPECT_NEAR(box(1, k), json["mesh"]["bbox_max"][k].get<double>(), 6e-5);
  }
  // Weighted joints as in the json.
  const std::vector<bool> weighted = rig->WeightedJoints();
  for (const auto& j : json["joints"])
    EXPECT_EQ(weighted[j["index"].get<int>()], j["weighted"].get<bool>()) << j["name"];
  EXPECT_EQ(rig->source_format, "gltf");
  EXPECT_EQ(rig->source_up_axis, "+Y");
  EXPECT_EQ(rig->source_forward_axis, "+Z");
  EXPECT_EQ(rig->unit_scale_applied, 1.0);
}

TEST_P(GlbImportTest, EveryFrameMatchesTheGroundTruthCsv) {
  const std::string animal = GetParam();
  KEYANIM_REQUIRE_DATA("rigs/" + animal + "/" + animal + ".glb");
  const auto json = testing::ReadJson(DataPath("rigs/" + animal + "/" + animal + ".json"));
  auto rig = ImportRig(DataPath("rigs/" + animal + "/" + animal + ".glb"));
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  const double size = rig->Size();
  ASSERT_EQ(rig->clips.size(), json["animations"].size());
  double worst_deg = 0.0, worst_t = 0.0;
  for (const auto& anim : json["animations"]) {
    const std::string name = anim["name"];
    const Clip* clip = rig->FindClip(name);
    ASSERT_NE(clip, nullptr) << name;
    EXPECT_EQ(clip->num_frames(), ReadmeTable().at(animal).frames.at(name)) << name;
    EXPECT_EQ(clip->num_frames(), anim["frames"].get<int>()) << name;
    EXPECT_DOUBLE_EQ(clip->fps, 30.0);
    const auto rows = testing::ReadGroundTruth(DataPath("rigs/" + animal + "/" + name + ".gt.csv"));
    ASSERT_EQ(rows.size(), static_cast<size_t>(clip->num_frames() * rig->skeleton.num_joints()));
    for (const auto& r : rows) {
      ASSERT_LT(r.frame, clip->num_frames());
      ASSERT_EQ(rig->skeleton.names[r.joint_index], r.joint);
      ASSERT_EQ(rig->skeleton.parents[r.joint_index], r.parent_index);
      const Transform& t = clip->frames[r.frame][r.joint_index];
      const double deg = testing::PreciseAngleDeg(t.rotation, r.rotation);
      const double dt = (t.translation - r.translation).norm() / size;
      worst_deg = std::max(worst_deg, deg);
      worst_t = std::max(worst_t, dt);
      EXPECT_LT(deg, 0.01) << name << " frame " << r.frame << " joint " << r.joint;
      EXPECT_LT(dt, 1e-5) << name << " frame " << r.frame << " joint " << r.joint;
    }
    // Translation channels as listed in the json.
    std::vector<std::string> moving;
    for (int j = 0; j < rig->skeleton.num_joints(); ++j)
      if (clip->has_translation[j]) moving.push_back(rig->skeleton.names[j]);
    EXPECT_EQ(moving, anim["translation_channels"].get<std::vector<std::string>>()) << name;
  }
  std::cout << "[figures] " << animal << ": max rotation error vs CSV " << worst_deg
            << " deg, max translation error " << worst_t << " of model size" << std::endl;
  RecordProperty("max_rotation_error_deg", std::to_string(worst_deg));
  RecordProperty("max_translation_error_rel", std::to_string(worst_t));
}

// Core's rest-relative rotations on real data: local = rest * relative, and the
// inverse recovers the local rotation of every frame.
TEST_P(GlbImportTest, RestRelativeRotationRoundTrips) {
  const std::string animal = GetParam();
  KEYANIM_REQUIRE_DATA("rigs/" + animal + "/" + animal + ".glb");
  auto rig = ImportRig(DataPath("rigs/" + animal + "/" + animal + ".glb"));
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  const Skeleton& s = rig->skeleton;
  double worst = 0.0, largest_relative = 0.0;
  for (const Clip& clip : rig->clips)
    for (int f = 0; f < clip.num_frames(); ++f)
      for (int j = 0; j < s.num_joints(); ++j) {
        const Eigen::Quaterniond rel = RestRelativeRotation(s, clip, f, j);
        const Eigen::Quaterniond back = LocalFromRestRelative(s, j, rel);
        worst = std::max(worst, testing::PreciseAngleDeg(back, clip.frames[f][j].rotation));
        EXPECT_LT(
            testing::PreciseAngleDeg(s.rest_local[j].rotation * rel, clip.frames[f][j].rotation),
            1e-6);
        largest_relative =
            std::max(largest_relative, AngleBetweenDeg(rel, Eigen::Quaterniond::Identity()));
      }
  EXPECT_LT(worst, 1e-6);
  // The gaits do move the joints away from rest (the relative rotation is not trivial).
  EXPECT_GT(largest_relative, 10.0);
}

INSTANTIATE_TEST_SUITE_P(Rigs, GlbImportTest, ::testing::ValuesIn(testing::RigAnimals()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace keyanim
