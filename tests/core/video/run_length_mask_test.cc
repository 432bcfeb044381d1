// RunLengthMask (video/mask/run_length_mask.h): exact round trips on masks
// made by hand, and the size it keeps for a blob, derived from its rows.
#include "video/mask/run_length_mask.h"

#include <gtest/gtest.h>

#include <random>

#include "synthetic_images.h"

namespace keyanim::internal {
namespace {

// 255 inside the ellipse with semi-axes (a, b) around the centre of a w x h image.
Image Ellipse(int w, int h, double a, double b) {
  Image m = Image::Zeros(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5 - w / 2.0) / a, v = (y + 0.5 - h / 2.0) / b;
      if (u * u + v * v <= 1) m.at(x, y) = 255;
    }
  return m;
}

void ExpectSame(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_EQ(a.data, b.data);
}

TEST(RunLengthMask, RoundTripsEdgeCases) {
  Image first = Image::Zeros(7, 5, 1), last = Image::Zeros(7, 5, 1);
  first.at(0, 0) = 255, last.at(6, 4) = 255;
  Image full = Image::Zeros(7, 5, 1);
  for (uint8_t& v : full.data) v = 255;
  Image one = Image::Zeros(1, 1, 1);
  one.at(0, 0) = 255;
  // A run that wraps from one row's end into the next row's start.
  const Image wrap = testing::RectMask(7, 5, 0, 1, 7, 2);
  for (const Image& m : {Image::Zeros(7, 5, 1), first, last, full, one, wrap})
    ExpectSame(RunLengthMask::Encode(m).Decode(), m);
}

TEST(RunLengthMask, RoundTripsNoise) {
  std::mt19937 rng(13);
  std::bernoulli_distribution on(0.4);
  Image m = Image::Zeros(53, 31, 1);
  for (uint8_t& v : m.data) v = on(rng) ? 255 : 0;
  ExpectSame(RunLengthMask::Encode(m).Decode(), m);
}

TEST(RunLengthMask, KeepsOtherValuesRaw) {
  Image grey = testing::RectMask(9, 6, 2, 1, 4, 3);
  grey.at(0, 0) = 128;  // not a 0 / 255 mask
  const RunLengthMask r = RunLengthMask::Encode(grey);
  ExpectSame(r.Decode(), grey);
  EXPECT_GE(r.bytes(), grey.data.size());
  Image late = testing::RectMask(9, 6, 2, 1, 4, 3);
  late.at(6, 1) = 7;  // right after a run of 255
  ExpectSame(RunLengthMask::Encode(late).Decode(), late);
  std::mt19937 rng(5);
  const Image bgr = testing::RandomImage(8, 4, &rng);  // three channels
  ExpectSame(RunLengthMask::Encode(bgr).Decode(), bgr);
}

TEST(RunLengthMask, KeepsTwoChangesPerRowOfABlob) {
  // An ellipse inside its box (no row touches the box's sides): each of its
  // rows is one run, two changes of 4 bytes, whatever the run's length.
  const Image m = Ellipse(120, 70, 57, 33);
  int rows = 0;
  for (int y = 0; y < m.height; ++y) {
    bool any = false;
    for (int x = 0; x < m.width; ++x) any = any || m.at(x, y) == 255;
    rows += any;
  }
  ASSERT_EQ(rows, 66);  // |y + 0.5 - 35| <= 33
  const RunLengthMask r = RunLengthMask::Encode(m);
  EXPECT_EQ(r.bytes(), 2u * 4 * rows);
  EXPECT_EQ(r.width(), 120);
  EXPECT_EQ(r.height(), 70);
  ExpectSame(r.Decode(), m);
}

TEST(RunLengthMask, DefaultIsEmpty) {
  const RunLengthMask r;
  EXPECT_TRUE(r.Decode().empty());
  EXPECT_EQ(r.bytes(), 0u);
}

}  // namespace
}  // namespace keyanim::internal
