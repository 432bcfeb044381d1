// The period test of issue 6 on the multi-cycle clips of ../shared/data/clips:
// the detected gait period equals clip.json's cycle_frames within one frame.
// Silhouettes from the exact masks go through keyanim's own pipeline
// (ExtractSilhouettes on the masks folder against a black background, so the
// clean / crop / binarise / blur steps are the ones the video path uses); the
// same test runs on keyanim's own segmentation of clip.mp4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "keyanim/cycles/cycles.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/video/silhouettes.h"
#include "test_data.h"

namespace keyanim {
namespace {

struct ClipInfo {
  int frames = 0, cycle_frames = 0;
  double fps = 0;
};

ClipInfo ReadClipInfo(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  return {j.at("frames").get<int>(), j.at("cycle_frames").get<int>(), j.at("fps").get<double>()};
}

Result<CycleAnalysis> CyclesOf(const Silhouettes& s, double fps) {
  Eigen::MatrixXd x(s.size(), static_cast<Eigen::Index>(s.width) * s.height);
  for (int i = 0; i < s.size(); ++i)
    for (size_t p = 0; p < s.images[i].data.size(); ++p) x(i, p) = s.images[i].data[p] / 255.0;
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel m, AnalyzeFrames(x, s.width, s.height));
  return AnalyzeCycles(m.trajectories, m.filtered_trajectories, fps);
}

void Check(const std::string& clip, const std::string& source, const Result<Silhouettes>& s,
           const ClipInfo& info) {
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->size(), info.frames);
  Result<CycleAnalysis> a = CyclesOf(*s, info.fps);
  ASSERT_TRUE(a.ok()) << a.status().message();
  std::string starts;
  for (int st : a->starts) starts += " " + std::to_string(st);
  std::printf(
      "[ PERIOD   ] %-26s %-6s frames %3d cycle_frames %2d detected %6.2f (%.3f s) "
      "cycles %d starts%s\n",
      clip.c_str(), source.c_str(), info.frames, info.cycle_frames, a->period.period,
      a->period_seconds(), a->num_cycles(), starts.c_str());
  EXPECT_LE(std::abs(a->period.period - info.cycle_frames), 1.0);
  // Consecutive starts are one period apart (within the search window's jitter).
  for (size_t i = 1; i < a->starts.size(); ++i)
    EXPECT_LE(std::abs(a->starts[i] - a->starts[i - 1] - info.cycle_frames), 2) << i;
  EXPECT_GE(a->num_cycles(), info.frames / info.cycle_frames - 1);
}

class ClipPeriod : public ::testing::TestWithParam<const char*> {};

TEST_P(ClipPeriod, ExactMasks) {
  const std::string clip = GetParam();
  KEYANIM_REQUIRE_DATA("clips/" + clip + "/masks/0000.png");
  const std::string dir = testing::DataPath("clips/" + clip);
  const ClipInfo info = ReadClipInfo(dir + "/clip.json");
  const std::string tmp = testing::TempDir("clip_period_" + clip);
  const Result<Image> first = ReadImage(dir + "/masks/0000.png", 1);
  ASSERT_TRUE(first.ok());
  ASSERT_TRUE(WriteImage(tmp + "/black.png", Image::Zeros(first->width, first->height, 3)).ok());
  SilhouetteOptions o;
  o.method = SilhouetteMethod::kBackground;
  o.background_path = tmp + "/black.png";
  Check(clip, "exact", ExtractSilhouettes(dir + "/masks", o), info);
}

TEST_P(ClipPeriod, OwnSegmentation) {
  const std::string clip = GetParam();
  KEYANIM_REQUIRE_DATA("clips/" + clip + "/clip.mp4");
  const std::string dir = testing::DataPath("clips/" + clip);
  Check(clip, "own", ExtractSilhouettes(dir + "/clip.mp4", SilhouetteOptions()),
        ReadClipInfo(dir + "/clip.json"));
}

INSTANTIATE_TEST_SUITE_P(MultiCycle, ClipPeriod,
                         ::testing::Values("horse_breed_gallop_pan", "horse_breed_gallop_static",
                                           "fox_run_pan", "deer_run_static", "wolf_run_pan",
                                           "feline_run_pan"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           return std::string(i.param);
                         });

}  // namespace
}  // namespace keyanim
