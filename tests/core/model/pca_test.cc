#include "keyanim/model/pca.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>
#include <utility>

#include "keyanim/model/fourier.h"

namespace keyanim {
namespace {

// Frames = mean + a_i u1 + b_i u2 with orthonormal u1, u2 and zero-mean,
// orthogonal coefficient vectors: XᵀX has eigenvalues Σa² = 36 and Σb² = 4.
struct Known {
  Eigen::MatrixXd frames;
  Eigen::VectorXd u1, u2, a, b, mean;
};
Known MakeKnown() {
  Known k;
  k.u1 = (Eigen::VectorXd(8) << 1, 1, 1, 1, 0, 0, 0, 0).finished() / 2.0;
  k.u2 = (Eigen::VectorXd(8) << 0, 0, 0, 0, 1, -1, 1, -1).finished() / 2.0;
  k.a = (Eigen::VectorXd(4) << 3, 3, -3, -3).finished();
  k.b = (Eigen::VectorXd(4) << 1, -1, 1, -1).finished();
  k.mean = Eigen::VectorXd::LinSpaced(8, 0.1, 0.8);
  k.frames.resize(4, 8);
  for (int i = 0; i < 4; ++i)
    k.frames.row(i) = (k.mean + k.a(i) * k.u1 + k.b(i) * k.u2).transpose();
  return k;
}

TEST(Pca, RecoversKnownComponentsAndVariances) {
  const Known k = MakeKnown();
  auto r = ComputePca(k.frames, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->eigenvalues.size(), 2);  // rank 2
  EXPECT_NEAR(r->eigenvalues(0), 36.0, 1e-9);
  EXPECT_NEAR(r->eigenvalues(1), 4.0, 1e-9);
  EXPECT_NEAR(r->energy_curve(0), 0.9, 1e-12);
  EXPECT_NEAR(r->energy_curve(1), 1.0, 1e-12);
  ASSERT_EQ(r->num_components(), 2);  // 0.95 needs both
  EXPECT_NEAR(r->energy_kept, 1.0, 1e-12);
  EXPECT_TRUE(r->mean.isApprox(k.mean, 1e-12));
  // Signs: the largest-magnitude pixel is positive (u1 is all +, u2's first non-zero is +).
  EXPECT_TRUE(r->components.col(0).isApprox(k.u1, 1e-9));
  EXPECT_TRUE(r->components.col(1).isApprox(k.u2, 1e-9));
  EXPECT_TRUE(r->trajectories.col(0).isApprox(k.a, 1e-9));
  EXPECT_TRUE(r->trajectories.col(1).isApprox(k.b, 1e-9));
}

TEST(Pca, EnergyFractionChoosesComponentCount) {
  const Known k = MakeKnown();
  PcaOptions o;
  o.energy_fraction = 0.85;
  auto r = ComputePca(k.frames, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->num_components(), 1);
  EXPECT_NEAR(r->energy_kept, 0.9, 1e-12);
  o.min_components = 2;
  EXPECT_EQ(ComputePca(k.frames, o)->num_components(), 2);
  o.energy_fraction = 0.0;
  EXPECT_EQ(ComputePca(k.frames, o).status().code(), StatusCode::kInvalidArgument);
}

TEST(Pca, BadInput) {
  EXPECT_EQ(ComputePca(Eigen::MatrixXd::Ones(1, 5)).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ComputePca(Eigen::MatrixXd::Ones(3, 5)).status().code(),
            StatusCode::kFailedPrecondition);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Random(3, 5);
  nan(1, 1) = std::nan("");
  EXPECT_EQ(ComputePca(nan).status().code(), StatusCode::kInvalidArgument);
}

// Frames with a decaying spectrum: 40 random orthonormal directions with
// variances 2^-k, plus a mean, on 300 frames of 120 pixels.
Eigen::MatrixXd DecayingFrames(int n, int p) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd dirs(p, 40), coef(n, 40);
  for (int i = 0; i < dirs.size(); ++i) dirs(i) = g(rng);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(dirs);
  const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(p, 40);
  for (int k = 0; k < 40; ++k)
    for (int i = 0; i < n; ++i) coef(i, k) = std::pow(2.0, -0.5 * k) * g(rng);
  Eigen::MatrixXd x = coef * basis.transpose();
  x.rowwise() += Eigen::RowVectorXd::LinSpaced(p, 0.0, 1.0);
  return x;
}

// The partial (Lanczos) solver agrees with the dense one on the leading
// eigenpairs, on both sides (pixels < frames: XᵀX; frames < pixels: X Xᵀ), and
// is deterministic.
TEST(Pca, PartialSolverMatchesDense) {
  for (const auto& [n, p] : {std::pair{300, 120}, std::pair{100, 260}}) {
    const Eigen::MatrixXd x = DecayingFrames(n, p);
    PcaOptions dense_opt, partial_opt;
    dense_opt.solver = PcaSolver::kDense;
    partial_opt.solver = PcaSolver::kPartial;
    dense_opt.energy_fraction = partial_opt.energy_fraction = 0.99;
    // More components than the solver's first try: it has to ask for more.
    dense_opt.min_components = partial_opt.min_components = kPartialComponents + 6;
    auto d = ComputePca(x, dense_opt);
    auto r = ComputePca(x, partial_opt);
    ASSERT_TRUE(d.ok() && r.ok()) << r.status().message();
    SCOPED_TRACE("n " + std::to_string(n) + " p " + std::to_string(p));
    ASSERT_EQ(r->num_components(), d->num_components());
    EXPECT_EQ(r->num_components(), kPartialComponents + 6);
    ASSERT_GE(r->eigenvalues.size(), r->num_components());
    for (int k = 0; k < r->eigenvalues.size(); ++k)
      EXPECT_NEAR(r->eigenvalues(k), d->eigenvalues(k), 1e-9 * d->eigenvalues(0)) << k;
    for (int k = 0; k < r->num_components(); ++k) {
      EXPECT_NEAR(r->energy_curve(k), d->energy_curve(k), 1e-9) << k;
      // Same sign; the accuracy of an eigenvector scales with 1 / its eigenvalue gap.
      EXPECT_LT((r->components.col(k) - d->components.col(k)).norm(), 1e-6) << k;
    }
    EXPECT_LT((r->trajectories - d->trajectories).norm(), 1e-7 * d->trajectories.norm());
    EXPECT_NEAR(r->energy_kept, d->energy_kept, 1e-9);
    auto again = ComputePca(x, partial_opt);
    EXPECT_EQ(again->eigenvalues, r->eigenvalues);
    EXPECT_EQ(again->components, r->components);
  }
}

// The partial solver reports kPartialComponents pairs when they are enough
// (it solves for more at once: the reported count is the fewest of 24, 48, ...
// that suffice, whatever the solver asked for), more only when they are not;
// each eigenvalue within 1e-10 relative of the dense solver's (the Lanczos
// tolerance bounds the error at that), plus the dense solver's own rounding,
// absolute: ~1e-16 of the largest eigenvalue per accumulated product.
TEST(Pca, PartialSolverReportsTheFewestPairsThatSuffice) {
  const Eigen::MatrixXd x = DecayingFrames(300, 120);
  PcaOptions dense_opt, partial_opt;
  dense_opt.solver = PcaSolver::kDense;
  partial_opt.solver = PcaSolver::kPartial;
  auto d = ComputePca(x, dense_opt);
  ASSERT_TRUE(d.ok());
  // Variances 2^-k: k components keep ~1 - 2^-k of the energy. 0.9 needs 4:
  // the 24 are reported. 1 - 2^-30 needs 30: the 48-pair solve's, of which
  // 34 are above the rank tolerance (2^-k > 1e-10 for k <= 33).
  for (const auto& [fraction, reported] :
       {std::pair{0.9, kPartialComponents}, std::pair{1 - std::pow(2.0, -30), 34}}) {
    SCOPED_TRACE("energy " + std::to_string(fraction));
    dense_opt.energy_fraction = partial_opt.energy_fraction = fraction;
    auto r = ComputePca(x, partial_opt);
    auto dk = ComputePca(x, dense_opt);
    ASSERT_TRUE(r.ok() && dk.ok()) << r.status().message();
    EXPECT_EQ(r->num_components(), dk->num_components());
    ASSERT_EQ(r->eigenvalues.size(), reported);
    for (int k = 0; k < r->eigenvalues.size(); ++k)
      EXPECT_NEAR(r->eigenvalues(k), d->eigenvalues(k),
                  1e-10 * d->eigenvalues(k) + 1e-14 * d->eigenvalues(0))
          << k;
  }
}

TEST(Fourier, KeepsTheTwoStrongestSinusoids) {
  const int n = 64;
  Eigen::MatrixXd x(n, 1), expected(n, 1);
  for (int t = 0; t < n; ++t) {
    const double w = 2 * M_PI * t / n;
    expected(t, 0) = 1.0 + 5 * std::sin(3 * w) + 2 * std::cos(7 * w);
    x(t, 0) = expected(t, 0) + 0.5 * std::sin(11 * w);
  }
  auto r = FourierFilter(x, {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->filtered.isApprox(expected, 1e-12));
  EXPECT_EQ(r->peak_bins[0], (std::vector<int>{3, 7}));
  // AC energies: 25/2 + 4/2 kept of 25/2 + 4/2 + 0.25/2.
  EXPECT_NEAR(r->energy_kept(0), 14.5 / 14.625, 1e-12);
  EXPECT_NEAR(r->total_energy_kept, 14.5 / 14.625, 1e-12);
  // One peak, odd length (not a power of two).
  Eigen::MatrixXd y(45, 1);
  for (int t = 0; t < 45; ++t)
    y(t, 0) = 3 * std::cos(2 * M_PI * 4 * t / 45) + std::sin(2 * M_PI * t / 45);
  FourierOptions one;
  one.num_peaks = 1;
  auto r1 = FourierFilter(y, one);
  ASSERT_TRUE(r1.ok());
  for (int t = 0; t < 45; ++t)
    EXPECT_NEAR(r1->filtered(t, 0), 3 * std::cos(2 * M_PI * 4 * t / 45), 1e-9);
  EXPECT_NEAR(r1->energy_kept(0), 9.0 / 10.0, 1e-12);
}

}  // namespace
}  // namespace keyanim
