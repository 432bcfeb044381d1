// Key selection by gait-phase coverage (keys/phase_keys.h) on synthetic loops
// whose phases are known, so the keys are derivable by hand.
#include "keyanim/keys/phase_keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "keyanim/keys/condition.h"
#include "keyanim/keys/select_keys.h"

namespace keyanim {
namespace {

// `cycles` turns of the unit circle in (x, y), `period` frames a turn, z = 0.
Eigen::MatrixXd Circle(int period, int cycles) {
  const int n = period * cycles;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 3);
  for (int f = 0; f < n; ++f) {
    const double a = 2 * M_PI * f / period;
    x(f, 0) = std::cos(a);
    x(f, 1) = std::sin(a);
  }
  return x;
}

// Every offset covers a clean circle equally well (its keys are a rotation of
// offset 0's), so the smallest offset wins: phases 0, 1/4, 1/2, 3/4 of the
// 40-frame cycle are frames 0, 10, 20, 30.
TEST(PhaseKeys, FourKeysOfACircleAreAQuarterCycleApart) {
  Result<PhaseKeyResult> r = SelectKeysByPhase(Circle(40, 3), 4);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NEAR(r->phase.period, 40.0, 0.01);
  EXPECT_EQ(r->keys, (std::vector<int>{0, 10, 20, 30}));
  ASSERT_EQ(r->key_phase.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const double gap = std::fabs(r->key_phase[k] - 0.25 * k);
    EXPECT_LT(std::min(gap, 1 - gap), 0.5 / 40) << k;
  }
  EXPECT_NEAR(r->atypicality, 0.0, 1e-12);
  // Five keys: a fifth of a cycle (8 frames) apart.
  Result<PhaseKeyResult> five = SelectKeysByPhase(Circle(40, 3), 5);
  ASSERT_TRUE(five.ok()) << five.status().message();
  EXPECT_EQ(five->keys, (std::vector<int>{0, 8, 16, 24, 32}));
}

// The first stride is lifted off the loop (z = 0.3, as a badly segmented
// cycle): its frames are 0.3 from the median of the three cycles at their
// phase, the others 0, so every key comes from the later strides, and of
// those the earlier: the 0, 1/4, 1/2, 3/4 phases of the second cycle.
TEST(PhaseKeys, KeysComeFromTheTypicalStrides) {
  Eigen::MatrixXd x = Circle(40, 3);
  x.block(0, 2, 40, 1).setConstant(0.3);
  Result<PhaseKeyResult> r = SelectKeysByPhase(x, 4);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->keys, (std::vector<int>{40, 50, 60, 70}));
  EXPECT_NEAR(r->atypicality, 0.0, 1e-12);
  // Coverage: the 40 lifted frames are at least 0.3 from every key.
  EXPECT_GE(r->coverage, 40 * 0.3 / 120 - 1e-12);
}

// A clip of one closed cycle (the plate: 12 frames) is one cycle of n frames.
TEST(PhaseKeys, OneClosedCycleIsSpreadOverItsFrames) {
  Result<PhaseKeyResult> r = SelectKeysByPhase(Circle(12, 1), 4);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->phase.single_cycle);
  EXPECT_EQ(r->keys, (std::vector<int>{0, 3, 6, 9}));
  // As many keys as frames: every frame, each target taking its own.
  Result<PhaseKeyResult> all = SelectKeysByPhase(Circle(12, 1), 12);
  ASSERT_TRUE(all.ok()) << all.status().message();
  EXPECT_EQ(all->keys, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
}

// No repeating motion: the phase criterion refuses, SelectKeys falls back to
// the condition criterion's keys and says why.
TEST(PhaseKeys, NoPeriodFallsBackToTheConditionKeysWithANote) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise;
  Eigen::MatrixXd x(30, 4);
  for (int f = 0; f < 30; ++f)
    for (int c = 0; c < 4; ++c) x(f, c) = (c == 0 ? 0.2 * f : 0.0) + 0.01 * noise(rng);
  const Status refused = SelectKeysByPhase(x, 4).status();
  EXPECT_EQ(refused.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(refused.message().find("no gait period"), std::string::npos) << refused.message();
  std::string note;
  Result<std::vector<int>> keys = SelectKeys(x, 4, KeyCriterion::kPhase, {}, {}, &note);
  ASSERT_TRUE(keys.ok()) << keys.status().message();
  Result<ConditionSearchResult> condition = SelectKeysByCondition(x, 4);
  ASSERT_TRUE(condition.ok());
  EXPECT_EQ(*keys, condition->keys);
  EXPECT_NE(note.find("no gait period"), std::string::npos) << note;
  EXPECT_NE(note.find("keys by the condition criterion"), std::string::npos) << note;
  // With a period, the phase keys and no note.
  Result<std::vector<int>> phase =
      SelectKeys(Circle(40, 3), 4, KeyCriterion::kPhase, {}, {}, &note);
  ASSERT_TRUE(phase.ok()) << phase.status().message();
  EXPECT_EQ(*phase, (std::vector<int>{0, 10, 20, 30}));
  EXPECT_TRUE(note.empty()) << note;
}

TEST(PhaseKeys, RejectsKeyCountsOutsideTheFrames) {
  for (int count : {0, 121}) {
    const Status s = SelectKeysByPhase(Circle(40, 3), count).status();
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << count;
    EXPECT_EQ(s.message(), "phase keys: " + std::to_string(count) + " keys for 120 frames");
  }
  PhaseKeyOptions bad;
  bad.num_dims = -1;
  EXPECT_EQ(SelectKeysByPhase(Circle(40, 3), 4, bad).status().message(),
            "phase keys: num_dims must be >= 0");
}

}  // namespace
}  // namespace keyanim
