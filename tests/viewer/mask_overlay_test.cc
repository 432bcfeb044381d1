// The mask overlay of the video inset: the tint and outline land on the
// mask's pixels and nowhere else, the confidence strip puts each frame's bar
// where its confidence says, and the masks are read from a silhouettes
// folder with one-line errors. Expected pixels are derived by hand from the
// formulas in keyanim/viewer/mask_overlay.h.
#include "keyanim/viewer/mask_overlay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "keyanim/viewer/mask_track.h"
#include "test_data.h"

namespace keyanim::viewer {
namespace {

// A 6 x 5 frame of one BGR colour (100, 50, 200) and a mask of the 4 x 3
// block x 1..4, y 1..3.
Image Frame() {
  Image f = Image::Zeros(6, 5, 3);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) f.at(x, y, 0) = 100, f.at(x, y, 1) = 50, f.at(x, y, 2) = 200;
  return f;
}

Image BlockMask() {
  Image m = Image::Zeros(6, 5, 1);
  for (int y = 1; y <= 3; ++y)
    for (int x = 1; x <= 4; ++x) m.at(x, y) = 255;
  return m;
}

MaskOverlayStyle Style(int outline) {
  MaskOverlayStyle s;
  s.alpha = 0.5;
  s.ok[0] = 0, s.ok[1] = 200, s.ok[2] = 0;
  s.low[0] = 0, s.low[1] = 0, s.low[2] = 250;
  s.outline_px = outline;
  return s;
}

void ExpectPixel(const Image& im, int x, int y, int b, int g, int r) {
  EXPECT_EQ(im.at(x, y, 0), b) << "(" << x << ", " << y << ") blue";
  EXPECT_EQ(im.at(x, y, 1), g) << "(" << x << ", " << y << ") green";
  EXPECT_EQ(im.at(x, y, 2), r) << "(" << x << ", " << y << ") red";
}

TEST(MaskOverlayTest, TintInsideOutlineOnTheEdgeFrameOutside) {
  Result<Image> out = OverlayMask(Frame(), BlockMask(), /*low_confidence=*/false, Style(1));
  ASSERT_TRUE(out.ok()) << out.status().message();
  ASSERT_EQ(out->channels, 3);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) {
      const bool in = x >= 1 && x <= 4 && y >= 1 && y <= 3;
      // Only (2, 2) and (3, 2) have all 8 neighbours in the mask.
      const bool interior = y == 2 && (x == 2 || x == 3);
      if (!in) {
        ExpectPixel(*out, x, y, 100, 50, 200);
      } else if (interior) {
        ExpectPixel(*out, x, y, 50, 125, 100);  // (100 + 0) / 2, (50 + 200) / 2, (200 + 0) / 2
      } else {
        ExpectPixel(*out, x, y, 0, 200, 0);  // the outline: the tint itself
      }
    }
}

TEST(MaskOverlayTest, LowConfidenceTintsInItsOwnColour) {
  Result<Image> out = OverlayMask(Frame(), BlockMask(), /*low_confidence=*/true, Style(1));
  ASSERT_TRUE(out.ok());
  ExpectPixel(*out, 2, 2, 50, 25, 225);  // (100 + 0) / 2, (50 + 0) / 2, (200 + 250) / 2
  ExpectPixel(*out, 1, 1, 0, 0, 250);
  ExpectPixel(*out, 0, 0, 100, 50, 200);
}

TEST(MaskOverlayTest, NoOutlineAndTheFrameBorderIsNotAnEdge) {
  Result<Image> out = OverlayMask(Frame(), BlockMask(), false, Style(0));
  ASSERT_TRUE(out.ok());
  ExpectPixel(*out, 1, 1, 50, 125, 100);
  ExpectPixel(*out, 4, 3, 50, 125, 100);
  // A mask covering the whole frame has no background beside it: no outline.
  Image all = Image::Zeros(6, 5, 1);
  std::fill(all.data.begin(), all.data.end(), 255);
  out = OverlayMask(Frame(), all, false, Style(2));
  ASSERT_TRUE(out.ok());
  ExpectPixel(*out, 0, 0, 50, 125, 100);
  ExpectPixel(*out, 5, 4, 50, 125, 100);
}

TEST(MaskOverlayTest, ThickOutlineReachesInward) {
  // A 9 x 9 mask in a 11 x 11 frame: with outline 2 the pixels 2 or more
  // away from the background (the 5 x 5 centre, x and y 3..7) are tinted.
  Image frame = Image::Zeros(11, 11, 1);
  std::fill(frame.data.begin(), frame.data.end(), 100);
  Image mask = Image::Zeros(11, 11, 1);
  for (int y = 1; y <= 9; ++y)
    for (int x = 1; x <= 9; ++x) mask.at(x, y) = 200;  // >= 128 is the animal
  Result<Image> out = OverlayMask(frame, mask, false, Style(2));
  ASSERT_TRUE(out.ok());
  ExpectPixel(*out, 2, 5, 0, 200, 0);
  ExpectPixel(*out, 3, 5, 50, 150, 50);  // grey 100 with (0, 200, 0)
  ExpectPixel(*out, 7, 7, 50, 150, 50);
  ExpectPixel(*out, 8, 7, 0, 200, 0);
  ExpectPixel(*out, 0, 5, 100, 100, 100);
  // A pixel of 127 is background.
  mask.at(5, 5) = 127;
  out = OverlayMask(frame, mask, false, Style(0));
  ASSERT_TRUE(out.ok());
  ExpectPixel(*out, 5, 5, 100, 100, 100);
  ExpectPixel(*out, 4, 5, 50, 150, 50);
}

