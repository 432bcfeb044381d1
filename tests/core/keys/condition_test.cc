// The pruned condition search against brute force (JacobiSVD on every
// combination) on random problems with fixed seeds.
#include "keyanim/keys/condition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "keyanim/model/key_model.h"

namespace keyanim {
namespace {

struct Brute {
  std::vector<int> keys;
  double condition = std::numeric_limits<double>::infinity();
};

void BruteRecurse(const Eigen::MatrixXd& q, int nc, std::vector<int>& cur, int start, Brute* best) {
  if (static_cast<int>(cur.size()) == nc) {
    const double c = ConditionNumber(SelectRows(q, cur));
    if (c < best->condition) best->condition = c, best->keys = cur;
    return;
  }
  for (int f = start; f < q.rows(); ++f) {
    cur.push_back(f);
    BruteRecurse(q, nc, cur, f + 1, best);
    cur.pop_back();
  }
}

Brute BruteForce(const Eigen::MatrixXd& p, int nc, const KeyModelOptions& opt) {
  Eigen::MatrixXd q = KeyDesignMatrix(p, nc, opt).value();
  Brute best;
  std::vector<int> cur;
  BruteRecurse(q, nc, cur, 0, &best);
  return best;
}

// Brute force where sets within 1e-10 (relative) of the minimum count as tied:
// the first of them in lexicographic order is kept. Counts optima tied by more
// than one set in *ties.
Brute BruteForceWithTies(const Eigen::MatrixXd& p, int nc, const KeyModelOptions& opt, int* ties) {
  const Eigen::MatrixXd q = KeyDesignMatrix(p, nc, opt).value();
  std::vector<std::pair<double, std::vector<int>>> all;
  std::vector<int> cur(nc);
  std::function<void(int, int)> rec = [&](int depth, int start) {
    if (depth == nc) {
      all.push_back({ConditionNumber(SelectRows(q, cur)), cur});
      return;
    }
    for (int f = start; f < q.rows(); ++f) cur[depth] = f, rec(depth + 1, f + 1);
  };
  rec(0, 0);
  Brute best;
  for (const auto& [c, k] : all)
    if (c < best.condition * (1 - 1e-10)) best.condition = c, best.keys = k;
  int tied = 0;
  for (const auto& a : all) tied += std::abs(a.first - best.condition) <= 1e-10 * best.condition;
  *ties += tied > 1;
  return best;
}

// Trajectory-like data: a few harmonics with noise, decreasing scale per column.
Eigen::MatrixXd RandomProjections(int n, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  Eigen::MatrixXd p(n, cols);
  for (int c = 0; c < cols; ++c) {
    const double ph = phase(rng), scale = 10.0 / (1 + c);
    for (int i = 0; i < n; ++i)
      p(i, c) = scale * (std::sin(2 * M_PI * (c / 2 + 1) * i / n + ph) + 0.3 * g(rng));
  }
  return p;
}

TEST(ConditionSearch, MatchesBruteForceLinearAndAffine) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    for (int nc : {1, 2, 3, 4, 5}) {
      for (auto variant : {KeyModelVariant::kLinear, KeyModelVariant::kAffine}) {
        const int n = 9 + static_cast<int>(seed % 6);
        const Eigen::MatrixXd p = RandomProjections(n, 6, seed * 31 + nc);
        ConditionSearchOptions opt;
        opt.model.variant = variant;
        opt.num_threads = 1 + static_cast<int>(seed % 2);
        auto r = SelectKeysByCondition(p, nc, opt);
        ASSERT_TRUE(r.ok()) << r.status().message();
        const Brute b = BruteForce(p, nc, opt.model);
        SCOPED_TRACE("seed " + std::to_string(seed) + " nc " + std::to_string(nc) + " " +
                     KeyModelVariantName(variant));
        if (nc > 1) {
          EXPECT_EQ(r->keys, b.keys);
        }
        EXPECT_NEAR(r->condition, b.condition, 1e-9 * b.condition);
        EXPECT_EQ(r->combinations, Binomial(n, nc));
      }
    }
  }
}

TEST(ConditionSearch, FourKeysOnLongerClipMatchesBruteForce) {
  const Eigen::MatrixXd p = RandomProjections(30, 4, 7);
  auto r = SelectKeysByCondition(p, 4, {});
  ASSERT_TRUE(r.ok());
  const Brute b = BruteForce(p, 4, {});
  EXPECT_EQ(r->keys, b.keys);
  EXPECT_NEAR(r->condition, b.condition, 1e-9 * b.condition);
  EXPECT_LT(r->exact_evaluations, r->combinations);  // the prune does something
}

