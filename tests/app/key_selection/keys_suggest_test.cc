// keyanim keys --suggest (app/key_selection.h): on a hand-made model whose
// answer is derived by hand (keys/next_key.h's case), through the job and
// through the real binary's message; and the current keys' errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "keyanim/app/key_selection.h"
#include "keyanim/model/analysis_model.h"
#include "test_data.h"

namespace keyanim::app {
namespace {

// Five frames whose PCA coordinates are (x, y, z) with an identity basis. For
// the affine key model and keys {0, 1}: residuals ‖(y, z)‖ = 0, 0, 1, √13,
// √1.25; adding frame 2, 3 or 4 leaves 4 / 5, 1.75 / 5, 3 / 5 (derivation in
// tests/core/keys/next_key_test.cc): frame 3.
std::string HandMadeModel(const std::string& dir) {
  AnalysisModel m;
  m.width = 3;
  m.height = 1;
  m.num_frames = 5;
  m.fps = 30;
  m.source_folder = "hand";
  for (int f = 0; f < 5; ++f) m.frame_files.push_back("f" + std::to_string(f) + ".png");
  m.options.fourier_filter = false;
  m.mean_image = Eigen::VectorXd::Constant(3, 0.5);
  m.components = Eigen::MatrixXd::Identity(3, 3);
  m.eigenvalues = Eigen::Vector3d(3, 2, 1);
  m.energy_curve = Eigen::Vector3d(0.5, 5.0 / 6, 1);
  m.energy_kept = 1;
  m.trajectories.resize(5, 3);
  m.trajectories << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 2, 3, 1, 0.5, 1;
  const std::string path = dir + "/model.json";
  const Status s = SaveAnalysisModel(path, m);
  EXPECT_TRUE(s.ok()) << s.message();
  return path;
}

TEST(KeysSuggest, HandMadeModel) {
  const std::string model = HandMadeModel(keyanim::testing::TempDir("keys_suggest_job"));
  KeysOptions o;
  o.model = model;
  o.suggest = true;
  o.current = {0, 1};
  Result<KeysResult> r = RunKeys(o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->keys, (std::vector<int>{0, 1}));
  EXPECT_EQ(r->suggested, 3);
  ASSERT_EQ(r->frame_residual.size(), 5);
  EXPECT_NEAR(r->frame_residual[3], std::sqrt(13.0), 1e-9);
  EXPECT_NEAR(r->frame_residual[4], std::sqrt(1.25), 1e-9);
  const std::string text = r->messages.Text(true);
  char line[160];
  std::snprintf(line, sizeof line,
                "suggested next key: frame 3 (affine key model weights; mean residual of the "
                "silhouette coordinates %.6f -> %.6f)\n",
                (1 + std::sqrt(13.0) + std::sqrt(1.25)) / 5, 0.35);
  EXPECT_NE(text.find(line), std::string::npos) << text;
  EXPECT_NE(text.find("frames to check (largest residual): 3 (3.605551) 4 (1.118034) 2 "
                      "(1.000000)\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("criterion given, affine model"), std::string::npos) << text;
}

std::string RunBinary(const std::string& args) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen((KEYANIM_BINARY " " + args).c_str(), "r"), pclose);
  std::array<char, 512> buf;
  while (p && fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  return out;
}

TEST(KeysSuggest, TheCommandPrintsTheSuggestion) {
  const std::string model = HandMadeModel(keyanim::testing::TempDir("keys_suggest_cli"));
  const std::string out = RunBinary("keys " + model + " --suggest --keys 0,1 --json");
  EXPECT_NE(out.find("\"frame\": 3"), std::string::npos) << out;
  EXPECT_NE(out.find("\"frames_to_check\": [\n   3,\n   4,\n   2\n  ]"), std::string::npos) << out;
}

TEST(KeysSuggest, Errors) {
  const std::string model = HandMadeModel(keyanim::testing::TempDir("keys_suggest_errors"));
  KeysOptions o;
  o.model = model;
  o.current = {0, 1};
  EXPECT_EQ(RunKeys(o).status().message(), "keys: --keys (the current keys) goes with --suggest");
  o.suggest = true;
  o.current = {0, 1, 2, 3, 4};
  EXPECT_EQ(RunKeys(o).status().message(),
            "model.json: 5 affine keys need 4 components, the model has 3 (analyze with a higher "
            "--energy)");
  o.estimator = WeightSource::kRbf;
  o.current = {0, 5};
  EXPECT_NE(RunKeys(o).status().message().find("key 5 out of range"), std::string::npos);
}

}  // namespace
}  // namespace keyanim::app
