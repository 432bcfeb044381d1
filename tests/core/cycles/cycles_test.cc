// Cycles on synthetic signals whose period, phase and dynamics are known.
#include "keyanim/cycles/cycles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_data.h"

namespace keyanim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n x 2: (cos, sin) of phase 2 pi (t - shift) / period, plus Gaussian noise.
Eigen::MatrixXd Circle(int n, double period, double shift, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, noise);
  Eigen::MatrixXd x(n, 2);
  for (int t = 0; t < n; ++t) {
    const double ph = 2 * kPi * (t - shift) / period;
    x(t, 0) = std::cos(ph) + g(rng);
    x(t, 1) = std::sin(ph) + g(rng);
  }
  return x;
}

TEST(EstimatePeriod, FractionalPeriodWithNoise) {
  const Eigen::MatrixXd x = Circle(120, 17.3, 0, 0.05, 1);
  Result<PeriodEstimate> p = EstimatePeriod(x);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->lag, 17);
  EXPECT_NEAR(p->period, 17.3, 0.3);
}

TEST(EstimatePeriod, SymmetricGaitIsNotHalved) {
  // The first column has a second bump every half cycle, as a left/right
  // symmetric gait gives; the second column breaks the symmetry.
  const int n = 100;
  const double period = 25;
  Eigen::MatrixXd x(n, 2);
  for (int t = 0; t < n; ++t) {
    const double ph = 2 * kPi * t / period;
    x(t, 0) = std::cos(2 * ph) + 0.2 * std::cos(ph);
    x(t, 1) = 0.8 * std::sin(ph);
  }
  Result<PeriodEstimate> p = EstimatePeriod(x);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->lag, 25);
  // The half-period lag is a local minimum too, but shallower than the period's.
  EXPECT_LT(p->difference(12), p->difference(8));
  EXPECT_LT(p->difference(12), p->difference(16));
  EXPECT_GT(p->difference(12), 10 * p->difference(25));
}

TEST(EstimatePeriod, Errors) {
  EXPECT_FALSE(EstimatePeriod(Eigen::MatrixXd::Zero(6, 2)).ok());   // too short for 2 cycles
  EXPECT_FALSE(EstimatePeriod(Eigen::MatrixXd::Ones(40, 2)).ok());  // constant
  Eigen::MatrixXd bad = Circle(40, 10, 0, 0, 1);
  bad(3, 1) = std::nan("");
  EXPECT_FALSE(EstimatePeriod(bad).ok());
}

TEST(AnalyzeCycles, StartsAtMaximaAndMeanCycle) {
  // Maxima of cos at t = 3 + 20 k; 5 complete cycles in 104 frames.
  const Eigen::MatrixXd x = Circle(104, 20, 3, 0.0, 1);
  CycleOptions o;
  Result<CycleAnalysis> a = AnalyzeCycles(x, x, 25.0, o);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_NEAR(a->period.period, 20, 1e-6);
  EXPECT_NEAR(a->period_seconds(), 0.8, 1e-6);
  EXPECT_EQ(a->starts, (std::vector<int>{3, 23, 43, 63, 83}));
  ASSERT_EQ(a->num_cycles(), 5);  // the last one is 83..103
  EXPECT_EQ(a->length, 20);
  for (int l = 0; l < 20; ++l) {
    const double ph = 2 * kPi * l / 20;
    EXPECT_NEAR(a->mean(l, 0), std::cos(ph), 1e-9);
    EXPECT_NEAR(a->mean(l, 1), std::sin(ph), 1e-9);
    EXPECT_NEAR(a->stddev(l, 0), 0, 1e-9);
    // Velocity per frame: the finite difference over one frame.
    EXPECT_NEAR(a->velocity_mean(l, 0), std::cos(ph + 2 * kPi / 20) - std::cos(ph), 1e-9);
  }
  // A rotation by 2 pi / 20 maps V_{t-1} to V_t exactly.
  const double c = std::cos(2 * kPi / 20), s = std::sin(2 * kPi / 20);
  EXPECT_NEAR(a->dynamics.a(0, 0), c, 1e-4);
  EXPECT_NEAR(a->dynamics.a(0, 1), -s, 1e-4);
  EXPECT_NEAR(a->dynamics.a(1, 0), s, 1e-4);
  EXPECT_GT(a->dynamics.r2, 0.999);
}

