#include "keyanim/model/key_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "keyanim/model/pose_matrix.h"
#include "test_data.h"

namespace keyanim {
namespace {

TEST(KeyModel, LinearHandExample) {
  // Keys {0, 1} have Q_K = I, so W = P and Ŷ = P Y.
  const Eigen::MatrixXd p = (Eigen::MatrixXd(4, 2) << 1, 0, 0, 1, 1, 1, 2, -1).finished();
  const Eigen::MatrixXd y = (Eigen::MatrixXd(2, 2) << 10, 0, 0, 20).finished();
  auto r = PredictPoses(p, {0, 1}, y);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Eigen::MatrixXd expected =
      (Eigen::MatrixXd(4, 2) << 10, 0, 0, 20, 10, 20, 20, -20).finished();
  EXPECT_TRUE(r->poses.isApprox(expected, 1e-12));
  EXPECT_NEAR(r->weights.condition, 1.0, 1e-12);
  EXPECT_TRUE(r->mapping.isApprox(y, 1e-12));
  // err = Σ|Ŷ − Yref| against a reference off by 1 in one entry and 2 in another.
  Eigen::MatrixXd ref = expected;
  ref(2, 1) += 1, ref(3, 0) -= 2;
  EXPECT_NEAR(PoseError(r->poses, ref).value(), 3.0, 1e-12);
  EXPECT_NEAR(MeanAbsPoseError(r->poses, ref).value(), 3.0 / 8, 1e-12);
}

TEST(KeyModel, AffineHandExampleWeightsSumToOne) {
  // One component p plus the ones column, keys {0, 1} at p = 0 and p = 1:
  // Q_K⁻¹ = [[-1, 1], [1, 0]], so frame p gets weights (1 − p, p).
  const Eigen::MatrixXd p = (Eigen::MatrixXd(4, 1) << 0, 1, 0.5, 2).finished();
  KeyModelOptions o;
  o.variant = KeyModelVariant::kAffine;
  const Eigen::MatrixXd y = (Eigen::MatrixXd(2, 1) << 0, 10).finished();
  auto r = PredictPoses(p, {0, 1}, y, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Eigen::MatrixXd w = (Eigen::MatrixXd(4, 2) << 1, 0, 0, 1, 0.5, 0.5, -1, 2).finished();
  EXPECT_TRUE(r->weights.weights.isApprox(w, 1e-12));
  EXPECT_TRUE(r->poses.isApprox(10 * p, 1e-12));
}

TEST(KeyModel, ReproducesKeyPosesAndAffineRowsSumToOne) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Random(12, 5);
  const Eigen::MatrixXd yref = Eigen::MatrixXd::Random(12, 7) * 90;
  const std::vector<int> keys = {1, 4, 7, 10};
  for (auto variant : {KeyModelVariant::kLinear, KeyModelVariant::kAffine}) {
    KeyModelOptions o;
    o.variant = variant;
    auto r = PredictPoses(p, keys, SelectRows(yref, keys), o);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(SelectRows(r->poses, keys).isApprox(SelectRows(yref, keys), 1e-9));
    EXPECT_TRUE(SelectRows(r->weights.weights, keys).isIdentity(1e-9));
    if (variant == KeyModelVariant::kAffine) {
      EXPECT_TRUE(r->weights.weights.rowwise().sum().isOnes(1e-9));
      // A constant pose column is reproduced exactly by the affine model only.
      Eigen::MatrixXd constant = Eigen::MatrixXd::Constant(4, 1, 33.0);
      EXPECT_TRUE(
          (r->weights.weights * constant).isApprox(Eigen::MatrixXd::Constant(12, 1, 33), 1e-9));
    }
    EXPECT_TRUE(r->poses.isApprox(r->weights.design * r->mapping, 1e-9));
  }
}

TEST(KeyModel, Errors) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Random(6, 3);
  p.row(4) = p.row(1);
  const Eigen::MatrixXd y = Eigen::MatrixXd::Ones(3, 2);
  auto singular = PredictPoses(p.leftCols(2), {1, 4}, y.topRows(2));
  EXPECT_EQ(singular.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(singular.status().message().find("key set {1, 4} is singular (condition number"),
            std::string::npos)
      << singular.status().message();
  auto dup = PredictPoses(p, {1, 3, 1}, y);
  EXPECT_EQ(dup.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(dup.status().message().find("key 1 repeated"), std::string::npos);
  auto range = PredictPoses(p, {1, 3, 6}, y);
  EXPECT_NE(range.status().message().find("key 6 out of range (6 frames"), std::string::npos)
      << range.status().message();
  EXPECT_NE(ComputeKeyWeights(p.topRows(2), {0, 1, 2})
                .status()
                .message()
                .find("3 keys but only 2 frames"),
            std::string::npos);
  EXPECT_EQ(PredictPoses(p, {0, 1, 2, 3}, Eigen::MatrixXd::Ones(4, 2)).status().code(),
            StatusCode::kFailedPrecondition);  // 4 linear keys, 3 components
  Eigen::MatrixXd nan = y;
  nan(0, 0) = std::nan("");
  EXPECT_EQ(PredictPoses(p, {0, 2, 3}, nan).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(PredictPoses(p, {0, 2, 3}, y.topRows(2)).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(PoseError(y, p).status().code(), StatusCode::kInvalidArgument);
}

TEST(PoseMatrix, CsvRoundTripAndErrors) {
  const std::string dir = testing::TempDir("pose_csv");
  Eigen::MatrixXd m(3, 2);
  m << 1.5, -2, 3.25, 4, 1e-3, 90;
  ASSERT_TRUE(SavePoseMatrixCsv(dir + "/p.csv", m, {"a", "b"}).ok());
  auto r = LoadPoseMatrixCsv(dir + "/p.csv");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->isApprox(m, 0));
  std::ofstream(dir + "/ragged.csv") << "1,2\n3\n";
  EXPECT_NE(LoadPoseMatrixCsv(dir + "/ragged.csv")
                .status()
                .message()
                .find("ragged.csv: line 2 has 1 columns, expected 2"),
            std::string::npos);
  std::ofstream(dir + "/text.csv") << "x,y\n1,2\n3,abc\n";
  EXPECT_NE(LoadPoseMatrixCsv(dir + "/text.csv").status().message().find("line 3, column 2"),
            std::string::npos);
  EXPECT_EQ(LoadPoseMatrixCsv(dir + "/none.csv").status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace keyanim
