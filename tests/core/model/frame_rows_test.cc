#include "keyanim/model/frame_rows.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "keyanim/model/analysis_model.h"
#include "keyanim/model/pca.h"

namespace keyanim {
namespace {

// n x p bytes, row-major: mid-grey plus 40 random orthonormal directions with
// coefficient deviations 150 · 0.93^k grey levels, rounded and clamped. The
// leading 30 eigenvalues stand well clear of the rounding's noise floor (about
// n / 12), so their eigenvectors are well determined.
std::vector<uint8_t> QuantisedFrames(int n, int p, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd dirs(p, 40);
  for (int i = 0; i < dirs.size(); ++i) dirs(i) = g(rng);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(dirs);
  const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(p, 40);
  std::vector<uint8_t> bytes(static_cast<size_t>(n) * p);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd x = Eigen::VectorXd::Constant(p, 127.5);
    for (int k = 0; k < 40; ++k) x += 150 * std::pow(0.93, k) * g(rng) * basis.col(k);
    for (int j = 0; j < p; ++j)
      bytes[static_cast<size_t>(i) * p + j] =
          static_cast<uint8_t>(std::clamp(std::lround(x(j)), 0L, 255L));
  }
  return bytes;
}

// ‖a − b‖ or ‖a + b‖, whichever is smaller: equality up to sign.
double SignFreeDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

TEST(FrameRows, ReadsBytesOver255InBlocks) {
  const int n = 2 * static_cast<int>(kFrameBlockRows) + 7, p = 5;
  std::vector<uint8_t> bytes(static_cast<size_t>(n) * p);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>((i * 37) % 256);
  const FrameRows rows(bytes.data(), n, p);
  ASSERT_EQ(rows.rows(), n);
  ASSERT_EQ(rows.cols(), p);
  const Eigen::MatrixXd x = rows.ToMatrix();
  EXPECT_EQ(x(1, 2), bytes[7] / 255.0);
  EXPECT_EQ(x(n - 1, p - 1), bytes.back() / 255.0);
  // Blocks of kFrameBlockRows rows, the last one shorter, in order, covering every row.
  std::vector<Eigen::Index> begins, counts;
  rows.ForEachBlock([&](Eigen::Index begin, const FrameRows::Block& block) {
    begins.push_back(begin);
    counts.push_back(block.rows());
    EXPECT_EQ(Eigen::MatrixXd(block), x.middleRows(begin, block.rows()));
  });
  EXPECT_EQ(begins, (std::vector<Eigen::Index>{0, kFrameBlockRows, 2 * kFrameBlockRows}));
  EXPECT_EQ(counts, (std::vector<Eigen::Index>{kFrameBlockRows, kFrameBlockRows, 7}));
  // Mean of pixel 0: bytes (37 · 5 i) mod 256 over the rows, by hand.
  double sum0 = 0;
  for (int i = 0; i < n; ++i) sum0 += (37 * 5 * i) % 256;
  EXPECT_NEAR(rows.Mean()(0), sum0 / 255.0 / n, 1e-15);
  EXPECT_LT((rows.Mean() - x.colwise().mean().transpose()).norm(), 1e-14);
}

// The Lanczos product's blocks: a view's bytes as exact values 0-255 (255 x
// ToBlock's), in blocks of the rows asked for; the view's pixels read as runs
// (here three: 1-3, 7, 9-10) in the view's order.
TEST(FrameRows, ByteBlocksOfAViewAreItsBytes) {
  const int n = 11, p = 12;
  std::vector<uint8_t> bytes(static_cast<size_t>(n) * p);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>((i * 37) % 256);
  const FrameRows view = FrameRows(bytes.data(), n, p).Pixels({1, 2, 3, 7, 9, 10});
  const Eigen::MatrixXd x = view.ToMatrix();
  std::vector<Eigen::Index> counts;
  view.ForEachByteBlock(4, [&](Eigen::Index begin, const FrameRows::Block& block) {
    counts.push_back(block.rows());
    ASSERT_EQ(block.cols(), 6);
    for (Eigen::Index r = 0; r < block.rows(); ++r) {
      const std::vector<int> pixels{1, 2, 3, 7, 9, 10};
      for (int k = 0; k < 6; ++k)
        EXPECT_EQ(block(r, k), bytes[static_cast<size_t>((begin + r) * p + pixels[k])]);
    }
    EXPECT_EQ(Eigen::MatrixXd(block / 255.0), x.middleRows(begin, block.rows()));
  });
  EXPECT_EQ(counts, (std::vector<Eigen::Index>{4, 4, 3}));
}

// The partial solver reading 8-bit rows block by block agrees with the same
// solver on the n x p matrix of doubles, and both with the dense solver, on
// both sides (pixels < frames: XᵀX; frames < pixels: X Xᵀ), over several blocks.
TEST(FrameRows, PartialPcaMatchesTheDoubleMatrix) {
  for (const auto& [n, p] : {std::pair{700, 120}, std::pair{300, 700}}) {
    SCOPED_TRACE("n " + std::to_string(n) + " p " + std::to_string(p));
    const std::vector<uint8_t> bytes = QuantisedFrames(n, p, 3);
    const FrameRows rows(bytes.data(), n, p);
    const Eigen::MatrixXd x = rows.ToMatrix();
    PcaOptions o;
    o.solver = PcaSolver::kPartial;
    o.energy_fraction = 0.9;
    o.min_components = 30;  // more than the solver's first try
    auto r = ComputePca(rows, o);
    auto m = ComputePca(x, o);
    o.solver = PcaSolver::kDense;
    auto d = ComputePca(x, o);
    ASSERT_TRUE(r.ok() && m.ok() && d.ok()) << r.status().message();
    ASSERT_EQ(r->num_components(), 30);
    ASSERT_EQ(m->num_components(), 30);
    ASSERT_EQ(r->eigenvalues.size(), m->eigenvalues.size());
    EXPECT_LT((r->mean - m->mean).norm(), 1e-14);
    for (int k = 0; k < r->eigenvalues.size(); ++k) {
      EXPECT_NEAR(r->eigenvalues(k), m->eigenvalues(k), 1e-8 * m->eigenvalues(k)) << k;
      EXPECT_NEAR(r->eigenvalues(k), d->eigenvalues(k), 1e-8 * d->eigenvalues(k)) << k;
    }
    EXPECT_NEAR(r->energy_kept, m->energy_kept, 1e-12);
    for (int k = 0; k < r->num_components(); ++k) {
      EXPECT_LT(SignFreeDistance(r->components.col(k), m->components.col(k)), 1e-8) << k;
      EXPECT_LT(SignFreeDistance(r->trajectories.col(k), m->trajectories.col(k)),
                1e-8 * m->trajectories.col(k).norm())
          << k;
    }
  }
}

// Pixels equal in every frame (a crop's empty border) are left out of the
// partial solve and are 0 in every component; the rest equals the solve on
// every pixel of the double matrix.
TEST(FrameRows, PartialPcaSkipsConstantPixels) {
  const int n = 700, p = 120;
  std::vector<uint8_t> bytes = QuantisedFrames(n, p, 4);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 45; ++k) bytes[static_cast<size_t>(i) * p + k] = k < 30 ? 0 : 255;
  const FrameRows rows(bytes.data(), n, p);
  EXPECT_EQ(rows.VaryingPixels().size(), static_cast<size_t>(p - 45));
  EXPECT_EQ(rows.Pixels({1, 50}).ToMatrix(), rows.ToMatrix()(Eigen::all, {1, 50}));
  PcaOptions o;
  o.solver = PcaSolver::kPartial;
  o.min_components = 30;
  auto r = ComputePca(rows, o);
  auto m = ComputePca(rows.ToMatrix(), o);
  ASSERT_TRUE(r.ok() && m.ok()) << r.status().message();
  ASSERT_EQ(r->num_components(), m->num_components());
  ASSERT_EQ(r->eigenvalues.size(), m->eigenvalues.size());
  EXPECT_EQ(r->components.topRows(45).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(r->mean.head(30).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(r->mean(40), 1.0);
  for (int k = 0; k < r->eigenvalues.size(); ++k)
    EXPECT_NEAR(r->eigenvalues(k), m->eigenvalues(k), 1e-8 * m->eigenvalues(k)) << k;
  for (int k = 0; k < r->num_components(); ++k)
    EXPECT_LT(SignFreeDistance(r->components.col(k), m->components.col(k)), 1e-8) << k;
}

// Three varying pixels have rank 3, but Lanczos on their 3 x 3 problem gives
// at most 2 pairs: the solve falls back to every pixel and finds all three.
TEST(FrameRows, FewVaryingPixelsFallBackToEveryPixel) {
  const int n = 300, p = 40;
  std::vector<uint8_t> bytes(static_cast<size_t>(n) * p, 9);
  std::mt19937 rng(2);
  for (int i = 0; i < n; ++i)
    for (int k : {3, 17, 30}) bytes[static_cast<size_t>(i) * p + k] = rng() % 256;
  const FrameRows rows(bytes.data(), n, p);
  PcaOptions o;
  o.solver = PcaSolver::kPartial;
  o.energy_fraction = 1.0;
  auto r = ComputePca(rows, o);
  o.solver = PcaSolver::kDense;
  auto d = ComputePca(rows.ToMatrix(), o);
  ASSERT_TRUE(r.ok() && d.ok()) << r.status().message();
  ASSERT_EQ(d->eigenvalues.size(), 3);
  ASSERT_EQ(r->eigenvalues.size(), 3);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(r->eigenvalues(k), d->eigenvalues(k), 1e-8 * d->eigenvalues(k)) << k;
}

// One varying pixel: too few for the reduced Lanczos solve, which must not
// fail the PCA: the every-pixel solve finds the one eigenvalue, the pixel's
// centred sum of squares.
TEST(FrameRows, OneVaryingPixelFallsBackToEveryPixel) {
  const int n = 300, p = 40;
  std::vector<uint8_t> bytes(static_cast<size_t>(n) * p, 9);
  for (int i = 0; i < n; ++i) bytes[static_cast<size_t>(i) * p + 5] = i % 2 ? 255 : 0;
  PcaOptions o;
  o.solver = PcaSolver::kPartial;
  auto r = ComputePca(FrameRows(bytes.data(), n, p), o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_GE(r->eigenvalues.size(), 1);
  // Values 0 and 1 (255 / 255) in equal numbers: mean 0.5, each frame 0.25 away squared.
  EXPECT_NEAR(r->eigenvalues(0), n * 0.25, 1e-9 * n);
  EXPECT_NEAR(std::abs(r->components(5, 0)), 1.0, 1e-12);
}

// Up to kDensePcaMaxFrames frames the 8-bit input takes the dense path on the
// same doubles: the model is bit-identical to the double matrix's.
TEST(FrameRows, DenseAnalysisIsBitIdentical) {
  const int n = 40, w = 12, h = 10;
  const std::vector<uint8_t> bytes = QuantisedFrames(n, w * h, 8);
  const FrameRows rows(bytes.data(), n, w * h);
  AnalysisOptions o;
  o.pca.energy_fraction = 1.0;
  auto a = AnalyzeFrames(rows, w, h, o);
  auto b = AnalyzeFrames(rows.ToMatrix(), w, h, o);
  ASSERT_TRUE(a.ok() && b.ok()) << a.status().message();
  EXPECT_EQ(a->mean_image, b->mean_image);
  EXPECT_EQ(a->components, b->components);
  EXPECT_EQ(a->eigenvalues, b->eigenvalues);
  EXPECT_EQ(a->trajectories, b->trajectories);
  EXPECT_EQ(a->filtered_trajectories, b->filtered_trajectories);
  EXPECT_EQ(AnalyzeFrames(rows, w + 1, h, o).status().code(), StatusCode::kInvalidArgument);
}

TEST(FrameRows, RefusesTooFewFrames) {
  const std::vector<uint8_t> bytes(10, 7);
  EXPECT_EQ(ComputePca(FrameRows(bytes.data(), 1, 10)).status().code(),
            StatusCode::kInvalidArgument);
  PcaOptions o;
  o.solver = PcaSolver::kPartial;
  EXPECT_EQ(ComputePca(FrameRows(bytes.data(), 2, 5), o).status().code(),
            StatusCode::kFailedPrecondition);  // identical frames: no variance
}

}  // namespace
}  // namespace keyanim
