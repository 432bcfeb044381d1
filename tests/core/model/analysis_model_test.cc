#include "keyanim/model/analysis_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "keyanim/video/image.h"
#include "test_data.h"

namespace keyanim {
namespace {

// A disc moving on a circle: a smooth periodic silhouette sequence.
Eigen::MatrixXd MovingDisc(int n, int w, int h) {
  Eigen::MatrixXd f(n, w * h);
  for (int i = 0; i < n; ++i) {
    const double cx = w / 2.0 + 4 * std::cos(2 * M_PI * i / n),
                 cy = h / 2.0 + 3 * std::sin(2 * M_PI * i / n);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double d = std::hypot(x - cx, y - cy);
        f(i, y * w + x) = 1.0 / (1.0 + std::exp(2.0 * (d - 5.0)));
      }
  }
  return f;
}

TEST(AnalysisModel, SaveLoadRoundTrip) {
  auto m = AnalyzeFrames(MovingDisc(20, 24, 16), 24, 16, {});
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_TRUE(m->Validate().ok());
  EXPECT_GE(m->energy_kept, 0.95);
  EXPECT_GT(m->filter_total_energy_kept, 0.5);
  EXPECT_LE(m->filter_total_energy_kept, 1.0);
  const std::string dir = testing::TempDir("analysis_model");
  ASSERT_TRUE(SaveAnalysisModel(dir + "/m.json", *m).ok());
  EXPECT_TRUE(std::filesystem::exists(dir + "/m.bin"));
  auto back = LoadAnalysisModel(dir + "/m.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->num_components(), m->num_components());
  EXPECT_TRUE(back->components.isApprox(m->components, 0));
  EXPECT_TRUE(back->filtered_trajectories.isApprox(m->filtered_trajectories, 0));
  EXPECT_TRUE(back->mean_image.isApprox(m->mean_image, 0));
  EXPECT_EQ(back->width, 24);
  // Truncated arrays file: DataLoss naming the .bin.
  std::filesystem::resize_file(dir + "/m.bin", 100);
  auto bad = LoadAnalysisModel(dir + "/m.json");
  EXPECT_EQ(bad.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(bad.status().message().find("m.bin: truncated"), std::string::npos)
      << bad.status().message();
  std::ofstream(dir + "/x.json") << "{\"format\": \"other\"}";
  EXPECT_EQ(LoadAnalysisModel(dir + "/x.json").status().code(), StatusCode::kDataLoss);
}

TEST(AnalysisModel, FolderOfPngs) {
  const std::string dir = testing::TempDir("analysis_folder");
  std::filesystem::create_directories(dir + "/silhouettes");
  const Eigen::MatrixXd f = MovingDisc(8, 24, 16);
  for (int i = 0; i < 8; ++i) {
    Image im = Image::Zeros(24, 16, 1);
    for (int k = 0; k < 24 * 16; ++k) im.data[k] = static_cast<uint8_t>(std::lround(255 * f(i, k)));
    char name[32];
    std::snprintf(name, sizeof(name), "/silhouettes/%04d.png", i);
    ASSERT_TRUE(WriteImage(dir + name, im).ok());
  }
  auto m = AnalyzeSilhouetteFolder(dir, {});
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->num_frames, 8);
  EXPECT_EQ(m->frame_files.front(), "0000.png");
  EXPECT_NEAR(m->mean_image(0), f.col(0).mean(), 1.0 / 255);
  Image odd = Image::Zeros(10, 10, 1);
  ASSERT_TRUE(WriteImage(dir + "/silhouettes/0009.png", odd).ok());
  auto bad = AnalyzeSilhouetteFolder(dir, {});
  EXPECT_NE(bad.status().message().find("0009.png: silhouette is 10x10"), std::string::npos)
      << bad.status().message();
  EXPECT_EQ(AnalyzeSilhouetteFolder(dir + "/nope", {}).status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace keyanim
