// keyanim report: the numbers behind every plot (taken from the page's own
// data block), the self-contained page, and a headless Chromium render.
#include "keyanim/app/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "keyanim/base/file_util.h"
#include "keyanim/video/image.h"
#include "test_data.h"

namespace keyanim {
namespace {

constexpr double kPi = 3.14159265358979323846;
namespace fs = std::filesystem;
using namespace app;

TEST(CurveExtrema, PeaksValleysAndPlateaus) {
  Eigen::VectorXd v(10);
  v << 0, 2, 1, 1, 3, 3, 0, -1, 0, 5;
  std::vector<int> mx, mn;
  CurveExtrema(v, &mx, &mn);
  EXPECT_EQ(mx, (std::vector<int>{1, 4}));  // the plateau 4-5 counts once, at 4
  EXPECT_EQ(mn, (std::vector<int>{2, 7}));  // 2-3 plateau at 2; the ends are not extrema
}

// 40 frames of a period-10 motion: a disc sliding left-right and a bar whose
// height follows the other quadrature, as PNGs in DIR/silhouettes/.
std::string WriteSyntheticModel(const std::string& dir) {
  fs::create_directories(dir + "/silhouettes");
  for (int t = 0; t < 40; ++t) {
    const double ph = 2 * kPi * t / 10;
    Image im = Image::Zeros(32, 16, 1);
    const double cx = 16 + 6 * std::cos(ph), bar = 8 + 5 * std::sin(ph);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 32; ++x) {
        const double d = std::hypot(x + 0.5 - cx, y + 0.5 - 6);
        const bool on = d < 4 || (x >= 2 && x < 5 && 16 - y <= bar);
        im.data[y * 32 + x] = on ? 255 : 0;
      }
    char name[32];
    std::snprintf(name, sizeof(name), "/silhouettes/%04d.png", t);
    EXPECT_TRUE(WriteImage(dir + name, im).ok());
  }
  Result<AnalysisModel> m = AnalyzeSilhouetteFolder(dir);
  EXPECT_TRUE(m.ok()) << m.status().message();
  EXPECT_TRUE(SaveAnalysisModel(dir + "/model.json", *m).ok());
  return dir + "/model.json";
}

nlohmann::json PageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir("report");
    model_path_ = WriteSyntheticModel(dir_);
    Result<AnalysisModel> m = LoadAnalysisModel(model_path_);
    ASSERT_TRUE(m.ok());
    model_ = *m;
  }
  std::string dir_, model_path_;
  AnalysisModel model_;
};

