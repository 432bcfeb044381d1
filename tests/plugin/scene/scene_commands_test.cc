// The scene commands through the plugin loaded by path (PluginLibrary::Load)
// and Execute() on a SceneHost, on the bundled gallop sample: the whole
// chain kaLoadRig .. kaEvaluate, checked against the file-based commands
// (app::RunAnalyze / RunPredict / RunEvaluate) on the same keys and poses,
// then undone command by command and redone. The silhouettes take seconds,
// so only the end-to-end test extracts them from the video; the error tests
// use a 3-frame synthetic image folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/ten_parameters.h"
#include "keyanim/app/analyze.h"
#include "keyanim/app/evaluate.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_selection.h"
#include "keyanim/app/predict.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/condition.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/model/key_model.h"
#include "keyanim/video/image.h"
#include "scene_support.h"
#include "test_data.h"

namespace keyanim::plugin {
namespace {

using testing::LoadedScene;

std::string Asset(const std::string& relative) {
  return ::keyanim::testing::AssetsDir() + "/" + relative;
}
const std::string kClip = "clips/horse_breed_gallop_plate/";
const std::string kRig = "rigs/horse_breed/";

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// "mean_joint_error_deg X ..." (kaEvaluate's first line) -> X.
double MeanJointError(const std::string& result) {
  std::istringstream in(result);
  std::string word;
  double value = NAN;
  in >> word >> value;
  EXPECT_EQ(word, "mean_joint_error_deg") << result;
  return value;
}

// Two BVH texts with the same hierarchy and the same motion up to rounding
// noise: the bake goes through Transform composition, predict writes its
// blended values directly, so zero translations differ at the 1e-30 level.
void ExpectSameBvh(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string ta, tb;
  int token = 0, numeric_differences = 0;
  while (true) {
    const bool more_a = static_cast<bool>(ia >> ta), more_b = static_cast<bool>(ib >> tb);
    ASSERT_EQ(more_a, more_b) << "BVH token counts differ after token " << token;
    if (!more_a) break;
    ++token;
    if (ta == tb) continue;
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double va = std::strtod(ta.c_str(), &end_a), vb = std::strtod(tb.c_str(), &end_b);
    ASSERT_TRUE(*end_a == '\0' && *end_b == '\0')
        << "token " << token << ": " << ta << " vs " << tb;
    EXPECT_NEAR(va, vb, 1e-6 * std::max(1.0, std::abs(va))) << "token " << token;
    ++numeric_differences;
  }
  EXPECT_GT(token, 1000);  // a real file: hierarchy + 12 frames of motion
  std::printf("BVH: %d tokens, %d differ only by rounding\n", token, numeric_differences);
}

std::vector<int> ParseKeys(const std::string& text) {
  std::istringstream in(text);
  std::vector<int> keys;
  for (int k; in >> k;) keys.push_back(k);
  return keys;
}

// kaKeyPose -query lines "KEY JOINT X Y Z" -> the rotation of `joint` at `key`.
Eigen::Vector3d QueriedRotation(const std::string& result, int key, const std::string& joint) {
  std::istringstream in(result);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    int k;
    std::string j;
    Eigen::Vector3d e;
    if (l >> k >> j >> e.x() >> e.y() >> e.z() && k == key && j == joint) return e;
  }
  ADD_FAILURE() << "no line for key " << key << " joint " << joint << " in:\n" << result;
  return Eigen::Vector3d::Constant(NAN);
}

double MaxRotationDifference(const Clip& a, const Clip& b) {
  EXPECT_EQ(a.num_frames(), b.num_frames());
  double worst = 0;
  for (int f = 0; f < std::min(a.num_frames(), b.num_frames()); ++f)
    for (size_t j = 0; j < a.frames[f].size(); ++j)
      worst = std::max(worst, a.frames[f][j].rotation.angularDistance(b.frames[f][j].rotation));
  return worst;
}

TEST(SceneCommands, PluginRegistersEverySceneCommandAndTheNode) {
  LoadedScene scene;
  ASSERT_TRUE(scene.loaded()) << scene.load_error();
  for (const char* name : {"kaLoadRig", "kaSilhouettes", "kaAnalyze", "kaSelectKeys", "kaKeyPose",
                           "kaPredict", "kaBake", "kaExport", "kaEvaluate", "kaCurrentTime"}) {
    const CommandEntry* e = scene.registry().FindCommand(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_FALSE(e->argv_subcommand) << name;
  }
  EXPECT_NE(scene.registry().FindNode("keyModel"), nullptr);
  const std::string usage = scene.Run("help kaKeyPose");
  for (const char* flag : {"-k", "-key", "-j", "-joint", "-r", "-rotate", "-p", "-poses", "-fm",
                           "-frameMap", "-q", "-query"})
    EXPECT_NE(usage.find(flag), std::string::npos) << flag << " in\n" << usage;
}

// One clip, every command, compared with the file-based chain; then undo and redo.
TEST(SceneCommands, EndToEndOnTheGallopSampleMatchesTheFileCommandsAndUndoes) {
  LoadedScene scene;
  ASSERT_TRUE(scene.loaded()) << scene.load_error();
  SceneHost& host = scene.host();
  const std::string out = ::keyanim::testing::TempDir("scene_e2e");
  const std::string rig_path = Asset(kRig + "horse_breed.glb");
  const std::string gt = Asset(kRig + "gallop.gt.csv");
  const std::string map = Asset(kClip + "clip.json");

  KEYANIM_ASSERT_RUN(scene, "kaLoadRig " + rig_path);
  ASSERT_NE(host.GetRig(), nullptr);
  KEYANIM_ASSERT_RUN(scene,
                     "kaSilhouettes -v " + Asset(kClip + "clip.mp4") + " -o " + out + "/sil");
  ASSERT_NE(host.FindNode("keyModel1"), nullptr);
  EXPECT_EQ(host.FindNode("keyModel1")->type_name(), "keyModel");
  EXPECT_NE(KEYANIM_ASSERT_RUN(scene, "kaAnalyze").find("12 frames"), std::string::npos);
  const std::vector<int> keys = ParseKeys(KEYANIM_ASSERT_RUN(scene, "kaSelectKeys -c 4"));
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_EQ(ParseKeys(KEYANIM_ASSERT_RUN(scene, "kaSelectKeys -q")), keys);
  KEYANIM_ASSERT_RUN(scene, "kaKeyPose -p " + gt + " -fm " + map);
  KEYANIM_ASSERT_RUN(scene, "kaPredict");
  EXPECT_NE(KEYANIM_ASSERT_RUN(scene, "kaBake").find("12 frames"), std::string::npos);
  const Clip baked = host.GetAnimation();
  ASSERT_EQ(baked.num_frames(), 12);
  const double scene_error =
      MeanJointError(KEYANIM_ASSERT_RUN(scene, "kaEvaluate -t " + gt + " -fm " + map));

  // The file-based chain on the silhouettes kaSilhouettes wrote.
  app::AnalyzeOptions ao;
  ao.silhouettes_dir = out + "/sil";
  ao.out = out + "/model.json";
  ASSERT_TRUE(app::RunAnalyze(ao).ok());
  auto model = LoadAnalysisModel(ao.out);
  ASSERT_TRUE(model.ok()) << model.status().message();
  app::KeysOptions ko;
  ko.model = ao.out;
  auto file_keys = app::RunKeys(ko);
  ASSERT_TRUE(file_keys.ok()) << file_keys.status().message();
  EXPECT_EQ(file_keys->keys, keys) << "kaSelectKeys -c 4 differs from keyanim keys";
  app::PredictOptions po;
  po.model = ao.out;
  po.keys = keys;
  po.poses.path = gt;
  po.poses.frame_map = map;
  po.rig = rig_path;
  po.out = out + "/file/animation";
  std::filesystem::create_directories(out + "/file");
  auto predicted = app::RunPredict(po);
  ASSERT_TRUE(predicted.ok()) << predicted.status().message();
  app::EvaluateJobOptions eo;
  eo.anim = po.out + ".glb";
  eo.truth = gt;
  eo.frame_map = map;
  auto file_report = app::RunEvaluate(eo);
  ASSERT_TRUE(file_report.ok()) << file_report.status().message();

  // The same prediction in memory (what RunPredict bakes before glTF's float32).
  auto rig = ImportRig(rig_path);
  ASSERT_TRUE(rig.ok());
  auto poses = app::LoadKeyPoses({gt, "", map}, *rig, keys);
  ASSERT_TRUE(poses.ok());
  // The default weights: kaPredict and predict both use them.
  auto weights = app::FitKeyModel(*model, keys, app::FitOptions());
  ASSERT_TRUE(weights.ok());
  ASSERT_TRUE(weights->note.empty()) << weights->note;  // the sample has a gait period
  PredictOptions pr;
  pr.blend = BlendSpace::kQuaternion;
  pr.rig_size = rig->Size();
  auto prediction =
      PredictFromWeights(rig->skeleton, rig->PelvisJoint(), *poses, weights->weights, pr);
  ASSERT_TRUE(prediction.ok());
  EXPECT_LT(MaxRotationDifference(baked, prediction->clip), 1e-12);
  std::optional<FrameMap> fm = ReadFrameMap(map).value();
  auto truth = MatchClipToSkeleton(ReadGroundTruthCsv(gt).value(), rig->skeleton, "horse_breed");
  ASSERT_TRUE(truth.ok());
  auto truth_frames = ResampleByFrameMap(*truth, &*fm, 12, gt);
  ASSERT_TRUE(truth_frames.ok());
  auto memory_report = EvaluateAnimation(rig->skeleton, prediction->clip, *truth_frames);
  ASSERT_TRUE(memory_report.ok());
  EXPECT_NEAR(scene_error, memory_report->mean_joint_error_deg, 1e-9);
  // RunEvaluate reads predict's glb (float32): the scene's kaExport glb reads back the same.
  EXPECT_EQ(KEYANIM_ASSERT_RUN(scene, "kaExport -f " + out + "/scene.glb -t gltf"),
            "wrote " + out + "/scene.glb");
  eo.anim = out + "/scene.glb";
  auto scene_file_report = app::RunEvaluate(eo);
  ASSERT_TRUE(scene_file_report.ok()) << scene_file_report.status().message();
  EXPECT_NEAR(scene_file_report->report.mean_joint_error_deg,
              file_report->report.mean_joint_error_deg, 1e-9);
  EXPECT_NEAR(scene_error, file_report->report.mean_joint_error_deg, 1e-5);  // float32 of the glb
  std::printf(
      "mean joint error: scene kaEvaluate %.12f deg, in-memory predict %.12f, file-based "
      "RunPredict+RunEvaluate %.12f, kaExport glb + RunEvaluate %.12f\n",
      scene_error, memory_report->mean_joint_error_deg, file_report->report.mean_joint_error_deg,
      scene_file_report->report.mean_joint_error_deg);

  // At the key frames the bake is the key pose.
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < rig->skeleton.num_joints(); ++j)
      EXPECT_LT(baked.frames[keys[k]][j].rotation.angularDistance(poses->poses[k][j].rotation),
                1e-9)
          << "key " << keys[k] << " joint " << rig->skeleton.names[j];

  // The glb re-imported is the bake (float32), the BVH and params are predict's.
  RigImportOptions io;
  io.require_skin = false;
  auto back = ImportRig(out + "/scene.glb", io);
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back->clips.size(), 1u);
  ASSERT_EQ(back->skeleton.names, rig->skeleton.names);
  EXPECT_LT(MaxRotationDifference(back->clips[0], baked), 1e-6);
  KEYANIM_ASSERT_RUN(scene, "kaExport -f " + out + "/scene.bvh -t bvh");
  ExpectSameBvh(ReadText(out + "/scene.bvh"), ReadText(po.out + ".bvh"));
  KEYANIM_ASSERT_RUN(scene, "kaExport -f " + out + "/scene.params.json -t params");
  auto params = ReadTenParameters(out + "/scene.params.json");
  auto file_params = ReadTenParameters(po.out + ".params.json");
  ASSERT_TRUE(params.ok()) << params.status().message();
  ASSERT_TRUE(file_params.ok());
  EXPECT_EQ(params->key_frames, keys);
  ASSERT_EQ(params->params.rows(), 12);
  EXPECT_LT((params->params - file_params->params).cwiseAbs().maxCoeff(), 1e-9);

