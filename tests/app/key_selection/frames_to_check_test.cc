// The frames to check: largest residual first, never a key, whatever the
// key's residual is (a solved key row is zero only up to rounding).
#include <gtest/gtest.h>

#include "keyanim/app/next_key.h"

namespace keyanim::app {
namespace {

TEST(FramesToCheck, LargestResidualFirstAndNeverAKey) {
  NextKeySuggestion s;
  s.residual.resize(5);
  s.residual << 0.5, 1e-16, 0.5, 0.2, 0.7;
  EXPECT_EQ(FramesToCheck(s, {1}), (std::vector<int>{4, 0, 2, 3}));
  // A key whose residual ties the largest others is still left out.
  EXPECT_EQ(FramesToCheck(s, {0, 4}), (std::vector<int>{2, 3, 1}));
  EXPECT_EQ(FramesToCheck(s, {1}, 2), (std::vector<int>{4, 0}));
  EXPECT_TRUE(FramesToCheck(s, {0, 1, 2, 3, 4}).empty());
}

}  // namespace
}  // namespace keyanim::app
