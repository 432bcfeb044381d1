#include "keyanim/anim/ground_truth.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/json_int.h"
#include "keyanim/base/file_util.h"

namespace keyanim {

namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool ParseDouble(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && std::isfinite(*v);
}

bool ParseInt(const std::string& s, int* v) {
  double d;
  // Out-of-range values are refused: converting them to int is undefined.
  if (!ParseDouble(s, &d) || d != std::floor(d) || std::abs(d) > 1e9) return false;
  *v = static_cast<int>(d);
  return true;
}

struct Row {
  int frame, joint, parent;
  std::string name;
  Transform t;
};

Result<Row> ParseRow(const std::string& line, const std::string& where) {
  std::vector<std::string> c = SplitCsv(line);
  if (c.size() != 15)
    return DataLoss(where + ": expected 15 columns, found " + std::to_string(c.size()));
  Row r;
  double v[15];
  if (!ParseInt(c[0], &r.frame) || !ParseInt(c[2], &r.joint) || !ParseInt(c[4], &r.parent))
    return DataLoss(where + ": frame, joint_index or parent_index is not an integer");
  for (int i : {5, 6, 7, 8, 12, 13, 14})
    if (!ParseDouble(c[i], &v[i]))
      return DataLoss(where + ": column " + std::to_string(i + 1) + " ('" + c[i] +
                      "') is not a finite number");
  r.name = c[3];
  r.t.rotation = Eigen::Quaterniond(v[8], v[5], v[6], v[7]);
  if (std::abs(r.t.rotation.norm() - 1.0) > 1e-3)
    return DataLoss(where + ": quaternion is not unit length");
  r.t.rotation.normalize();
  r.t.translation = Eigen::Vector3d(v[12], v[13], v[14]);
  return r;
}

}  // namespace

Result<NamedClip> ReadGroundTruthCsv(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  const std::string& name = path;  // errors name the file as the user gave it
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("frame,time_s,joint_index,joint", 0) != 0)
    return DataLoss(name +
                    ": not a ground-truth CSV (header must start with "
                    "frame,time_s,joint_index,joint)");
  NamedClip out;
  out.source_path = path;
  out.clip.name = BaseName(path);
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    KEYANIM_ASSIGN_OR_RETURN(Row r, ParseRow(line, name + ":" + std::to_string(line_no)));
    const std::string where = name + ":" + std::to_string(line_no);
    if (r.frame == 0 && r.joint == static_cast<int>(out.joint_names.size())) {
      out.joint_names.push_back(r.name);
      out.parent_indices.push_back(r.parent);
    }
    const int nj = static_cast<int>(out.joint_names.size());
    if (r.frame == out.clip.num_frames()) out.clip.frames.emplace_back();
    if (r.frame != out.clip.num_frames() - 1 || r.joint < 0 || r.joint >= nj ||
        out.joint_names[r.joint] != r.name ||
        r.joint != static_cast<int>(out.clip.frames.back().size()))
      return DataLoss(where +
                      ": rows out of order (expected frames 0..N-1, each with joints "
                      "0..J-1 in order)");
    out.clip.frames.back().push_back(r.t);
  }
  if (out.clip.frames.empty()) return DataLoss(name + ": no data rows");
  for (int f = 0; f < out.clip.num_frames(); ++f)
    if (out.clip.frames[f].size() != out.joint_names.size())
      return DataLoss(name + ": frame " + std::to_string(f) + " has " +
                      std::to_string(out.clip.frames[f].size()) + " joints, frame 0 has " +
                      std::to_string(out.joint_names.size()));
  return out;
}

