// keyanim predict: key poses + an analysis model -> the rig's animation for
// every video frame, written as glTF, BVH and the study's 10-parameter form.
#include "keyanim/plugin/predict_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "keyanim/anim/ground_truth.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/bvh_write.h"
#include "keyanim/exporter/gltf_write.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/model/key_model.h"
#include "predict_internal.h"

namespace keyanim {

namespace fs = std::filesystem;

namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Result<NamedClip> PosesFromRigFile(const std::string& path, const std::string& animation) {
  RigImportOptions io;
  io.require_skin = false;
  KEYANIM_ASSIGN_OR_RETURN(Rig poses_rig, ImportRig(path, io));
  if (poses_rig.clips.empty())
    return InvalidArgument(BaseName(path) + ": has no animation with the key poses");
  const Clip* clip = &poses_rig.clips[0];
  if (!animation.empty()) {
    clip = poses_rig.FindClip(animation);
    if (!clip) return NotFound(BaseName(path) + ": no animation named '" + animation + "'");
  }
  return NameClip(*clip, poses_rig.skeleton, path);
}

}  // namespace

Result<KeyPoses> LoadKeyPoses(const std::string& poses_path, const std::string& frame_map_path,
                              const std::string& animation, const Rig& rig,
                              const std::vector<int>& keys) {
  const std::string ext = Lower(fs::path(poses_path).extension().string());
  const std::string rig_name = BaseName(rig.source_path);
  std::optional<FrameMap> map;
  if (!frame_map_path.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(FrameMap m, ReadFrameMap(frame_map_path));
    map = std::move(m);
  }
  if (ext == ".json") {
    if (map)
      return InvalidArgument(
          BaseName(poses_path) +
          ": JSON key poses are keyed by video frame; --frame-map does not apply");
    return ReadKeyPosesJson(poses_path, rig.skeleton, rig_name, keys);
  }
  NamedClip named;
  if (ext == ".csv") {
    KEYANIM_ASSIGN_OR_RETURN(named, ReadGroundTruthCsv(poses_path));
  } else {
    KEYANIM_ASSIGN_OR_RETURN(named, PosesFromRigFile(poses_path, animation));
  }
  KEYANIM_ASSIGN_OR_RETURN(Clip clip, MatchClipToSkeleton(named, rig.skeleton, rig_name));
  return KeyPosesFromClip(clip, keys, map ? &*map : nullptr, poses_path);
}

namespace {

std::string ParamsCsv(const Prediction& p, const KeyPoses& keys) {
  std::ostringstream out;
  out << "frame,tx,ty,tz,rx_deg,ry_deg,rz_deg";
  for (int k : keys.key_frames) out << ",w_key" << k;
  out << "\n";
  for (int f = 0; f < p.weights.rows(); ++f) {
    out << f;
    for (int c = 0; c < 6; ++c) out << fmt::format(",{:.9g}", p.pelvis(f, c));
    for (int k = 0; k < p.weights.cols(); ++k) out << fmt::format(",{:.9g}", p.weights(f, k));
    out << "\n";
  }
  return out.str();
}

std::string ParamsJson(const Prediction& p, const KeyPoses& keys, const Rig& rig,
                       const PredictCommandOptions& o, double condition) {
  nlohmann::json j;
  j["format"] = "keyanim.params";
  j["version"] = 1;
  j["rig"] = o.rig;
  j["model"] = o.model;
  j["variant"] = o.variant;
  j["blend"] = BlendSpaceName(p.layout.blend);
  j["fps"] = p.clip.fps;
  j["frames"] = p.weights.rows();
  j["pelvis_joint"] = rig.skeleton.names[p.layout.pelvis];
  j["key_frames"] = keys.key_frames;
  j["key_condition_number"] = condition;
  j["key_poses_source"] = o.poses;
  j["columns"] = {"tx", "ty", "tz", "rx_deg", "ry_deg", "rz_deg"};
  for (int k : keys.key_frames) j["columns"].push_back("w_key" + std::to_string(k));
  j["params"] = nlohmann::json::array();
  for (int f = 0; f < p.weights.rows(); ++f) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 6; ++c) row.push_back(p.pelvis(f, c));
    for (int k = 0; k < p.weights.cols(); ++k) row.push_back(p.weights(f, k));
    j["params"].push_back(std::move(row));
  }
  j["key_poses"] = nlohmann::json::parse(KeyPosesToJson(keys, rig.skeleton));
  return j.dump(1);
}

}  // namespace

