// The next key (keys/next_key.h): per-frame residuals and the look-ahead
// choice on a hand-made affine case, the phase estimator filling the widest
// phase gap, and the errors.
#include "keyanim/keys/next_key.h"

#include <gtest/gtest.h>

#include <cmath>

namespace keyanim {
namespace {

// Five frames (x, y, z). Keys {0, 1}: the affine key model with K = 2 uses x
// and a constant, so w = (1 − x, x) and both keys sit at y = z = 0: the
// residual is ‖(y, z)‖. With a third key c it uses x and y (barycentric in
// the xy plane) and the residual is |z − Σ w z_k|; since keys 0 and 1 have
// z = 0, ẑ = w_c z_c = (y / y_c) z_c:
//   c = 2 (y 1, z 0):   ẑ = 0     -> |3| (f3) + |1| (f4)           = 4
//   c = 3 (y 2, z 3):   ẑ = 1.5 y -> |1.5| (f2) + |1 − 0.75| (f4)  = 1.75
//   c = 4 (y 0.5, z 1): ẑ = 2 y   -> |2| (f2) + |3 − 4| (f3)       = 3
Eigen::MatrixXd HandMade() {
  Eigen::MatrixXd p(5, 3);
  p << 0, 0, 0,  //
      1, 0, 0,   //
      0, 1, 0,   //
      0, 2, 3,   //
      1, 0.5, 1;
  return p;
}

NextKeyOptions Affine() {
  NextKeyOptions o;
  o.estimator.estimator = WeightEstimator::kAffine;
  return o;
}

TEST(NextKey, ResidualsAndLookAheadOnAHandMadeCase) {
  Result<NextKeySuggestion> s = SuggestNextKey(HandMade(), {0, 1}, Affine());
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->used, WeightEstimator::kAffine);
  ASSERT_EQ(s->residual.size(), 5);
  EXPECT_NEAR(s->residual[0], 0, 1e-12);
  EXPECT_NEAR(s->residual[1], 0, 1e-12);
  EXPECT_NEAR(s->residual[2], 1, 1e-9);
  EXPECT_NEAR(s->residual[3], std::sqrt(13.0), 1e-9);
  EXPECT_NEAR(s->residual[4], std::sqrt(1.25), 1e-9);
  EXPECT_NEAR(s->mean_residual, (1 + std::sqrt(13.0) + std::sqrt(1.25)) / 5, 1e-9);
  EXPECT_TRUE(std::isinf(s->mean_residual_with[0]));
  EXPECT_TRUE(std::isinf(s->mean_residual_with[1]));
  EXPECT_NEAR(s->mean_residual_with[2], 4.0 / 5, 1e-9);
  EXPECT_NEAR(s->mean_residual_with[3], 1.75 / 5, 1e-9);
  EXPECT_NEAR(s->mean_residual_with[4], 3.0 / 5, 1e-9);
  EXPECT_EQ(s->frame, 3);
  EXPECT_NEAR(s->mean_residual_after, 1.75 / 5, 1e-9);
}

// A clean gait of period 12 over 36 frames with keys at phases 0, 1/4, 1/2:
// the only gap wider than a quarter cycle is (1/2, 1), and by symmetry the key
// that helps most makes the knots even: phase 3/4, a frame 9 mod 12.
TEST(NextKey, PhaseEstimatorFillsTheWidestPhaseGap) {
  const int n = 36;
  Eigen::MatrixXd x(n, 4);
  for (int f = 0; f < n; ++f) {
    const double a = 2 * M_PI * f / 12.0;
    x.row(f) << std::cos(a), std::sin(a), 0.5 * std::cos(2 * a), 0.3 * std::sin(2 * a);
  }
  NextKeyOptions o;
  o.estimator.estimator = WeightEstimator::kPhase;
  Result<NextKeySuggestion> s = SuggestNextKey(x, {0, 3, 6}, o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->used, WeightEstimator::kPhase);
  EXPECT_EQ(s->frame % 12, 9) << s->frame;
  EXPECT_LT(s->mean_residual_after, 0.5 * s->mean_residual);
  // The doubt is largest in the gap, at the keys zero.
  EXPECT_GT(s->residual[9], s->residual[2]);
  EXPECT_EQ(s->residual[3], 0);
}

TEST(NextKey, Errors) {
  Result<NextKeySuggestion> all = SuggestNextKey(HandMade(), {0, 1, 2, 3, 4}, Affine());
  EXPECT_EQ(all.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(all.status().message(), "next key: every frame is already a key");
  Result<NextKeySuggestion> out = SuggestNextKey(HandMade(), {0, 7}, Affine());
  EXPECT_FALSE(out.ok());
}

}  // namespace
}  // namespace keyanim
