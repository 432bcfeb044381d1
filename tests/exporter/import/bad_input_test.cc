// Bad input: each case is generated from the real rigs (or written by hand) and
// must give a non-OK Result whose one-line message names the file and the
// problem; nothing may crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

#include "import_support.h"
#include "keyanim/exporter/rig_import.h"
#include "test_data.h"

namespace keyanim {
namespace {

using testing::DataPath;
using testing::ReadBytes;
using testing::TempDir;
using testing::WriteBytes;

const char kHorse[] = "rigs/horse_breed/horse_breed.glb";

void ExpectError(const std::string& path, const std::string& problem,
                 const RigImportOptions& options = {}) {
  const auto rig = ImportRig(path, options);
  ASSERT_FALSE(rig.ok()) << path << " imported";
  const std::string& m = rig.status().message();
  std::cout << "[error] " << m << std::endl;
  EXPECT_EQ(m.rfind(path, 0), 0u) << "message does not start with the file: " << m;
  EXPECT_NE(m.find(problem), std::string::npos) << "message lacks '" << problem << "': " << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << "message is not one line: " << m;
}

TEST(BadInputTest, MissingFileAndDirectory) {
  const std::string dir = TempDir("bad_missing");
  ExpectError(dir + "/no_such_rig.glb", "no such file");
  ExpectError(dir, "directory");
}

TEST(BadInputTest, FilesThatAreNotModels) {
  const std::string dir = TempDir("bad_not_model");
  std::ofstream(dir + "/notes.glb") << "this is a text file, not a rig\n";
  ExpectError(dir + "/notes.glb", "not a model");
  std::ofstream(dir + "/empty.glb");
  ExpectError(dir + "/empty.glb", "empty");
  KEYANIM_REQUIRE_DATA("rigs/horse/preview.png");
  WriteBytes(dir + "/picture.glb", ReadBytes(DataPath("rigs/horse/preview.png")));
  ExpectError(dir + "/picture.glb", "not a model");
  WriteBytes(dir + "/picture.fbx", ReadBytes(DataPath("rigs/horse/preview.png")));
  ExpectError(dir + "/picture.fbx", "not a model");
}

// A valid glTF 2.0 file with one triangle and no skin.
std::string WriteSkinlessGltf(const std::string& path) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string raw(reinterpret_cast<const char*>(positions), sizeof(positions));
  static const char kB64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i < raw.size(); i += 3) {
    uint32_t v = static_cast<uint8_t>(raw[i]) << 16;
    if (i + 1 < raw.size()) v |= static_cast<uint8_t>(raw[i + 1]) << 8;
    if (i + 2 < raw.size()) v |= static_cast<uint8_t>(raw[i + 2]);
    b64 += kB64[(v >> 18) & 63];
    b64 += kB64[(v >> 12) & 63];
    b64 += i + 1 < raw.size() ? kB64[(v >> 6) & 63] : '=';
    b64 += i + 2 < raw.size() ? kB64[v & 63] : '=';
  }
  nlohmann::json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"name", "triangle"}, {"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"buffers",
       {{{"byteLength", raw.size()}, {"uri", "data:application/octet-stream;base64," + b64}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", raw.size()}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}}}}}};
  std::ofstream(path) << doc.dump();
  return path;
}

TEST(BadInputTest, ModelWithoutSkin) {
  const std::string dir = TempDir("bad_no_skin");
  const std::string path = WriteSkinlessGltf(dir + "/triangle.gltf");
  ExpectError(path, "no skin");
}

TEST(BadInputTest, TruncatedGlbAtSeveralOffsets) {
  KEYANIM_REQUIRE_DATA(kHorse);
  const std::vector<char> bytes = ReadBytes(DataPath(kHorse));
  ASSERT_GT(bytes.size(), 1000u);
  const std::string dir = TempDir("bad_truncated");
  for (size_t cut :
       {size_t{5}, size_t{12}, size_t{20}, size_t{100}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string path = dir + "/cut_" + std::to_string(cut) + ".glb";
    WriteBytes(path, std::vector<char>(bytes.begin(), bytes.begin() + cut));
    ExpectError(path, "truncated");
  }
  // A glb whose header length was patched to match, but whose JSON chunk runs
  // past the end.
  std::vector<char> half(bytes.begin(), bytes.begin() + 100);
  const uint32_t len = 100;
  std::memcpy(half.data() + 8, &len, 4);
  WriteBytes(dir + "/short_json.glb", half);
  ExpectError(dir + "/short_json.glb", "truncated");
}

TEST(BadInputTest, TruncatedFbxAndCollada) {
  KEYANIM_REQUIRE_DATA("fbx/fox.fbx");
  KEYANIM_REQUIRE_DATA("dae/fox.dae");
  const std::string dir = TempDir("bad_truncated_dcc");
  for (const std::string& name : {std::string("fbx/fox.fbx"), std::string("dae/fox.dae")}) {
    const std::vector<char> bytes = ReadBytes(DataPath(name));
    const std::string path = dir + "/half_" + std::filesystem::path(name).filename().string();
    WriteBytes(path, std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2));
    const auto rig = ImportRig(path);
    ASSERT_FALSE(rig.ok()) << path;
    std::cout << "[error] " << rig.status().message() << std::endl;
    EXPECT_EQ(rig.status().message().rfind(path, 0), 0u) << rig.status().message();
  }
}

// Writes a NaN over the float `element` of accessor `accessor` in a copy of
// the glb (in its BIN chunk).
std::string PatchGlbFloat(const std::string& src, const std::string& dst, int accessor,
                          int element) {
  std::vector<char> bytes = ReadBytes(src);
  uint32_t json_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  const auto doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_len);
  const auto& acc = doc["accessors"][accessor];
  const auto& view = doc["bufferViews"][acc["bufferView"].get<int>()];
  const size_t bin = 20 + json_len + 8;
  const size_t offset = bin + view.value("byteOffset", 0) + acc.value("byteOffset", 0) +
                        4 * static_cast<size_t>(element);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + offset, &nan, 4);
  WriteBytes(dst, bytes);
  return dst;
}

