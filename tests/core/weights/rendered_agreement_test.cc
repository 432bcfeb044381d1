// Rendered agreement (weights/rendered_agreement.h) on the synthetic rig
// (tests/support/synthetic_rig.h): observed crops drawn from two key poses,
// a blend of them, and a pose no blend of them reaches. The key frames agree
// as the view fit says (their own key IoU), or exactly with the key
// residuals; the blend's own frame agrees nearly perfectly; the far pose
// agrees least, and the lowest-agreement rule suggests it.
#include "keyanim/weights/rendered_agreement.h"

#include <gtest/gtest.h>

#include "keyanim/keys/agreement_next_key.h"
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
  Eigen::MatrixXd observed;  // frames 0, 1: the keys; 2: their 50/50 blend; 3: far pose
  Eigen::MatrixXd weights;   // the prediction to judge: one-hot keys, 50/50 elsewhere
};

std::vector<Transform> NeckPose(const Skeleton& s, double deg, const Eigen::Vector3d& axis) {
  std::vector<Transform> pose = s.rest_local;
  pose[2].rotation = s.rest_local[2].rotation * AxisAngleDeg(deg, axis);
  pose[3].rotation = s.rest_local[3].rotation * AxisAngleDeg(0.6 * deg, axis);
  return pose;
}

Case MakeCase() {
  Case c;
  c.rig = testing::SyntheticRig();
  c.pieces = *BuildRigPieces(c.rig);
  const Skeleton& s = c.rig.skeleton;
  c.keys.key_frames = {0, 1};
  c.keys.poses = {NeckPose(s, 35, {1, 0, 0}), NeckPose(s, -35, {1, 0, 0})};
  c.options.rig_size = c.rig.Size();
  c.view.scale = 30.0 / c.rig.Size();
  const int cells = c.options.grid.width * c.options.grid.height;
  c.observed.resize(4, cells);
  c.weights.resize(4, 2);
  c.weights << 1, 0, 0, 1, 0.5, 0.5, 0.5, 0.5;
  for (int f = 0; f < 3; ++f) {
    Result<Eigen::VectorXf> img = RenderBlend(s, c.rig.PelvisJoint(), c.pieces, c.keys,
                                              c.weights.row(f).transpose(), c.view, c.options);
    EXPECT_TRUE(img.ok()) << img.status().message();
    c.observed.row(f) = img->cast<double>().transpose();
  }
  // Frame 3: the neck swung 80° sideways, a pose between no two keys.
  KeyPoses far;
  far.key_frames = {3};
  far.poses = {NeckPose(s, 80, {0, 1, 0})};
  Result<Eigen::VectorXf> img = RenderBlend(s, c.rig.PelvisJoint(), c.pieces, far,
                                            Eigen::VectorXd::Ones(1), c.view, c.options);
  EXPECT_TRUE(img.ok());
  c.observed.row(3) = img->cast<double>().transpose();
  return c;
}

TEST(RenderedAgreement, KeysAgreeAsTheViewFitSaysAndTheFarPoseLeast) {
  Case c = MakeCase();
  c.options.key_residuals = false;
  Result<RenderedAgreement> a = ComputeRenderedAgreement(
      c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, c.observed, c.weights, c.options);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_EQ(a->agreement.size(), 4);
  // The view fit's criterion is the mean key IoU over the same two renders.
  EXPECT_NEAR(0.5 * (a->agreement[0] + a->agreement[1]), a->view.key_iou, 1e-12);
  for (int k = 0; k < 2; ++k) {
    Result<Eigen::VectorXf> img = RenderBlend(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys,
                                              Eigen::VectorXd::Unit(2, k), a->view.view, c.options);
    ASSERT_TRUE(img.ok());
    EXPECT_DOUBLE_EQ(a->agreement[k], SoftIoU(*img, c.observed.row(k).transpose().cast<float>()));
  }
  // Frame 2 is drawn from the very blend judged; the fitted view is within
  // a few degrees of the true one (render_compare_test: key IoU > 0.97).
  EXPECT_GT(a->agreement[2], 0.95);
  EXPECT_LT(a->agreement[3], a->agreement[2] - 0.1);
  Result<AgreementKeySuggestion> s =
      SuggestKeyByAgreement(a->agreement, Eigen::MatrixXd(), c.keys.key_frames,
                            AgreementKeyOptions{AgreementKeyRule::kLowest, {}, 1.0});
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->frame, 3);
  // The gap rule agrees: frame 3 is also the farther from the keys (2 / 4
  // of the clip against 1 / 4; the affine model, no gait phase).
  AgreementKeyOptions gap;
  gap.estimator.estimator = WeightEstimator::kAffine;
  s = SuggestKeyByAgreement(a->agreement, Eigen::Vector4d(0, 1, 0.5, 0.5), c.keys.key_frames, gap);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->frame, 3);
  EXPECT_NEAR(s->score[3], 0.5 * (1 - a->agreement[3]), 1e-12);
}

TEST(RenderedAgreement, KeyResidualsMakeTheKeysAgreeExactly) {
  const Case c = MakeCase();  // key_residuals: the default
  Result<RenderedAgreement> a = ComputeRenderedAgreement(
      c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, c.observed, c.weights, c.options);
  ASSERT_TRUE(a.ok()) << a.status().message();
  // render(e_k) + (observed_k − render(e_k)) = observed_k, up to float rounding.
  EXPECT_NEAR(a->agreement[0], 1.0, 1e-5);
  EXPECT_NEAR(a->agreement[1], 1.0, 1e-5);
  EXPECT_LT(a->agreement[3], a->agreement[2] - 0.1);
}

TEST(RenderedAgreement, RefusesWeightsOfTheWrongShape) {
  const Case c = MakeCase();
  Result<RenderedAgreement> a =
      ComputeRenderedAgreement(c.rig.skeleton, c.rig.PelvisJoint(), c.pieces, c.keys, c.observed,
                               Eigen::MatrixXd::Constant(4, 3, 0.3), c.options);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("4 x 2"), std::string::npos) << a.status().message();
}

}  // namespace
}  // namespace keyanim
