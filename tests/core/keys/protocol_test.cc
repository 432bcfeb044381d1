// The study's protocol (chapter 4.3) on horse_breed_gallop_plate: 12 frames
// spread over one gallop cycle, like Muybridge's cat. Silhouettes are the exact
// masks, cropped (one box for the clip), halved, binarised and blurred here;
// the reference poses are the ground truth's XYZ Euler angles (degrees) of every
// joint at each frame's anim_frame. Prints the figures the issue asks for.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "keyanim/keys/cluster.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/spline.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/model/key_model.h"
#include "test_data.h"

namespace keyanim {
namespace {

const char* kClip = "clips/horse_breed_gallop_plate";

// n x p silhouettes from the exact masks.
Eigen::MatrixXd PlateSilhouettes(int* w, int* h) {
  std::vector<cv::Mat> masks;
  cv::Rect box;
  for (int i = 0; i < 12; ++i) {
    char name[64];
    std::snprintf(name, sizeof(name), "/masks/%04d.png", i);
    cv::Mat m = cv::imread(testing::DataPath(kClip) + name, cv::IMREAD_GRAYSCALE);
    EXPECT_FALSE(m.empty()) << name;
    const cv::Rect b = cv::boundingRect(m > 127);
    box = i ? (box | b) : b;
    masks.push_back(m);
  }
  box = cv::Rect(box.x - 4, box.y - 4, box.width + 8, box.height + 8) & cv::Rect(0, 0, 320, 180);
  Eigen::MatrixXd x;
  for (int i = 0; i < 12; ++i) {
    cv::Mat crop, small, bin, blur;
    masks[i](box).copyTo(crop);
    cv::resize(crop, small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    cv::threshold(small, bin, 127, 255, cv::THRESH_BINARY);
    cv::GaussianBlur(bin, blur, cv::Size(0, 0), 1.5);
    if (i == 0) x.resize(12, blur.total()), *w = blur.cols, *h = blur.rows;
    for (int k = 0; k < static_cast<int>(blur.total()); ++k) x(i, k) = blur.data[k] / 255.0;
  }
  return x;
}

// 12 x (3 · joints): euler_x/y/z_deg of each joint at the clip's anim frames,
// unwrapped over the frames (the CSV's angles are not).
Eigen::MatrixXd PlateReference() {
  std::ifstream cj(testing::DataPath(kClip) + "/clip.json");
  const nlohmann::json clip = nlohmann::json::parse(cj);
  std::ifstream gt(testing::DataPath("rigs/horse_breed/gallop.gt.csv"));
  std::string line;
  std::getline(gt, line);
  std::map<int, std::map<int, std::array<double, 3>>> by_frame;  // frame -> joint -> euler
  int joints = 0;
  while (std::getline(gt, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    std::string s;
    while (std::getline(ss, s, ',')) f.push_back(s);
    const int frame = std::stoi(f[0]), joint = std::stoi(f[2]);
    by_frame[frame][joint] = {std::stod(f[9]), std::stod(f[10]), std::stod(f[11])};
    joints = std::max(joints, joint + 1);
  }
  Eigen::MatrixXd y(12, 3 * joints);
  for (int i = 0; i < 12; ++i) {
    const int af = clip["records"][i]["anim_frame"];
    for (int j = 0; j < joints; ++j)
      for (int c = 0; c < 3; ++c) y(i, 3 * j + c) = by_frame.at(af).at(j)[c];
  }
  for (int i = 1; i < 12; ++i)
    for (int c = 0; c < y.cols(); ++c)
      y(i, c) -= 360.0 * std::round((y(i, c) - y(i - 1, c)) / 360.0);
  return y;
}

double ErrorAt(const Eigen::MatrixXd& p, const Eigen::MatrixXd& y, const std::vector<int>& keys,
               KeyModelVariant v) {
  KeyModelOptions o;
  o.variant = v;
  auto r = PredictPoses(p, keys, SelectRows(y, keys), o);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? PoseError(r->poses, y).value() : INFINITY;
}

struct Protocol {
  AnalysisModel model;
  Eigen::MatrixXd y;
};

Protocol Load(bool filter) {
  int w = 0, h = 0;
  const Eigen::MatrixXd x = PlateSilhouettes(&w, &h);
  AnalysisOptions ao;
  ao.fourier_filter = filter;
  ao.pca.min_components = 8;  // linear models up to 8 keys need 8 components
  auto m = AnalyzeFrames(x, w, h, ao);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return {*m, PlateReference()};
}

TEST(Protocol, HorseBreedGallopPlate) {
  KEYANIM_REQUIRE_DATA(kClip);
  KEYANIM_REQUIRE_DATA("rigs/horse_breed/gallop.gt.csv");
  for (bool filter : {false, true}) {
    const Protocol pr = Load(filter);
    const Eigen::MatrixXd& p = pr.model.KeyProjections(filter);
    std::printf(
        "\n== %s trajectories: %d components for %.3f energy (95%% needs %d), filter r = %.3f\n",
        filter ? "filtered" : "raw", pr.model.num_components(), pr.model.energy_kept,
        [&] {
          int k = 0;
          while (pr.model.energy_curve(k) < 0.95) ++k;
          return k + 1;
        }(),
        pr.model.filter_total_energy_kept);
    double best_opt[2] = {0, 0};
    for (auto v : {KeyModelVariant::kLinear, KeyModelVariant::kAffine}) {
      ExhaustiveSearchOptions eo;
      eo.model.variant = v;
      auto opt = SearchAllCombinations(p, pr.y, 4, eo);
      ASSERT_TRUE(opt.ok()) << opt.status().message();
      ConditionSearchOptions co;
      co.model.variant = v;
      auto cond = SelectKeysByCondition(p, 4, co);
      ASSERT_TRUE(cond.ok()) << cond.status().message();
      const double e_opt = opt->stats.min, e_cond = ErrorAt(p, pr.y, cond->keys, v);
      best_opt[v == KeyModelVariant::kAffine] = e_opt;
      std::printf(
          "%s, 4 keys: optimal %s err %.1f | condition %s (cond %.3f) err %.1f = %.3fx | "
          "mean %.1f worst %.1f\n",
          KeyModelVariantName(v), FormatKeys(opt->best_by_error[0].keys).c_str(), e_opt,
          FormatKeys(cond->keys).c_str(), cond->condition, e_cond, e_cond / e_opt, opt->stats.mean,
          opt->stats.max);
      EXPECT_EQ(cond->keys, opt->best_by_condition[0].keys);  // two searches, one minimum
      if (!filter) {
        EXPECT_LE(e_cond, 1.15 * e_opt) << KeyModelVariantName(v);
      }
      for (int nc = 1; nc <= 6; ++nc) {
        if (v == KeyModelVariant::kLinear && nc > p.cols()) continue;
        auto all = SearchAllCombinations(p, pr.y, nc, eo);
        auto sp = SelectKeysBySpline(p, nc, {});
        ASSERT_TRUE(all.ok() && sp.ok());
        KeyModelOptions ko;
        ko.variant = v;
        auto pred = PredictPoses(p, sp->keys, SelectRows(pr.y, sp->keys), ko);
        const double e_sp = pred.ok() ? PoseError(pred->poses, pr.y).value() : INFINITY;
        std::printf("  %s nc=%d: optimal %.1f, spline %s %.1f = %.3fx%s\n", KeyModelVariantName(v),
                    nc, all->stats.min, FormatKeys(sp->keys).c_str(), e_sp, e_sp / all->stats.min,
                    pred.ok() ? "" : " (singular)");
      }
    }
    std::printf("affine / linear at their own optimal keys: %.3f\n", best_opt[1] / best_opt[0]);
    if (!filter) {
      EXPECT_LE(best_opt[1], 0.75 * best_opt[0]);
    }
  }
}

}  // namespace
}  // namespace keyanim
