#include "keyanim/app/span_floor_report.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "keyanim/model/key_model.h"
#include "keyanim/weights/span_floor.h"

namespace keyanim::app {

namespace {

double Ratio(double error, double floor) {
  if (floor > 0) return error / floor;
  return error > 0 ? std::numeric_limits<double>::infinity() : 1.0;
}

std::string RatioText(double r) {
  return std::isinf(r) ? std::string("inf") : fmt::format("{:.2f}", r);
}

nlohmann::json RatioJson(double r) { return std::isinf(r) ? nlohmann::json() : nlohmann::json(r); }

}  // namespace

double JointFloor::ratio() const { return Ratio(error_deg, floor_deg); }
double SpanFloorComparison::ratio() const { return Ratio(error_deg, floor_deg); }

Result<SpanFloorComparison> CompareToSpanFloor(const Skeleton& skeleton, int pelvis,
                                               double rig_size, const KeyPoses& keys,
                                               const Clip& truth, const EvaluationReport& achieved,
                                               BlendSpace blend, const EvaluateOptions& evaluate) {
  if (static_cast<int>(achieved.joints.size()) != skeleton.num_joints())
    return InvalidArgument(fmt::format("span floor: the report has {} joints, the skeleton {}",
                                       achieved.joints.size(), skeleton.num_joints()));
  SpanFloorOptions fo;
  fo.blend = blend;
  fo.rig_size = rig_size;
  fo.evaluate = evaluate;
  KEYANIM_ASSIGN_OR_RETURN(SpanFloor floor, ComputeSpanFloor(skeleton, pelvis, keys, truth, fo));
  SpanFloorComparison c;
  c.keys = keys.key_frames;
  c.blend = blend;
  c.error_deg = achieved.mean_joint_error_deg;
  c.floor_deg = floor.floor_deg();
  for (size_t j = 0; j < achieved.joints.size(); ++j) {
    const JointError& a = achieved.joints[j];
    if (!a.moving) continue;
    c.joints.push_back({a.name, a.mean_deg, floor.report.joints[j].mean_deg});
  }
  return c;
}

std::string SpanFloorText(const SpanFloorComparison& c) {
  std::string s = fmt::format(
      "span_floor_keys {} ({} blend)\nspan_floor_deg {:.3f}\nerror_to_floor {}\n"
      "{:<24} {:>9} {:>9} {:>9}\n",
      FormatKeys(c.keys), BlendSpaceName(c.blend), c.floor_deg, RatioText(c.ratio()), "joint",
      "mean", "floor", "ratio");
  for (const JointFloor& j : c.joints)
    s += fmt::format("{:<24} {:>9.3f} {:>9.3f} {:>9}\n", j.name, j.error_deg, j.floor_deg,
                     RatioText(j.ratio()));
  return s;
}

std::string SpanFloorJson(const SpanFloorComparison& c) {
  nlohmann::json j = {{"keys", c.keys},
                      {"blend", BlendSpaceName(c.blend)},
                      {"floor_deg", c.floor_deg},
                      {"error_deg", c.error_deg},
                      {"error_to_floor", RatioJson(c.ratio())},
                      {"joints", nlohmann::json::array()}};
  for (const JointFloor& e : c.joints)
    j["joints"].push_back({{"name", e.name},
                           {"error_deg", e.error_deg},
                           {"floor_deg", e.floor_deg},
                           {"error_to_floor", RatioJson(e.ratio())}});
  return j.dump(1) + "\n";
}

}  // namespace keyanim::app
