// EvaluateSplineFit (the curves of fig. 4.13 and 5.5) against values derived
// by hand from its definition: cubic Hermite segments through the control
// frames with finite-difference velocities (central inside the clip, one-sided
// at its ends), the tangent line beyond the first and last control frame.
#include <gtest/gtest.h>

#include <cmath>

#include "keyanim/keys/spline.h"

namespace keyanim {
namespace {

// A line's finite differences are its slope exactly, a cubic Hermite segment
// with exact end slopes reproduces any polynomial of degree <= 3, and the
// tangent line of a line is the line: the fit is the line at every sample,
// between, on and beyond the control frames.
TEST(SplineFit, ReproducesALineEverywhere) {
  const int n = 9, s = 4;
  Eigen::MatrixXd x(n, 3);
  for (int t = 0; t < n; ++t) x.row(t) << 1.5 - 0.25 * t, -2.0 + 3.0 * t, 7.0;
  SplineKeyOptions o;
  o.num_curves = 2;
  Result<Eigen::MatrixXd> f = EvaluateSplineFit(x, {6, 2}, s, o);  // any order
  ASSERT_TRUE(f.ok()) << f.status().message();
  ASSERT_EQ(f->rows(), (n - 1) * s + 1);
  ASSERT_EQ(f->cols(), 2);
  for (int i = 0; i < f->rows(); ++i) {
    const double t = static_cast<double>(i) / s;
    EXPECT_NEAR((*f)(i, 0), 1.5 - 0.25 * t, 1e-12) << "t " << t;
    EXPECT_NEAR((*f)(i, 1), -2.0 + 3.0 * t, 1e-12) << "t " << t;
  }
}

// x = t²: the central difference (x(t+1) - x(t-1)) / 2 = 2t is exact inside
// the clip, so between interior control frames the fit is the parabola itself;
// before the first (2) it is the tangent 4 + 4 (t - 2), after the last (8) the
// tangent 64 + 16 (t - 8).
TEST(SplineFit, QuadraticBetweenInteriorControlFramesTangentsOutside) {
  const int n = 11, s = 2;
  Eigen::MatrixXd x(n, 1);
  for (int t = 0; t < n; ++t) x(t, 0) = t * t;
  Result<Eigen::MatrixXd> f = EvaluateSplineFit(x, {5, 8, 2}, s);
  ASSERT_TRUE(f.ok()) << f.status().message();
  ASSERT_EQ(f->rows(), 21);
  ASSERT_EQ(f->cols(), 1);  // num_curves 6 clamped to the one column
  for (int i = 0; i < f->rows(); ++i) {
    const double t = 0.5 * i;
    const double want = t < 2 ? 4 + 4 * (t - 2) : t > 8 ? 64 + 16 * (t - 8) : t * t;
    EXPECT_NEAR((*f)(i, 0), want, 1e-12) << "t " << t;
  }
  EXPECT_NEAR((*f)(0, 0), -4.0, 1e-12);   // 4 + 4 (0 - 2)
  EXPECT_NEAR((*f)(20, 0), 96.0, 1e-12);  // 64 + 16 (10 - 8)
  EXPECT_NEAR((*f)(7, 0), 12.25, 1e-12);  // 3.5²
}

// A single control frame: the tangent line there, over the whole clip.
TEST(SplineFit, OneControlFrameIsItsTangentLine) {
  Eigen::MatrixXd x(7, 1);
  for (int t = 0; t < 7; ++t) x(t, 0) = t * t;
  Result<Eigen::MatrixXd> f = EvaluateSplineFit(x, {3}, 3);
  ASSERT_TRUE(f.ok());
  ASSERT_EQ(f->rows(), 19);
  for (int i = 0; i < 19; ++i) EXPECT_NEAR((*f)(i, 0), 9 + 6 * (i / 3.0 - 3), 1e-12) << i;
}

// Worked by hand. x = t² on 0..4, control frames {0, 4}: one-sided velocities
// v(0) = x(1) - x(0) = 1, v(4) = x(4) - x(3) = 7; h = 4, at t = 2 (u = 1/2) the
// Hermite basis is h00 = h01 = 1/2, h10 = h/8 = 1/2, h11 = -h/8 = -1/2:
// s(2) = 0 + 1/2 + 8 - 7/2 = 5 (the parabola is 4 there).
// x = (0, 1, 0), control frames {0, 2}: v = (1, 0, -1), h = 2;
// u = 1/4: h10 = 2 (1/64 - 1/8 + 1/4) = 9/32, h11 = 2 (1/64 - 1/16) = -3/32,
// s(0.5) = 9/32 + 3/32 = 0.375; u = 1/2: s(1) = 1/4 + 1/4 = 0.5; s(1.5) = 0.375.
TEST(SplineFit, HandWorkedSegmentsWithOneSidedVelocities) {
  Eigen::MatrixXd p(5, 1);
  p << 0, 1, 4, 9, 16;
  Result<Eigen::MatrixXd> f = EvaluateSplineFit(p, {0, 4}, 1);
  ASSERT_TRUE(f.ok());
  ASSERT_EQ(f->rows(), 5);
  EXPECT_NEAR((*f)(0, 0), 0.0, 1e-12);
  EXPECT_NEAR((*f)(2, 0), 5.0, 1e-12);
  EXPECT_NEAR((*f)(4, 0), 16.0, 1e-12);
  Eigen::MatrixXd hat(3, 2);
  hat << 0, 10, 1, 20, 0, 30;  // second column a line: 10 + 10 t
  Result<Eigen::MatrixXd> g = EvaluateSplineFit(hat, {0, 2}, 2);
  ASSERT_TRUE(g.ok());
  ASSERT_EQ(g->rows(), 5);
  ASSERT_EQ(g->cols(), 2);
  const double want[5] = {0, 0.375, 0.5, 0.375, 0};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR((*g)(i, 0), want[i], 1e-12) << i;
    EXPECT_NEAR((*g)(i, 1), 10 + 5.0 * i, 1e-12) << i;
  }
}

// The header's promise: at integer t it is the curve whose error
// SelectKeysBySpline minimises. With velocity_weight 0 that error is
// Σ_t Σ_curves (s(t) - x(t))², recomputed here from the fit (two separately
// coded evaluations of the same spline).
TEST(SplineFit, AtIntegerFramesItIsTheCurveTheKeySearchScores) {
  const int n = 24;
  Eigen::MatrixXd x(n, 8);
  for (int t = 0; t < n; ++t)
    for (int c = 0; c < 8; ++c) x(t, c) = std::sin(2 * M_PI * (c + 1) * t / n + 0.3 * c) / (c + 1);
  SplineKeyOptions o;
  o.velocity_weight = 0.0;
  for (int nk : {1, 3, 5}) {
    Result<SplineKeyResult> r = SelectKeysBySpline(x, nk, o);
    ASSERT_TRUE(r.ok());
    Result<Eigen::MatrixXd> f = EvaluateSplineFit(x, r->keys, 1, o);
    ASSERT_TRUE(f.ok());
    ASSERT_EQ(f->rows(), n);
    ASSERT_EQ(f->cols(), 6);  // num_curves 6 of the 8 columns
    const double err = (*f - x.leftCols(6)).squaredNorm();
    EXPECT_NEAR(err, r->error, 1e-9 * std::max(1.0, r->error)) << nk << " keys";
    for (int k : r->keys)
      for (int c = 0; c < 6; ++c) EXPECT_NEAR((*f)(k, c), x(k, c), 1e-12);
  }
}

TEST(SplineFit, Errors) {
  Eigen::MatrixXd x(6, 2);
  for (int t = 0; t < 6; ++t) x.row(t) << t, t * t;
  EXPECT_EQ(EvaluateSplineFit(x, {}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EvaluateSplineFit(x, {-1, 3}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EvaluateSplineFit(x, {2, 6}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EvaluateSplineFit(x, {4, 1, 4}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EvaluateSplineFit(x, {1, 4}, 0).status().code(), StatusCode::kInvalidArgument);
  SplineKeyOptions bad;
  bad.num_curves = 0;
  EXPECT_EQ(EvaluateSplineFit(x, {1, 4}, 1, bad).status().code(), StatusCode::kInvalidArgument);
  // The valid neighbours of those calls succeed.
  EXPECT_TRUE(EvaluateSplineFit(x, {0, 5}).ok());
  EXPECT_TRUE(EvaluateSplineFit(x, {1, 4}, 1).ok());
}

}  // namespace
}  // namespace keyanim
