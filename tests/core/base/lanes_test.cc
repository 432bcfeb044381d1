// The lane runner behind the parallel extraction (core/src/base/lanes.h).
#include "base/lanes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

namespace keyanim::internal {
namespace {

TEST(RunLanes, CallsEveryLaneOnceLaneZeroOnTheCaller) {
  std::mutex mu;
  std::multiset<int> seen;
  std::thread::id lane0;
  RunLanes(4, [&](int lane) {
    std::lock_guard<std::mutex> lock(mu);
    seen.insert(lane);
    if (lane == 0) lane0 = std::this_thread::get_id();
  });
  EXPECT_EQ(seen, (std::multiset<int>{0, 1, 2, 3}));
  EXPECT_EQ(lane0, std::this_thread::get_id());
}

TEST(RunLanes, ReturnsOnlyWhenEveryLaneHasFinished) {
  std::atomic<int> done{0};
  RunLanes(3, [&](int) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++done;
  });
  EXPECT_EQ(done.load(), 3);
}

TEST(LaneCount, ZeroMeansOnePerCoreOtherwiseAsAsked) {
  EXPECT_GE(LaneCount(0), 1);
  EXPECT_EQ(LaneCount(0), std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  EXPECT_EQ(LaneCount(5), 5);
}

}  // namespace
}  // namespace keyanim::internal
