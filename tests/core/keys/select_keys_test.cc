#include "keyanim/keys/select_keys.h"

#include <gtest/gtest.h>

#include <cmath>

#include "keyanim/keys/cluster.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/spline.h"

namespace keyanim {
namespace {

// Two cycles of a 3-component gait-like trajectory and a reference pose
// matrix that is an exact linear function of it (so the optimal keys have
// error ~0 and the search is well defined).
struct Clip {
  Eigen::MatrixXd p, ref;
  Clip() : p(24, 4), ref(24, 4) {
    for (int t = 0; t < 24; ++t) {
      const double a = 2 * M_PI * t / 12.0;
      p.row(t) << std::cos(a), std::sin(a), 0.3 * std::sin(2 * a + 0.4), 0.1 * std::cos(3 * a);
      ref.row(t) << 10 * p(t, 0), 5 * p(t, 1) + p(t, 2), -3 * p(t, 2) + p(t, 3), p(t, 0) - p(t, 1);
    }
  }
};

TEST(SelectKeys, ParsesTheFiveCriteriaAndRejectsOthersListingThem) {
  EXPECT_EQ(*ParseKeyCriterion("condition"), KeyCriterion::kCondition);
  EXPECT_EQ(*ParseKeyCriterion("spline"), KeyCriterion::kSpline);
  EXPECT_EQ(*ParseKeyCriterion("cluster"), KeyCriterion::kCluster);
  EXPECT_EQ(*ParseKeyCriterion("optimal"), KeyCriterion::kOptimal);
  EXPECT_EQ(*ParseKeyCriterion("phase"), KeyCriterion::kPhase);
  EXPECT_STREQ(KeyCriterionName(KeyCriterion::kPhase), "phase");
  const Status bad = ParseKeyCriterion("best").status();
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(bad.message(),
            "unknown key criterion 'best' (expected condition, spline, cluster, optimal or phase)");
}

// Each name dispatches to its criterion: the same keys as the direct call.
TEST(SelectKeys, EachCriterionGivesItsOwnFunctionsKeys) {
  const Clip c;
  KeyModelOptions km;
  ConditionSearchOptions co;
  co.model = km;
  for (KeyCriterion k : {KeyCriterion::kCondition, KeyCriterion::kSpline, KeyCriterion::kCluster}) {
    const auto r = SelectKeys(c.p, 4, k, {}, km);
    ASSERT_TRUE(r.ok()) << static_cast<int>(k) << ": " << r.status().message();
  }
  const auto direct_condition = SelectKeysByCondition(c.p, 4, co);
  const auto direct_spline = SelectKeysBySpline(c.p, 4);
  const auto direct_cluster = SelectKeysByCluster(c.p, 4);
  ASSERT_TRUE(direct_condition.ok() && direct_spline.ok() && direct_cluster.ok());
  EXPECT_EQ(*SelectKeys(c.p, 4, KeyCriterion::kCondition, {}, km), direct_condition->keys);
  EXPECT_EQ(*SelectKeys(c.p, 4, KeyCriterion::kSpline), direct_spline->keys);
  EXPECT_EQ(*SelectKeys(c.p, 4, KeyCriterion::kCluster), direct_cluster->keys);
  ExhaustiveSearchOptions eo;
  eo.model = km;
  eo.num_ranked = 1;
  const auto best = SearchAllCombinations(c.p, c.ref, 4, eo);
  ASSERT_TRUE(best.ok()) << best.status().message();
  const auto optimal = SelectKeys(c.p, 4, KeyCriterion::kOptimal, c.ref, km);
  ASSERT_TRUE(optimal.ok()) << optimal.status().message();
  EXPECT_EQ(*optimal, best->best_by_error[0].keys);
  EXPECT_EQ(optimal->size(), 4u);
  // The reference is linear in p: 4 keys of the linear model reproduce it.
  EXPECT_LT(best->best_by_error[0].error, 1e-8);
}

TEST(SelectKeys, OptimalNeedsAReferenceOfTheClipsFrames) {
  const Clip c;
  const Status none = SelectKeys(c.p, 4, KeyCriterion::kOptimal).status();
  EXPECT_EQ(none.message(), "the optimal criterion needs a reference pose matrix");
  const Status rows = SelectKeys(c.p, 4, KeyCriterion::kOptimal, c.ref.topRows(20)).status();
  EXPECT_EQ(rows.message(), "the reference has 20 pose rows, the clip 24 frames");
  // A criterion's own error comes through: more keys than frames.
  EXPECT_EQ(SelectKeys(c.p, 25, KeyCriterion::kSpline).status().code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace keyanim
