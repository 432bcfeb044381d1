// The next key from the rendered agreement (keys/agreement_next_key.h): the
// doubt, the lowest-agreement rule and the reach rule on a hand-made affine
// case, the reference, and the errors.
#include "keyanim/keys/agreement_next_key.h"

#include <gtest/gtest.h>

#include <cmath>

namespace keyanim {
namespace {

// Five frames (x, y). Keys {0, 1} sit at y = 0, so with a third key c the
// affine key model (K = 3: x, y and a constant; barycentric in the plane)
// gives the new key the weight w_c = y_f / y_c in frame f:
//   c = 2 (y 1): f2 1, f3 min(2, 1) = 1,   f4 min(3, 1) = 1
//   c = 3 (y 2): f2 0.5, f3 1,             f4 min(1.5, 1) = 1
//   c = 4 (y 3): f2 1/3, f3 2/3,           f4 1
// With agreement {1, 1, 0.7, 0.7, 0.5} the doubt is {0, 0, 0.3, 0.3, 0.5}:
//   reach(2) = 0.3 + 0.3 + 0.5 = 1.1, reach(3) = 0.15 + 0.3 + 0.5 = 0.95,
//   reach(4) = 0.1 + 0.2 + 0.5 = 0.8;  the lowest agreement is frame 4's.
Eigen::MatrixXd Coords() {
  Eigen::MatrixXd p(5, 2);
  p << 0, 0,  //
      1, 0,   //
      0, 1,   //
      0, 2,   //
      1, 3;
  return p;
}

AgreementKeyOptions Options(AgreementKeyRule rule) {
  AgreementKeyOptions o;
  o.rule = rule;
  o.estimator.estimator = WeightEstimator::kAffine;
  return o;
}

const Eigen::VectorXd kAgreement = (Eigen::VectorXd(5) << 1, 1, 0.7, 0.7, 0.5).finished();

TEST(AgreementNextKey, LowestAgreementIsTheFrameExplainedWorst) {
  Result<AgreementKeySuggestion> s = SuggestKeyByAgreement(kAgreement, Eigen::MatrixXd(), {0, 1},
                                                           Options(AgreementKeyRule::kLowest));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->frame, 4);
  EXPECT_NEAR(s->doubt[2], 0.3, 1e-12);
  EXPECT_NEAR(s->doubt[4], 0.5, 1e-12);
  EXPECT_TRUE(std::isinf(s->score[0]) && s->score[0] < 0);
  EXPECT_NEAR(s->score[3], 0.3, 1e-12);
}

TEST(AgreementNextKey, ReachSumsTheDoubtTheNewKeyWeighs) {
  Result<AgreementKeySuggestion> s =
      SuggestKeyByAgreement(kAgreement, Coords(), {0, 1}, Options(AgreementKeyRule::kReach));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->used, WeightEstimator::kAffine);
  EXPECT_NEAR(s->score[2], 1.1, 1e-9);
  EXPECT_NEAR(s->score[3], 0.95, 1e-9);
  EXPECT_NEAR(s->score[4], 0.8, 1e-9);
  EXPECT_TRUE(std::isinf(s->score[1]) && s->score[1] < 0);
  EXPECT_EQ(s->frame, 2);  // not the lowest agreement (frame 4): it reaches less
}

TEST(AgreementNextKey, ReferenceDiscountsTheProxiesOwnMismatch) {
  AgreementKeyOptions o = Options(AgreementKeyRule::kLowest);
  o.reference = 0.8;  // e.g. the key IoU without key residuals
  Result<AgreementKeySuggestion> s =
      SuggestKeyByAgreement(kAgreement, Eigen::MatrixXd(), {0, 1}, o);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->doubt[0], 0.0, 1e-12);  // 0.8 − 1 clamps to 0
  EXPECT_NEAR(s->doubt[2], 0.1, 1e-12);
  EXPECT_NEAR(s->doubt[4], 0.3, 1e-12);
  EXPECT_EQ(s->frame, 4);
}

// kGap with the affine model (no phase): δ_c = min_k |c − k| / n, keys {0, 1}
// of 5 frames: δ = 1/5, 2/5, 3/5 for frames 2, 3, 4. Doubt {0.5, 0.3, 0.15}
// there: scores 0.1, 0.12, 0.09; the lowest agreement (frame 2) sits beside
// a key, frame 3 is picked.
TEST(AgreementNextKey, GapWeighsTheDoubtByTheDistanceToTheKeys) {
  const Eigen::VectorXd a = (Eigen::VectorXd(5) << 1, 1, 0.5, 0.7, 0.85).finished();
  Result<AgreementKeySuggestion> s =
      SuggestKeyByAgreement(a, Coords(), {0, 1}, Options(AgreementKeyRule::kGap));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_NEAR(s->score[2], 0.1, 1e-12);
  EXPECT_NEAR(s->score[3], 0.12, 1e-12);
  EXPECT_NEAR(s->score[4], 0.09, 1e-12);
  EXPECT_EQ(s->frame, 3);
}

// With the phase estimator δ is the cyclic phase distance: a clean gait of
// period 12 over 36 frames, keys at phases 0, 1/4, 1/2 (frames 0, 3, 6) and a
// uniform doubt 0.2: the frames at phase 3/4 are 1/4 cycle from every
// neighbouring key (score 0.05), any other non-key frame at most 1/6 (0.0333);
// ties go to the smaller frame, 9.
TEST(AgreementNextKey, GapUsesTheGaitPhaseWithThePhaseEstimator) {
  const int n = 36;
  Eigen::MatrixXd x(n, 4);
  for (int f = 0; f < n; ++f) {
    const double t = 2 * M_PI * f / 12.0;
    x.row(f) << std::cos(t), std::sin(t), 0.5 * std::cos(2 * t), 0.3 * std::sin(2 * t);
  }
  AgreementKeyOptions o;
  o.rule = AgreementKeyRule::kGap;
  o.estimator.estimator = WeightEstimator::kPhase;
  Result<AgreementKeySuggestion> s =
      SuggestKeyByAgreement(Eigen::VectorXd::Constant(n, 0.8), x, {0, 3, 6}, o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->used, WeightEstimator::kPhase);
  EXPECT_EQ(s->frame, 9);
  EXPECT_NEAR(s->score[9], 0.2 * 0.25, 1e-3);  // the period is refined, not given
  EXPECT_NEAR(s->score[21], 0.2 * 0.25, 1e-3);
  EXPECT_NEAR(s->score[10], 0.2 / 6, 1e-3);
  EXPECT_NEAR(s->score[1], 0.2 / 12, 1e-3);
}

TEST(AgreementNextKey, RefusesBadInput) {
  const AgreementKeyOptions o = Options(AgreementKeyRule::kReach);
  Result<AgreementKeySuggestion> s = SuggestKeyByAgreement(kAgreement, Coords(), {0, 5}, o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("key frame 5 outside 0..4"), std::string::npos)
      << s.status().message();
  s = SuggestKeyByAgreement(kAgreement, Coords().topRows(4), {0, 1}, o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("4 coordinate rows for 5 frames"), std::string::npos);
  s = SuggestKeyByAgreement(kAgreement, Coords(), {0, 1, 2, 3, 4}, o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace keyanim
