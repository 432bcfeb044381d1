#include "keyanim/keys/spline.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "keyanim/keys/cluster.h"
#include "keyanim/keys/kmeans.h"

namespace keyanim {
namespace {

// x(t) = (t − 10)² over t = 0..20. The tangent line at t0 misses the parabola
// by (t − t0)² in position and 2 |t − t0| in velocity, both least at t0 = 10:
// one key goes to the extremum (the vertex).
TEST(SplineKeys, OneKeyOnAParabolaIsItsVertex) {
  Eigen::MatrixXd x(21, 2);
  for (int t = 0; t <= 20; ++t) x.row(t) << (t - 10.0) * (t - 10.0), 0.5 * (t - 10.0) * (t - 10.0);
  auto r = SelectKeysBySpline(x, 1, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->keys, (std::vector<int>{10}));
}

TEST(SplineKeys, ErrorFallsWithEachKeyAndVanishesWithAllFrames) {
  Eigen::MatrixXd x(15, 3);
  for (int t = 0; t < 15; ++t)
    x.row(t) << std::cos(2 * M_PI * t / 15), std::sin(4 * M_PI * t / 15), 0.1 * t * t;
  auto r = SelectKeysBySpline(x, 15, {});
  ASSERT_TRUE(r.ok());
  for (size_t i = 1; i < r->error_after_step.size(); ++i)
    EXPECT_LE(r->error_after_step[i], r->error_after_step[i - 1] + 1e-12);
  EXPECT_NEAR(r->error_after_step.back(), 0.0, 1e-9);
  std::vector<int> all(15);
  for (int i = 0; i < 15; ++i) all[i] = i;
  EXPECT_EQ(r->keys, all);
  EXPECT_EQ(SelectKeysBySpline(x, 16, {}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(SelectKeysBySpline(x, 0, {}).status().code(), StatusCode::kInvalidArgument);
}

// Refinement only moves control points to neighbour frames that lower the
// spline error: with no passes the keys are the greedy's, and the refined
// error never exceeds the greedy's.
TEST(SplineKeys, RefinementNeverRaisesTheErrorAndZeroPassesIsTheGreedy) {
  Eigen::MatrixXd x(24, 6);
  for (int t = 0; t < 24; ++t)
    for (int c = 0; c < 6; ++c)
      x(t, c) = std::sin(2 * M_PI * (c + 1) * t / 24.0 + 0.3 * c) / (c + 1);
  for (int nc = 1; nc <= 6; ++nc) {
    SplineKeyOptions plain;
    plain.max_refine_passes = 0;
    auto g = SelectKeysBySpline(x, nc, plain);
    auto r = SelectKeysBySpline(x, nc, {});
    ASSERT_TRUE(g.ok() && r.ok());
    std::vector<int> order = g->selection_order;
    std::sort(order.begin(), order.end());
    EXPECT_EQ(g->keys, order);
    EXPECT_DOUBLE_EQ(g->error, g->error_before_refinement);
    EXPECT_EQ(r->selection_order, g->selection_order);
    EXPECT_LE(r->error, r->error_before_refinement);
    EXPECT_DOUBLE_EQ(r->error_before_refinement, g->error);
  }
  SplineKeyOptions bad;
  bad.max_refine_passes = -1;
  EXPECT_EQ(SelectKeysBySpline(x, 2, bad).status().code(), StatusCode::kInvalidArgument);
}

TEST(KMeans, SeparatesWellSeparatedBlobsDeterministically) {
  Eigen::MatrixXd pts(9, 2);
  pts << 0, 0, 0.1, 0, 0, 0.1, 10, 10, 10.1, 10, 10, 10.2, -10, 5, -10.1, 5, -10, 5.1;
  auto a = KMeans(pts, 3, {});
  auto b = KMeans(pts, 3, {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->labels, b->labels);
  for (int blob = 0; blob < 3; ++blob) {
    EXPECT_EQ(a->labels[3 * blob], a->labels[3 * blob + 1]);
    EXPECT_EQ(a->labels[3 * blob], a->labels[3 * blob + 2]);
  }
  EXPECT_NE(a->labels[0], a->labels[3]);
  EXPECT_NE(a->labels[0], a->labels[6]);
  EXPECT_NE(a->labels[3], a->labels[6]);
  EXPECT_NEAR(
      a->inertia,
      (pts.topRows(3).rowwise() - pts.topRows(3).colwise().mean()).squaredNorm() +
          (pts.middleRows(3, 3).rowwise() - pts.middleRows(3, 3).colwise().mean()).squaredNorm() +
          (pts.bottomRows(3).rowwise() - pts.bottomRows(3).colwise().mean()).squaredNorm(),
      1e-12);
  EXPECT_EQ(KMeans(Eigen::MatrixXd::Zero(4, 2), 2, {}).status().code(),
            StatusCode::kInvalidArgument);
}

// Three cycles of a circle in (PC1, PC2): 4 classes of control points, one key
// per class; each key's pose is the same phase in any cycle.
TEST(ClusterKeys, OneKeyPerPoseClassOverCycles) {
  const int n = 90, period = 30;
  Eigen::MatrixXd x(n, 2);
  for (int t = 0; t < n; ++t)
    x.row(t) << std::cos(2 * M_PI * t / period), std::sin(2 * M_PI * t / period);
  ClusterKeyOptions o;
  o.num_control_points = 16;
  auto r = SelectKeysByCluster(x, 4, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->keys.size(), 4u);
  std::vector<int> phases;
  for (int k : r->keys) phases.push_back(k % period);
  std::sort(phases.begin(), phases.end());
  // Four distinct phases, spread around the cycle (every gap ≥ period / 8).
  for (int i = 0; i < 4; ++i) {
    const int gap = (i + 1 < 4 ? phases[i + 1] : phases[0] + period) - phases[i];
    EXPECT_GE(gap, period / 8) << "phases " << phases[0] << " " << phases[1] << " " << phases[2]
                               << " " << phases[3];
  }
  EXPECT_EQ(SelectKeysByCluster(x.leftCols(1), 2, o).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace keyanim
