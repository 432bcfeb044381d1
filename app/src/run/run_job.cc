// The run chain (run.h): each stage writes into the staging folder; the
// files record the user's folder, so a staged run's bytes are an unstaged one's.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "keyanim/anim/ten_parameters.h"
#include "keyanim/app/cycles.h"
#include "keyanim/app/key_selection.h"
#include "keyanim/app/model_input.h"
#include "keyanim/app/next_key.h"
#include "keyanim/app/prediction_files.h"
#include "keyanim/app/render_weights.h"
#include "keyanim/app/report.h"
#include "keyanim/app/run.h"
#include "keyanim/app/silhouettes.h"
#include "keyanim/app/staging.h"
#include "keyanim/base/file_util.h"
#include "keyanim/base/staged_dir.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/model/key_model.h"

namespace keyanim::app {

namespace fs = std::filesystem;

namespace {

// An earlier run's cycles sidecar would describe other poses: it goes when
// this run finds no cycles. (The pose template and the animation files stay:
// the animator may still be posing the one, and the other names its poses.)
const char* const kStaleOutputs[] = {"model.json.cycles.json"};

// The run's folder: files are written under `stage`, named as under `dest`.
struct RunFolder {
  std::string dest;  // the user's folder, as given
  FolderAlias alias;
  std::string Staged(const std::string& name) const {
    return (fs::path(alias.staging) / name).string();
  }
  std::string Final(const std::string& name) const { return (fs::path(dest) / name).string(); }
};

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

// DIR/run.json: how the folder was made, so `keyanim report DIR/model.json`
// finds the rig, the ground truth and the variant without flags. Paths absolute.
std::string RunRecordJson(const RunOptions& o) {
  auto abs = [](const std::string& p) {
    std::error_code ec;
    return p.empty() ? p : fs::absolute(p, ec).lexically_normal().string();
  };
  nlohmann::json j = {{"format", "keyanim.run"},
                      {"version", 1},
                      {"video", abs(o.video)},
                      {"rig", abs(o.rig)},
                      {"poses", abs(o.poses.path)},
                      {"poses_animation", o.poses.animation},
                      {"frame_map", abs(o.poses.frame_map)},
                      {"num_keys", o.num_keys},
                      {"criterion", KeyCriterionName(o.criterion)},
                      {"variant", KeyModelVariantName(o.fit.variant)},
                      {"blend", BlendSpaceName(o.fit.blend)},
                      {"fourier", o.fit.fourier}};
  return j.dump(1) + "\n";
}

// Silhouettes (and their messages), then the analysis model (DIR/model.json)
// the key model reads.
Result<ModelInput> Analyse(const RunOptions& o, const RunFolder& folder, const ProgressFn& progress,
                           int* frames, Messages* messages) {
  SilhouetteOptions so;
  so.method = o.method;
  KEYANIM_RETURN_IF_ERROR(ApplySegmentationHints(o.hints, &so));
  // Every frame's mask, as `silhouettes` writes them: the viewer overlays
  // them on the video (--mask-overlay) to show where segmentation failed.
  KEYANIM_ASSIGN_OR_RETURN(so.on_mask, MaskFolderWriter(folder.alias.staging));
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, ExtractSilhouettes(o.video, so, progress));
  AddSilhouetteMessages(s, o.out_dir, messages);
  KEYANIM_RETURN_IF_ERROR(WriteSilhouettes(s, folder.alias.staging));
  *frames = s.size();
  AnalysisModel model;
  KEYANIM_ASSIGN_OR_RETURN(ModelInput in, ModelInputFromSilhouettes(s, o.fit.fourier, &model));
  model.source_folder = o.out_dir;
  // The report's contact sheet finds the silhouettes through these names.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(folder.Staged("silhouettes"))))
    if (e.path().extension() == ".png") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  if (static_cast<int>(files.size()) == model.num_frames) model.frame_files = files;
  KEYANIM_RETURN_IF_ERROR(SaveAnalysisModel(folder.Staged("model.json"), model));
  return in;
}

// DIR/model.json.cycles.json, with the 10-parameter block when poses were
// predicted; a clip without two cycles (the 12-frame sample) gets a note.
void AddCycles(const RunOptions& o, const RunFolder& folder, Messages* messages) {
  CyclesOptions co;
  co.model = folder.Staged("model.json");
  co.staged = folder.alias;
  if (!o.poses.path.empty()) co.params = folder.Staged("animation.params.json");
  Result<CyclesResult> a = RunCycles(co);
  if (a.ok())
    messages->Info(Sprintf("wrote %s (period %.2f frames)",
                           CyclesPath(folder.Final("model.json")).c_str(), a->pcs.period.period));
  else
    messages->Info("no gait cycles: " + folder.alias.InText(a.status().message()));
}

// The report is part of every run, so a user can look at what was found.
Status AddReport(const RunOptions& o, const RunFolder& folder, const std::vector<int>& keys,
                 Messages* messages) {
  ReportOptions ro;
  ro.model = folder.Staged("model.json");
  ro.out = folder.Staged("report.html");
  ro.keys = keys;
  ro.num_keys = o.num_keys;
  ro.staged = folder.alias;
  KEYANIM_RETURN_IF_ERROR(RunReport(ro).status());
  messages->Info("wrote " + folder.Final("report.html"));
  return Status::Ok();
}

// Without poses, run stops after the keys: DIR/pose_template.glb is the rig
// keyed at each chosen frame, for the animator to pose in the DCC.
Status AddPoseTemplate(const RunFolder& folder, const Rig& rig, const std::vector<int>& keys,
                       double fps, Messages* messages) {
  const Rig t = PoseTemplate(rig, keys, fps);
  KEYANIM_RETURN_IF_ERROR(
      WriteRigGltf(folder.Staged("pose_template.glb"), t, nullptr, PredictedAnimationGltfOptions(t))
          .status());
  messages->Output(
      "wrote " + folder.Final("pose_template.glb") +
      "\nNext: open it in your DCC (e.g. Blender: File > Import > glTF), pose the rig at frames " +
      FormatKeys(keys) +
      " (frame numbers = video frames), save it as glTF/FBX, then run again with --poses <that "
      "file>.");
  return Status::Ok();
}

// The key model fit over the animator's poses -> DIR/animation.{glb,bvh,params.*}.
Status AddPrediction(const RunOptions& o, const RunFolder& folder, const Rig& rig,
                     const ModelInput& model, const std::vector<int>& keys, Messages* messages) {
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, LoadKeyPoses(o.poses, rig, keys));
  KEYANIM_ASSIGN_OR_RETURN(FittedKeyModel fit,
                           FitKeyModel(model.projections, model.fps, poses.key_frames, o.fit));
  if (fit.estimator == WeightSource::kRender) {
    std::string summary;
    KEYANIM_RETURN_IF_ERROR(RefineByRendering(rig, poses, folder.alias.staging, &fit, &summary));
    messages->Info("render: " + folder.alias.InText(summary));
  }
  KEYANIM_ASSIGN_OR_RETURN(Prediction prediction, Predict(fit, TargetOf(rig), poses));
  PredictionFileOptions fo;
  // The projections came from the video itself: it is the prediction's source.
  fo.provenance = {o.rig, o.video, o.poses.path, KeyModelVariantName(fit.variant),
                   WeightSourceName(fit.estimator)};
  if (!fit.note.empty()) messages->Info("note: " + fit.note);
  messages->Info("weights: " + WeightsSummary(fit));
  fo.condition = fit.condition;
  KEYANIM_ASSIGN_OR_RETURN(
      std::vector<std::string> written,
      WritePredictionFiles(folder.Staged("animation"), rig, prediction, poses, fo));
  for (const std::string& f : written) messages->Info("wrote " + folder.alias.Recorded(f));
  return Status::Ok();
}

