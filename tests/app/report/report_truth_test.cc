// The report's truth sections (fig. 4.14 error against key count, the
// per-joint error bars) on the bundled sample, as `keyanim run` writes them:
// relations the numbers must satisfy, and agreement with `keyanim evaluate`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "keyanim/app/run.h"
#include "keyanim/base/file_util.h"
#include "test_data.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace app;

const std::string kClip = "/clips/horse_breed_gallop_plate";
const std::string kRig = "/rigs/horse_breed/horse_breed.glb";
const std::string kTruth = "/rigs/horse_breed/gallop.gt.csv";

json PageData(const std::string& html_path) {
  Result<std::string> html = ReadFile(html_path);
  EXPECT_TRUE(html.ok()) << html_path;
  if (!html.ok()) return json();
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const size_t a = html->find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = html->find("</script>", a);
  return json::parse(html->substr(a + open.size(), b - a - open.size()));
}

// keyanim run on the sample, as the README demo does, into DIR.
Status RunSample(const std::string& dir, BlendSpace blend,
                 WeightSource estimator = app::kDefaultEstimator,
                 KeyCriterion criterion = app::kDefaultKeyCriterion) {
  const std::string assets = testing::AssetsDir();
  RunOptions o;
  o.video = assets + kClip + "/clip.mp4";
  o.rig = assets + kRig;
  o.poses.path = assets + kTruth;
  o.poses.frame_map = assets + kClip + "/clip.json";
  o.out_dir = dir;
  o.fit.blend = blend;
  o.fit.estimator = estimator;
  o.criterion = criterion;
  return RunRun(o).status();
}

class ReportTruth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(testing::TempDir("run"));
    status_ = new Status(RunSample(*dir_, app::kDefaultBlend));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete status_;
  }
  void SetUp() override {
    ASSERT_TRUE(status_->ok()) << status_->message();
    data_ = PageData(*dir_ + "/report.html");
    ASSERT_TRUE(data_.contains("error_vs_keys"));
    ASSERT_TRUE(data_.contains("joint_errors"));
  }
  static std::string* dir_;
  static Status* status_;
  json data_;
};
std::string* ReportTruth::dir_ = nullptr;
Status* ReportTruth::status_ = nullptr;

double Num(const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); }

TEST_F(ReportTruth, ErrorAgainstKeyCountRelations) {
  const json& e = data_["error_vs_keys"];
  const int n = data_["frames"];
  ASSERT_EQ(n, 12);
  std::vector<int> counts(n);
  for (int i = 0; i < n; ++i) counts[i] = i + 1;  // 1..min(n, error_max_keys = 12)
  ASSERT_EQ(e["num_keys"].get<std::vector<int>>(), counts);
  EXPECT_EQ(e["variant"], "affine");
  EXPECT_EQ(fs::path(e["truth"].get<std::string>()).filename(), "gallop.gt.csv");
  // Y_ref: 3 Euler angles of each moving joint, the joints the error bars show.
  EXPECT_EQ(e["num_parameters"].get<int>(),
            3 * static_cast<int>(data_["joint_errors"]["joints"].size()));
  const json& by = e["criteria"];
  for (const char* c : {"condition", "spline", "cluster", "optimal"})
    ASSERT_TRUE(by.contains(c)) << c;
  ASSERT_EQ(e["mean_all"].size(), counts.size());
  for (size_t i = 0; i < counts.size(); ++i) {
    const int nc = counts[i];
    // C(12, nc) <= 924 combinations: the exhaustive criteria are all computed.
    const double best = Num(by["optimal"]["error"][i]), mean_all = Num(e["mean_all"][i]);
    ASSERT_TRUE(std::isfinite(best) && std::isfinite(mean_all)) << nc << " keys";
    ASSERT_TRUE(std::isfinite(Num(by["condition"]["error"][i]))) << nc << " keys";
    EXPECT_LE(best, mean_all + 1e-9) << nc << " keys";
    for (const auto& [name, crit] : by.items()) {
      ASSERT_EQ(crit["error"].size(), counts.size()) << name;
      const double err = Num(crit["error"][i]);
      if (!std::isfinite(err)) continue;
      EXPECT_GE(err, 0) << name;
      EXPECT_LE(best, err + 1e-9) << name << " at " << nc << " keys";
      const std::vector<int> keys = crit["keys"][i];
      ASSERT_EQ(static_cast<int>(keys.size()), nc) << name << " at " << nc << " keys";
      EXPECT_EQ(std::set<int>(keys.begin(), keys.end()).size(), keys.size()) << name;
      for (int k : keys) EXPECT_TRUE(k >= 0 && k < n) << name << " key " << k;
    }
  }
  // Every frame a key: each frame is predicted from its own true pose.
  std::vector<int> all(n);
  for (int f = 0; f < n; ++f) all[f] = f;
  for (const auto& [name, crit] : by.items()) {
    EXPECT_LT(Num(crit["error"][n - 1]), 1e-6) << name;
    EXPECT_EQ(crit["keys"][n - 1].get<std::vector<int>>(), all) << name;
  }
  EXPECT_LT(Num(e["mean_all"][n - 1]), 1e-6);
  // The figure's condition keys at 4 are the page's; the run's own keys (the
  // phase criterion by default) are the page's keys.
  Result<std::string> keys_text = ReadFile(*dir_ + "/keys.json");
  ASSERT_TRUE(keys_text.ok());
  const std::vector<int> run_keys = json::parse(*keys_text)["keys"];
  ASSERT_EQ(run_keys.size(), 4u);
  EXPECT_EQ(by["condition"]["keys"][3], data_["condition_keys"]);
  EXPECT_EQ(data_["keys"].get<std::vector<int>>(), run_keys);
}

