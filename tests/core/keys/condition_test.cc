// The pruned condition search against brute force (JacobiSVD on every
// combination) on random problems with fixed seeds.
#include "keyanim/keys/condition.h"

#include <gtest/gtest.h>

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
