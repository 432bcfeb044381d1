#include "keyanim/anim/key_poses.h"

#include <map>
#include <nlohmann/json.hpp>

#include "base/json_format.h"
#include "base/json_int.h"
#include "keyanim/base/file_util.h"

namespace keyanim {

Result<KeyPoses> KeyPosesFromClip(const Clip& clip, const std::vector<int>& keys,
                                  const FrameMap* map, const std::string& source) {
  KeyPoses out;
  out.source_path = source;
  out.key_frames = keys;
  for (int k : keys) {
    if (map && (k < 0 || k >= map->num_frames()))
      return InvalidArgument(BaseName(map->source_path) + ": no record for key " +
                             std::to_string(k) + " (it maps " + std::to_string(map->num_frames()) +
                             " video frames)");
    const int f = map ? map->anim_frame[k] : k;
    if (f < 0 || f >= clip.num_frames())
      return InvalidArgument(BaseName(source) + ": no pose for key " + std::to_string(k) +
                             " (frame " + std::to_string(f) + "; the animation has " +
                             std::to_string(clip.num_frames()) + " frames)");
    out.poses.push_back(clip.frames[f]);
  }
  return out;
}

Result<KeyPoses> ReadKeyPosesJson(const std::string& path, const Skeleton& skeleton,
                                  const std::string& rig_name, const std::vector<int>& keys) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return KeyPosesFromJsonText(text, path, skeleton, rig_name, keys);
}

Result<KeyPoses> KeyPosesFromJsonText(const std::string& text, const std::string& path,
                                      const Skeleton& skeleton, const std::string& rig_name,
                                      const std::vector<int>& keys) {
  const std::string& name = path;  // errors name the file as the user gave it
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !internal::HasJsonFormat(j, "keyanim.key_poses"))
    return DataLoss(name + ": not a keyanim.key_poses JSON file");
  if (!j.contains("joints") || !j["joints"].is_array() || !j.contains("keys") ||
      !j["keys"].is_array())
    return DataLoss(name + ": needs 'joints' and 'keys' arrays");
  // Read it as a named clip (one frame per key entry), then match by name.
  NamedClip named;
  named.source_path = path;
  std::map<int, int> entry_of_frame;
  try {
    for (const auto& n : j["joints"]) named.joint_names.push_back(n.get<std::string>());
    const size_t nj = named.joint_names.size();
    for (size_t e = 0; e < j["keys"].size(); ++e) {
      const auto& k = j["keys"][e];
      const auto& rot = k.at("rotations");
      const bool has_t = k.contains("translations");
      if (rot.size() != nj || (has_t && k["translations"].size() != nj))
        return DataLoss(name + ": keys[" + std::to_string(e) + "] has " +
                        std::to_string(rot.size()) + " rotations for " + std::to_string(nj) +
                        " joints");
      std::vector<Transform> pose(nj);
      for (size_t i = 0; i < nj; ++i) {
        pose[i].rotation =
            Eigen::Quaterniond(rot[i].at(3).get<double>(), rot[i].at(0).get<double>(),
                               rot[i].at(1).get<double>(), rot[i].at(2).get<double>());
        if (!(pose[i].rotation.norm() > 1e-6))
          return DataLoss(name + ": keys[" + std::to_string(e) + "] joint '" +
                          named.joint_names[i] + "' has a zero quaternion");
        pose[i].rotation.normalize();
        if (has_t)
          for (int c = 0; c < 3; ++c)
            pose[i].translation[c] = k["translations"][i].at(c).get<double>();
      }
      // Joints without translations keep the rig's rest translation.
      if (!has_t)
        for (size_t i = 0; i < nj; ++i) {
          const int sj = skeleton.Find(named.joint_names[i]);
          if (sj >= 0) pose[i].translation = skeleton.rest_local[sj].translation;
        }
      entry_of_frame[internal::JsonInt(k.at("frame"), "frame")] = static_cast<int>(e);
      named.clip.frames.push_back(std::move(pose));
    }
  } catch (const std::exception& e) {
    return DataLoss(name + ": malformed key poses: " + e.what());
  }
  KEYANIM_ASSIGN_OR_RETURN(Clip clip, MatchClipToSkeleton(named, skeleton, rig_name));
  KeyPoses out;
  out.source_path = path;
  out.key_frames = keys;
  for (int k : keys) {
    auto it = entry_of_frame.find(k);
    if (it == entry_of_frame.end())
      return InvalidArgument(name + ": no pose for key " + std::to_string(k));
    out.poses.push_back(clip.frames[it->second]);
  }
  return out;
}

std::string KeyPosesToJson(const KeyPoses& poses, const Skeleton& skeleton) {
  nlohmann::json j;
  j["format"] = "keyanim.key_poses";
  j["version"] = 1;
  j["joints"] = skeleton.names;
  j["keys"] = nlohmann::json::array();
  for (int k = 0; k < poses.num_keys(); ++k) {
    nlohmann::json e;
    e["frame"] = poses.key_frames[k];
    e["rotations"] = nlohmann::json::array();
    e["translations"] = nlohmann::json::array();
    for (const Transform& t : poses.poses[k]) {
      e["rotations"].push_back({t.rotation.x(), t.rotation.y(), t.rotation.z(), t.rotation.w()});
      e["translations"].push_back({t.translation.x(), t.translation.y(), t.translation.z()});
    }
    j["keys"].push_back(std::move(e));
  }
  return j.dump(1);
}

Result<Prediction> PredictFromWeights(const Skeleton& skeleton, int pelvis, const KeyPoses& keys,
                                      const Eigen::MatrixXd& weights,
                                      const PredictOptions& options) {
  if (weights.cols() != keys.num_keys())
    return InvalidArgument("key weights have " + std::to_string(weights.cols()) + " columns for " +
                           std::to_string(keys.num_keys()) + " keys");
  if (!weights.allFinite()) return InvalidArgument("key weights are not finite");
  PoseLayoutOptions lo;
  lo.blend = options.blend;
  lo.size = options.rig_size;
  KEYANIM_ASSIGN_OR_RETURN(PoseLayout layout, MakePoseLayout(skeleton, pelvis, keys.poses, lo));
  Prediction out;
  out.layout = layout;
  out.key_vectors.resize(keys.num_keys(), layout.size());
  for (int k = 0; k < keys.num_keys(); ++k)
    out.key_vectors.row(k) = EncodePose(layout, skeleton, keys.poses[k]);
  out.weights = weights;
  const Eigen::MatrixXd y_hat = weights * out.key_vectors;
  out.clip.name = options.clip_name;
  out.clip.fps = options.fps;
  out.clip.has_translation.assign(skeleton.num_joints(), false);
  out.clip.has_translation[pelvis] = true;
  for (int j : layout.translated_joints) out.clip.has_translation[j] = true;
  out.pelvis.resize(weights.rows(), 6);
  for (int f = 0; f < weights.rows(); ++f) {
    out.clip.frames.push_back(DecodePose(layout, skeleton, y_hat.row(f)));
    out.pelvis.row(f) = PelvisSixDof(skeleton, pelvis, out.clip.frames.back());
  }
  return out;
}

}  // namespace keyanim
