// White-box checks of the private background models (video/background_model.h):
// the pan mosaic's median against a plain sort, and the windowed subtraction
// against subtracting the window itself.
#include "video/background_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace keyanim::internal {
namespace {

Image Random(int w, int h, std::mt19937* rng) {
  Image im = Image::Zeros(w, h, 3);
  std::uniform_int_distribution<int> v(0, 255);
  for (uint8_t& b : im.data) b = static_cast<uint8_t>(v(*rng));
  return im;
}

// Element count / 2 of the sorted values: what nth_element gave before.
uint8_t SortedMedian(std::vector<uint8_t> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(BuildMosaic, MedianOfUnshiftedFramesIsTheSortedMedian) {
  std::mt19937 rng(7);
  for (int n : {1, 2, 9, 10, 95}) {
    std::vector<Image> frames;
    for (int k = 0; k < n; ++k) frames.push_back(Random(37, 11, &rng));
    std::vector<const Image*> ptrs;
    for (const Image& f : frames) ptrs.push_back(&f);
    const Mosaic m = BuildMosaic(ptrs, std::vector<std::array<double, 2>>(n, {0.0, 0.0}), 2);
    const Image median = MedianImage(ptrs);
    ASSERT_EQ(m.image.width, 38);  // the frame plus one column and row of margin
    ASSERT_EQ(m.image.height, 12);
    int wrong = 0;
    for (int y = 0; y < 11; ++y)
      for (int x = 0; x < 37; ++x)
        for (int c = 0; c < 3; ++c) {
          std::vector<uint8_t> v;
          for (const Image& f : frames) v.push_back(f.at(x, y, c));
          wrong += m.image.at(x, y, c) != SortedMedian(v);
          wrong += median.at(x, y, c) != SortedMedian(v);
        }
    EXPECT_EQ(wrong, 0) << n << " frames";
    EXPECT_EQ(m.image.at(37, 11, 0), 0) << "a pixel no frame covers is 0";
  }
}

TEST(BuildMosaic, FramesAtTheirRoundedOffsetsTakeTheMedianOfTheCoveringFrames) {
  // Three 4x1 rows at camera offsets 0, 2.4 and 3.6, placed at the whole
  // pixels 0, 2 and 4: mosaic column x sees frame k at its column x - 2k, so
  // columns 0-1 see one frame, 2-3 two, 4-5 two, 6-7 one.
  auto row = [](std::vector<int> v) {
    Image im = Image::Zeros(4, 1, 3);
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) im.at(x, 0, c) = static_cast<uint8_t>(v[x]);
    return im;
  };
  const Image a = row({10, 20, 30, 40}), b = row({50, 60, 70, 80}), c = row({90, 5, 15, 25});
  const Mosaic m = BuildMosaic({&a, &b, &c}, {{0, 0}, {2.4, 0}, {3.6, 0}});
  ASSERT_EQ(m.image.width, 9);
  const int expected[8] = {10, 20,
                           50,  // {30, 50}: the upper of two
                           60,  // {40, 60}
                           90,  // {70, 90}
                           80,  // {80, 5}: sorted {5, 80}, the upper
                           15, 25};
  for (int x = 0; x < 8; ++x) EXPECT_EQ(m.image.at(x, 0, 1), expected[x]) << "column " << x;
}

TEST(SubtractAt, EqualsSubtractingTheWindow) {
  // A smooth background: on noise the 3x3 range would cover every value.
  Image big = Image::Zeros(60, 40, 3);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 60; ++x)
      for (int c = 0; c < 3; ++c)
        big.at(x, y, c) = static_cast<uint8_t>(128 + 60 * std::sin(0.2 * x + 0.3 * y + c));
  const int ox = 7, oy = 5, w = 32, h = 24;
  Image window = Image::Zeros(w, h, 3), frame;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) window.at(x, y, c) = big.at(x + ox, y + oy, c);
  frame = window;
  for (int y = 8; y < 16; ++y)  // an object on the window
    for (int x = 10; x < 20; ++x) frame.at(x, y, 0) = frame.at(x, y, 0) ^ 0x80;
  Workspace ws;
  Image at, plain;
  SubtractAt(frame, MakeSubtractor(big, 20), ox, oy, false, &at, &ws);
  Subtract(frame, MakeSubtractor(window, 20), false, &plain, &ws);
  // The 3x3 range differs only on the window's edge, where the big image
  // has neighbours the window lacks (and the outline rule looks one pixel
  // further); the object must be found the same.
  int inside = 0, found = 0;
  for (int y = 2; y < h - 2; ++y)
    for (int x = 2; x < w - 2; ++x) {
      EXPECT_EQ(at.at(x, y), plain.at(x, y)) << x << "," << y;
      inside += x >= 10 && x < 20 && y >= 8 && y < 16, found += at.at(x, y) == 255;
    }
  EXPECT_GT(found, 0);
  EXPECT_LE(found, inside + 2 * (10 + 8) + 4) << "at most the object and its outline";
}

}  // namespace
}  // namespace keyanim::internal
