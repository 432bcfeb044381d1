// keyanim run: video -> silhouettes -> analysis -> keys -> (poses) -> animation.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "keyanim/base/file_util.h"
#include "keyanim/exporter/gltf_write.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/condition.h"
#include "keyanim/model/key_model.h"
#include "keyanim/plugin/cycles_command.h"
#include "keyanim/plugin/predict_command.h"
#include "keyanim/plugin/progress.h"
#include "keyanim/plugin/report_command.h"
#include "predict_internal.h"

namespace keyanim {

namespace fs = std::filesystem;

namespace {

// The rig with an animation of max(keys) + 1 frames whose frame k holds the
// rig's first animation's pose at k (wrapped), or the rest pose: the animator
// re-poses the key frames in a DCC and saves the file as the key poses.
Rig PoseTemplate(const Rig& rig, const std::vector<int>& keys, double fps) {
  Rig t = rig;
  Clip clip;
  clip.name = "keyanim_pose_template";
  clip.fps = fps;
  const Clip* first = rig.clips.empty() ? nullptr : &rig.clips[0];
  int last = 0;
  for (int k : keys) last = std::max(last, k);
  clip.has_translation.assign(rig.skeleton.num_joints(), false);
  for (int f = 0; f <= last; ++f)
    clip.frames.push_back(first ? first->frames[f % first->num_frames()] : rig.skeleton.rest_local);
  if (first && !first->has_translation.empty()) clip.has_translation = first->has_translation;
  t.clips = {clip};
  return t;
}

std::string KeysJson(const std::vector<int>& keys, const std::string& criterion,
                     const std::string& variant, double condition, int frames) {
  nlohmann::json j;
  j["format"] = "keyanim.keys";
  j["version"] = 1;
  j["criterion"] = criterion;
  j["variant"] = variant;
  j["frames"] = frames;
  j["keys"] = keys;
  j["condition_number"] = condition;
  return j.dump(1) + "\n";
}

// DIR/run.json: how the folder was made, so `keyanim report DIR/model.json`
// finds the rig, the ground truth and the variant without flags. Paths absolute.
std::string RunRecordJson(const RunCommandOptions& o) {
  auto abs = [](const std::string& p) {
    std::error_code ec;
    return p.empty() ? p : fs::absolute(p, ec).lexically_normal().string();
  };
  nlohmann::json j = {{"format", "keyanim.run"},
                      {"version", 1},
                      {"video", abs(o.video)},
                      {"rig", abs(o.rig)},
                      {"poses", abs(o.poses)},
                      {"poses_animation", o.poses_animation},
                      {"frame_map", abs(o.frame_map)},
                      {"num_keys", o.num_keys},
                      {"criterion", o.criterion},
                      {"variant", o.variant},
                      {"blend", o.blend},
                      {"fourier", o.fourier}};
  return j.dump(1) + "\n";
}

// DIR/model.json.cycles.json with the 10-parameter block when poses were
// predicted; a clip without two cycles (the 12-frame sample) gets a note.
void WriteRunCycles(const RunCommandOptions& o) {
  CyclesCommandOptions co;
  co.model = (fs::path(o.out_dir) / "model.json").string();
  co.quiet = true;
  if (!o.poses.empty()) co.params = (fs::path(o.out_dir) / "animation.params.json").string();
  Result<CycleAnalysis> a = RunCycles(co);
  if (o.quiet) return;
  if (a.ok())
    std::printf("wrote %s (period %.2f frames)\n", CyclesPath(co.model).c_str(), a->period.period);
  else
    std::printf("no gait cycles: %s\n", a.status().message().c_str());
}

Result<ModelInput> Analyse(const RunCommandOptions& o, int* frames) {
  SilhouetteOptions so;
  KEYANIM_ASSIGN_OR_RETURN(so.method, ParseMethod(o.silhouette_method));
  TerminalProgress progress(o.quiet);
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, ExtractSilhouettes(o.video, so, progress.Callback()));
  progress.Finish();
  KEYANIM_RETURN_IF_ERROR(WriteSilhouettes(s, o.out_dir));
  *frames = s.size();
  AnalysisModel model;
  KEYANIM_ASSIGN_OR_RETURN(ModelInput in, ModelInputFromSilhouettes(s, o.fourier, &model));
  model.source_folder = o.out_dir;
  // The report's contact sheet finds the silhouettes through these names.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(o.out_dir) / "silhouettes"))
    if (e.path().extension() == ".png") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  if (static_cast<int>(files.size()) == model.num_frames) model.frame_files = files;
  KEYANIM_RETURN_IF_ERROR(SaveAnalysisModel((fs::path(o.out_dir) / "model.json").string(), model));
  return in;
}

// The report is part of every run, so a user can look at what was found.
Status WriteRunReport(const RunCommandOptions& o, const std::vector<int>& keys) {
  ReportCommandOptions ro;
  ro.model = (fs::path(o.out_dir) / "model.json").string();
  ro.out = (fs::path(o.out_dir) / "report.html").string();
  ro.keys = keys;
  ro.num_keys = o.num_keys;
  ro.quiet = true;
  KEYANIM_RETURN_IF_ERROR(RunReport(ro));
  if (!o.quiet) std::printf("wrote %s\n", ro.out.c_str());
  return Status::Ok();
}

// Without poses, run stops after the keys: DIR/pose_template.glb is the rig
// keyed at each chosen frame, for the animator to pose in the DCC.
Status WritePoseTemplate(const RunCommandOptions& o, const Rig& rig, const std::vector<int>& keys,
                         double fps) {
  const std::string path = (fs::path(o.out_dir) / "pose_template.glb").string();
  GltfWriteOptions go;
  go.skinned_mesh = true;
  go.pieces = false;
  go.ellipsoids = false;
  go.closing_key = false;
  KEYANIM_RETURN_IF_ERROR(WriteRigGltf(path, PoseTemplate(rig, keys, fps), nullptr, go).status());
  std::printf(
      "wrote %s\nNext: open it in your DCC (e.g. Blender: File > Import > glTF), pose the rig at "
      "frames %s (frame numbers = video frames), save it as glTF/FBX, then run again with "
      "--poses <that file>.\n",
      path.c_str(), FormatKeys(keys).c_str());
  return Status::Ok();
}

}  // namespace

