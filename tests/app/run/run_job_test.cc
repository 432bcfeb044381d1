// `keyanim run` as a job: its staged folder (nothing of a failed attempt is
// left, an existing folder is unchanged), its messages, and its options'
// checks. On the bundled 12-frame sample (assets/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "keyanim/app/run.h"
#include "keyanim/base/file_util.h"
#include "test_data.h"

namespace keyanim::app {
namespace {

namespace fs = std::filesystem;

RunOptions Sample(const std::string& out) {
  const std::string a = testing::AssetsDir();
  RunOptions o;
  o.video = a + "/clips/horse_breed_gallop_plate/clip.mp4";
  o.rig = a + "/rigs/horse_breed/horse_breed.glb";
  o.out_dir = out;
  return o;
}

// Every entry of `dir` (names only), sorted.
std::vector<std::string> Entries(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(RunJob, ValidateNamesTheProblem) {
  RunOptions o = Sample("x");
  EXPECT_TRUE(o.Validate().ok());
  o.criterion = KeyCriterion::kSpline;
  EXPECT_EQ(o.Validate().message(),
            "run: only --criterion condition or phase is wired (use keyanim keys for others)");
  o.criterion = KeyCriterion::kPhase;
  EXPECT_TRUE(o.Validate().ok());
  o = Sample("");
  EXPECT_EQ(o.Validate().message(), "--out is required");
}

TEST(RunJob, AFailedRunLeavesNothing) {
  const std::string parent = testing::TempDir("failed");
  RunOptions o = Sample(parent + "/run");
  o.poses.path = parent + "/no_such_poses.csv";  // found missing after the silhouettes
  Result<RunResult> r = RunRun(o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no_such_poses.csv"), std::string::npos)
      << r.status().message();
  EXPECT_TRUE(Entries(parent).empty()) << "left: " << Entries(parent).front();
}

TEST(RunJob, AFailedRunLeavesAnExistingFolderAsItWas) {
  const std::string dir = testing::TempDir("existing") + "/run";
  fs::create_directories(dir);
  ASSERT_TRUE(WriteFileAtomic(dir + "/notes.txt", "mine\n").ok());
  ASSERT_TRUE(WriteFileAtomic(dir + "/keys.json", "an earlier run's\n").ok());
  RunOptions o = Sample(dir);
  o.poses.path = dir + "/no_such_poses.csv";
  ASSERT_FALSE(RunRun(o).ok());
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"keys.json", "notes.txt"}));
  EXPECT_EQ(ReadFile(dir + "/keys.json").value(), "an earlier run's\n");
  EXPECT_EQ(Entries(fs::path(dir).parent_path().string()), (std::vector<std::string>{"run"}));
}

TEST(RunJob, WithoutPosesTheTemplateIsTheAnswer) {
  const std::string dir = testing::TempDir("template") + "/run";
  Result<RunResult> r = RunRun(Sample(dir));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->frames, 12);
  EXPECT_EQ(r->keys.size(), 4u);
  // What -q keeps: the template and what to do with it, nothing else.
  const std::string quiet = r->messages.Text(true);
  EXPECT_EQ(quiet.rfind("wrote " + dir + "/pose_template.glb\nNext: ", 0), 0u) << quiet;
  EXPECT_EQ(quiet.find("report.html"), std::string::npos);
  const std::string all = r->messages.Text(false);
  EXPECT_NE(all.find("12 frames; keys (phase, affine): "), std::string::npos) << all;
  EXPECT_NE(all.find("wrote " + dir + "/report.html"), std::string::npos) << all;
  for (const char* f : {"keys.json", "model.json", "model.bin", "pose_template.glb", "report.html",
                        "run.json", "silhouettes", "silhouettes.json"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  // The model records the user's folder, never the staging one.
  const std::string model = ReadFile(dir + "/model.json").value();
  EXPECT_EQ(model.find(".tmp."), std::string::npos);
  EXPECT_NE(model.find("\"source_folder\": \"" + dir + "\""), std::string::npos);
  // No staging folder is left beside it.
  EXPECT_EQ(Entries(fs::path(dir).parent_path().string()), (std::vector<std::string>{"run"}));
}

}  // namespace
}  // namespace keyanim::app