// Where the prediction from `keys` is most in doubt, from the images alone
// (app/next_key.h, the weights of o.fit): an Info line, nothing when the
// measure cannot be had (e.g. a key set the estimator refuses with one more key).
void AddFramesToCheck(const RunOptions& o, const ModelInput& model, const std::vector<int>& keys,
                      RunResult* r) {
  Result<NextKeySuggestion> s =
      SuggestNextKeyFor(model.projections, keys, o.fit.estimator, o.fit.variant);
  if (!s.ok()) return;
  r->frames_to_check = FramesToCheck(*s, keys);
  r->suggested_key = s->frame;
  r->messages.Info(
      Sprintf("frames to check (%s weights, largest silhouette residual): %s; one "
              "more key would help most at frame %d (keyanim keys --suggest)",
              WeightsName(s->used), FormatKeys(r->frames_to_check).c_str(), s->frame));
}

// The keys of o.criterion and the key model's condition number for them; a
// phase criterion that finds no gait period falls back to condition, said in
// an Info line.
Status ChooseRunKeys(const RunOptions& o, const ModelInput& model, RunResult* r) {
  if (o.criterion == KeyCriterion::kCondition) {
    ConditionSearchOptions co;
    co.max_candidates = kMaxKeyCandidates;
    co.model.variant = o.fit.variant;
    Result<ConditionSearchResult> found = SelectKeysByCondition(model.projections, o.num_keys, co);
    if (!found.ok()) return found.status().WithContext(o.video);
    r->keys = found->keys;
    r->condition = found->condition;
    return Status::Ok();
  }
  KeyModelOptions km;
  km.variant = o.fit.variant;
  std::string note;
  Result<std::vector<int>> keys =
      SelectKeys(model.projections, o.num_keys, o.criterion, Eigen::MatrixXd(), km, &note);
  if (!keys.ok()) return keys.status().WithContext(o.video);
  if (!note.empty()) r->messages.Info("note: " + note);
  r->keys = *keys;
  Result<Eigen::MatrixXd> q = KeyDesignMatrix(model.projections, o.num_keys, km);
  if (!q.ok()) return q.status().WithContext(o.video);
  r->condition = ConditionNumber(SelectRows(*q, r->keys));
  return Status::Ok();
}

