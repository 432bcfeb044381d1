// Render-and-compare weights (weights/render_compare.h) on the synthetic rig
// (tests/support/synthetic_rig.h): observed silhouettes rendered from known
// blends of two key poses with a known view; the view fit recovers the view,
// the refinement recovers the blends, the prior holds the start, key rows
// stay one-hot, and bad input is refused.
#include "keyanim/weights/render_compare.h"

#include <gtest/gtest.h>

#include "keyanim/rig/build_pieces.h"
#include "synthetic_rig.h"

namespace keyanim {
namespace {

using testing::AxisAngleDeg;

struct Case {
  Rig rig;
  RigPieces pieces;
  KeyPoses keys;
  RenderCompareOptions options;
  OrthoView view{20, 10, 0};
};

// Two key poses that bend the neck and head 35° up and down.
Case MakeCase() {
  Case c;
  c.rig = testing::SyntheticRig();
  c.pieces = *BuildRigPieces(c.rig);
  const Skeleton& s = c.rig.skeleton;
  c.keys.key_frames = {0, 1};
  for (double deg : {35.0, -35.0}) {
    std::vector<Transform> pose = s.rest_local;
    pose[2].rotation = s.rest_local[2].rotation * AxisAngleDeg(deg, {1, 0, 0});
    pose[3].rotation = s.rest_local[3].rotation * AxisAngleDeg(0.6 * deg, {1, 0, 0});
    c.keys.poses.push_back(pose);
  }
  c.options.rig_size = c.rig.Size();
  c.view.scale = 30.0 / c.rig.Size();  // the rig's diagonal about 30 crop pixels
  return c;
}

// Observed crops: frame f rendered from blend (1 - t_f, t_f, 0, ...).
Eigen::MatrixXd Observe(const Case& c, const std::vector<double>& t) {
  Eigen::MatrixXd obs(t.size(), c.options.grid.width * c.options.grid.height);
  for (size_t f = 0; f < t.size(); ++f) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(c.keys.num_keys());
    w[0] = 1 - t[f], w[1] = t[f];
    Result<Eigen::VectorXf> img =
        RenderBlend(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, w, c.view, c.options);
    EXPECT_TRUE(img.ok()) << img.status().message();
    obs.row(f) = img->cast<double>().transpose();
  }
  return obs;
}

TEST(RenderCompare, ViewFitRecoversTheViewOfTheKeys) {
  const Case c = MakeCase();
  const Eigen::MatrixXd obs = Observe(c, {0.0, 1.0});
  Result<ViewFit> fit =
      FitViewAtKeys(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, obs, c.options);
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_GT(fit->key_iou, 0.97);
  // The grid (15° by 15°) plus refinement: within a few degrees and percent.
  EXPECT_NEAR(fit->view.yaw_deg, c.view.yaw_deg, 4.0);
  EXPECT_NEAR(fit->view.pitch_deg, c.view.pitch_deg, 4.0);
  EXPECT_NEAR(fit->view.scale / c.view.scale, 1.0, 0.04);
}

TEST(RenderCompare, RefinementRecoversKnownBlendsAndKeepsKeysExact) {
  Case c = MakeCase();
  const std::vector<double> t = {0.0, 1.0, 0.3, 0.5, 0.75};
  const Eigen::MatrixXd obs = Observe(c, t);
  Eigen::MatrixXd start(5, 2);
  // Key rows off one-hot (the refinement must restore them); non-key rows
  // 0.3 / 0.3 / 0.35 off the truth.
  start << 0.7, 0.3, 0.2, 0.8, 0.6, 0.4, 0.8, 0.2, 0.4, 0.6;
  c.options.prior_weight = 0, c.options.smooth_weight = 0;
  Result<RenderCompareResult> r = RefineWeightsByRendering(c.rig.skeleton, c.rig.PelvisJoint(),
                                                           c.pieces, c.keys, obs, start, c.options);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->weights.row(0), Eigen::RowVector2d(1, 0));
  EXPECT_EQ(r->weights.row(1), Eigen::RowVector2d(0, 1));
  for (int f = 2; f < 5; ++f) {
    // The smallest step is 0.2 / 2^3 = 0.025; the view is fitted, not given.
    EXPECT_NEAR(r->weights(f, 1), t[f], 0.05) << "frame " << f;
    EXPECT_NEAR(r->weights.row(f).sum(), 1.0, 1e-12);
    EXPECT_GT(r->refined_iou[f], r->start_iou[f]);
  }
  // A strong prior keeps the start: even the smallest step, 0.025 along
  // e_a - e_b, costs 100 * 2 * 0.025^2 = 0.125 IoU units, more than such a
  // step can gain, so not one step is taken.
  c.options.prior_weight = 100;
  r = RefineWeightsByRendering(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, obs, start,
                               c.options);
  ASSERT_TRUE(r.ok());
  for (int f = 2; f < 5; ++f) EXPECT_NEAR(r->weights(f, 1), start(f, 1), 1e-12);
}

TEST(RenderCompare, SearchMovesOnlyTheKeysTheStartBlends) {
  Case c = MakeCase();
  c.keys.key_frames.push_back(2);
  c.keys.poses.push_back(c.rig.skeleton.rest_local);  // a third key: the rest pose
  Eigen::MatrixXd obs = Observe(c, {0.0, 1.0, 0.0, 0.3});
  Result<Eigen::VectorXf> rest = RenderBlend(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys,
                                             Eigen::Vector3d(0, 0, 1), c.view, c.options);
  ASSERT_TRUE(rest.ok());
  obs.row(2) = rest->cast<double>().transpose();  // key 2's own silhouette
  Eigen::MatrixXd start(4, 3);
  start << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.6, 0.4, 0;
  c.options.prior_weight = 0, c.options.smooth_weight = 0;
  Result<RenderCompareResult> r = RefineWeightsByRendering(c.rig.skeleton, c.rig.PelvisJoint(),
                                                           c.pieces, c.keys, obs, start, c.options);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->weights(3, 2), 0.0);  // the rest key had no weight in the start
  EXPECT_NEAR(r->weights(3, 1), 0.3, 0.05);
}

TEST(RenderCompare, EllipsoidsRenderTheirOwnBlendAtIouOne) {
  Case c = MakeCase();
  c.options.geometry = ProxyGeometry::kEllipsoids;
  const Eigen::MatrixXd obs = Observe(c, {0.0, 1.0, 0.5});
  Result<Eigen::VectorXf> img = RenderBlend(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys,
                                            Eigen::Vector2d(0.5, 0.5), c.view, c.options);
  ASSERT_TRUE(img.ok());
  EXPECT_DOUBLE_EQ(SoftIoU(*img, obs.row(2).transpose().cast<float>()), 1.0);
  // The other key's pose differs visibly.
  EXPECT_LT(SoftIoU(obs.row(0).transpose().cast<float>(), obs.row(1).transpose().cast<float>()),
            0.95);
}

TEST(RenderCompare, RefusesMismatchedInput) {
  const Case c = MakeCase();
  const Eigen::MatrixXd obs = Observe(c, {0.0, 1.0, 0.5});
  Result<RenderCompareResult> r =
      RefineWeightsByRendering(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, obs,
                               Eigen::MatrixXd::Constant(3, 3, 0.3), c.options);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("3 x 2"), std::string::npos) << r.status().message();
  r = RefineWeightsByRendering(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys,
                               obs.leftCols(100), Eigen::MatrixXd::Constant(3, 2, 0.5), c.options);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("96 x 48"), std::string::npos) << r.status().message();
  RenderCompareOptions bad = c.options;
  bad.max_sweeps = 0;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace keyanim
