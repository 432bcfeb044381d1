// `keyanim report MODEL --out report.html`: one self-contained HTML page
// (inline SVG plots, silhouettes as base64 PNG data URIs, no network) showing
// what the analysis found: contact sheet with the keys, energy curve, the
// first four trajectories raw and Fourier-filtered with their extrema, the
// keys of two criteria (condition number, spline fit), the spline fit of the
// PC trajectories with the frame clusters (fig. 5.5), the cycle starts and
// the mean cycle of the PCs and of the predicted 10-parameter poses (fig.
// 5.7-5.8); with a ground truth, the error against key count per criterion
// (fig. 4.14) and per-joint error bars of the prediction. The numbers behind every plot are also
// embedded as JSON
// (<script type="application/json" id="report-data">) so tests and tools can
// read them; a small script sets document.title to "ok" once it has checked
// that every plot rendered (a headless browser test reads the title).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "keyanim/anim/evaluate.h"
#include "keyanim/app/messages.h"
#include "keyanim/app/staging.h"
#include "keyanim/base/status.h"
#include "keyanim/cycles/cycles.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/model/key_model.h"

namespace keyanim::app {

struct ReportOptions {
  std::string model;
  std::string out;        // report.html
  std::string cycles;     // cycles file; empty = MODEL.cycles.json when present, else computed
  std::vector<int> keys;  // keys to highlight; empty = the condition criterion's
  int num_keys = 4;
  int max_thumbnails = 200;  // contact sheet: every k-th frame beyond this many
  // What `keyanim run` knows; each empty field is taken from run.json beside
  // MODEL (keyanim run writes it), so a run folder's report needs no flags.
  std::string params;     // OUT.params.json; empty = run's / animation.params.json beside MODEL
  std::string truth;      // ground-truth CSV (<anim>.gt.csv); empty = run's --poses when a .csv
  std::string frame_map;  // clip.json: video frame i shows truth frame anim_frame[i]
  std::string anim;       // predicted animation (glb) for the per-joint errors;
                          // empty = animation.glb beside MODEL when a truth is known
  std::string rig;        // rig whose skeleton reads the truth; empty = run's, else `anim`'s
  // Key model for the error against key count; unset = run's, else affine.
  std::optional<KeyModelVariant> variant;
  bool fourier = false;  // key model on the filtered trajectories (run.json's "fourier")
  // Error against key count: 1..min(n, error_max_keys) keys; the exhaustive
  // criteria only up to these many combinations (condition number; optimal and
  // the mean over all key sets).
  int error_max_keys = 12;
  double max_condition_combinations = 2e7;
  double max_exhaustive_combinations = 2e5;
  // `keyanim run`'s staging folder: the page records (and finds the
  // silhouettes at) the destination's paths.
  FolderAlias staged;
  Status Validate() const;  // InvalidArgument: no model or out, num_keys < 1, max_thumbnails < 1
};

// Fig. 5.5: the spline of keys/spline.h through the control points of
// SelectKeysByCluster, the control points' classes in the (PC1, PC2) plane,
// and each class's frame nearest its centroid (the keys).
struct ClusterFitData {
  std::vector<int> control_points, labels, keys;
  Eigen::MatrixXd centroids;  // classes x 2, (PC1, PC2) means of the control points
  int samples_per_frame = 4;
  Eigen::MatrixXd spline;  // ((n - 1) s + 1) x 2: the fitted PC1, PC2 at t = i / s
};

// Fig. 4.14: the study's err of the key model (Euler angles blended, keys
// posed from the truth) as a mean per parameter, mean |Ŷ − Y_ref| in degrees over
// the frames and the moving joints' rest-relative XYZ Euler angles, for each key
// count and criterion. NaN where not computed (too many combinations,
// singular key set, or a criterion that needs more components).
struct KeyCountErrorData {
  std::string variant;
  int num_parameters = 0;  // columns of Y_ref: 3 x moving joints
  std::vector<int> num_keys;
  std::vector<std::string> criteria;                // condition, spline, cluster, optimal
  std::vector<std::vector<double>> error;           // [criterion][key count]
  std::vector<std::vector<std::vector<int>>> keys;  // [criterion][key count]
  std::vector<double> mean_all;  // mean over every non-singular key set (NaN: too many)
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
  // Why the spline keys and the cluster figure are left out ("" when drawn):
  // the iterative spline fit is run on clips of up to kMaxSplineFrames.
  std::string spline_note;
  bool has_cluster = false;
  ClusterFitData cluster;
  bool has_cycles = false;
  CycleAnalysis cycles;
  std::string cycles_note;  // why there are no cycles
  bool has_parameter_cycles = false;
  ParameterCycles parameter_cycles;
  std::string parameter_note;  // why there are none ("" when no params file)
  std::string truth_path, anim_path;
  bool has_key_count_errors = false;
  KeyCountErrorData key_count_errors;
  std::string truth_note;  // why the truth sections are missing
  bool has_evaluation = false;
  EvaluationReport evaluation;          // the prediction (anim) against the truth
  std::vector<std::string> thumbnails;  // frame file paths in the contact sheet
  std::vector<int> thumbnail_frames;
};

// Local extrema of a curve: frames t with v(t) > both neighbours (maxima) or
// < both (minima), ends excluded; plateaus count once, at their first frame.
void CurveExtrema(const Eigen::VectorXd& v, std::vector<int>* maxima, std::vector<int>* minima);

Result<ReportData> BuildReportData(const ReportOptions& options);
// The page; errors only when a thumbnail cannot be read.
Result<std::string> RenderReportHtml(const ReportData& data);

struct ReportResult {
  std::string out;   // the page written
  size_t bytes = 0;  // its size
  Messages messages;
};
Result<ReportResult> RunReport(const ReportOptions& options);

}  // namespace keyanim::app
