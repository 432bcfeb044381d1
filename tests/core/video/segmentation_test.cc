// Synthetic checks of the segmentation building blocks: hand-made images
// whose answer is known (centroid, cleaning, crop, translation).
#include "keyanim/video/segmentation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace keyanim {
namespace {

Image Rect(int w, int h, int x0, int y0, int rw, int rh) {
  Image m = Image::Zeros(w, h, 1);
  for (int y = y0; y < y0 + rh; ++y)
    for (int x = x0; x < x0 + rw; ++x) m.at(x, y) = 255;
  return m;
}

// A smooth texture defined everywhere, so a sub-pixel shift is exact.
double Texture(double x, double y) {
  static const double k[6][4] = {{0.21, 0.05, 0.3, 40},  {0.07, 0.17, 1.1, 35},
                                 {0.13, -0.11, 2.0, 30}, {0.31, 0.23, 0.7, 20},
                                 {-0.05, 0.29, 2.9, 25}, {0.41, -0.37, 1.7, 15}};
  double v = 128;
  for (const auto& t : k) v += t[3] * std::sin(t[0] * x + t[1] * y + t[2]);
  return v;
}

Image TextureImage(int w, int h, double ox, double oy) {
  Image im = Image::Zeros(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = std::clamp(Texture(x + ox, y + oy), 0.0, 255.0);
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = static_cast<uint8_t>(v * (0.6 + 0.2 * c));
    }
  return im;
}

TEST(MaskMoments, RectangleCentroidBoxArea) {
  const MaskMoments m = ComputeMaskMoments(Rect(40, 30, 10, 5, 10, 5));
  EXPECT_EQ(m.area, 50);
  // Pixels 10..19 have centres 10.5..19.5: mean 15.0; rows 5..9 -> 7.5.
  EXPECT_DOUBLE_EQ(m.centroid_x, 15.0);
  EXPECT_DOUBLE_EQ(m.centroid_y, 7.5);
  EXPECT_EQ(m.box_x, 10);
  EXPECT_EQ(m.box_y, 5);
  EXPECT_EQ(m.box_width, 10);
  EXPECT_EQ(m.box_height, 5);
}

TEST(MaskMoments, EmptyMaskHasNoArea) {
  EXPECT_EQ(ComputeMaskMoments(Image::Zeros(8, 8, 1)).area, 0);
}

TEST(CleanMask, KeepsLargestComponentAndFillsSmallHoles) {
  Image m = Rect(60, 40, 5, 5, 20, 20);  // 400 px
  for (int y = 30; y < 34; ++y)          // a far, smaller blob
    for (int x = 50; x < 54; ++x) m.at(x, y) = 255;
  m.at(10, 10) = 0, m.at(11, 10) = 0;  // 2-px hole: filled
  for (int y = 14; y < 21; ++y)        // 49-px hole: above 1 % of 400, kept
    for (int x = 14; x < 21; ++x) m.at(x, y) = 0;
  const Image c = CleanMask(m, 0.01);
  EXPECT_EQ(c.at(51, 31), 0) << "smaller component must go";
  EXPECT_EQ(c.at(10, 10), 255) << "small hole must be filled";
  EXPECT_EQ(c.at(17, 17), 0) << "large hole must stay";
  EXPECT_EQ(ComputeMaskMoments(c).area, 400 - 49);
}

TEST(CleanMask, JoinsAPartCutOffByAOnePixelGap) {
  Image m = Rect(60, 40, 5, 5, 20, 20);
  for (int y = 8; y < 12; ++y)  // a 4x4 "head" one column away from the body
    for (int x = 26; x < 30; ++x) m.at(x, y) = 255;
  const Image c = CleanMask(m, 0.01);
  EXPECT_EQ(c.at(28, 10), 255);
}

TEST(EstimateTranslation, RecoversSubPixelShift) {
  const double dx = 3.5, dy = -2.25;
  // Content at p in `from` is at p + d in `to`: to(p) = from(p - d).
  const Image from = TextureImage(320, 180, 0, 0);
  const Image to = TextureImage(320, 180, -dx, -dy);
  Result<Translation> t = EstimateTranslation(from, to);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_NEAR(t->dx, dx, 0.15);
  EXPECT_NEAR(t->dy, dy, 0.15);
}

TEST(EstimateTranslation, IgnoresAStaticObjectOverAMovingBackground) {
  // A tracked animal: a bright block that stays put while the scene slides.
  Image from = TextureImage(320, 180, 0, 0), to = TextureImage(320, 180, -7, -1);
  for (Image* im : {&from, &to})
    for (int y = 70; y < 120; ++y)
      for (int x = 120; x < 200; ++x)
        for (int c = 0; c < 3; ++c) im->at(x, y, c) = static_cast<uint8_t>((x * 7 + y * 3) % 256);
  Result<Translation> t = EstimateTranslation(from, to);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->dx, 7, 0.3);
  EXPECT_NEAR(t->dy, 1, 0.3);
}