Result<Clip> MatchClipToSkeleton(const NamedClip& named, const Skeleton& skeleton,
                                 const std::string& rig_name) {
  const std::string src = BaseName(named.source_path);
  std::map<std::string, int> by_name;
  for (size_t i = 0; i < named.joint_names.size(); ++i) by_name[named.joint_names[i]] = int(i);
  std::vector<int> from(skeleton.num_joints(), -1);
  std::vector<std::string> missing, extra;
  for (int j = 0; j < skeleton.num_joints(); ++j) {
    auto it = by_name.find(skeleton.names[j]);
    if (it == by_name.end())
      missing.push_back(skeleton.names[j]);
    else
      from[j] = it->second;
  }
  for (const std::string& n : named.joint_names)
    if (skeleton.Find(n) < 0) extra.push_back(n);
  auto more = [](size_t n) { return n > 1 ? " (and " + std::to_string(n - 1) + " more)" : ""; };
  if (!missing.empty())
    return InvalidArgument(src + ": joint '" + missing[0] + "' of the rig " + rig_name +
                           " is missing" + more(missing.size()) +
                           ": the poses do not match the rig");
  if (!extra.empty())
    return InvalidArgument(src + ": joint '" + extra[0] + "' is not in the rig " + rig_name +
                           more(extra.size()) + ": the poses do not match the rig");
  Clip clip;
  clip.name = named.clip.name;
  clip.fps = named.clip.fps;
  clip.has_translation.assign(skeleton.num_joints(), false);
  for (const auto& frame : named.clip.frames) {
    std::vector<Transform> f(skeleton.num_joints());
    for (int j = 0; j < skeleton.num_joints(); ++j) {
      f[j] = frame[from[j]];
      f[j].scale = skeleton.rest_local[j].scale;
      if ((f[j].translation - skeleton.rest_local[j].translation).norm() > 1e-9)
        clip.has_translation[j] = true;
    }
    clip.frames.push_back(std::move(f));
  }
  return clip;
}

NamedClip NameClip(const Clip& clip, const Skeleton& skeleton, const std::string& source) {
  NamedClip named;
  named.source_path = source;
  named.joint_names = skeleton.names;
  named.parent_indices = skeleton.parents;
  named.clip = clip;
  return named;
}

Result<FrameMap> ReadFrameMap(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  const std::string& name = path;
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return DataLoss(name + ": not valid JSON");
  if (!j.contains("records") || !j["records"].is_array() || j["records"].empty())
    return DataLoss(name + ": no 'records' array (not a clip.json frame map)");
  FrameMap map;
  map.source_path = path;
  if (j.contains("source_glb") && j["source_glb"].is_string()) map.source_glb = j["source_glb"];
  if (j.contains("animation") && j["animation"].is_string()) map.animation = j["animation"];
  for (size_t i = 0; i < j["records"].size(); ++i) {
    const nlohmann::json& r = j["records"][i];
    int frame = -1;
    try {
      if (r.is_object() && r.contains("anim_frame"))
        frame = internal::JsonInt(r["anim_frame"], "anim_frame", 0, INT32_MAX);
    } catch (const internal::JsonIntError&) {
      frame = -1;
    }
    if (frame < 0)
      return DataLoss(name + ": records[" + std::to_string(i) +
                      "] has no anim_frame in 0..2147483647");
    map.anim_frame.push_back(frame);
  }
  return map;
}

Result<Clip> ResampleByFrameMap(const Clip& clip, const FrameMap* map, int num_video_frames,
                                const std::string& clip_source) {
  if (map && map->num_frames() < num_video_frames)
    return InvalidArgument(BaseName(map->source_path) + ": maps " +
                           std::to_string(map->num_frames()) + " video frames, need " +
                           std::to_string(num_video_frames));
  Clip out;
  out.name = clip.name;
  out.fps = clip.fps;
  out.has_translation = clip.has_translation;
  for (int i = 0; i < num_video_frames; ++i) {
    const int f = map ? map->anim_frame[i] : i;
    if (f >= clip.num_frames())
      return InvalidArgument(BaseName(clip_source) + ": has " + std::to_string(clip.num_frames()) +
                             " frames, video frame " + std::to_string(i) + " needs frame " +
                             std::to_string(f));
    out.frames.push_back(clip.frames[f]);
  }
  return out;
}

}  // namespace keyanim
