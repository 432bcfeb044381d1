// The file-based commands (`keyanim rig info`, `keys`, ...) through the
// registry: the same Command classes the batch host's argv subcommands run,
// here called with Maya-style text through Execute() on a SceneHost.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/condition.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/registry.h"
#include "keyanim/plugin/commands.h"
#include "test_data.h"

namespace keyanim::plugin {
namespace {

namespace fs = std::filesystem;

std::string HorseGlb() { return testing::AssetsDir() + "/rigs/horse_breed/horse_breed.glb"; }
std::string PlateClip() {
  return testing::AssetsDir() + "/clips/horse_breed_gallop_plate/clip.mp4";
}

// "... keys (0-based frames): 0 3 7 10\n..." -> {0, 3, 7, 10}; empty if absent.
std::vector<int> KeysLine(const std::string& text) {
  const std::string tag = "keys (0-based frames):";
  const size_t at = text.find(tag);
  if (at == std::string::npos) return {};
  std::istringstream line(text.substr(at + tag.size(), text.find('\n', at) - at - tag.size()));
  std::vector<int> keys;
  for (int k; line >> k;) keys.push_back(k);
  return keys;
}

// stdout of the keyanim binary (the argv host), or "" when it fails.
std::string RunBinary(const std::string& arguments) {
  const std::string command = std::string(KEYANIM_BINARY) + " " + arguments + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 4096> buffer;
  for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0;)
    out.append(buffer.data(), n);
  return out;
}

class FileCommandsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(RegisterFileCommands(registry_).ok());
    host_.SetRegistry(&registry_);
    host_.SetQuiet(true);
  }
  // Runs one command line; the command's result, or the error message.
  Result<std::string> Run(const std::string& line) {
    Result<std::unique_ptr<Command>> done = Execute(registry_, host_, line);
    if (!done.ok()) return done.status();
    return (*done)->result();
  }

  Registry registry_;
  SceneHost host_;
};

TEST_F(FileCommandsTest, EverySubcommandIsAnArgvCommandThatIsNotUndoable) {
  const std::vector<std::string> names = {
      "rig info", "rig export", "silhouettes", "analyze", "keys",   "predict", "evaluate",
      "run",      "study",      "cycles",      "loop",    "report", "render"};
  for (const std::string& name : names) {
    const CommandEntry* entry = registry_.FindCommand(name);
    ASSERT_NE(entry, nullptr) << name;
    EXPECT_TRUE(entry->argv_subcommand) << name;
    ASSERT_NE(entry->syntax, nullptr) << name;
    EXPECT_FALSE(entry->syntax().description().empty()) << name;
    std::unique_ptr<Command> command = entry->create();
    ASSERT_NE(command, nullptr) << name;
    EXPECT_FALSE(command->IsUndoable()) << name;
  }
  // Nothing else: the scene commands register separately.
  // `view` is the viewer host's own (viewer/src/view_command.cc): the plugin has no window.
  EXPECT_EQ(registry_.FindCommand("view"), nullptr);
  for (const std::string& name : registry_.CommandNames()) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

// The argv host builds `keyanim keys --count,-n` etc. from these specs, so
// they must be what the CLI11 declarations were.
TEST_F(FileCommandsTest, SyntaxKeepsTheSubcommandsFlags) {
  const Syntax keys = registry_.FindCommand("keys")->syntax();
  ASSERT_EQ(keys.args().size(), 1u);
  EXPECT_EQ(keys.args()[0].name, "model");
  const FlagSpec* count = keys.FindFlag("count");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->short_name, "n");
  EXPECT_EQ(count->type, ArgType::kInt);
  EXPECT_EQ(count->default_value, "4");
  const FlagSpec* criterion = keys.FindFlag("criterion");
  ASSERT_NE(criterion, nullptr);
  EXPECT_EQ(criterion->choices,
            (std::vector<std::string>{"condition", "spline", "cluster", "optimal", "phase"}));
  EXPECT_EQ(criterion->default_value, "phase");
  EXPECT_EQ(keys.FindFlag("json")->type, ArgType::kBool);

  const Syntax exp = registry_.FindCommand("rig export")->syntax();
  EXPECT_EQ(exp.FindFlag("out")->short_name, "o");
  EXPECT_TRUE(exp.FindFlag("out")->required);
  EXPECT_EQ(exp.FindFlag("proxies")->default_value, "both");

  const Syntax analyze = registry_.FindCommand("analyze")->syntax();
  EXPECT_EQ(analyze.FindFlag("energy")->default_value, "0.95");
  EXPECT_EQ(analyze.FindFlag("min-components")->default_value, "0");

  const Syntax predict = registry_.FindCommand("predict")->syntax();
  EXPECT_EQ(predict.FindFlag("keys")->type, ArgType::kIntList);
  EXPECT_EQ(predict.FindFlag("variant")->default_value, "affine");
  EXPECT_EQ(predict.FindFlag("blend")->default_value, "quaternion");
  EXPECT_EQ(registry_.FindCommand("report")->syntax().FindFlag("keys")->type, ArgType::kIntList);

  const Syntax study = registry_.FindCommand("study")->syntax();
  EXPECT_EQ(study.FindFlag("sources")->type, ArgType::kStringList);
  EXPECT_EQ(study.FindFlag("sources")->default_value, "exact,own");
}

