// The key model's analysis of silhouettes in memory (model_input.h): every
// component for a clip the dense PCA takes, the energy cut with a floor of
// kPartialComponents past it, so a long clip's PCA stays a partial one.
#include "keyanim/app/model_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace keyanim::app {
namespace {

// n silhouettes of 12 x 8 px: three strong smooth modes (a gait-like cycle)
// (each a travelling wave, two components: sin(t + a x) = sin t cos a x +
// cos t sin a x) plus faint noise on every pixel, so the centred data has
// full rank (96) but six components hold nearly all its energy.
Silhouettes Synthetic(int n) {
  Silhouettes s;
  s.source = "synthetic";
  s.width = 12, s.height = 8, s.frame_width = 120, s.frame_height = 80;
  s.crop_width = 12, s.crop_height = 8;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    Image im = Image::Zeros(12, 8, 1);
    const double t = 2 * M_PI * i / 30.0;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 12; ++x) {
        const double v = 128 + 60 * std::sin(t + 0.5 * x) + 40 * std::cos(2 * t + 0.7 * y) +
                         25 * std::sin(3 * t + 0.3 * (x + y)) + noise(rng);
        im.at(x, y) = static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
      }
    s.images.push_back(im);
    s.frames.push_back(SilhouetteFrame{});
  }
  return s;
}

TEST(ModelInputFromSilhouettes, ShortClipKeepsEveryComponent) {
  AnalysisModel model;
  const Result<ModelInput> in = ModelInputFromSilhouettes(Synthetic(300), false, &model);
  ASSERT_TRUE(in.ok()) << in.status().message();
  // Full rank: min(n - 1, p) = 96 components, all the energy.
  EXPECT_EQ(model.num_components(), 96);
  EXPECT_EQ(in->projections.cols(), 96);
  EXPECT_NEAR(model.energy_kept, 1.0, 1e-9);
}

TEST(ModelInputFromSilhouettes, LongClipKeepsTheEnergyCutWithAFloor) {
  const int n = kDensePcaMaxFrames + 1;
  AnalysisModel model;
  const Result<ModelInput> in = ModelInputFromSilhouettes(Synthetic(n), false, &model);
  ASSERT_TRUE(in.ok()) << in.status().message();
  // Six components pass 95 % of the energy, so the floor decides: 24, not 96.
  ASSERT_GE(model.energy_curve.size(), 6);
  EXPECT_GE(model.energy_curve(5), 0.99);
  EXPECT_EQ(model.num_components(), kPartialComponents);
  EXPECT_EQ(in->projections.rows(), n);
  EXPECT_EQ(in->projections.cols(), kPartialComponents);
  EXPECT_GT(model.energy_kept, 0.95);
  EXPECT_LT(model.energy_kept, 1.0);
}

}  // namespace
}  // namespace keyanim::app
