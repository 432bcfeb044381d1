// The spread confidence (mask_spread.h) on hand-computed boxes: a box of
// half the frame or less is trusted, the whole frame is not.
#include "video/mask_spread.h"

#include <gtest/gtest.h>

namespace keyanim::internal {
namespace {

SilhouetteFrame Box(int w, int h, double confidence = 1) {
  SilhouetteFrame f;
  f.box_width = w, f.box_height = h, f.confidence = confidence;
  return f;
}

TEST(MaskSpread, FallsFromHalfTheFrameToTheWholeFrame) {
  // A 100 x 50 frame: 2 (1 - covered), clamped to [0, 1].
  EXPECT_DOUBLE_EQ(SpreadConfidence(Box(28, 50), 100, 50), 1.0);   // 28 %, the renders' widest
  EXPECT_DOUBLE_EQ(SpreadConfidence(Box(50, 50), 100, 50), 1.0);   // half
  EXPECT_DOUBLE_EQ(SpreadConfidence(Box(75, 50), 100, 50), 0.5);   // 3/4
  EXPECT_DOUBLE_EQ(SpreadConfidence(Box(90, 50), 100, 50), 0.2);
  EXPECT_DOUBLE_EQ(SpreadConfidence(Box(100, 50), 100, 50), 0.0);  // the whole frame
}

TEST(MaskSpread, KeepsTheLowerConfidenceAndTakesTheMedian) {
  Silhouettes s;
  s.frame_width = 100, s.frame_height = 50;
  s.frames = {Box(20, 20, 0.3), Box(100, 50), Box(75, 50), Box(10, 10), Box(90, 50, 0.1)};
  RateSpread(&s);
  EXPECT_DOUBLE_EQ(s.frames[0].confidence, 0.3);  // the track's own, lower
  EXPECT_DOUBLE_EQ(s.frames[1].confidence, 0.0);
  EXPECT_DOUBLE_EQ(s.frames[2].confidence, 0.5);
  EXPECT_DOUBLE_EQ(s.frames[3].confidence, 1.0);
  EXPECT_DOUBLE_EQ(s.frames[4].confidence, 0.1);
  EXPECT_DOUBLE_EQ(MedianConfidence(s), 0.3);  // of {0, 0.1, 0.3, 0.5, 1}
  EXPECT_DOUBLE_EQ(MedianConfidence(Silhouettes()), 1.0);
}

}  // namespace
}  // namespace keyanim::internal