// --keys takes "3,17,40" or "3 17 40", as CLI11's delimiter(',') did.
TEST_F(FileCommandsTest, KeyListsParseCommaOrSpaceSeparated) {
  const Syntax predict = registry_.FindCommand("predict")->syntax();
  const std::vector<std::string> common = {"--poses", "p.csv", "--rig", "r.glb", "--out", "o"};
  for (const std::vector<std::string>& keys :
       {std::vector<std::string>{"m.json", "--keys", "3,17,40"},
        std::vector<std::string>{"m.json", "--keys", "3", "17", "40"}}) {
    std::vector<std::string> tokens = keys;
    tokens.insert(tokens.end(), common.begin(), common.end());
    Result<ArgDatabase> db = ParseArguments("predict", predict, tokens);
    ASSERT_TRUE(db.ok()) << db.status().message();
    EXPECT_EQ(db->GetIntList("keys"), (std::vector<int>{3, 17, 40}));
    EXPECT_EQ(db->Arg(0), "m.json");
    EXPECT_EQ(db->GetString("variant"), "affine");  // unset: the default
  }
}

TEST_F(FileCommandsTest, RigInfoJsonAgreesWithImportRig) {
  Result<std::string> json_text = Run("rig info \"" + HorseGlb() + "\" -json");
  ASSERT_TRUE(json_text.ok()) << json_text.status().message();
  const nlohmann::json info = nlohmann::json::parse(*json_text);

  RigImportOptions io;
  io.require_skin = false;  // what rig info reads with
  Result<Rig> rig = ImportRig(HorseGlb(), io);
  ASSERT_TRUE(rig.ok()) << rig.status().message();
  const Skeleton& sk = rig->skeleton;
  EXPECT_EQ(info["schema_version"], 1);
  EXPECT_EQ(info["format"], rig->source_format);
  ASSERT_EQ(info["joints"].size(), sk.names.size());
  for (size_t j = 0; j < sk.names.size(); ++j) {
    EXPECT_EQ(info["joints"][j]["name"], sk.names[j]) << j;
    EXPECT_EQ(info["joints"][j]["parent"], sk.parents[j]) << j;
  }
  int vertices = 0, triangles = 0;
  for (const SkinnedMesh& m : rig->meshes) {
    vertices += static_cast<int>(m.positions.rows());
    triangles += static_cast<int>(m.triangles.rows());
  }
  EXPECT_EQ(info["vertices"], vertices);
  EXPECT_EQ(info["triangles"], triangles);
  ASSERT_EQ(info["animations"].size(), rig->clips.size());
  for (size_t c = 0; c < rig->clips.size(); ++c) {
    EXPECT_EQ(info["animations"][c]["name"], rig->clips[c].name);
    EXPECT_EQ(info["animations"][c]["frames"], rig->clips[c].num_frames());
  }
  EXPECT_EQ(info["root_joint"], sk.names[rig->RootJoint()]);

  // The text form is the result too, and names the file.
  Result<std::string> text = Run("rig info \"" + HorseGlb() + "\"");
  ASSERT_TRUE(text.ok()) << text.status().message();
  EXPECT_NE(text->find("horse_breed.glb (gltf): " + std::to_string(sk.names.size()) + " joints"),
            std::string::npos)
      << *text;
}

