// Shared by the cycles tests on ../shared/data/clips: clip.json's figures,
// silhouettes from the exact masks through keyanim's own pipeline, and the
// cycle analysis of a set of silhouettes.
#pragma once

#include <string>

#include "keyanim/cycles/cycles.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::testing {

struct ClipInfo {
  int frames = 0, cycle_frames = 0;
  double fps = 0;
};
ClipInfo ReadClipInfo(const std::string& clip_json);

// ExtractSilhouettes on CLIP/masks against a black background written into
// `tmp`, so cleaning, crop, binarisation and blur are the video path's.
Result<Silhouettes> ExactMaskSilhouettes(const std::string& clip_dir, const std::string& tmp);

// AnalyzeFrames (default options) then AnalyzeCycles (default options) with the
// maxima on the Fourier-filtered first component. `model` receives the analysis if set.
Result<CycleAnalysis> CyclesOf(const Silhouettes& s, double fps, AnalysisModel* model = nullptr);

}  // namespace keyanim::testing