TEST(BadInputTest, NanInInverseBindMatrixOrAnimationKey) {
  KEYANIM_REQUIRE_DATA(kHorse);
  const std::vector<char> bytes = ReadBytes(DataPath(kHorse));
  uint32_t json_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  const auto doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_len);
  const std::string dir = TempDir("bad_nan");
  // Joint 1's inverse bind matrix, translation x (column-major element 12).
  const int ibm = doc["skins"][0]["inverseBindMatrices"];
  ExpectError(PatchGlbFloat(DataPath(kHorse), dir + "/nan_bind.glb", ibm, 16 + 12), "non-finite");
  // The first rotation key of the first animation's first channel.
  const auto& anim = doc["animations"][0];
  const int sampler = anim["channels"][0]["sampler"];
  const int output = anim["samplers"][sampler]["output"];
  ExpectError(PatchGlbFloat(DataPath(kHorse), dir + "/nan_key.glb", output, 0), "non-finite");
}

TEST(InfluenceTest, MaxInfluencesKeepsTheStrongestWithAWarning) {
  KEYANIM_REQUIRE_DATA(kHorse);
  auto full = ImportRig(DataPath(kHorse));
  ASSERT_TRUE(full.ok()) << full.status().message();
  size_t most = 0;
  for (const auto& v : full->meshes[0].influences) most = std::max(most, v.size());
  ASSERT_GT(most, 1u) << "the rig needs vertices with several influences for this test";
  RigImportOptions options;
  options.max_influences = 1;
  RigImportReport report;
  auto limited = ImportRig(DataPath(kHorse), options, &report);
  ASSERT_TRUE(limited.ok()) << limited.status().message();
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("influences"), std::string::npos) << report.warnings[0];
  const auto& a = full->meshes[0].influences;
  const auto& b = limited->meshes[0].influences;
  ASSERT_EQ(a.size(), b.size());
  for (size_t v = 0; v < a.size(); ++v) {
    ASSERT_EQ(b[v].size(), 1u);
    EXPECT_EQ(b[v][0].joint, a[v][0].joint);  // the strongest
    EXPECT_DOUBLE_EQ(b[v][0].weight, 1.0);
  }
  // Default import keeps all, normalised and sorted.
  for (const auto& v : a) {
    double sum = 0.0;
    for (size_t i = 0; i < v.size(); ++i) {
      sum += v[i].weight;
      if (i > 0) {
        EXPECT_GE(v[i - 1].weight, v[i].weight);
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace keyanim
