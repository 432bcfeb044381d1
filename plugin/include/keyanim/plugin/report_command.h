// `keyanim report MODEL --out report.html`: one self-contained HTML page
// (inline SVG plots, silhouettes as base64 PNG data URIs, no network) showing
// what the analysis found: contact sheet with the keys, energy curve, the
// first four trajectories raw and Fourier-filtered with their extrema, the
// keys of two criteria (condition number, spline fit), the cycle starts and
// the mean cycle. The numbers behind every plot are also embedded as JSON
// (<script type="application/json" id="report-data">) so tests and tools can
// read them; a small script sets document.title to "ok" once it has checked
// that every plot rendered (a headless browser test reads the title).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/cycles/cycles.h"
#include "keyanim/model/analysis_model.h"

namespace keyanim {

struct ReportCommandOptions {
  std::string model;
  std::string out;        // report.html
  std::string cycles;     // cycles file; empty = MODEL.cycles.json when present, else computed
  std::vector<int> keys;  // keys to highlight; empty = the condition criterion's
  int num_keys = 4;
  int max_thumbnails = 200;  // contact sheet: every k-th frame beyond this many
  bool quiet = false;
};

// The numbers behind the plots.
struct ReportData {
  std::string model_path;
  int num_frames = 0, width = 0, height = 0, num_components = 0;
  double fps = 0;
  Eigen::VectorXd energy_curve;                  // cumulative fraction per component
  Eigen::MatrixXd raw;                           // n x c (c = min(4, nv)) raw trajectories
  Eigen::MatrixXd filtered;                      // n x c, or empty
  std::vector<std::vector<int>> maxima, minima;  // per plotted component, frames (filtered curve)
  std::vector<int> keys;                         // highlighted (given or condition)
  std::vector<int> condition_keys;               // condition-number criterion
  double condition = 0;
  std::vector<int> spline_keys;  // spline-fit criterion
  bool has_cycles = false;
  CycleAnalysis cycles;
  std::vector<std::string> thumbnails;  // frame file paths in the contact sheet
  std::vector<int> thumbnail_frames;
};

// Local extrema of a curve: frames t with v(t) > both neighbours (maxima) or
// < both (minima), ends excluded; plateaus count once, at their first frame.
void CurveExtrema(const Eigen::VectorXd& v, std::vector<int>* maxima, std::vector<int>* minima);

Result<ReportData> BuildReportData(const ReportCommandOptions& options);
// The page; errors only when a thumbnail cannot be read.
Result<std::string> RenderReportHtml(const ReportData& data);
Status RunReport(const ReportCommandOptions& options);

}  // namespace keyanim