Status RunRun(const RunCommandOptions& o) {
  if (o.criterion != "condition")
    return InvalidArgument(
        "run: only --criterion condition is wired yet (use keyanim keys for others)");
  std::error_code ec;
  if (!fs::exists(o.video, ec)) return NotFound(o.video + ": no such video or folder");
  // Read and check the rig (and the poses) before any long work.
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(o.rig));
  fs::create_directories(o.out_dir, ec);
  if (ec) return IoError(o.out_dir + ": cannot create the output folder: " + ec.message());
  int frames = 0;
  KEYANIM_ASSIGN_OR_RETURN(ModelInput model, Analyse(o, &frames));
  KEYANIM_RETURN_IF_ERROR(
      WriteFileAtomic((fs::path(o.out_dir) / "run.json").string(), RunRecordJson(o)));
  std::error_code stale;  // an earlier run's sidecar would describe other poses
  fs::remove(CyclesPath((fs::path(o.out_dir) / "model.json").string()), stale);
  ConditionSearchOptions co;
  KEYANIM_ASSIGN_OR_RETURN(co.model.variant, ParseKeyModelVariant(o.variant));
  Result<ConditionSearchResult> found = SelectKeysByCondition(model.projections, o.num_keys, co);
  if (!found.ok()) return found.status().WithContext(o.video);
  const std::vector<int>& keys = found->keys;
  KEYANIM_RETURN_IF_ERROR(
      WriteFileAtomic((fs::path(o.out_dir) / "keys.json").string(),
                      KeysJson(keys, o.criterion, o.variant, found->condition, frames)));
  if (!o.quiet)
    std::printf("%d frames; keys (%s, %s): %s, condition number %.3g\n", frames,
                o.criterion.c_str(), o.variant.c_str(), FormatKeys(keys).c_str(), found->condition);

  if (o.poses.empty()) {
    KEYANIM_RETURN_IF_ERROR(WritePoseTemplate(o, rig, keys, model.fps));
    WriteRunCycles(o);
    return WriteRunReport(o, keys);
  }
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses,
                           LoadKeyPoses(o.poses, o.frame_map, o.poses_animation, rig, keys));
  KEYANIM_ASSIGN_OR_RETURN(PredictionOutputs built, BuildPrediction(rig, model.projections, poses,
                                                                    o.variant, o.blend, model.fps));
  PredictCommandOptions po;
  po.model = o.video;
  po.poses = o.poses;
  po.rig = o.rig;
  po.variant = o.variant;
  po.blend = o.blend;
  std::vector<std::string> written;
  KEYANIM_RETURN_IF_ERROR(WritePredictionFiles((fs::path(o.out_dir) / "animation").string(), rig,
                                               built, poses, po, &written));
  if (!o.quiet)
    for (const std::string& f : written) std::printf("wrote %s\n", f.c_str());
  WriteRunCycles(o);
  return WriteRunReport(o, keys);
}

}  // namespace keyanim