  // Query, set and the node's own outputs.
  const int key = keys[1];
  const int joint = rig->PelvisJoint() == 1 ? 2 : 1;
  const std::string jname = rig->skeleton.names[joint];
  const Eigen::Vector3d expect = ToEulerXyzDeg(
      rig->skeleton.rest_local[joint].rotation.conjugate() * poses->poses[1][joint].rotation);
  const std::string query = "kaKeyPose -q -k " + std::to_string(key) + " -j " + jname;
  EXPECT_LT((QueriedRotation(scene.Run(query), key, jname) - expect).norm(), 1e-7);
  KEYANIM_ASSERT_RUN(scene, "kaCurrentTime -t 5");
  EXPECT_EQ(host.CurrentTime(), 5);
  EXPECT_EQ(scene.Run("kaCurrentTime -q"), "5");
  Node* node = host.FindNode("keyModel1");
  auto rotations = node->GetOutput("rotations");
  ASSERT_TRUE(rotations.ok()) << rotations.status().message();
  for (int j = 0; j < rig->skeleton.num_joints(); ++j) {
    const Eigen::Quaterniond q((*rotations)[4 * j], (*rotations)[4 * j + 1],
                               (*rotations)[4 * j + 2], (*rotations)[4 * j + 3]);
    EXPECT_LT(q.angularDistance(baked.frames[5][j].rotation), 1e-12) << j;
  }
  EXPECT_EQ(node->GetOutput("numFrames").value(), std::vector<double>{12});
  EXPECT_EQ(node->GetOutput("fps").value(), std::vector<double>{30});
  KEYANIM_ASSERT_RUN(scene,
                     "kaKeyPose -k " + std::to_string(key) + " -j " + jname + " -r \"10 -20 30\"");
  EXPECT_LT((QueriedRotation(scene.Run(query), key, jname) - Eigen::Vector3d(10, -20, 30)).norm(),
            1e-7);
  KEYANIM_ASSERT_RUN(scene, "kaSelectKeys -k 0,3,6,9");

