// The achieved error against the span floor (app/span_floor_report.h): the
// floor, the ratio and the per-joint rows on a case derived by hand, and
// `keyanim evaluate --keys` (RunEvaluate) giving the floor span_floor.h
// computes for the same keys and truth, per clip and per joint.
#include "keyanim/app/span_floor_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "keyanim/anim/ground_truth.h"
#include "keyanim/app/evaluate.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/weights/span_floor.h"
#include "synthetic_rig.h"
#include "test_data.h"

namespace keyanim::app {
namespace {

using keyanim::testing::AxisAngleDeg;
using keyanim::testing::SyntheticSkeleton;

constexpr int kPelvis = 1;  // "body"

std::vector<Transform> Posed(const Skeleton& s, const Eigen::Quaterniond& neck) {
  std::vector<Transform> pose = s.rest_local;
  pose[2].rotation = s.rest_local[2].rotation * neck;
  return pose;
}

// One moving joint (the neck). Keys: rest and 40° about X; truth: rest, 40°
// about X, then 30° about Y. The first two frames are the keys (floor 0); on
// the third the blend u = (w s, 0, 0, 1 + w (c − 1)) (s = sin 20°, c = cos 20°)
// against q = (0, S, 0, cos 15°), S = sin 15°, minimises (w s)² + (1 + w (c −
// 1))² S² at w = −(c − 1) S² / (s² + (c − 1)² S²); decoded it is α about X,
// tan(α/2) = w s / (1 + w (c − 1)), at e from the truth, cos(e/2) = cos(α/2)
// cos 15°. Achieved: the rest pose throughout, errors 0, 40° and 30°.
TEST(SpanFloorReport, MatchesTheHandDerivedFloor) {
  const Skeleton s = SyntheticSkeleton();
  const Eigen::Quaterniond x40 = AxisAngleDeg(40, {1, 0, 0});
  KeyPoses keys;
  keys.key_frames = {0, 1};
  keys.poses = {Posed(s, Eigen::Quaterniond::Identity()), Posed(s, x40)};
  Clip truth;
  truth.frames = {keys.poses[0], keys.poses[1], Posed(s, AxisAngleDeg(30, {0, 1, 0}))};
  Clip rest;
  rest.frames.assign(3, s.rest_local);
  Result<EvaluationReport> achieved = EvaluateAnimation(s, rest, truth);
  ASSERT_TRUE(achieved.ok()) << achieved.status().message();
  ASSERT_NEAR(achieved->mean_joint_error_deg, (0 + 40 + 30) / 3.0, 1e-9);

  Result<SpanFloorComparison> c = CompareToSpanFloor(s, kPelvis, 1.0, keys, truth, *achieved,
                                                     BlendSpace::kQuaternion, EvaluateOptions{});
  ASSERT_TRUE(c.ok()) << c.status().message();
  const double h = 20.0 * M_PI / 180.0, sn = std::sin(h), cm = std::cos(h) - 1;
  const double half = 15.0 * M_PI / 180.0, s2 = std::pow(std::sin(half), 2);
  const double w = -cm * s2 / (sn * sn + cm * cm * s2);
  const double alpha_half = std::atan2(w * sn, 1 + w * cm);
  const double e = 2 * std::acos(std::cos(alpha_half) * std::cos(half)) * 180.0 / M_PI;
  EXPECT_NEAR(c->floor_deg, e / 3, 1e-6);
  EXPECT_NEAR(c->error_deg, 70.0 / 3, 1e-9);
  EXPECT_NEAR(c->ratio(), 70.0 / e, 1e-6);
  ASSERT_EQ(c->joints.size(), 1u);
  EXPECT_EQ(c->joints[0].name, "neck");
  EXPECT_NEAR(c->joints[0].floor_deg, e / 3, 1e-6);
  EXPECT_NEAR(c->joints[0].ratio(), 70.0 / e, 1e-6);
  EXPECT_EQ(c->keys, (std::vector<int>{0, 1}));

  const std::string text = SpanFloorText(*c);
  EXPECT_NE(text.find("span_floor_keys {0, 1} (quaternion blend)\n"), std::string::npos) << text;
  char line[64];
  std::snprintf(line, sizeof line, "span_floor_deg %.3f\nerror_to_floor %.2f\n", e / 3, 70.0 / e);
  EXPECT_NE(text.find(line), std::string::npos) << text;
}

// Truth frames that are the key poses: floor 0; a ratio over it is infinite
// (null in JSON), not a division by zero.
TEST(SpanFloorReport, ZeroFloorGivesAnInfiniteRatio) {
  const Skeleton s = SyntheticSkeleton();
  KeyPoses keys;
  keys.key_frames = {0, 1};
  keys.poses = {Posed(s, Eigen::Quaterniond::Identity()), Posed(s, AxisAngleDeg(40, {1, 0, 0}))};
  Clip truth;
  truth.frames = keys.poses;
  Clip rest;
  rest.frames.assign(2, s.rest_local);
  Result<EvaluationReport> achieved = EvaluateAnimation(s, rest, truth);
  ASSERT_TRUE(achieved.ok());
  Result<SpanFloorComparison> c = CompareToSpanFloor(s, kPelvis, 1.0, keys, truth, *achieved,
                                                     BlendSpace::kQuaternion, EvaluateOptions{});
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_LT(c->floor_deg, 1e-9);
  EXPECT_TRUE(std::isinf(c->ratio()));
  EXPECT_NE(SpanFloorText(*c).find("error_to_floor inf\n"), std::string::npos);
  EXPECT_NE(SpanFloorJson(*c).find("\"error_to_floor\": null"), std::string::npos)
      << SpanFloorJson(*c);
}

// evaluate --keys on the bundled rig: its trot scored against the gallop's
// truth (first 24 frames), the floor of keys {0, 7, 15, 22} with the truth's
// poses, against ComputeSpanFloor on the same truth and poses.
TEST(SpanFloorReport, EvaluateGivesTheFloorSpanFloorComputes) {
  const std::string rig_path = keyanim::testing::AssetsDir() + "/rigs/horse_breed/horse_breed.glb";
  const std::string gt = keyanim::testing::AssetsDir() + "/rigs/horse_breed/gallop.gt.csv";
  EvaluateJobOptions o;
  o.anim = rig_path;
  o.animation = "trot";
  o.truth = gt;
  o.keys = {0, 7, 15, 22};
  Result<EvaluateResult> r = RunEvaluate(o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->floor.has_value());

  RigImportOptions io;
  io.require_skin = false;
  Result<Rig> rig = ImportRig(rig_path, io);
  ASSERT_TRUE(rig.ok());
  Result<NamedClip> named = ReadGroundTruthCsv(gt);
  ASSERT_TRUE(named.ok());
  Result<Clip> all = MatchClipToSkeleton(*named, rig->skeleton, "horse");
  ASSERT_TRUE(all.ok());
  Clip truth;
  truth.frames.assign(all->frames.begin(), all->frames.begin() + 24);
  Result<KeyPoses> poses = KeyPosesFromClip(truth, o.keys, nullptr, gt);
  ASSERT_TRUE(poses.ok());
  SpanFloorOptions fo;
  fo.rig_size = rig->Size();
  Result<SpanFloor> floor = ComputeSpanFloor(rig->skeleton, rig->PelvisJoint(), *poses, truth, fo);
  ASSERT_TRUE(floor.ok()) << floor.status().message();

  EXPECT_GT(floor->floor_deg(), 0.5);
  EXPECT_NEAR(r->floor->floor_deg, floor->floor_deg(), 1e-9);
  EXPECT_NEAR(r->floor->error_deg, r->report.mean_joint_error_deg, 1e-12);
  EXPECT_NEAR(r->floor->ratio(), r->report.mean_joint_error_deg / floor->floor_deg(), 1e-9);
  size_t row = 0;
  for (size_t j = 0; j < floor->report.joints.size(); ++j) {
    if (!r->report.joints[j].moving) continue;
    ASSERT_LT(row, r->floor->joints.size());
    EXPECT_EQ(r->floor->joints[row].name, r->report.joints[j].name);
    EXPECT_NEAR(r->floor->joints[row].floor_deg, floor->report.joints[j].mean_deg, 1e-9);
    EXPECT_NEAR(r->floor->joints[row].error_deg, r->report.joints[j].mean_deg, 1e-12);
    ++row;
  }
  EXPECT_EQ(row, r->floor->joints.size());
  const std::string text = r->messages.Text(true);
  EXPECT_NE(text.find("span_floor_keys {0, 7, 15, 22} (quaternion blend)\n"), std::string::npos);
  EXPECT_NE(text.find("mean_joint_error_deg "), std::string::npos);
}

}  // namespace
}  // namespace keyanim::app