TEST_F(FileCommandsTest, RigInfoOnAMissingFileNamesIt) {
  const std::string missing = testing::TempDir("missing") + "/no_such_rig.glb";
  Result<std::string> r = Run("rig info " + missing);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find(missing + ": no such file"), std::string::npos)
      << r.status().message();
  EXPECT_EQ(r.status().message().find('\n'), std::string::npos);
}

// silhouettes -> analyze -> keys on the bundled 12-frame clip, all through
// the registry; the keys must be the ones the argv host prints and the ones
// core's condition search picks on the same model.
class FileCommandsModelTest : public FileCommandsTest {
 protected:
  static void SetUpTestSuite() {
    work_ = new std::string(testing::TempDir("model"));
    Registry registry;
    ASSERT_TRUE(RegisterFileCommands(registry).ok());
    SceneHost host(&registry);
    host.SetQuiet(true);
    auto sil = Execute(registry, host, "silhouettes " + PlateClip() + " -out " + *work_ + "/sil");
    ASSERT_TRUE(sil.ok()) << sil.status().message();
    auto model =
        Execute(registry, host, "analyze " + *work_ + "/sil -out " + *work_ + "/model.json");
    ASSERT_TRUE(model.ok()) << model.status().message();
  }
  static void TearDownTestSuite() {
    delete work_;
    work_ = nullptr;
  }
  static std::string Model() { return *work_ + "/model.json"; }
  static std::string* work_;
};
std::string* FileCommandsModelTest::work_ = nullptr;

TEST_F(FileCommandsModelTest, KeysMatchTheArgvHostAndTheConditionSearch) {
  Result<AnalysisModel> model = LoadAnalysisModel(Model());
  ASSERT_TRUE(model.ok()) << model.status().message();
  ASSERT_EQ(model->num_frames, 12);
  ConditionSearchOptions co;
  co.model.variant = KeyModelVariant::kAffine;  // keys' default variant
  Result<ConditionSearchResult> truth = SelectKeysByCondition(model->KeyProjections(false), 4, co);
  ASSERT_TRUE(truth.ok()) << truth.status().message();

  Result<std::string> text = Run("keys " + Model() + " -count 4 -criterion condition");
  ASSERT_TRUE(text.ok()) << text.status().message();
  EXPECT_EQ(KeysLine(*text), truth->keys) << *text;
  EXPECT_EQ(RunBinary("keys " + Model() + " --count 4 --criterion condition"), *text);

  for (const char* criterion : {"spline", "cluster"}) {
    Result<std::string> r = Run("keys " + Model() + " -n 3 -criterion " + criterion);
    ASSERT_TRUE(r.ok()) << r.status().message();
    const std::vector<int> keys = KeysLine(*r);
    EXPECT_EQ(keys.size(), 3u) << *r;
    EXPECT_EQ(KeysLine(RunBinary("keys " + Model() + " -n 3 --criterion " + criterion)), keys)
        << criterion;
  }

  Result<std::string> json_text = Run("keys " + Model() + " -count 4 -criterion condition -json");
  ASSERT_TRUE(json_text.ok()) << json_text.status().message();
  const nlohmann::json j = nlohmann::json::parse(*json_text);
  EXPECT_EQ(j["keys"].get<std::vector<int>>(), truth->keys);
  EXPECT_NEAR(j["condition"].get<double>(), truth->condition, 1e-9 * truth->condition);
  EXPECT_EQ(j["num_frames"], 12);
}

TEST_F(FileCommandsModelTest, BadValuesGetOneLineErrors) {
  // A value outside the choices: refused by the parser, naming the flag.
  Result<std::string> r = Run("keys " + Model() + " -criterion best");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(),
            "keys: -criterion must be one of condition|spline|cluster|optimal|phase, got 'best'");
  r = Run("keys " + Model() + " -count four");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "keys: -count expects an integer, got 'four'");
  // A value the command itself refuses: the implementation's message.
  r = Run("keys " + Model() + " -count 13");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "keys: --count 13 for a model of 12 frames");
  // A missing model file is named.
  r = Run("keys " + *work_ + "/nope.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("nope.json"), std::string::npos) << r.status().message();
}

}  // namespace
}  // namespace keyanim::plugin