  // Undo in reverse, checking what each restores.
  UndoStack& undo = scene.undo();
  ASSERT_TRUE(undo.Undo(host).ok());  // kaSelectKeys -k
  EXPECT_EQ(ParseKeys(scene.Run("kaSelectKeys -q")), keys);
  ASSERT_TRUE(undo.Undo(host).ok());  // kaKeyPose -k -j -r
  EXPECT_LT((QueriedRotation(scene.Run(query), key, jname) - expect).norm(), 1e-7);
  ASSERT_TRUE(undo.Undo(host).ok());  // kaCurrentTime
  EXPECT_EQ(host.CurrentTime(), 0);
  EXPECT_EQ(node->GetInput("time").value(), std::vector<double>{0});
  ASSERT_TRUE(undo.Undo(host).ok());  // kaBake
  EXPECT_EQ(host.GetAnimation().num_frames(), 0);
  ASSERT_TRUE(undo.Undo(host).ok());  // kaPredict
  EXPECT_EQ(node->GetOutput("numFrames").value(), std::vector<double>{0});
  EXPECT_NE(scene.Error("kaBake").find("run kaPredict first"), std::string::npos);
  ASSERT_TRUE(undo.Undo(host).ok());  // kaKeyPose -p
  EXPECT_EQ(scene.Error("kaKeyPose -q"), "kaKeyPose: no key poses: run kaKeyPose first");
  ASSERT_TRUE(undo.Undo(host).ok());  // kaSelectKeys -c 4
  EXPECT_EQ(scene.Run("kaSelectKeys -q"), "");
  ASSERT_TRUE(undo.Undo(host).ok());  // kaAnalyze
  EXPECT_EQ(scene.Error("kaSelectKeys -c 4"), "kaSelectKeys: no analysis: run kaAnalyze first");
  ASSERT_TRUE(undo.Undo(host).ok());  // kaSilhouettes (it created keyModel1)
  EXPECT_EQ(host.FindNode("keyModel1"), nullptr);
  ASSERT_TRUE(undo.Undo(host).ok());  // kaLoadRig
  EXPECT_EQ(host.GetRig(), nullptr);
  EXPECT_FALSE(undo.CanUndo());