// Removes the earlier run's outputs this run did not make, then moves the
// staged files into the user's folder.
Status CommitRun(StagedDir& staged, const RunFolder& folder) {
  std::error_code ec;
  for (const char* name : kStaleOutputs)
    if (!fs::exists(folder.Staged(name), ec)) fs::remove(fs::path(staged.destination()) / name, ec);
  return staged.Commit();
}

}  // namespace

Status RunOptions::Validate() const {
  if (criterion != KeyCriterion::kCondition && criterion != KeyCriterion::kPhase)
    return InvalidArgument(
        "run: only --criterion condition or phase is wired (use keyanim keys for others)");
  if (video.empty()) return InvalidArgument("run: no video given");
  if (rig.empty()) return InvalidArgument("--rig is required");
  if (out_dir.empty()) return InvalidArgument("--out is required");
  SilhouetteOptions unused;
  return ApplySegmentationHints(hints, &unused);
}

Result<RunResult> RunRun(const RunOptions& o, const ProgressFn& progress) {
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  std::error_code ec;
  if (!fs::exists(o.video, ec)) return NotFound(o.video + ": no such video or folder");
  // Read and check the rig before any long work.
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(o.rig));
  KEYANIM_ASSIGN_OR_RETURN(StagedDir staged, StagedDir::Create(o.out_dir));
  RunFolder folder{o.out_dir, FolderAlias{staged.path(), o.out_dir}};
  RunResult r;
  KEYANIM_ASSIGN_OR_RETURN(ModelInput model, Analyse(o, folder, progress, &r.frames, &r.messages));
  KEYANIM_RETURN_IF_ERROR(WriteFileAtomic(folder.Staged("run.json"), RunRecordJson(o)));
  KEYANIM_RETURN_IF_ERROR(ChooseRunKeys(o, model, &r));
  const std::string criterion = KeyCriterionName(o.criterion);
  const std::string variant = KeyModelVariantName(o.fit.variant);
  KEYANIM_RETURN_IF_ERROR(
      WriteFileAtomic(folder.Staged("keys.json"),
                      KeyFramesJson(r.keys, criterion, variant, r.condition, r.frames)));
  r.messages.Info(Sprintf("%d frames; keys (%s, %s): %s, condition number %.3g", r.frames,
                          criterion.c_str(), variant.c_str(), FormatKeys(r.keys).c_str(),
                          r.condition));
  AddFramesToCheck(o, model, r.keys, &r);
  if (o.poses.path.empty())
    KEYANIM_RETURN_IF_ERROR(AddPoseTemplate(folder, rig, r.keys, model.fps, &r.messages));
  else
    KEYANIM_RETURN_IF_ERROR(AddPrediction(o, folder, rig, model, r.keys, &r.messages));
  AddCycles(o, folder, &r.messages);
  KEYANIM_RETURN_IF_ERROR(AddReport(o, folder, r.keys, &r.messages));
  for (const auto& e : fs::directory_iterator(folder.alias.staging, ec))
    r.written.push_back(folder.Final(e.path().filename().string()));
  std::sort(r.written.begin(), r.written.end());
  KEYANIM_RETURN_IF_ERROR(CommitRun(staged, folder));
  return r;
}

}  // namespace keyanim::app