TEST_F(Report, NumbersBehindThePlots) {
  ReportOptions o;
  o.model = model_path_;
  o.out = dir_ + "/report.html";
  Result<ReportData> d = BuildReportData(o);
  ASSERT_TRUE(d.ok()) << d.status().message();
  ASSERT_TRUE(RunReport(o).ok());
  Result<std::string> html = ReadFile(o.out);
  ASSERT_TRUE(html.ok());
  const nlohmann::json j = PageData(*html);
  // Energy curve and trajectories are the model's.
  ASSERT_EQ(j["energy_curve"].size(), static_cast<size_t>(model_.energy_curve.size()));
  for (int i = 0; i < model_.energy_curve.size(); ++i)
    EXPECT_DOUBLE_EQ(j["energy_curve"][i].get<double>(), model_.energy_curve(i));
  const int c = std::min(4, model_.num_components());
  ASSERT_EQ(j["trajectories_raw"].size(), static_cast<size_t>(c));
  for (int k = 0; k < c; ++k)
    for (int t = 0; t < 40; ++t) {
      EXPECT_DOUBLE_EQ(j["trajectories_raw"][k][t].get<double>(), model_.trajectories(t, k));
      EXPECT_DOUBLE_EQ(j["trajectories_filtered"][k][t].get<double>(),
                       model_.filtered_trajectories(t, k));
    }
  // Extrema: exactly the frames of the filtered curves strictly above (below)
  // both neighbouring values, per plotted component; the symmetric synthetic
  // motion makes exact two-frame plateaus, which count once at their first frame.
  for (int k = 0; k < c; ++k) {
    std::vector<std::pair<double, int>> runs;  // (value, first frame) of equal-value runs
    for (int t = 0; t < 40; ++t) {
      const double v = model_.filtered_trajectories(t, k);
      if (runs.empty() || runs.back().first != v) runs.push_back({v, t});
    }
    std::vector<int> mx, mn;
    for (size_t r = 1; r + 1 < runs.size(); ++r) {
      if (runs[r].first > runs[r - 1].first && runs[r].first > runs[r + 1].first)
        mx.push_back(runs[r].second);
      if (runs[r].first < runs[r - 1].first && runs[r].first < runs[r + 1].first)
        mn.push_back(runs[r].second);
    }
    EXPECT_EQ(j["maxima"][k].get<std::vector<int>>(), mx) << k;
    EXPECT_EQ(j["minima"][k].get<std::vector<int>>(), mn) << k;
  }
  EXPECT_GE(j["maxima"][0].size(), 3u);  // at least one per cycle, 4 cycles, ends excluded
  // Cycles: the period is 10 frames, the starts are PC1 maxima.
  ASSERT_TRUE(j.contains("cycles"));
  EXPECT_NEAR(j["cycles"]["period_frames"].get<double>(), 10, 0.5);
  const std::vector<int> starts = j["cycles"]["starts"];
  ASSERT_GE(starts.size(), 3u);
  for (size_t i = 1; i < starts.size(); ++i) EXPECT_EQ(starts[i] - starts[i - 1], 10);
  EXPECT_EQ(j["cycles"]["mean"][0].size(), 10u);
  // Keys: keyanim keys' default, the phase criterion's: 4 frames a quarter of
  // the 10-frame cycle apart (2.5 frames, so 2 or 3 on whole frames).
  const std::vector<int> keys = j["keys"];
  ASSERT_EQ(keys.size(), 4u);
  for (size_t i = 1; i < keys.size(); ++i) {
    EXPECT_GE(keys[i] - keys[i - 1], 2) << i;
    EXPECT_LE(keys[i] - keys[i - 1], 3) << i;
  }
  EXPECT_EQ(j["condition_keys"].size(), 4u);
  EXPECT_EQ(j["spline_keys"].size(), 4u);
  EXPECT_GT(j["condition"].get<double>(), 1.0);
  // Contact sheet: every frame, embedded; the keys framed.
  EXPECT_EQ(j["thumbnail_frames"].size(), 40u);
  EXPECT_EQ(Count(*html, "src=\"data:image/png;base64,"), 40);
  EXPECT_EQ(Count(*html, "<figure class=\"key\">"), 4);
  // Self-contained: no external resource.
  EXPECT_EQ(Count(*html, "src=\"http"), 0);
  EXPECT_EQ(Count(*html, "<link"), 0);
  EXPECT_EQ(Count(*html, "@import"), 0);
  // Fig. 5.5: the spline interpolates the trajectories at its control points
  // (cubic Hermite), and each class's centroid is the mean of its members.
  ASSERT_TRUE(j.contains("cluster"));
  const auto& cl = j["cluster"];
  const std::vector<int> ctrl = cl["control_points"], labels = cl["labels"];
  const int sp = cl["samples_per_frame"];
  ASSERT_EQ(labels.size(), ctrl.size());
  ASSERT_GE(ctrl.size(), 4u);
  EXPECT_EQ(cl["keys"].size(), 4u);
  ASSERT_EQ(cl["spline"].size(), 2u);
  ASSERT_EQ(cl["spline"][0].size(), static_cast<size_t>(39 * sp + 1));
  for (int f : ctrl)
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(cl["spline"][k][f * sp].get<double>(), model_.trajectories(f, k), 1e-9)
          << "frame " << f;
  for (size_t cls = 0; cls < cl["centroids"][0].size(); ++cls) {
    double sum = 0;
    int members = 0;
    for (size_t i = 0; i < ctrl.size(); ++i)
      if (labels[i] == static_cast<int>(cls)) sum += model_.trajectories(ctrl[i], 0), ++members;
    ASSERT_GT(members, 0);
    EXPECT_NEAR(cl["centroids"][0][cls].get<double>(), sum / members, 1e-9);
  }
  // One <svg class="plot"> per plot the page announces (energy, 4 PCs, key
  // plane, fig. 5.5's two, 2 mean cycles, cycle plane).
  const int plots = Count(*html, "<svg class=\"plot\"");
  EXPECT_EQ(plots, 1 + c + 1 + 2 + 3);
  EXPECT_NE(html->find("data-plots=\"" + std::to_string(plots) + "\""), std::string::npos);
}

TEST_F(Report, GivenKeysAndBadKeys) {
  ReportOptions o;
  o.model = model_path_;
  o.keys = {0, 7, 13};
  Result<ReportData> d = BuildReportData(o);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->keys, (std::vector<int>{0, 7, 13}));
  o.keys = {3, 40};
  Result<ReportData> bad = BuildReportData(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("key 40"), std::string::npos);
  o.model = dir_ + "/missing.json";
  EXPECT_FALSE(BuildReportData(o).ok());
}

// Opens the page in headless Chromium: the page's script sets the title to
// "ok" only when every plot has a curve and a non-empty box and every image
// decoded; console errors are logged to stderr and must not appear.
TEST_F(Report, RendersInHeadlessChromium) {
  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium))
    GTEST_SKIP() << "SKIPPED: " << chromium << " not installed (apt-get install chromium)";
  ReportOptions o;
  o.model = model_path_;
  o.out = dir_ + "/report.html";
  ASSERT_TRUE(RunReport(o).ok());
  const std::string profile = dir_ + "/chromium-profile";
  fs::remove_all(profile);
  const std::string flags =
      std::string(chromium) +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --enable-logging=stderr --v=0 --virtual-time-budget=5000 --user-data-dir=" +
      profile;
  const std::string dom = dir_ + "/dom.html", shot = dir_ + "/shot.png", log = dir_ + "/log.txt";
  ASSERT_EQ(std::system(("timeout 120 " + flags + " --dump-dom file://" + o.out + " > " + dom +
                         " 2> " + log)
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("timeout 120 " + flags + " --window-size=1000,3000 --screenshot=" + shot +
                         " file://" + o.out + " >> " + log + " 2>&1")
                            .c_str()),
            0);
  Result<std::string> text = ReadFile(dom), errors = ReadFile(log);
  ASSERT_TRUE(text.ok() && errors.ok());
  EXPECT_NE(text->find("<title>ok</title>"), std::string::npos)
      << text->substr(0, std::min<size_t>(400, text->size()));
  EXPECT_EQ(errors->find("Uncaught"), std::string::npos) << *errors;
  EXPECT_EQ(errors->find(":CONSOLE("), std::string::npos) << *errors;
  EXPECT_GT(fs::file_size(shot), 10000u);
}

}  // namespace
}  // namespace keyanim
