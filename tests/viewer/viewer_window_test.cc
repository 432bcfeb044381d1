// The viewer through a real GLFW window under Xvfb: its screenshot has the
// rig's pixels where the projection of the posed rig's bounding box says.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "keyanim/anim/ten_parameters.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/render/silhouette_renderer.h"
#include "keyanim/rig/rig.h"
#include "test_data.h"

namespace keyanim {
namespace {

// Linear blend skinning on the CPU: model-space vertices of every mesh at `local`.
std::vector<Eigen::Vector3d> SkinnedVertices(const Rig& rig, const std::vector<Transform>& local) {
  const auto posed = rig.skeleton.ModelMatrices(local);
  std::vector<Eigen::Vector3d> out;
  for (const SkinnedMesh& m : rig.meshes)
    for (int v = 0; v < m.num_vertices(); ++v) {
      Eigen::Vector4d p = Eigen::Vector4d::Zero();
      const Eigen::Vector4d rest(m.positions(v, 0), m.positions(v, 1), m.positions(v, 2), 1);
      for (const SkinInfluence& in : m.influences[v])
        p += in.weight * (posed[in.joint] * m.inverse_bind[in.joint] * rest);
      out.push_back(p.head<3>());
    }
  return out;
}

bool IsRigPixel(const Image& im, int x, int y) {
  // The skinned mesh is drawn in a warm brown (R > G > B); background and
  // grid are near-grey.
  const int b = im.at(x, y, 0), g = im.at(x, y, 1), r = im.at(x, y, 2);
  return r - b > 40 && r > g && g > b;
}

// The rig's pixels in `im` (the side preset, which is core's SideCamera)
// lie inside the projection of the posed mesh's bounding box and fill it.
void ExpectRigInsideItsProjectedBox(const Image& im, const Rig& rig,
                                    const std::vector<Transform>& pose, const std::string& what) {
  const int w = im.width, h = im.height;
  // The viewer opens on the side preset, which is core's SideCamera.
  const PinholeCamera cam = SideCamera(rig, w, h);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const Eigen::Vector3d& p : SkinnedVertices(rig, pose))
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  Eigen::Vector2d plo = Eigen::Vector2d::Constant(1e30), phi = -plo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                                 c & 4 ? hi.z() : lo.z());
    const Eigen::Vector2d p = cam.Project(corner);
    plo = plo.cwiseMin(p), phi = phi.cwiseMax(p);
  }
  int count = 0, outside = 0;
  Eigen::Vector2d seen_lo = Eigen::Vector2d::Constant(1e30), seen_hi = -seen_lo;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!IsRigPixel(im, x, y)) continue;
      ++count;
      const Eigen::Vector2d c(x + 0.5, y + 0.5);
      seen_lo = seen_lo.cwiseMin(c), seen_hi = seen_hi.cwiseMax(c);
      if ((c.array() < plo.array() - 1.5).any() || (c.array() > phi.array() + 1.5).any()) ++outside;
    }
  ASSERT_GT(count, 5000) << "too few rig pixels in " << what;
  EXPECT_LT(outside, count / 1000) << "rig pixels outside the projected box";
  // The box is tight around the far side too: the seen extent fills most of it.
  EXPECT_GT((seen_hi - seen_lo).x(), 0.85 * (phi - plo).x());
  EXPECT_GT((seen_hi - seen_lo).y(), 0.85 * (phi - plo).y());
}

TEST(ViewerWindowTest, XvfbScreenshotShowsTheHorseInsideItsProjectedBox) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "SKIPPED: xvfb-run not installed (apt-get install xvfb)";
  const std::string rig_path = testing::AssetsDir() + "/rigs/horse_breed/horse_breed.glb";
  const std::string out = testing::TempDir("viewer_window") + "/window.png";
  const int w = 640, h = 360, frame = 7;
  const std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(KEYANIM_BINARY) +
                          " view " + rig_path + " --screenshot-window --screenshot " + out +
                          " --frame " + std::to_string(frame) + " --size 640x360";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto im = ReadImage(out, 3);
  ASSERT_TRUE(im.ok()) << im.status().message();
  ASSERT_EQ(im->width, w);
  ASSERT_EQ(im->height, h);

  auto rig = ImportRig(rig_path);
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  const Clip* gallop = rig->FindClip("gallop");
  ASSERT_NE(gallop, nullptr);
  ExpectRigInsideItsProjectedBox(*im, *rig, gallop->frames[frame], out);
}

// `keyanim view OUT.params.json --screenshot` (headless) of `keyanim run`'s
// 10-parameter animation: the rig is drawn where its evaluated pose projects.
TEST(ViewerWindowTest, ParamsFileScreenshotShowsTheEvaluatedPose) {
  const std::string a = testing::AssetsDir();
  const std::string dir = testing::TempDir("viewer_params");
  const std::string run = std::string(KEYANIM_BINARY) + " --quiet run " + a +
                          "/clips/horse_breed_gallop_plate/clip.mp4 --rig " + a +
                          "/rigs/horse_breed/horse_breed.glb --poses " + a +
                          "/rigs/horse_breed/gallop.gt.csv --frame-map " + a +
                          "/clips/horse_breed_gallop_plate/clip.json --out " + dir + "/run";
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  // Outside the run folder there are no video/silhouette insets to mistake
  // for the rig.
  const std::string params = dir + "/animation.params.json";
  std::filesystem::copy_file(dir + "/run/animation.params.json", params);
  const std::string out = dir + "/shot.png";
  const int frame = 5;
  const std::string cmd = std::string(KEYANIM_BINARY) + " view " + params + " --screenshot " + out +
                          " --frame " + std::to_string(frame) + " --size 640x360";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto im = ReadImage(out, 3);
  ASSERT_TRUE(im.ok()) << im.status().message();
  ASSERT_EQ(im->width, 640);
  ASSERT_EQ(im->height, 360);
  auto rig = ImportRig(a + "/rigs/horse_breed/horse_breed.glb");
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  auto p = ReadTenParameters(params);
  ASSERT_TRUE(p.ok()) << p.status().message();
  TenParameterRigOptions to;
  to.rig_size = rig->Size();
  auto ten = MakeTenParameterRig(*p, rig->skeleton, "horse_breed.glb", to);
  ASSERT_TRUE(ten.ok()) << ten.status().message();
  const std::vector<Transform> pose =
      EvaluateTenParameters(*ten, rig->skeleton, p->params.row(frame));
  ExpectRigInsideItsProjectedBox(*im, *rig, pose, out);
  // The pose differs from the rest pose, so the check would catch a viewer
  // drawing the rest pose instead.
  double moved = 0;
  for (int j = 0; j < rig->skeleton.num_joints(); ++j)
    moved = std::max(moved, pose[j].rotation.angularDistance(rig->skeleton.rest_local[j].rotation));
  EXPECT_GT(moved, 0.1);
}

}  // namespace
}  // namespace keyanim