TEST(MaskOverlayTest, SizeMismatchIsAnError) {
  Result<Image> out = OverlayMask(Frame(), Image::Zeros(5, 5, 1), false);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().message(), "the mask is 5x5, the video frame 6x5");
}

TEST(ConfidenceStripTest, BarsLineAndCurrentFrame) {
  // 4 frames over 8 columns: frame i has columns 2i, 2i + 1. Height 5: a
  // confidence c reaches row 4 - round(4 c); the threshold 0.5 is row 2.
  const std::vector<double> c = {1.0, 0.25, 0.5, 0.0};
  Result<Image> im = ConfidenceStrip(c, /*current=*/1, /*threshold=*/0.5, 8, 5, Style(1));
  ASSERT_TRUE(im.ok()) << im.status().message();
  ASSERT_EQ(im->width, 8);
  ASSERT_EQ(im->height, 5);
  ExpectPixel(*im, 0, 0, 0, 200, 0);  // frame 0: full height, ok
  ExpectPixel(*im, 1, 4, 0, 200, 0);
  ExpectPixel(*im, 2, 2, 128, 128, 128);  // frame 1 (0.25, low) stops below the line
  ExpectPixel(*im, 2, 3, 0, 0, 250);
  ExpectPixel(*im, 2, 1, 30, 30, 30);
  ExpectPixel(*im, 3, 0, 255, 255, 255);  // current frame 1: centre column (2*1+1)*8/8 = 3
  ExpectPixel(*im, 3, 4, 255, 255, 255);
  ExpectPixel(*im, 4, 2, 0, 200, 0);  // frame 2 at the threshold is ok and reaches the line
  ExpectPixel(*im, 5, 1, 30, 30, 30);
  ExpectPixel(*im, 6, 4, 0, 0, 250);  // frame 3 at 0: one low row
  ExpectPixel(*im, 7, 3, 30, 30, 30);
  ExpectPixel(*im, 7, 2, 128, 128, 128);
  EXPECT_FALSE(ConfidenceStrip(c, 0, 0.5, 0, 5).ok());
}

// A silhouettes folder as `keyanim silhouettes` writes it, reduced to what
// the overlay reads.
std::string WriteFolder(const std::string& name, const std::string& frames, bool masks) {
  namespace fs = std::filesystem;
  const std::string dir = testing::TempDir(name);
  std::ofstream(dir + "/silhouettes.json")
      << R"({"format": "keyanim.silhouettes", "count": 2, "frame_width": 6, "frame_height": 5, )"
      << R"("frames": )" << frames << "}";
  if (masks) {
    fs::create_directories(dir + "/masks");
    EXPECT_TRUE(WriteImage(dir + "/masks/0000.png", BlockMask()).ok());
    EXPECT_TRUE(WriteImage(dir + "/masks/0001.png", Image::Zeros(6, 5, 1)).ok());
  }
  return dir;
}

TEST(MaskTrackTest, ReadsMasksAndConfidence) {
  const std::string dir =
      WriteFolder("track", R"([{"index": 0, "confidence": 0.9}, {"confidence": 0.3}])", true);
  Result<MaskTrack> t = ReadMaskTrack(dir);
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->masks.size(), 2u);
  EXPECT_EQ(t->masks[0].at(1, 1), 255);
  EXPECT_EQ(t->masks[0].at(0, 0), 0);
  ASSERT_EQ(t->confidence.size(), 2u);
  EXPECT_DOUBLE_EQ(t->confidence[1], 0.3);
  // The command's warning threshold, 0.5 (app/silhouettes.h).
  EXPECT_FALSE(t->Low(0));
  EXPECT_TRUE(t->Low(1));
  EXPECT_FALSE(t->Low(2));
}

TEST(MaskTrackTest, WithoutConfidenceNothingIsFlagged) {
  Result<MaskTrack> t = ReadMaskTrack(WriteFolder("plain", "[{}, {}]", true));
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_TRUE(t->confidence.empty());
  EXPECT_FALSE(t->Low(1));
}

TEST(MaskTrackTest, OneLineErrors) {
  const std::string none = WriteFolder("nomasks", "[{}, {}]", false);
  Result<MaskTrack> t = ReadMaskTrack(none);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message(),
            none + "/masks: no masks folder (`keyanim silhouettes VIDEO --out DIR` writes it)");
  t = ReadMaskTrack(WriteFolder("some", R"([{"confidence": 1}, {}])", true));
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("confidence on some frames only"), std::string::npos);
  const std::string small = WriteFolder("small", "[{}, {}]", true);
  ASSERT_TRUE(WriteImage(small + "/masks/0001.png", Image::Zeros(3, 5, 1)).ok());
  t = ReadMaskTrack(small);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message(), small + "/masks/0001.png: 3x5, the record's frames are 6x5");
}

}  // namespace
}  // namespace keyanim::viewer