std::string PredictionParamsJson(const Prediction& prediction, const KeyPoses& keys, const Rig& rig,
                                 const PredictCommandOptions& options, double condition) {
  return ParamsJson(prediction, keys, rig, options, condition);
}

Result<PredictionOutputs> BuildPrediction(const Rig& rig, const Eigen::MatrixXd& projections,
                                          const KeyPoses& keys, const std::string& variant,
                                          const std::string& blend, double fps) {
  KEYANIM_ASSIGN_OR_RETURN(KeyModelVariant v, ParseKeyModelVariant(variant));
  KEYANIM_ASSIGN_OR_RETURN(BlendSpace b, ParseBlendSpace(blend));
  KeyModelOptions km;
  km.variant = v;
  KEYANIM_ASSIGN_OR_RETURN(KeyWeights w, ComputeKeyWeights(projections, keys.key_frames, km));
  PredictOptions po;
  po.blend = b;
  po.fps = fps;
  po.rig_size = rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(
      Prediction p, PredictFromWeights(rig.skeleton, rig.PelvisJoint(), keys, w.weights, po));
  return PredictionOutputs{std::move(p), w.condition};
}

Status WritePredictionFiles(const std::string& out, const Rig& rig, const PredictionOutputs& result,
                            const KeyPoses& keys, const PredictCommandOptions& o,
                            std::vector<std::string>* written) {
  BvhWriteOptions bo;
  if (o.bvh_order == "zyx")
    bo.order = BvhRotationOrder::kZYX;
  else if (o.bvh_order != "zxy")
    return InvalidArgument("unknown BVH rotation order '" + o.bvh_order + "' (zxy or zyx)");
  // Build every text first so a failure leaves nothing behind.
  KEYANIM_ASSIGN_OR_RETURN(std::string bvh, BvhText(rig.skeleton, result.prediction.clip, bo));
  const std::string params_json = ParamsJson(result.prediction, keys, rig, o, result.condition);
  const std::string params_csv = ParamsCsv(result.prediction, keys);
  Rig baked = rig;
  baked.clips = {result.prediction.clip};
  GltfWriteOptions go;
  go.skinned_mesh = true;
  go.pieces = false;
  go.ellipsoids = false;
  go.closing_key = false;  // a video is not assumed to loop
  const std::vector<std::pair<std::string, std::string>> texts = {
      {out + ".bvh", bvh}, {out + ".params.json", params_json}, {out + ".params.csv", params_csv}};
  std::vector<std::string> done;
  auto cleanup = [&](const Status& s) {
    std::error_code ec;
    for (const std::string& f : done) fs::remove(f, ec);
    return s;
  };
  Result<GltfWriteSummary> g = WriteRigGltf(out + ".glb", baked, nullptr, go);
  if (!g.ok()) return g.status();
  done.push_back(out + ".glb");
  for (const auto& [path, text] : texts) {
    Status s = WriteFileAtomic(path, text);
    if (!s.ok()) return cleanup(s);
    done.push_back(path);
  }
  if (written) *written = done;
  return Status::Ok();
}

Result<PredictSummary> RunPredict(const PredictCommandOptions& o) {
  if (o.out.empty()) return InvalidArgument("--out is required");
  KEYANIM_ASSIGN_OR_RETURN(ModelInput model, LoadModelInput(o.model, o.fourier));
  KEYANIM_RETURN_IF_ERROR(ValidateKeys(o.keys, static_cast<int>(model.projections.rows()))
                              .WithContext(BaseName(o.model)));
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(o.rig));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses keys,
                           LoadKeyPoses(o.poses, o.frame_map, o.poses_animation, rig, o.keys));
  Result<PredictionOutputs> built =
      BuildPrediction(rig, model.projections, keys, o.variant, o.blend, model.fps);
  if (!built.ok()) return built.status().WithContext(BaseName(o.model));
  PredictSummary summary;
  KEYANIM_RETURN_IF_ERROR(WritePredictionFiles(o.out, rig, *built, keys, o, &summary.written));
  summary.frames = static_cast<int>(model.projections.rows());
  summary.keys = keys.num_keys();
  summary.condition = built->condition;
  return summary;
}

}  // namespace keyanim
