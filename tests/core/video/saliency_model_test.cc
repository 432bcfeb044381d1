// The learned model's failure modes give one line naming the file and the
// setup command; with the model installed (scripts/setup_learned.sh) its map
// has the contract's shape and range.
#include "video/saliency_model.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_data.h"

namespace keyanim {
namespace {

// A valid ONNX graph of the wrong shape: Identity on 1x3x64x64, written by
//   onnx.helper.make_model(make_graph([make_node("Identity", ["x"], ["y"])],
//   "g", [x], [y]), opset 13, ir_version 7)  with x, y float [1, 3, 64, 64].
constexpr unsigned char kIdentityModel[] = {
    0x08, 0x07, 0x3a, 0x4f, 0x0a, 0x10, 0x0a, 0x01, 0x78, 0x12, 0x01, 0x79, 0x22, 0x08, 0x49,
    0x64, 0x65, 0x6e, 0x74, 0x69, 0x74, 0x79, 0x12, 0x01, 0x67, 0x5a, 0x1b, 0x0a, 0x01, 0x78,
    0x12, 0x16, 0x0a, 0x14, 0x08, 0x01, 0x12, 0x10, 0x0a, 0x02, 0x08, 0x01, 0x0a, 0x02, 0x08,
    0x03, 0x0a, 0x02, 0x08, 0x40, 0x0a, 0x02, 0x08, 0x40, 0x62, 0x1b, 0x0a, 0x01, 0x79, 0x12,
    0x16, 0x0a, 0x14, 0x08, 0x01, 0x12, 0x10, 0x0a, 0x02, 0x08, 0x01, 0x0a, 0x02, 0x08, 0x03,
    0x0a, 0x02, 0x08, 0x40, 0x0a, 0x02, 0x08, 0x40, 0x42, 0x04, 0x0a, 0x00, 0x10, 0x0d};

std::string WriteFile(const std::string& path, const void* data, size_t n) {
  std::ofstream(path, std::ios::binary).write(static_cast<const char*>(data), n);
  return path;
}

Image Grey(int w, int h) {
  Image im = Image::Zeros(w, h, 3);
  for (size_t i = 0; i < im.data.size(); ++i) im.data[i] = static_cast<uint8_t>(i * 7);
  return im;
}

TEST(SaliencyModel, MissingModelNamesTheSetupScript) {
  const std::string path = testing::TempDir("missing") + "/isnet.onnx";
  Result<std::unique_ptr<SaliencyModel>> m = SaliencyModel::Load(path, 0);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(m.status().message(), path + ": no learned model; run scripts/setup_learned.sh");
}

TEST(SaliencyModel, CorruptModelIsOneLine) {
  const char junk[] = "this is not an ONNX graph, only 48 bytes of text";
  const std::string path =
      WriteFile(testing::TempDir("corrupt") + "/isnet.onnx", junk, sizeof(junk));
  Result<std::unique_ptr<SaliencyModel>> m = SaliencyModel::Load(path, 0);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(m.status().message(),
            path + ": not a model OpenCV can read; run scripts/setup_learned.sh");
}

TEST(SaliencyModel, WrongShapeIsOneLine) {
  const std::string path = WriteFile(testing::TempDir("shape") + "/identity.onnx", kIdentityModel,
                                     sizeof(kIdentityModel));
  Result<std::unique_ptr<SaliencyModel>> m = SaliencyModel::Load(path, 1);
  ASSERT_TRUE(m.ok()) << m.status().message();  // a valid graph: the shape shows when it runs
  Result<Image> map = (*m)->Run(Grey(80, 50), 64, 64);
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(map.status().message(), path +
                                        ": model output is 1x3x64x64, expected 1x1x64x64; run "
                                        "scripts/setup_learned.sh");
  // An input the graph cannot take fails as one line too.
  Result<Image> other = (*m)->Run(Grey(80, 50), 128, 64);
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.status().message().find('\n'), std::string::npos) << other.status().message();
  EXPECT_NE(other.status().message().find(path + ": "), std::string::npos);
}

TEST(SaliencyModel, InputSizeMustBeAMultipleOf64) {
  const std::string path = WriteFile(testing::TempDir("size") + "/identity.onnx", kIdentityModel,
                                     sizeof(kIdentityModel));
  Result<std::unique_ptr<SaliencyModel>> m = SaliencyModel::Load(path, 1);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ((*m)->Run(Grey(80, 50), 100, 64).status().code(), StatusCode::kInvalidArgument);
}

TEST(SaliencyModel, InstalledModelMapsAtTheInputSize) {
  const std::string path = DefaultSaliencyModelPath();
  if (!std::ifstream(path)) GTEST_SKIP() << path << " absent: run scripts/setup_learned.sh";
  Result<std::unique_ptr<SaliencyModel>> m = SaliencyModel::Load(path, 0);
  ASSERT_TRUE(m.ok()) << m.status().message();
  Result<Image> map = (*m)->Run(Grey(200, 120), 192, 128);
  ASSERT_TRUE(map.ok()) << map.status().message();
  EXPECT_EQ(map->width, 192);
  EXPECT_EQ(map->height, 128);
  EXPECT_EQ(map->channels, 1);
  // Min-max normalised: the range is exactly 0..255.
  uint8_t lo = 255, hi = 0;
  for (uint8_t v : map->data) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 255);
}

}  // namespace
}  // namespace keyanim