TEST(EstimateTranslation, ReachesAFifteenPixelPanFromRest) {
  // The documented reach: 2 px at the coarsest of the 4 levels is 16 px.
  const Image from = TextureImage(320, 180, 0, 0), to = TextureImage(320, 180, -15, 6);
  Result<Translation> t = EstimateTranslation(from, to);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->dx, 15, 0.15);
  EXPECT_NEAR(t->dy, -6, 0.15);
  EXPECT_GT(t->response, 0.9) << "every tile of a pure translation agrees";
}

TEST(EstimateTranslation, RejectsDifferentSizes) {
  EXPECT_FALSE(EstimateTranslation(Image::Zeros(10, 10, 3), Image::Zeros(12, 10, 3)).ok());
}

TEST(SubtractBackground, FindsExactlyTheObject) {
  const Image bg = TextureImage(100, 60, 0, 0);
  Image frame = bg;
  for (int y = 20; y < 40; ++y)
    for (int x = 30; x < 70; ++x)
      frame.at(x, y, 0) = 255, frame.at(x, y, 1) = 0, frame.at(x, y, 2) = 0;
  Result<Image> m = SubtractBackground(frame, bg, 20, false);
  ASSERT_TRUE(m.ok());
  const MaskMoments mm = ComputeMaskMoments(*m);
  EXPECT_EQ(mm.area, 800);
  EXPECT_EQ(mm.box_x, 30);
  EXPECT_EQ(mm.box_y, 20);
}

TEST(CropSilhouette, CentresTheMaskAndScalesIt) {
  // A 20x10 rectangle centred at (45, 35) in a 100x60 frame; a 40x20 crop
  // resampled to 80x40 doubles it: 40x20 px in the middle of the output.
  const Image mask = Rect(100, 60, 35, 30, 20, 10);
  const Image out = CropSilhouette(mask, 45, 35, 40, 20, 80, 40, 0);
  ASSERT_EQ(out.width, 80);
  ASSERT_EQ(out.height, 40);
  const MaskMoments m = ComputeMaskMoments(out);
  EXPECT_NEAR(m.centroid_x, 40, 0.01);
  EXPECT_NEAR(m.centroid_y, 20, 0.01);
  EXPECT_EQ(m.area, 40 * 20);
}

TEST(CropSilhouette, BlurKeepsMassAndSoftensEdges) {
  const Image mask = Rect(100, 60, 35, 30, 20, 10);
  const Image sharp = CropSilhouette(mask, 45, 35, 40, 20, 80, 40, 0);
  const Image soft = CropSilhouette(mask, 45, 35, 40, 20, 80, 40, 2.0);
  double a = 0, b = 0;
  for (size_t i = 0; i < sharp.data.size(); ++i) a += sharp.data[i], b += soft.data[i];
  EXPECT_NEAR(b / a, 1.0, 0.02);
  EXPECT_EQ(sharp.at(20, 20), 255);  // the edge pixel of the 40-wide block
  EXPECT_GT(soft.at(20, 20), 60);
  EXPECT_LT(soft.at(20, 20), 200);
}

}  // namespace
}  // namespace keyanim
