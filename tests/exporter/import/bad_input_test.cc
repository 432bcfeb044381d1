// Bad input: each case is generated from the real rigs (or written by hand) and
// must give a non-OK Result whose one-line message names the file and the
// problem; nothing may crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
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

// A glb whose first buffer is an object without byteLength: the container
// check must look the key up, not index a missing one (undefined in a
// release build), and the file still fails as an import, naming it.
TEST(BadInputTest, GlbBufferWithoutByteLength) {
  std::string json = R"({"asset":{"version":"2.0"},"buffers":[{}]})";
  while (json.size() % 4) json += ' ';
  const std::string bin(12, '\0');
  auto u32 = [](std::string* out, uint32_t v) { out->append(reinterpret_cast<char*>(&v), 4); };
  std::string glb = "glTF";
  u32(&glb, 2);
  u32(&glb, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(&glb, static_cast<uint32_t>(json.size()));
  glb += "JSON" + json;
  u32(&glb, static_cast<uint32_t>(bin.size()));
  glb += std::string("BIN\0", 4) + bin;
  const std::string path = TempDir("bad_buffer_keys") + "/no_byte_length.glb";
  WriteBytes(path, std::vector<char>(glb.begin(), glb.end()));
  ExpectError(path, "cannot read as glb");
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

// A zero quaternion is no rotation: the first rotation key of the first
// rotation channel set to (0, 0, 0, 0) must be refused, naming the key.
TEST(BadInputTest, ZeroQuaternionKeyIsRefused) {
  KEYANIM_REQUIRE_DATA(kHorse);
  const std::vector<char> bytes = ReadBytes(DataPath(kHorse));
  uint32_t json_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  const auto doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_len);
  const auto& anim = doc["animations"][0];
  int output = -1;
  for (const auto& ch : anim["channels"])
    if (ch["target"]["path"] == "rotation") {
      output = anim["samplers"][ch["sampler"].get<int>()]["output"];
      break;
    }
  ASSERT_GE(output, 0);
  const std::string dir = TempDir("bad_zero_quat");
  const std::string path = dir + "/zero_quat.glb";
  PatchGlbFloat(DataPath(kHorse), path, output, 0);
  for (int e = 1; e < 4; ++e) PatchGlbFloat(path, path, output, e);
  // PatchGlbFloat writes NaN; zero the same four floats instead.
  std::vector<char> patched = ReadBytes(path);
  const float nan = std::numeric_limits<float>::quiet_NaN(), zero = 0.0f;
  for (size_t i = 0; i + 4 <= patched.size(); i += 4)
    if (std::memcmp(patched.data() + i, &nan, 4) == 0) std::memcpy(patched.data() + i, &zero, 4);
  WriteBytes(path, patched);
  ExpectError(path, "rotation key 0 is a zero (or non-finite) quaternion");
}

// The same glb with its JSON chunk rewritten by `edit` (the chunk re-padded).
void RewriteGlbJson(const std::string& src, const std::string& dst,
                    const std::function<void(nlohmann::json*)>& edit) {
  const std::vector<char> bytes = ReadBytes(src);
  uint32_t json_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  auto doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_len);
  edit(&doc);
  std::string json = doc.dump();
  while (json.size() % 4) json += ' ';
  std::vector<char> out(bytes.begin(), bytes.begin() + 12);
  const uint32_t len = static_cast<uint32_t>(json.size()), type = 0x4E4F534A;  // "JSON"
  out.insert(out.end(), reinterpret_cast<const char*>(&len),
             reinterpret_cast<const char*>(&len) + 4);
  out.insert(out.end(), reinterpret_cast<const char*>(&type),
             reinterpret_cast<const char*>(&type) + 4);
  out.insert(out.end(), json.begin(), json.end());
  out.insert(out.end(), bytes.begin() + 20 + json_len, bytes.end());
  const uint32_t total = static_cast<uint32_t>(out.size());
  std::memcpy(out.data() + 8, &total, 4);
  WriteBytes(dst, out);
}

