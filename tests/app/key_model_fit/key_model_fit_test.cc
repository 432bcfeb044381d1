// The one key model fit (app/key_model_fit.h): at a key frame the weights
// select that key's pose alone (W = Q (Q_K)^+, so W_K = I), for both
// variants; the analysis overload's frame rate and trajectories rules.
#include "keyanim/app/key_model_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "keyanim/app/model_input.h"

namespace keyanim::app {
namespace {

Eigen::MatrixXd RandomProjections(int n, int nv, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd p(n, nv);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < nv; ++c) p(i, c) = normal(gen);
  return p;
}

TEST(KeyModelFit, WeightsAtTheKeysAreTheIdentity) {
  const Eigen::MatrixXd p = RandomProjections(20, 6, 7);
  const std::vector<int> keys = {2, 7, 11, 16};
  for (KeyModelVariant v : {KeyModelVariant::kLinear, KeyModelVariant::kAffine}) {
    FitOptions o;
    o.estimator = WeightSource::kKeyModel;
    o.variant = v;
    Result<FittedKeyModel> fit = FitKeyModel(p, 25.0, keys, o);
    ASSERT_TRUE(fit.ok()) << fit.status().message();
    ASSERT_EQ(fit->weights.rows(), 20);
    ASSERT_EQ(fit->weights.cols(), 4);
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j)
        EXPECT_NEAR(fit->weights(keys[k], j), k == j ? 1.0 : 0.0, 1e-9) << KeyModelVariantName(v);
    EXPECT_GE(fit->condition, 1.0);  // a condition number is never below 1
    EXPECT_EQ(fit->fps, 25.0);
    EXPECT_EQ(fit->keys, keys);
    EXPECT_EQ(fit->variant, v);
  }
}

TEST(KeyModelFit, AffineWeightsSumToOne) {
  // The affine model has a constant column: every frame's weights sum to 1.
  FitOptions o;
  o.estimator = WeightSource::kKeyModel;
  o.variant = KeyModelVariant::kAffine;
  Result<FittedKeyModel> fit = FitKeyModel(RandomProjections(30, 5, 11), 30.0, {1, 9, 17, 25}, o);
  ASSERT_TRUE(fit.ok());
  for (int f = 0; f < 30; ++f) EXPECT_NEAR(fit->weights.row(f).sum(), 1.0, 1e-9) << f;
}

// The default estimator is phase. On a clean periodic clip (a loop of period
// 10 frames, four cycles) a frame one period after a key has that key's phase,
// so its weights are that key's alone.
TEST(KeyModelFit, DefaultPhaseWeightsRepeatTheKeysOnePeriodLater) {
  constexpr double kPi = 3.14159265358979323846;
  Eigen::MatrixXd p(40, 2);
  for (int f = 0; f < 40; ++f)
    p.row(f) << std::cos(2 * kPi * f / 10.0),
        std::sin(2 * kPi * f / 10.0) + 0.3 * std::sin(4 * kPi * f / 10.0);
  const std::vector<int> keys = {0, 3, 5, 8};
  Result<FittedKeyModel> fit = FitKeyModel(p, 30.0, keys, FitOptions());
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_EQ(fit->estimator, WeightSource::kPhase);
  EXPECT_TRUE(fit->note.empty()) << fit->note;
  EXPECT_EQ(WeightsSummary(*fit), "phase");
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(fit->weights(keys[k], j), k == j ? 1.0 : 0.0, 1e-9);
      EXPECT_NEAR(fit->weights(keys[k] + 10, j), k == j ? 1.0 : 0.0, 0.02) << keys[k] + 10;
      EXPECT_NEAR(fit->weights(keys[k] + 30, j), k == j ? 1.0 : 0.0, 0.02) << keys[k] + 30;
    }
}

// No gait period in random coordinates: the default falls back to the
// affine key model and the fit says so, for the hosts to print.
TEST(KeyModelFit, DefaultFallsBackToTheAffineKeyModelAndSaysSo) {
  FitOptions o;
  o.variant = KeyModelVariant::kLinear;  // the fallback is the affine model whatever was asked
  Result<FittedKeyModel> fit = FitKeyModel(RandomProjections(30, 5, 11), 30.0, {1, 9, 17, 25}, o);
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_EQ(fit->estimator, WeightSource::kKeyModel);
  EXPECT_EQ(fit->variant, KeyModelVariant::kAffine);
  EXPECT_NE(fit->note.find("used the affine key model"), std::string::npos) << fit->note;
  EXPECT_EQ(WeightsSummary(*fit).rfind("affine key model, condition number ", 0), 0u);
  for (int f = 0; f < 30; ++f) EXPECT_NEAR(fit->weights.row(f).sum(), 1.0, 1e-9) << f;
}

TEST(KeyModelFit, RepeatedKeysAreAnError) {
  EXPECT_FALSE(FitKeyModel(RandomProjections(20, 6, 3), 30.0, {2, 2, 5, 9}, FitOptions{}).ok());
}

TEST(KeyModelFit, AnalysisOverloadUsesTheModelsRateOrThirty) {
  AnalysisModel m;
  m.num_frames = 20;
  m.trajectories = RandomProjections(20, 6, 5);
  FitOptions o;
  o.fourier = true;  // asked, but the model has no filtered trajectories
  Result<FittedKeyModel> fit = FitKeyModel(m, {0, 5, 10, 15}, o);
  ASSERT_TRUE(fit.ok());
  EXPECT_EQ(fit->fps, kDefaultFps);
  EXPECT_FALSE(fit->fourier);
  m.fps = 24;
  EXPECT_EQ(FitKeyModel(m, {0, 5, 10, 15}, o)->fps, 24.0);
  EXPECT_EQ(ModelFps(m), 24.0);
}

TEST(KeyModelFit, PredictRefusesPosesOfOtherKeys) {
  Result<FittedKeyModel> fit = FitKeyModel(RandomProjections(20, 6, 9), 30.0, {1, 6, 12, 18}, {});
  ASSERT_TRUE(fit.ok());
  KeyPoses poses;
  poses.key_frames = {1, 6, 12, 19};
  Skeleton skeleton;
  Result<Prediction> p = Predict(*fit, PoseTarget{&skeleton, 0, 1.0}, poses);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().message(), "the key poses are for keys " + FormatKeys({1, 6, 12, 19}) +
                                      ", the key model for " + FormatKeys({1, 6, 12, 18}));
}

}  // namespace
}  // namespace keyanim::app