  // Redo everything: the scene is back, bake and evaluation included.
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(undo.Redo(host).ok()) << "redo " << i;
  EXPECT_FALSE(undo.CanRedo());
  ASSERT_NE(host.GetRig(), nullptr);
  EXPECT_EQ(ParseKeys(scene.Run("kaSelectKeys -q")), std::vector<int>({0, 3, 6, 9}));
  EXPECT_EQ(host.CurrentTime(), 5);
  ASSERT_TRUE(undo.Undo(host).ok());  // back to the keys the bake used
  EXPECT_EQ(MaxRotationDifference(host.GetAnimation(), baked), 0.0);
  EXPECT_EQ(MeanJointError(KEYANIM_ASSERT_RUN(scene, "kaEvaluate -t " + gt + " -fm " + map)),
            scene_error);
}

// A 3-frame clip: a white square crossing a black frame (an image folder,
// so kaSilhouettes takes milliseconds).
std::string TinyClip() {
  const std::string dir = ::keyanim::testing::TempDir("tiny_clip");
  for (int f = 0; f < 3; ++f) {
    Image im;
    im.width = 64;
    im.height = 48;
    im.channels = 3;
    im.data.assign(static_cast<size_t>(im.width) * im.height * 3, 0);
    for (int y = 18; y < 30; ++y)
      for (int x = 6 + 20 * f; x < 18 + 20 * f; ++x)
        for (int c = 0; c < 3; ++c) im.at(x, y, c) = 255;
    char name[32];
    std::snprintf(name, sizeof name, "/%04d.png", f);
    EXPECT_TRUE(WriteImage(dir + name, im).ok());
  }
  return dir;
}

