// The border-contrast mask and the in-place test `auto` runs on clips with
// no background image (in_place_animal.h), on hand-made frames whose answer
// is known: a dark body before a two-colour backdrop (sky over ground).
#include "video/in_place_animal.h"

#include <gtest/gtest.h>

#include <vector>

#include "keyanim/video/segmentation.h"
#include "keyanim/video/silhouettes.h"
#include "synthetic_images.h"
#include "video/segmentation/border_contrast.h"

namespace keyanim::internal {
namespace {

constexpr int kW = 160, kH = 90;

// Grey-blue sky over beige ground (y >= 60), a dark brown body on
// [x, x + 40) x [30, 60) and a leg [x + leg, x + leg + 4) x [60, 80).
Image Frame(int x, int leg) {
  static const uint8_t kBody[3] = {40, 60, 110}, kSky[3] = {200, 170, 150},
                       kGround[3] = {150, 190, 210};  // BGR
  Image f = Image::Zeros(kW, kH, 3);
  for (int y = 0; y < kH; ++y)
    for (int xx = 0; xx < kW; ++xx) {
      const bool body = xx >= x && xx < x + 40 && y >= 30 && y < 60;
      const bool leg_px = xx >= x + leg && xx < x + leg + 4 && y >= 60 && y < 80;
      const uint8_t* c = body || leg_px ? kBody : y < 60 ? kSky : kGround;
      for (int ch = 0; ch < 3; ++ch) f.at(xx, y, ch) = c[ch];
    }
  return f;
}

TEST(BorderContrast, FindsTheBodyAndLegAgainstTheBorderColours) {
  const Image mask = BorderContrastMask(Frame(60, 10), BorderContrastParams());
  Image truth = testing::RectMask(kW, kH, 60, 30, 40, 30);
  for (int y = 60; y < 80; ++y)
    for (int x = 70; x < 74; ++x) truth.at(x, y) = 255;
  Result<double> iou = MaskIoU(mask, truth);
  ASSERT_TRUE(iou.ok());
  EXPECT_DOUBLE_EQ(*iou, 1.0);
}

TEST(BorderContrast, AFrameOfBorderColoursOnlyIsEmpty) {
  const Image mask = BorderContrastMask(Frame(-100, 0), BorderContrastParams());
  EXPECT_EQ(ComputeMaskMoments(mask).area, 0);
}

TEST(InPlaceAnimal, AnAnimalThatStaysPutGetsTheBoxOfItsReach) {
  // The leg swings, the body stays: 1200 px of body in every frame and the
  // 80 px leg in different places, so persistence = 1200 / 1280. On the last
  // frame the leg reaches past the body, to x = 104.
  std::vector<Image> frames = {Frame(60, 0), Frame(60, 12), Frame(60, 24), Frame(60, 40)};
  std::vector<const Image*> sampled;
  for (const Image& f : frames) sampled.push_back(&f);
  const InPlaceAnimal a = FindInPlaceAnimal(sampled, {0, 10, 20, 30}, 3.0, 0.0005);
  EXPECT_TRUE(a.in_place);
  EXPECT_NEAR(a.persistence, 1200.0 / 1280.0, 1e-9);
  EXPECT_EQ(a.animal_width, 40);  // frame 0's
  // The frames' marks together: [60, 104) x [30, 80), grown by 20 % a side
  // (8.8 -> 9 px, 10 px).
  EXPECT_EQ(a.box.kind, SilhouettePrompt::Kind::kBox);
  EXPECT_EQ(a.box.x, 51);
  EXPECT_EQ(a.box.y, 20);
  EXPECT_EQ(a.box.width, 62);
  EXPECT_EQ(a.box.height, 70);
  EXPECT_EQ(a.box.frame, 0);
}

TEST(InPlaceAnimal, AnAnimalCrossingTheFrameIsNotInPlace) {
  // Moved 40 px each time, clear of the border band: no pixel is body in two
  // of the three frames.
  std::vector<Image> frames = {Frame(8, 0), Frame(48, 0), Frame(88, 0)};
  std::vector<const Image*> sampled;
  for (const Image& f : frames) sampled.push_back(&f);
  const InPlaceAnimal a = FindInPlaceAnimal(sampled, {0, 1, 2}, 0.0, 0.0005);
  EXPECT_FALSE(a.in_place);
  EXPECT_DOUBLE_EQ(a.persistence, 0.0);
}

TEST(InPlaceAnimal, ACameraMovingMoreThanTheAnimalIsWideLeavesItToThePan) {
  // The same still animal, but the tracker saw the background slide by 41 px,
  // more than the 40 px body: the mosaic sees behind it.
  std::vector<Image> frames = {Frame(60, 0), Frame(60, 12)};
  std::vector<const Image*> sampled = {&frames[0], &frames[1]};
  EXPECT_TRUE(FindInPlaceAnimal(sampled, {0, 1}, 39.0, 0.0005).in_place);
  EXPECT_FALSE(FindInPlaceAnimal(sampled, {0, 1}, 41.0, 0.0005).in_place);
}

}  // namespace
}  // namespace keyanim::internal
