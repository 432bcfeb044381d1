#include "keyanim/anim/ten_parameters.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/json_format.h"
#include "base/json_int.h"
#include "keyanim/base/file_util.h"

namespace keyanim {

Status TenParameters::Validate() const {
  const std::string name = BaseName(source_path);
  if (!(fps > 0)) return InvalidArgument(name + ": fps must be positive");
  if (params.rows() < 1) return InvalidArgument(name + ": no frames");
  if (params.cols() != 6 + num_keys())
    return InvalidArgument(name + ": params rows have " + std::to_string(params.cols()) +
                           " numbers, expected 6 + " + std::to_string(num_keys()) + " keys");
  if (!params.allFinite()) return InvalidArgument(name + ": params are not finite");
  return Status::Ok();
}

Result<TenParameters> ReadTenParameters(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  const std::string& name = path;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !internal::HasJsonFormat(j, "keyanim.params"))
    return DataLoss(name + ": not a keyanim.params JSON file");
  TenParameters t;
  t.source_path = path;
  try {
    if (internal::JsonInt(j.at("version"), "version") != 1)
      return DataLoss(name + ": unsupported keyanim.params version");
    t.rig_path = j.value("rig", "");
    KEYANIM_ASSIGN_OR_RETURN(t.blend, ParseBlendSpace(j.at("blend").get<std::string>()));
    t.fps = j.at("fps").get<double>();
    t.pelvis_joint = j.at("pelvis_joint").get<std::string>();
    t.key_frames = internal::JsonIntArray(j.at("key_frames"), "key_frames");
    const auto& rows = j.at("params");
    const int cols = 6 + t.num_keys();
    t.params.resize(static_cast<int>(rows.size()), cols);
    for (size_t f = 0; f < rows.size(); ++f) {
      if (static_cast<int>(rows[f].size()) != cols)
        return DataLoss(name + ": params[" + std::to_string(f) + "] has " +
                        std::to_string(rows[f].size()) + " numbers, expected " +
                        std::to_string(cols));
      for (int c = 0; c < cols; ++c) t.params(f, c) = rows[f][c].get<double>();
    }
    t.key_poses_json = j.at("key_poses").dump();
  } catch (const std::exception& e) {
    return DataLoss(name + ": malformed params file: " + e.what());
  }
  KEYANIM_RETURN_IF_ERROR(t.Validate());
  return t;
}

Result<std::vector<int>> ReadKeyFramesJson(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !internal::HasJsonFormat(j, "keyanim.keys"))
    return DataLoss(path + ": not a keyanim.keys JSON file");
  try {
    return internal::JsonIntArray(j.at("keys"), "keys");
  } catch (const std::exception& e) {
    return DataLoss(path + ": malformed keys: " + e.what());
  }
}

std::string TenParametersJson(const Prediction& p, const KeyPoses& keys, const Skeleton& skeleton,
                              const TenParametersProvenance& provenance, double condition) {
  nlohmann::json j;
  j["format"] = "keyanim.params";
  j["version"] = 1;
  j["rig"] = provenance.rig;
  j["model"] = provenance.source;
  j["variant"] = provenance.variant;
  if (!provenance.estimator.empty()) j["estimator"] = provenance.estimator;
  j["blend"] = BlendSpaceName(p.layout.blend);
  j["fps"] = p.clip.fps;
  j["frames"] = p.weights.rows();
  j["pelvis_joint"] = skeleton.names[p.layout.pelvis];
  j["key_frames"] = keys.key_frames;
  // cond(Q_K) belongs to the key model's regression; the other estimators
  // have none to report (their fit passes 0).
  j["key_condition_number"] = condition > 0 ? nlohmann::json(condition) : nlohmann::json(nullptr);
  j["key_poses_source"] = provenance.key_poses_source;
  j["columns"] = {"tx", "ty", "tz", "rx_deg", "ry_deg", "rz_deg"};
  for (int k : keys.key_frames) j["columns"].push_back("w_key" + std::to_string(k));
  j["params"] = nlohmann::json::array();
  for (int f = 0; f < p.weights.rows(); ++f) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 6; ++c) row.push_back(p.pelvis(f, c));
    for (int k = 0; k < p.weights.cols(); ++k) row.push_back(p.weights(f, k));
    j["params"].push_back(std::move(row));
  }
  j["key_poses"] = nlohmann::json::parse(KeyPosesToJson(keys, skeleton));
  return j.dump(1);
}

std::string TenParametersCsv(const Prediction& p, const KeyPoses& keys) {
  std::ostringstream out;
  out << "frame,tx,ty,tz,rx_deg,ry_deg,rz_deg";
  for (int k : keys.key_frames) out << ",w_key" << k;
  out << "\n";
  char number[40];
  auto put = [&](double v) {
    std::snprintf(number, sizeof(number), ",%.9g", v);
    out << number;
  };
  for (int f = 0; f < p.weights.rows(); ++f) {
    out << f;
    for (int c = 0; c < 6; ++c) put(p.pelvis(f, c));
    for (int k = 0; k < p.weights.cols(); ++k) put(p.weights(f, k));
    out << "\n";
  }
  return out.str();
}

std::string KeyFramesJson(const std::vector<int>& keys, const std::string& criterion,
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

Result<TenParameterRig> MakeTenParameterRig(const TenParameters& params, const Skeleton& skeleton,
                                            const std::string& rig_name,
                                            const TenParameterRigOptions& options) {
  const std::string name = BaseName(params.source_path);
  const int pelvis = skeleton.Find(params.pelvis_joint);
  if (pelvis < 0)
    return InvalidArgument(name + ": pelvis joint '" + params.pelvis_joint + "' is not in " +
                           rig_name);
  TenParameterRig out;
  KEYANIM_ASSIGN_OR_RETURN(out.keys, KeyPosesFromJsonText(params.key_poses_json, params.source_path,
                                                          skeleton, rig_name, params.key_frames));
  // Same layout options as PredictFromWeights, so the vectors are predict's.
  PoseLayoutOptions lo;
  lo.blend = params.blend;
  lo.size = options.rig_size;
  KEYANIM_ASSIGN_OR_RETURN(out.layout, MakePoseLayout(skeleton, pelvis, out.keys.poses, lo));
  out.key_vectors.resize(out.keys.num_keys(), out.layout.size());
  for (int k = 0; k < out.keys.num_keys(); ++k)
    out.key_vectors.row(k) = EncodePose(out.layout, skeleton, out.keys.poses[k]);
  return out;
}

std::vector<Transform> EvaluateTenParameters(const TenParameterRig& rig, const Skeleton& skeleton,
                                             const Eigen::RowVectorXd& row) {
  const int nc = static_cast<int>(rig.key_vectors.rows());
  Eigen::RowVectorXd y = row.segment(6, nc) * rig.key_vectors;
  // The pelvis block of a pose vector is its model-space pose relative to
  // rest; writing the 6 parameters there (instead of the blended block) lets
  // DecodePose solve the pelvis's local transform under its parent chain.
  const int p = rig.layout.pelvis;
  const Eigen::Matrix4d rest = skeleton.RestModelMatrices()[p];
  const Transform rest_model = Transform::FromMatrix(rest);
  y.head<3>() = row.head<3>() - rest.topRightCorner<3, 1>().transpose();
  const Eigen::Quaterniond r = FromEulerXyzDeg(row.segment<3>(3).transpose());
  y.segment(3, rig.layout.rotation_width()) =
      EncodeRotation(rig.layout.blend, rest_model.rotation.conjugate() * r).transpose();
  return DecodePose(rig.layout, skeleton, y);
}

}  // namespace keyanim