class SceneCommandErrors : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(scene_.loaded()) << scene_.load_error(); }
  void TinyNode() {
    const std::string r = scene_.Run("kaSilhouettes -m background -v " + TinyClip());
    ASSERT_EQ(r.rfind("3 silhouettes", 0), 0u) << r;
  }
  LoadedScene scene_;
};

TEST_F(SceneCommandErrors, LoadRigMissingFileNamesIt) {
  EXPECT_EQ(scene_.Error("kaLoadRig /nonexistent/x.glb"),
            "kaLoadRig: /nonexistent/x.glb: no such file");
  EXPECT_EQ(scene_.host().GetRig(), nullptr);
  EXPECT_EQ(scene_.Error("kaLoadRig " + Asset(kRig + "horse_breed.glb") + " -a canter"),
            "kaLoadRig: horse_breed.glb: no animation named 'canter'");
  EXPECT_EQ(scene_.host().GetRig(), nullptr);
}

TEST_F(SceneCommandErrors, PredictBeforeKeyPoses) {
  EXPECT_EQ(scene_.Error("kaPredict"), "kaPredict: no keyModel1 node: run kaSilhouettes first");
  TinyNode();
  EXPECT_EQ(scene_.Error("kaPredict"), "kaPredict: no key poses: run kaKeyPose first");
  EXPECT_EQ(scene_.Error("kaBake"), "kaBake: no key model: run kaPredict first");
  EXPECT_EQ(scene_.Error("kaExport -f x.glb"), "kaExport: no rig: run kaLoadRig first");
}

TEST_F(SceneCommandErrors, SelectKeysMoreKeysThanFrames) {
  TinyNode();
  EXPECT_EQ(scene_.Error("kaSelectKeys -c 4"), "kaSelectKeys: no analysis: run kaAnalyze first");
  KEYANIM_ASSERT_RUN(scene_, "kaAnalyze");
  EXPECT_EQ(scene_.Error("kaSelectKeys -c 4"), "kaSelectKeys: 4 keys but the clip has 3 frames");
  EXPECT_EQ(scene_.Error("kaSelectKeys -k 0,1,2,5"),
            "kaSelectKeys: 4 keys but the clip has 3 frames");
  EXPECT_EQ(scene_.Run("kaSelectKeys -q"), "");  // nothing changed
}

TEST_F(SceneCommandErrors, KeyPoseUnknownJointChangesNothing) {
  TinyNode();
  KEYANIM_ASSERT_RUN(scene_, "kaAnalyze");
  EXPECT_EQ(KEYANIM_ASSERT_RUN(scene_, "kaSelectKeys -k 0,2"), "0 2");
  EXPECT_EQ(scene_.Error("kaKeyPose -k 0 -j spine -r \"1 2 3\""),
            "kaKeyPose: no rig: run kaLoadRig first");
  KEYANIM_ASSERT_RUN(scene_, "kaLoadRig " + Asset(kRig + "horse_breed.glb"));
  EXPECT_EQ(scene_.Error("kaKeyPose -k 0 -j nosuch -r \"1 2 3\""),
            "kaKeyPose: joint 'nosuch' is not in horse_breed.glb");
  EXPECT_EQ(scene_.Error("kaKeyPose -k 1 -j spine -r \"1 2 3\""),
            "kaKeyPose: frame 1 is not a key (keys {0, 2})");
  EXPECT_EQ(scene_.Error("kaKeyPose -k 0 -j spine -r \"1 2\""),
            "kaKeyPose: -rotate expects \"X Y Z\" (degrees), got '1 2'");
  EXPECT_EQ(scene_.Error("kaKeyPose -q"), "kaKeyPose: no key poses: run kaKeyPose first");
  // A good one sets only that joint of that key, and undoes.
  KEYANIM_ASSERT_RUN(scene_, "kaKeyPose -k 2 -j spine -r \"1 2 3\"");
  const std::string all = KEYANIM_ASSERT_RUN(scene_, "kaKeyPose -q");
  EXPECT_LT((QueriedRotation(all, 2, "spine") - Eigen::Vector3d(1, 2, 3)).norm(), 1e-9);
  EXPECT_LT(QueriedRotation(all, 0, "spine").norm(), 1e-9);  // key 0 at rest
  ASSERT_TRUE(scene_.undo().Undo(scene_.host()).ok());
  EXPECT_EQ(scene_.Error("kaKeyPose -q"), "kaKeyPose: no key poses: run kaKeyPose first");
}

}  // namespace
}  // namespace keyanim::plugin
