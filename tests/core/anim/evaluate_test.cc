// The evaluation metrics on hand-made cases with hand-derived answers.
#include "keyanim/anim/evaluate.h"

#include <gtest/gtest.h>

#include "synthetic_rig.h"

namespace keyanim {
namespace {

using testing::AxisAngleDeg;

TEST(Evaluate, ConstantOffsetOnOneMovingJoint) {
  const Skeleton s = testing::SyntheticSkeleton();
  Clip truth, pred;
  for (int f = 0; f < 10; ++f) {
    std::vector<Transform> t = s.rest_local;
    t[2].rotation = s.rest_local[2].rotation * AxisAngleDeg(2.0 * f, Eigen::Vector3d::UnitX());
    std::vector<Transform> p = t;
    p[2].rotation = t[2].rotation * AxisAngleDeg(5.0, Eigen::Vector3d::UnitX());
    truth.frames.push_back(t);
    pred.frames.push_back(p);
  }
  Result<EvaluationReport> r = EvaluateAnimation(s, pred, truth);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->num_moving_joints, 1);  // only the neck moves (range 18 deg)
  EXPECT_NEAR(r->joints[2].range_deg, 18.0, 1e-9);
  EXPECT_NEAR(r->mean_joint_error_deg, 5.0, 1e-9);
  EXPECT_NEAR(r->max_joint_error_deg, 5.0, 1e-9);
  // 5 deg on X only, averaged over the 3 Euler axes.
  EXPECT_NEAR(r->euler_abs_error_deg, 5.0 / 3.0, 1e-6);
  EXPECT_NEAR(r->euler_abs_error_sum_deg, 50.0, 1e-5);
}

TEST(Evaluate, PerfectPredictionAndStillTruth) {
  const Skeleton s = testing::SyntheticSkeleton();
  Clip c;
  c.frames.assign(3, s.rest_local);
  Result<EvaluationReport> r = EvaluateAnimation(s, c, c);
  EXPECT_FALSE(r.ok());  // nothing moves: no figure to give
  c.frames[1][3].rotation = s.rest_local[3].rotation * AxisAngleDeg(30, Eigen::Vector3d::UnitY());
  r = EvaluateAnimation(s, c, c);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->mean_joint_error_deg, 0.0);
}

}  // namespace
}  // namespace keyanim