// A looped clip: every later copy of a frame is left out of the search, and
// the answer is the short clip's (its first occurrences).
TEST(ConditionSearch, LoopedClipGivesTheShortClipsKeys) {
  const Eigen::MatrixXd p = RandomProjections(30, 4, 7);
  Eigen::MatrixXd looped(300, 4);
  for (int copy = 0; copy < 10; ++copy) looped.middleRows(30 * copy, 30) = p;
  auto shrt = SelectKeysByCondition(p, 4, {});
  auto lng = SelectKeysByCondition(looped, 4, {});
  ASSERT_TRUE(shrt.ok() && lng.ok());
  EXPECT_EQ(lng->keys, shrt->keys);
  EXPECT_EQ(lng->candidates, 30);
  EXPECT_DOUBLE_EQ(lng->condition, shrt->condition);
  EXPECT_EQ(lng->combinations, Binomial(300, 4));
}

// max_candidates: the exact search over frames 0, 4, 8, ... of 200 (50 of
// them), mapped back to the clip's frames.
TEST(ConditionSearch, MaxCandidatesSearchesEvenlySpreadFrames) {
  const Eigen::MatrixXd p = RandomProjections(200, 4, 11);
  ConditionSearchOptions o;
  o.max_candidates = 50;
  auto spread = SelectKeysByCondition(p, 4, o);
  ASSERT_TRUE(spread.ok()) << spread.status().message();
  EXPECT_EQ(spread->candidates, 50);
  std::vector<int> every_fourth;
  for (int i = 0; i < 200; i += 4) every_fourth.push_back(i);
  auto sub = SelectKeysByCondition(SelectRows(p, every_fourth), 4, {});
  ASSERT_TRUE(sub.ok());
  std::vector<int> expected;
  for (int k : sub->keys) expected.push_back(4 * k);
  EXPECT_EQ(spread->keys, expected);
  EXPECT_NEAR(spread->condition, sub->condition, 1e-12 * sub->condition);
  // Below the cap the search is the exact one.
  o.max_candidates = 200;
  auto exact = SelectKeysByCondition(p, 4, o);
  ASSERT_TRUE(exact.ok());
  EXPECT_EQ(exact->keys, SelectKeysByCondition(p, 4, {})->keys);
  EXPECT_EQ(exact->candidates, 200);
}

// Random sizes, shapes and scales (both variants, nc = 3, 4, 5), including
// duplicated frames, which make exact ties: the search must return the
// lexicographically smallest of the tied sets, as the brute force (which keeps
// the first minimum in lexicographic order) does.
TEST(ConditionSearch, RandomizedAgainstBruteForceWithTies) {
  std::mt19937 rng(20261218);
  int ties = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int nc = 3 + trial % 3;
    const auto variant = (trial / 3) % 2 ? KeyModelVariant::kAffine : KeyModelVariant::kLinear;
    const int n = std::uniform_int_distribution<int>(nc + 2, nc == 5 ? 16 : 22)(rng);
    Eigen::MatrixXd p = RandomProjections(n, 6, static_cast<unsigned>(rng()));
    // A random scale per column: the affine constant column is then small or large against them.
    for (int c = 0; c < p.cols(); ++c)
      p.col(c) *= std::exp(std::normal_distribution<>(0, 1.5)(rng));
    if (trial % 4 == 0) {  // duplicate a few frames onto others
      for (int d = 0; d < 3; ++d) {
        const int from = std::uniform_int_distribution<int>(0, n - 1)(rng);
        const int to = std::uniform_int_distribution<int>(0, n - 1)(rng);
        if (from != to) p.row(to) = p.row(from);
      }
    }
    ConditionSearchOptions opt;
    opt.model.variant = variant;
    opt.num_threads = 1 + trial % 2;
    SCOPED_TRACE("trial " + std::to_string(trial) + " n " + std::to_string(n) + " nc " +
                 std::to_string(nc) + " " + KeyModelVariantName(variant));
    const Brute b = BruteForceWithTies(p, nc, opt.model, &ties);
    auto r = SelectKeysByCondition(p, nc, opt);
    if (!std::isfinite(b.condition) || b.condition > opt.model.max_condition) {
      EXPECT_FALSE(r.ok());
      continue;
    }
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->keys, b.keys);
    EXPECT_NEAR(r->condition, b.condition, 1e-9 * b.condition);
  }
  EXPECT_GT(ties, 0);  // the duplicates did produce tied optima
}

TEST(ConditionSearch, Errors) {
  const Eigen::MatrixXd p = RandomProjections(5, 3, 3);
  EXPECT_EQ(SelectKeysByCondition(p, 6, {}).status().code(), StatusCode::kInvalidArgument);
  // 4 linear keys need 4 components.
  EXPECT_EQ(SelectKeysByCondition(p, 4, {}).status().code(), StatusCode::kFailedPrecondition);
  // Rank-1 projections: every pair is singular.
  Eigen::MatrixXd r1(6, 2);
  r1.col(0) = Eigen::VectorXd::LinSpaced(6, 1, 6);
  r1.col(1) = 2 * r1.col(0);
  auto s = SelectKeysByCondition(r1, 2, {});
  EXPECT_EQ(s.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(s.status().message().find("singular"), std::string::npos) << s.status().message();
}

}  // namespace
}  // namespace keyanim