// The per-joint bars are `keyanim evaluate --json`'s figures (run as the
// binary, its own JSON); the headline mean and max are the bars' mean and max
// (every joint has the same frames).
TEST_F(ReportTruth, JointErrorsAreTheEvaluateCommands) {
  const std::string assets = testing::AssetsDir();
  const std::string out = *dir_ + "/evaluate.json";
  const std::string cmd = std::string(KEYANIM_BINARY) + " evaluate " + *dir_ +
                          "/animation.glb --truth " + assets + kTruth + " --frame-map " + assets +
                          kClip + "/clip.json --json > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  Result<std::string> text = ReadFile(out);
  ASSERT_TRUE(text.ok());
  const json ev = json::parse(*text);
  const json& je = data_["joint_errors"];
  EXPECT_EQ(fs::path(je["anim"].get<std::string>()).filename(), "animation.glb");
  std::vector<std::string> names;
  std::vector<double> mean, mx;
  for (const json& j : ev["joints"])
    if (j["moving"].get<bool>())
      names.push_back(j["name"]), mean.push_back(j["mean_deg"]), mx.push_back(j["max_deg"]);
  ASSERT_GE(names.size(), 10u);
  ASSERT_EQ(je["joints"].get<std::vector<std::string>>(), names);
  ASSERT_EQ(je["mean_deg"].size(), names.size());
  ASSERT_EQ(je["max_deg"].size(), names.size());
  double sum = 0, top = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_NEAR(je["mean_deg"][i].get<double>(), mean[i], 1e-9) << names[i];
    EXPECT_NEAR(je["max_deg"][i].get<double>(), mx[i], 1e-9) << names[i];
    EXPECT_LE(mean[i], mx[i] + 1e-12) << names[i];
    sum += mean[i], top = std::max(top, mx[i]);
  }
  EXPECT_NEAR(je["mean_joint_error_deg"].get<double>(), ev["mean_joint_error_deg"].get<double>(),
              1e-9);
  EXPECT_NEAR(je["max_joint_error_deg"].get<double>(), ev["max_joint_error_deg"].get<double>(),
              1e-9);
  EXPECT_NEAR(je["euler_abs_error_deg"].get<double>(), ev["euler_abs_error_deg"].get<double>(),
              1e-9);
  EXPECT_NEAR(je["mean_joint_error_deg"].get<double>(), sum / names.size(), 1e-9);
  EXPECT_NEAR(je["max_joint_error_deg"].get<double>(), top, 1e-9);
  EXPECT_GT(je["mean_joint_error_deg"].get<double>(), 0.1);  // a prediction, not the truth
}

// Fig. 4.14 blends Euler angles with the key model's weights at the condition
// criterion's keys. A run that uses all three predicts the same poses; exported to glb (float
// rotations), read back and evaluated, its study |Euler| error is fig. 4.14's condition error at
// the run's 4 keys: two separate computations of one number.
TEST(ReportTruthEuler, KeyCountErrorAtTheRunsKeysIsTheEvaluatedError) {
  const std::string dir = testing::TempDir("run_euler");
  ASSERT_TRUE(
      RunSample(dir, BlendSpace::kEuler, WeightSource::kKeyModel, KeyCriterion::kCondition).ok());
  const json d = PageData(dir + "/report.html");
  ASSERT_TRUE(d.contains("error_vs_keys") && d.contains("joint_errors"));
  const double fig = d["error_vs_keys"]["criteria"]["condition"]["error"][3].get<double>();
  const double evaluated = d["joint_errors"]["euler_abs_error_deg"].get<double>();
  EXPECT_GT(fig, 0.1);
  EXPECT_NEAR(fig, evaluated, 1e-5 * fig);
}

}  // namespace
}  // namespace keyanim