TEST(BadInputTest, ZeroScaleJointIsRefused) {
  KEYANIM_REQUIRE_DATA(kHorse);
  const std::string path = TempDir("bad_zero_scale") + "/zero_scale.glb";
  std::string joint;
  RewriteGlbJson(DataPath(kHorse), path, [&](nlohmann::json* doc) {
    auto& node = (*doc)["nodes"][(*doc)["skins"][0]["joints"][1].get<int>()];
    joint = node["name"];
    node["scale"] = {0.0, 0.0, 0.0};
  });
  ExpectError(path, "joint '" + joint + "' has a zero (or non-finite) scale in its rest transform");
}

// One corrupt byte in an FBX array header (a KeyValueFloat curve's element
// count made ~2^30): Assimp would allocate and fill gigabytes; the pre-scan
// refuses the file at once, naming the byte.
TEST(BadInputTest, FbxArrayCountBeyondItsDataIsRefused) {
  KEYANIM_REQUIRE_DATA("fbx/fox.fbx");
  std::vector<char> bytes = ReadBytes(DataPath("fbx/fox.fbx"));
  const std::string key = "KeyValueFloat";
  auto it = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  ASSERT_NE(it, bytes.end());
  const size_t type = static_cast<size_t>(it - bytes.begin()) + key.size();
  ASSERT_EQ(bytes[type], 'f');  // a float array: u32 count, u32 encoding, u32 bytes
  bytes[type + 4] = 0x40;       // the count's top byte
  const std::string path = TempDir("bad_fbx_count") + "/huge_curve.fbx";
  WriteBytes(path, bytes);
  const auto start = std::chrono::steady_clock::now();
  ExpectError(path, "corrupt FBX at byte " + std::to_string(type + 1) + ": array of ");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

// fox.fbx with the first key of its 4th raw KeyValueFloat curve made 1e30
// (a rotation curve, in degrees): Assimp's FBX converter inserts a key every
// 180 degrees of a rotation step and never returns, its memory growing (~25
// MB/s). The import runs in a bounded child: past the time or memory limit it
// fails with one line naming the file, and the host lives on.
std::string WriteStallingFbx(const std::string& path) {
  std::vector<char> bytes = ReadBytes(DataPath("fbx/fox.fbx"));
  const std::string key = "KeyValueFloat";
  int raw = 0;
  for (auto it = bytes.begin();
       (it = std::search(it, bytes.end(), key.begin(), key.end())) != bytes.end(); ++it) {
    const size_t type = static_cast<size_t>(it - bytes.begin()) + key.size();
    uint32_t encoding;
    std::memcpy(&encoding, bytes.data() + type + 5, 4);
    if (bytes[type] != 'f' || encoding != 0 || ++raw < 4) continue;
    const float huge = 1e30f;
    std::memcpy(bytes.data() + type + 13, &huge, 4);
    WriteBytes(path, bytes);
    return path;
  }
  ADD_FAILURE() << "fox.fbx has fewer than 4 raw KeyValueFloat arrays";
  return path;
}

TEST(BadInputTest, StallingFbxImportIsStoppedByTheTimeLimit) {
  KEYANIM_REQUIRE_DATA("fbx/fox.fbx");
  const std::string path = WriteStallingFbx(TempDir("bad_fbx_stall") + "/stall.fbx");
  RigImportOptions o;
  o.timeout_s = 3;
  o.memory_mib = 8192;
  const auto start = std::chrono::steady_clock::now();
  ExpectError(path, "import stopped after 3 s", o);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 8.0);
}

TEST(BadInputTest, StallingFbxImportIsStoppedByTheMemoryLimit) {
  KEYANIM_REQUIRE_DATA("fbx/fox.fbx");
  const std::string path = WriteStallingFbx(TempDir("bad_fbx_memory") + "/stall.fbx");
  RigImportOptions o;
  o.timeout_s = 60;
  o.memory_mib = 150;
  ExpectError(path, "import needs more than 150 MiB of memory", o);
}

// Every real FBX passes the pre-scan (it must not refuse a good file).
TEST(BadInputTest, FbxPreScanAcceptsTheSharedRigs) {
  for (const char* name : {"fox", "deer", "wolf"}) {
    const std::string rel = std::string("fbx/") + name + ".fbx";
    KEYANIM_REQUIRE_DATA(rel);
    const auto rig = ImportRig(DataPath(rel));
    EXPECT_TRUE(rig.ok()) << rig.status().message();
  }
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
