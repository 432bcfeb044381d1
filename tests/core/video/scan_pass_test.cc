// FrameCache (video/scan_pass.h): frames kept while they fit the budget, and
// none at all when the clip's announced length cannot fit.
#include "video/scan_pass.h"

#include <gtest/gtest.h>

#include <memory>

namespace keyanim::internal {
namespace {

SharedFrame Frame() { return std::make_shared<const Image>(Image::Zeros(10, 10, 3)); }  // 300 B

TEST(FrameCache, KeepsFramesWhileTheyFit) {
  FrameCache cache;
  cache.budget = 900;
  cache.Expect(3, 300);  // exactly the budget
  for (int i = 0; i < 3; ++i) cache.Add(Frame());
  EXPECT_TRUE(cache.complete);
  EXPECT_EQ(cache.frames.size(), 3u);
  EXPECT_EQ(cache.bytes, 900);
  cache.Add(Frame());  // one more: the cache gives up and frees what it held
  EXPECT_FALSE(cache.complete);
  EXPECT_TRUE(cache.frames.empty());
}

TEST(FrameCache, KeepsNothingOfAClipAnnouncedTooLong) {
  FrameCache cache;
  cache.budget = 900;
  cache.Expect(4, 300);
  EXPECT_FALSE(cache.complete);
  cache.Add(Frame());
  EXPECT_TRUE(cache.frames.empty());
  EXPECT_EQ(cache.bytes, 0);
}

TEST(FrameCache, UnknownLengthIsCachedUntilFull) {
  FrameCache cache;
  cache.budget = 900;
  cache.Expect(-1, 300);  // a container without a frame count
  cache.Add(Frame());
  EXPECT_TRUE(cache.complete);
  EXPECT_EQ(cache.frames.size(), 1u);
}

}  // namespace
}  // namespace keyanim::internal
