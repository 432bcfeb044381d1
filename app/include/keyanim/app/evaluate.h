// `keyanim evaluate`: an animation file against a ground-truth CSV
// (anim/evaluate.h), as text or JSON; with the key frames the animation was
// predicted from, also against the span floor of those keys
// (span_floor_report.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/app/messages.h"
#include "keyanim/app/span_floor_report.h"
#include "keyanim/base/status.h"

namespace keyanim::app {

struct EvaluateJobOptions {
  std::string anim;                   // glb (or any rig file ImportRig reads) with the animation
  std::string animation;              // its animation name; empty = the first
  std::string truth;                  // <anim>.gt.csv
  std::string frame_map;              // clip.json, optional: anim frame i <-> truth frame map[i]
  double moving_threshold_deg = 1.0;  // joints whose true rotation spans more are scored
  bool json = false;                  // the report as JSON (else text)
  // The key frames (0-based frames of ANIM) the animation was predicted from;
  // non-empty = also the span floor of these keys, their poses the truth's at
  // those frames (the ground-truth key poses of the study and the ablation),
  // blended in `blend` (the prediction's blend space).
  std::vector<int> keys;
  BlendSpace blend = BlendSpace::kQuaternion;
  // InvalidArgument: no anim, no truth, threshold < 0, a negative or repeated key.
  Status Validate() const;
};

struct EvaluateResult {
  EvaluationReport report;
  std::optional<SpanFloorComparison> floor;  // with keys
  Messages messages;                         // the report (kOutput), text or JSON
};

Result<EvaluateResult> RunEvaluate(const EvaluateJobOptions& options);

// The report as `keyanim evaluate` prints it: a summary then one row per
// moving joint; JSON with every joint (ends with a newline).
std::string EvaluationReportText(const EvaluationReport& report);
std::string EvaluationReportJson(const EvaluationReport& report);
// The same with the floor under "span_floor" (SpanFloorJson).
std::string EvaluationReportJson(const EvaluationReport& report, const SpanFloorComparison& floor);

}  // namespace keyanim::app
