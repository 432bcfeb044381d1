// The key model's commands: predict (key poses -> every frame), evaluate
// (an animation against ground truth) and run (the whole chain). One
// implementation each, shared by the CLI and any other host.
#pragma once

#include <string>
#include <vector>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/rig.h"

namespace keyanim {

// Defaults of the key model, chosen by measurement (docs/results.md).
inline constexpr const char* kDefaultVariant = "affine";
inline constexpr const char* kDefaultBlend = "quaternion";

// Loads key poses for `keys` onto `rig` from `poses_path`, by extension:
//  * .csv: a ground-truth CSV (<anim>.gt.csv); key k's pose is CSV frame
//    map[k] with a frame map, else CSV frame k;
//  * .json: keyanim.key_poses JSON (docs/formats.md);
//  * anything else: a rig file (glb, gltf, fbx, dae) whose animation
//    `animation` (empty = the first) holds the animator's pose at each key
//    frame: key k's pose is its frame k (the pose-template flow), or frame
//    map[k] with a frame map.
// Joints are matched by name and must agree with the rig's.
Result<KeyPoses> LoadKeyPoses(const std::string& poses_path, const std::string& frame_map_path,
                              const std::string& animation, const Rig& rig,
                              const std::vector<int>& keys);

struct PredictCommandOptions {
  std::string model;      // analysis model (keyanim analyze)
  std::vector<int> keys;  // video frames, 0-based
  std::string poses;      // see LoadKeyPoses
  std::string poses_animation;
  std::string frame_map;  // clip.json, optional
  std::string rig;
  std::string out;  // prefix: OUT.glb, OUT.bvh, OUT.params.json, OUT.params.csv
  std::string variant = kDefaultVariant;  // linear | affine
  std::string blend = kDefaultBlend;      // euler | quaternion | logmap
  std::string bvh_order = "zxy";          // zxy | zyx
  bool fourier = false;                   // key model on the Fourier-filtered trajectories
  bool quiet = false;
};

struct PredictSummary {
  int frames = 0;
  int keys = 0;
  double condition = 0;
  std::vector<std::string> written;
};

Result<PredictSummary> RunPredict(const PredictCommandOptions& options);

struct EvaluateCommandOptions {
  std::string anim;       // glb (or any rig file ImportRig reads) with the animation
  std::string animation;  // its animation name; empty = the first
  std::string truth;      // <anim>.gt.csv
  std::string frame_map;  // clip.json, optional: anim frame i <-> truth frame map[i]
  bool json = false;
  double moving_threshold_deg = 1.0;
};

// Evaluates and returns the report (the CLI prints it as text or JSON).
Result<EvaluationReport> RunEvaluate(const EvaluateCommandOptions& options);
std::string EvaluationReportText(const EvaluationReport& report);
std::string EvaluationReportJson(const EvaluationReport& report);

struct RunCommandOptions {
  std::string video;
  std::string rig;
  std::string poses;  // empty: stop after the keys, write the pose template
  std::string poses_animation;
  std::string frame_map;
  std::string out_dir;
  int num_keys = 4;
  std::string criterion = "condition";
  std::string variant = kDefaultVariant;
  std::string blend = kDefaultBlend;
  std::string silhouette_method = "auto";
  bool fourier = false;  // key model on Fourier-filtered trajectories
  bool quiet = false;
};

Status RunRun(const RunCommandOptions& options);

// The study's protocol on one test clip (a folder with clip.json, clip.mp4,
// masks/; its rig and gt.csv found at CLIP/../../rigs/<animal>/).
struct StudyOptions {
  std::string clip_dir;
  std::vector<std::string> sources = {"exact",
                                      "own"};  // silhouettes: exact masks, own segmentation
  int frames = 0;                              // first N frames only (0 = all)
  int max_keys = 6;                            // error against key count up to this many keys
  bool stats = false;                          // fig. 4.7 and tables 4.1-4.2 (exhaustive)
};
// Markdown sections for docs/results.md.
Result<std::string> RunStudy(const StudyOptions& options);

}  // namespace keyanim
