// The camera tracker against the pan clips' true camera: clip.json gives each
// frame's yaw and pitch, and with a long lens (focal_px ~4700) the background
// moves by focal_px * d(yaw) across and -focal_px * d(pitch) down the frame.
// Measured this way (2026-12-15): per-frame error 0.11-0.21 px rms and at
// most 0.74 px across (one frame of the fox), 0.07-0.09 px rms down; the
// tiled phase correlation it replaced gave 0.17-0.20 and 0.11-0.15 px rms.
// The worst single frame is held under a pixel, the mosaic's resolution. (Both read the pan about
// 1 % short across against this model; the tolerance absorbs that.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "keyanim/video/frame_source.h"
#include "test_data.h"
#include "video/background_model.h"

namespace keyanim {
namespace {

class PanTracking : public ::testing::TestWithParam<const char*> {};

TEST_P(PanTracking, FollowsTheTrueCamera) {
  const std::string rel = std::string("clips/") + GetParam();
  KEYANIM_REQUIRE_DATA(rel + "/clip.json");
  std::ifstream in(testing::DataPath(rel + "/clip.json"));
  const nlohmann::json clip = nlohmann::json::parse(in);
  const double focal = clip["camera_model"]["focal_px"].get<double>();
  Result<std::unique_ptr<FrameSource>> src =
      FrameSource::Open(testing::DataPath(rel + "/clip.mp4"));
  ASSERT_TRUE(src.ok()) << src.status().message();
  internal::TranslationTracker tracker;
  Image frame;
  double sum2[2] = {0, 0}, worst[2] = {0, 0};
  int n = 0;
  for (int i = 0; *(*src)->Next(&frame); ++i) {
    Result<Translation> t = tracker.Next(frame);
    ASSERT_TRUE(t.ok()) << t.status().message();
    if (i == 0) continue;
    const nlohmann::json& a = clip["records"][i - 1]["camera"];
    const nlohmann::json& b = clip["records"][i]["camera"];
    const double truth[2] = {
        focal * (b["yaw_rad"].get<double>() - a["yaw_rad"].get<double>()),
        -focal * (b["pitch_rad"].get<double>() - a["pitch_rad"].get<double>())};
    // The background moves against the camera: Translation is its motion.
    const double err[2] = {-t->dx - truth[0], -t->dy - truth[1]};
    for (int c = 0; c < 2; ++c)
      sum2[c] += err[c] * err[c], worst[c] = std::max(worst[c], std::abs(err[c]));
    ++n;
  }
  ASSERT_EQ(n + 1, static_cast<int>(clip["records"].size()));
  const double rms[2] = {std::sqrt(sum2[0] / n), std::sqrt(sum2[1] / n)};
  std::printf("[ tracking ] %-24s %d steps  x rms %.3f max %.3f  y rms %.3f max %.3f px\n",
              GetParam(), n, rms[0], worst[0], rms[1], worst[1]);
  EXPECT_LT(rms[0], 0.25);
  EXPECT_LT(rms[1], 0.15);
  EXPECT_LT(worst[0], 1.0);
  EXPECT_LT(worst[1], 0.5);
}

INSTANTIATE_TEST_SUITE_P(Clips, PanTracking,
                         ::testing::Values("horse_breed_gallop_pan", "fox_run_pan", "wolf_run_pan",
                                           "feline_run_pan"));

}  // namespace
}  // namespace keyanim