TEST(AnalyzeCycles, SpreadAndPooledCovariance) {
  // Cycle k is scaled by 1 + 0.1 (k - 1) (k = 0, 1, 2): per-phase std is 0.1 |x|.
  // Half a cycle more after the third, so its end (the fourth start, 48) is a
  // detected maximum and every span is exactly [16 k, 16 (k + 1)].
  const int period = 16, n = 3 * period + 8;
  Eigen::MatrixXd x(n, 1);
  for (int t = 0; t < n; ++t) {
    const int k = std::min(t / period, 2);
    x(t, 0) = (1 + 0.1 * (k - 1)) * std::cos(2 * kPi * t / period);
  }
  CycleOptions o;
  o.period.max_fraction = 1.0 / 3;
  Result<CycleAnalysis> a = AnalyzeCycles(x, x, 0, o);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_EQ(a->num_cycles(), 3);
  EXPECT_EQ(a->starts[0], 0);
  for (int l = 0; l < period; ++l) {
    const double base = std::cos(2 * kPi * l / period);
    EXPECT_NEAR(a->mean(l, 0), base, 1e-9);
    EXPECT_NEAR(a->stddev(l, 0), 0.1 * std::abs(base), 1e-9);
  }
  // Pooled: sum over phases of 2 (0.1 base)^2 over 2 * 16 dof = 0.01 * mean(base^2) = 0.005.
  EXPECT_NEAR(a->position_residual_cov(0, 0), 0.005, 1e-9);
  EXPECT_EQ(a->period_seconds(), 0);
}

TEST(AnalyzeCycles, DynamicsRecoveredFromSimulation) {
  // V_t = A V_{t-1} + b + e with a known stable A; x is the running sum of V.
  Eigen::Matrix2d A;
  A << 0.9, -0.3, 0.25, 0.8;
  const Eigen::Vector2d b(0.01, -0.02);
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 0.05);
  const int n = 4000;
  Eigen::MatrixXd x(n, 2);
  x.row(0).setZero();
  Eigen::Vector2d v(0.1, 0);
  for (int t = 1; t < n; ++t) {
    x.row(t) = x.row(t - 1) + v.transpose();
    v = A * v + b + Eigen::Vector2d(g(rng), g(rng));
  }
  Eigen::MatrixXd locate = Circle(n, 40, 0, 0, 1).leftCols(1);
  CycleOptions o;
  o.period.max_fraction = 0.05;
  Result<CycleAnalysis> a = AnalyzeCycles(x, locate, 0, o);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_EQ(a->dynamics.num_pairs, n - 2);
  EXPECT_LT((a->dynamics.a - A).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_LT((a->dynamics.b - b).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_NEAR(a->dynamics.noise_cov(0, 0), 0.0025, 0.0003);
  EXPECT_NEAR(a->dynamics.noise_cov(0, 1), 0.0, 0.0003);
}

TEST(AnalyzeCycles, NoCompleteCycle) {
  // 1.5 cycles of 20 frames, the first maximum at frame 15: 15 + 20 > 29.
  const Eigen::MatrixXd x = Circle(30, 20, 15, 0, 1);
  CycleOptions o;
  o.period.max_fraction = 0.9;
  Result<CycleAnalysis> a = AnalyzeCycles(x, x, 0, o);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("no complete cycle"), std::string::npos);
}

TEST(CyclesFile, RoundTrip) {
  const Eigen::MatrixXd x = Circle(90, 15, 2, 0.02, 3);
  Result<CycleAnalysis> a = AnalyzeCycles(x, x, 30.0, {});
  ASSERT_TRUE(a.ok());
  const std::string dir = testing::TempDir("cycles_file");
  const std::string path = dir + "/m.json.cycles.json";
  ASSERT_TRUE(SaveCycles(path, *a, dir + "/m.json").ok());
  Result<CycleAnalysis> b = LoadCycles(path);
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(b->starts, a->starts);
  EXPECT_EQ(b->num_cycles(), a->num_cycles());
  EXPECT_DOUBLE_EQ(b->period.period, a->period.period);
  EXPECT_LT((b->mean - a->mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((b->dynamics.a - a->dynamics.a).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((b->cycles.back() - a->cycles.back()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(CyclesPath("a/m.json"), "a/m.json.cycles.json");
  Result<CycleAnalysis> missing = LoadCycles(dir + "/none.json");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("none.json"), std::string::npos);
}

}  // namespace
}  // namespace keyanim
