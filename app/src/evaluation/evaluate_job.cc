#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "keyanim/anim/ground_truth.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/app/evaluate.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"

namespace keyanim::app {

Status EvaluateJobOptions::Validate() const {
  if (anim.empty()) return InvalidArgument("evaluate: no animation file given");
  if (truth.empty()) return InvalidArgument("--truth is required");
  if (!(moving_threshold_deg >= 0))
    return InvalidArgument("--moving-threshold must be >= 0 degrees");
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] < 0) return InvalidArgument(fmt::format("--keys: key {} is negative", keys[i]));
    for (size_t k = 0; k < i; ++k)
      if (keys[k] == keys[i])
        return InvalidArgument(fmt::format("--keys: key {} is repeated", keys[i]));
  }
  return Status::Ok();
}

namespace {

Result<EvaluateResult> Evaluate(const EvaluateJobOptions& o) {
  RigImportOptions io;
  io.require_skin = false;
  KEYANIM_ASSIGN_OR_RETURN(Rig anim, ImportRig(o.anim, io));
  const std::string name = BaseName(o.anim);
  if (anim.clips.empty()) return InvalidArgument(name + ": has no animation to evaluate");
  const Clip* clip = &anim.clips[0];
  if (!o.animation.empty()) {
    clip = anim.FindClip(o.animation);
    if (!clip) return NotFound(name + ": no animation named '" + o.animation + "'");
  }
  KEYANIM_ASSIGN_OR_RETURN(NamedClip named, ReadGroundTruthCsv(o.truth));
  KEYANIM_ASSIGN_OR_RETURN(Clip truth, MatchClipToSkeleton(named, anim.skeleton, name));
  std::optional<FrameMap> map;
  if (!o.frame_map.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(FrameMap m, ReadFrameMap(o.frame_map));
    map = std::move(m);
  }
  KEYANIM_ASSIGN_OR_RETURN(Clip truth_frames, ResampleByFrameMap(truth, map ? &*map : nullptr,
                                                                 clip->num_frames(), o.truth));
  keyanim::EvaluateOptions eo;
  eo.moving_threshold_deg = o.moving_threshold_deg;
  Result<EvaluationReport> report = EvaluateAnimation(anim.skeleton, *clip, truth_frames, eo);
  if (!report.ok()) return report.status().WithContext(name);
  EvaluateResult r;
  r.report = std::move(*report);
  if (o.keys.empty()) return r;
  for (int k : o.keys)
    if (k >= clip->num_frames())
      return InvalidArgument(fmt::format("{}: key {} is out of range (the animation has {} frames)",
                                         name, k, clip->num_frames()));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses,
                           KeyPosesFromClip(truth_frames, o.keys, nullptr, o.truth));
  Result<SpanFloorComparison> floor = CompareToSpanFloor(
      anim.skeleton, anim.PelvisJoint(), anim.Size(), poses, truth_frames, r.report, o.blend, eo);
  if (!floor.ok()) return floor.status().WithContext(name);
  r.floor = std::move(*floor);
  return r;
}

}  // namespace

Result<EvaluateResult> RunEvaluate(const EvaluateJobOptions& o) {
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  KEYANIM_ASSIGN_OR_RETURN(EvaluateResult r, Evaluate(o));
  if (o.json)
    r.messages.Output(r.floor ? EvaluationReportJson(r.report, *r.floor)
                              : EvaluationReportJson(r.report));
  else
    r.messages.Output(EvaluationReportText(r.report) + (r.floor ? SpanFloorText(*r.floor) : ""));
  return r;
}

std::string EvaluationReportText(const EvaluationReport& r) {
  std::string s = fmt::format(
      "frames {}, moving joints {}\nmean_joint_error_deg {:.3f}\nmax_joint_error_deg {:.3f}\n"
      "euler_abs_error_deg {:.3f}\neuler_abs_error_sum_deg {:.1f}\n"
      "{:<24} {:>9} {:>9} {:>9} {:>9}\n",
      r.num_frames, r.num_moving_joints, r.mean_joint_error_deg, r.max_joint_error_deg,
      r.euler_abs_error_deg, r.euler_abs_error_sum_deg, "joint", "range", "mean", "max", "euler");
  for (const JointError& j : r.joints) {
    if (!j.moving) continue;
    s += fmt::format("{:<24} {:>9.2f} {:>9.3f} {:>9.3f} {:>9.3f}\n", j.name, j.range_deg,
                     j.mean_deg, j.max_deg, j.euler_abs_deg);
  }
  return s;
}

std::string EvaluationReportJson(const EvaluationReport& r) {
  nlohmann::json j;
  j["frames"] = r.num_frames;
  j["moving_joints"] = r.num_moving_joints;
  j["mean_joint_error_deg"] = r.mean_joint_error_deg;
  j["max_joint_error_deg"] = r.max_joint_error_deg;
  j["euler_abs_error_deg"] = r.euler_abs_error_deg;
  j["euler_abs_error_sum_deg"] = r.euler_abs_error_sum_deg;
  j["joints"] = nlohmann::json::array();
  for (const JointError& e : r.joints)
    j["joints"].push_back({{"name", e.name},
                           {"moving", e.moving},
                           {"range_deg", e.range_deg},
                           {"mean_deg", e.mean_deg},
                           {"max_deg", e.max_deg},
                           {"euler_abs_deg", e.euler_abs_deg}});
  return j.dump(1) + "\n";
}

std::string EvaluationReportJson(const EvaluationReport& report, const SpanFloorComparison& floor) {
  nlohmann::json j = nlohmann::json::parse(EvaluationReportJson(report));
  j["span_floor"] = nlohmann::json::parse(SpanFloorJson(floor));
  return j.dump(1) + "\n";
}

}  // namespace keyanim::app
