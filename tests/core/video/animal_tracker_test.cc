// TrackAnimal's drop-out rule (animal_tracker.h) with a scripted proposer on
// still frames: the optical flow of a still frame is zero, so the prior of
// every frame is the mask kept on the one before.
#include "video/animal_tracker.h"

#include <gtest/gtest.h>

#include <vector>

namespace keyanim::internal {
namespace {

constexpr int kW = 64, kH = 48;

// A side x side square of 255 at (20, 10) in a kW x kH mask.
Image Square(int side) {
  Image m = Image::Zeros(kW, kH, 1);
  for (int y = 10; y < 10 + side; ++y)
    for (int x = 20; x < 20 + side; ++x) m.data[static_cast<size_t>(y) * kW + x] = 255;
  return m;
}

int64_t Area(const Image& m) {
  int64_t a = 0;
  for (uint8_t v : m.data) a += v != 0;
  return a;
}

// Proposes sides[index] (a square), whatever the frame shows.
class ScriptedProposer : public MaskProposer {
 public:
  explicit ScriptedProposer(std::vector<int> sides) : sides_(std::move(sides)) {}
  Result<Image> Propose(const Image&, int index, const Region&, const ProposalContext&) override {
    return Square(sides_[index]);
  }

 private:
  std::vector<int> sides_;
};

TEST(AnimalTracker, AMaskBelowTheMinimumAreaIsADropOut) {
  std::vector<Image> frames(5);
  for (Image& f : frames) {
    f = Image::Zeros(kW, kH, 3);
    for (uint8_t& v : f.data) v = 128;
  }
  // Squares of side 16, 12, 10, 6, 10: no sudden shrink (each keeps at
  // least 0.35 of the area before, and overlaps it by at least 0.25).
  ScriptedProposer proposer({16, 12, 10, 6, 10});
  TrackParams params;
  params.min_area = 50;
  Result<std::vector<TrackedMask>> t = TrackAnimal(frames, proposer, params, {});
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->size(), 5u);
  EXPECT_EQ(Area((*t)[0].mask), 256);
  EXPECT_DOUBLE_EQ((*t)[0].confidence, 1);  // the first frame: nothing to agree with
  EXPECT_EQ(Area((*t)[2].mask), 100);
  EXPECT_DOUBLE_EQ((*t)[2].confidence, 100.0 / 144);  // IoU with frame 1's 12 x 12
  // Frame 3 proposed 36 px (>= 0.35 x 100, overlap 0.36 >= 0.25): only the
  // minimum area makes it a drop-out; frame 2's mask stands in.
  EXPECT_EQ((*t)[3].mask.data, (*t)[2].mask.data);
  EXPECT_DOUBLE_EQ((*t)[3].confidence, 0);
  EXPECT_EQ(Area((*t)[4].mask), 100);
  EXPECT_DOUBLE_EQ((*t)[4].confidence, 1);  // the same square as the stand-in
  // Without the minimum the 6 x 6 square is kept.
  params.min_area = 1;
  t = TrackAnimal(frames, proposer, params, {});
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(Area((*t)[3].mask), 36);
  EXPECT_DOUBLE_EQ((*t)[3].confidence, 36.0 / 100);
}

}  // namespace
}  // namespace keyanim::internal
