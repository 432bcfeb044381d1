#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "keyanim/app/cycles.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/key_selection.h"
#include "keyanim/app/report.h"
#include "keyanim/base/file_util.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/keys/spline.h"
#include "report/report_internal.h"
#include "report/svg_plot.h"

namespace keyanim::app {

// The spline criterion's iterative fit grows faster than the clip: past this
// many frames (a 10,000-frame clip took minutes in it) the report leaves its
// keys and the cluster figure out, and says so.
constexpr int kMaxSplineFrames = 2000;
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using report::Col;
using report::Escape;
using report::Frames;
using report::kColors;
using report::ListText;
using report::Marker;
using report::Num;
using report::Plot;
using report::Series;

// RFC 4648 base64, hand-written: a dozen lines, no library of the stack has it.
std::string Base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(in[i]);
    const unsigned b1 = i + 1 < in.size() ? static_cast<unsigned char>(in[i + 1]) : 0;
    const unsigned b2 = i + 2 < in.size() ? static_cast<unsigned char>(in[i + 2]) : 0;
    const unsigned v = b0 << 16 | b1 << 8 | b2;
    out += t[v >> 18 & 63];
    out += t[v >> 12 & 63];
    out += i + 1 < in.size() ? t[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? t[v & 63] : '=';
  }
  return out;
}

json Columns(const Eigen::MatrixXd& m) {
  json cols = json::array();
  for (Eigen::Index c = 0; c < m.cols(); ++c) cols.push_back(Col(m, static_cast<int>(c)));
  return cols;
}

json CycleJson(const CycleAnalysis& c) {
  return {{"period_frames", c.period.period},
          {"period_seconds", c.period_seconds()},
          {"starts", c.starts},
          {"ends", c.ends},
          {"mean", Columns(c.mean)},
          {"stddev", Columns(c.stddev)}};
}

// NaN (not computed) as null: JSON has no NaN.
json Finite(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

json DataJson(const ReportData& d) {
  json j = {{"model", d.model_path},
            {"frames", d.num_frames},
            {"size", {d.width, d.height}},
            {"components", d.num_components},
            {"fps", d.fps},
            {"energy_curve", std::vector<double>(d.energy_curve.data(),
                                                 d.energy_curve.data() + d.energy_curve.size())},
            {"trajectories_raw", Columns(d.raw)},
            {"trajectories_filtered", Columns(d.filtered)},
            {"maxima", d.maxima},
            {"minima", d.minima},
            {"keys", d.keys},
            {"condition_keys", d.condition_keys},
            {"condition", d.condition},
            {"spline_keys", d.spline_keys},
            {"thumbnail_frames", d.thumbnail_frames}};
  if (d.has_cycles) j["cycles"] = CycleJson(d.cycles);
  if (!d.spline_note.empty()) j["spline_note"] = d.spline_note;
  if (d.has_cluster) {
    const ClusterFitData& c = d.cluster;
    j["cluster"] = {{"control_points", c.control_points},
                    {"labels", c.labels},
                    {"keys", c.keys},
                    {"centroids", Columns(c.centroids)},
                    {"samples_per_frame", c.samples_per_frame},
                    {"spline", Columns(c.spline)}};
  }
  if (d.has_key_count_errors) {
    const KeyCountErrorData& e = d.key_count_errors;
    json by = json::object();
    for (size_t c = 0; c < e.criteria.size(); ++c)
      by[e.criteria[c]] = {{"error", Finite(e.error[c])}, {"keys", e.keys[c]}};
    j["error_vs_keys"] = {{"variant", e.variant},           {"num_parameters", e.num_parameters},
                          {"num_keys", e.num_keys},         {"criteria", by},
                          {"mean_all", Finite(e.mean_all)}, {"truth", d.truth_path}};
  }
  if (d.has_evaluation) {
    const EvaluationReport& r = d.evaluation;
    json names = json::array(), mean = json::array(), mx = json::array();
    for (const JointError& e : r.joints)
      if (e.moving) names.push_back(e.name), mean.push_back(e.mean_deg), mx.push_back(e.max_deg);
    j["joint_errors"] = {{"anim", d.anim_path},
                         {"mean_joint_error_deg", r.mean_joint_error_deg},
                         {"max_joint_error_deg", r.max_joint_error_deg},
                         {"euler_abs_error_deg", r.euler_abs_error_deg},
                         {"joints", names},
                         {"mean_deg", mean},
                         {"max_deg", mx}};
  }
  if (d.has_parameter_cycles) {
    j["parameter_cycles"] = CycleJson(d.parameter_cycles.analysis);
    j["parameter_cycles"]["columns"] = d.parameter_cycles.columns;
    j["parameter_cycles"]["source"] = d.parameter_cycles.source;
  }
  return j;
}

}  // namespace

void CurveExtrema(const Eigen::VectorXd& v, std::vector<int>* maxima, std::vector<int>* minima) {
  maxima->clear(), minima->clear();
  const int n = static_cast<int>(v.size());
  for (int t = 1; t + 1 < n; ++t) {
    if (v(t) == v(t - 1)) continue;  // inside a plateau: counted at its first frame
    int e = t;
    while (e + 1 < n && v(e + 1) == v(t)) ++e;
    if (e + 1 >= n) break;
    if (v(t) > v(t - 1) && v(t) > v(e + 1)) maxima->push_back(t);
    if (v(t) < v(t - 1) && v(t) < v(e + 1)) minima->push_back(t);
  }
}

namespace {

// The PC cycles (the sidecar's when there is one) and the 10-parameter ones
// (the sidecar's block, else computed from the params file).
Status AddCycles(const ReportOptions& o, const AnalysisModel& m, ReportData* d) {
  const std::string cycles_path = o.cycles.empty() ? CyclesPath(o.model) : o.cycles;
  std::error_code ec;
  if (!o.cycles.empty() || fs::exists(cycles_path, ec)) {
    KEYANIM_ASSIGN_OR_RETURN(CycleFile f, LoadCycleFile(cycles_path));
    d->cycles = std::move(f.pcs), d->has_cycles = true;
    if (f.has_parameters) d->parameter_cycles = std::move(f.parameters);
    d->has_parameter_cycles = f.has_parameters;
  } else {
    Result<CycleAnalysis> a = AnalyzeCycles(
        m.trajectories, m.filtered_trajectories.size() ? m.filtered_trajectories : m.trajectories,
        d->fps);
    if (a.ok())
      d->cycles = std::move(*a), d->has_cycles = true;
    else
      d->cycles_note = a.status().message();
  }
  if (d->has_parameter_cycles) return Status::Ok();
  const std::string params = ResolveParamsPath(o.model, o.params);
  if (params.empty()) return Status::Ok();
  Result<ParameterCycles> p = ParameterCyclesOf(params, m, d->fps);
  if (p.ok()) {
    d->parameter_cycles = std::move(*p), d->has_parameter_cycles = true;
    d->parameter_cycles.source = o.staged.Recorded(d->parameter_cycles.source);
  } else {
    d->parameter_note = "No 10-parameter cycles: " + p.status().message();
  }
  return Status::Ok();
}

}  // namespace

Result<ReportData> BuildReportData(const ReportOptions& options) {
  ReportOptions o = options;
  report::ApplyRunRecord(&o);
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel m, LoadAnalysisModel(o.model));
  ReportData d;
  d.model_path = o.staged.Recorded(o.model);
  d.num_frames = m.num_frames, d.width = m.width, d.height = m.height;
  d.num_components = m.num_components();
  d.fps = ResolveModelFps(o.model, 0);
  d.energy_curve = m.energy_curve;
  const int c = std::min(4, m.num_components());
  d.raw = m.trajectories.leftCols(c);
  if (m.filtered_trajectories.size()) d.filtered = m.filtered_trajectories.leftCols(c);
  const Eigen::MatrixXd& ext = d.filtered.size() ? d.filtered : d.raw;
  d.maxima.resize(c), d.minima.resize(c);
  for (int k = 0; k < c; ++k) CurveExtrema(ext.col(k), &d.maxima[k], &d.minima[k]);
  const int nk = std::min(o.num_keys, m.num_frames);
  ConditionSearchOptions co;
  co.max_candidates = kMaxKeyCandidates;
  co.model.variant = o.variant.value_or(kDefaultVariant);
  const Eigen::MatrixXd& p = m.KeyProjections(o.fourier);
  if (Result<ConditionSearchResult> cr = SelectKeysByCondition(p, nk, co); cr.ok())
    d.condition_keys = cr->keys, d.condition = cr->condition;
  if (m.num_frames > kMaxSplineFrames) {
    d.spline_note = Sprintf(
        "spline keys and the cluster figure are drawn for clips of up to %d "
        "frames; this one has %d",
        kMaxSplineFrames, m.num_frames);
  } else {
    if (Result<SplineKeyResult> sr = SelectKeysBySpline(p, nk); sr.ok()) d.spline_keys = sr->keys;
    if (m.num_components() >= 2)
      if (Result<ClusterFitData> cf = report::ClusterFit(m.trajectories, nk); cf.ok())
        d.cluster = std::move(*cf), d.has_cluster = true;
  }
  if (o.keys.empty()) {
    // The keys `keyanim keys` picks by default (phase, or condition without
    // a gait period); the condition keys when those cannot be had.
    KeyModelOptions km;
    km.variant = co.model.variant;
    Result<std::vector<int>> chosen = SelectKeys(p, nk, kDefaultKeyCriterion, {}, km);
    d.keys = chosen.ok() ? *chosen : d.condition_keys;
  } else {
    d.keys = o.keys;
  }
  for (int k : d.keys)
    if (k < 0 || k >= m.num_frames)
      return InvalidArgument("report: key " + std::to_string(k) + " is outside the model's " +
                             std::to_string(m.num_frames) + " frames");
  KEYANIM_RETURN_IF_ERROR(AddCycles(o, m, &d));
  KEYANIM_RETURN_IF_ERROR(report::AddTruthSections(o, m, &d));
  for (std::string* note : {&d.cycles_note, &d.parameter_note, &d.truth_note})
    *note = o.staged.InText(*note);
  std::error_code ec;
  fs::path folder = o.staged.Actual(m.source_folder);
  if (fs::is_directory(folder / "silhouettes", ec)) folder /= "silhouettes";
  const int step =
      std::max(1, (m.num_frames + o.max_thumbnails - 1) / std::max(1, o.max_thumbnails));
  for (int i = 0; i < m.num_frames && i < static_cast<int>(m.frame_files.size()); ++i) {
    const bool key = std::find(d.keys.begin(), d.keys.end(), i) != d.keys.end();
    if (i % step && !key) continue;
    const fs::path p = folder / m.frame_files[i];
    if (!fs::is_regular_file(p, ec)) continue;  // moved silhouettes: a sheet without images
    d.thumbnails.push_back(p.string()), d.thumbnail_frames.push_back(i);
  }
  return d;
}

namespace {

const char* kStyle = R"(body{font-family:sans-serif;max-width:980px;margin:1em auto;color:#222}
h1{font-size:1.4em}h2{font-size:1.1em;margin-top:1.6em;border-bottom:1px solid #ccc}
.title{font-size:13px;font-weight:bold}.tick{font-size:10px;fill:#555}.legend{font-size:11px}
.sheet{display:flex;flex-wrap:wrap;gap:3px}.sheet figure{margin:0;text-align:center;font-size:10px}
.sheet img{display:block;border:2px solid #ddd;image-rendering:pixelated}
.sheet figure.key img{border-color:#e6a700}.sheet figure.key{font-weight:bold;color:#b07d00}
p.note{color:#555;font-size:.9em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px})";

// Counts the plots and the images, then sets the title: a headless browser
// test (and a reader) can tell the page rendered.
const char* kCheckScript = R"(<script>
window.addEventListener('load', function () {
  var data = JSON.parse(document.getElementById('report-data').textContent);
  var plots = document.querySelectorAll('svg.plot');
  var bad = [];
  plots.forEach(function (p, i) {
    if (!p.querySelector('path.series')) bad.push('plot ' + i + ' has no curve');
    var b = p.getBBox(); if (!(b.width > 0 && b.height > 0)) bad.push('plot ' + i + ' is empty');
  });
  var imgs = document.querySelectorAll('.sheet img');
  imgs.forEach(function (im, i) { if (!im.complete || im.naturalWidth === 0) bad.push('image ' + i); });
  if (plots.length !== Number(document.body.dataset.plots)) bad.push('plot count ' + plots.length);
  if (imgs.length !== data.thumbnail_frames.length) bad.push('image count ' + imgs.length);
  document.title = bad.length ? 'fail: ' + bad.join('; ') : 'ok';
  if (bad.length) console.error(document.title);
});
</script>)";

std::string TrajectoryPlots(const ReportData& d, int* plots) {
  std::string o;
  const std::vector<double> x = Frames(d.num_frames);
  std::vector<double> starts;
  if (d.has_cycles) starts.assign(d.cycles.starts.begin(), d.cycles.starts.end());
  std::vector<double> keys(d.keys.begin(), d.keys.end());
  for (int k = 0; k < d.raw.cols(); ++k) {
    std::vector<Series> s = {{"raw", x, Col(d.raw, k), "#999"}};
    const Eigen::MatrixXd& ext = d.filtered.size() ? d.filtered : d.raw;
    if (d.filtered.size()) s.push_back({"filtered (2 peaks)", x, Col(d.filtered, k), kColors[k]});
    std::vector<Marker> marks;
    for (int t : d.maxima[k]) marks.push_back({double(t), ext(t, k), "#d62728", false});
    for (int t : d.minima[k]) marks.push_back({double(t), ext(t, k), "#1f77b4", true});
    o += Plot("PC" + std::to_string(k + 1) + " over frames: maxima red, minima blue" +
                  (k == 0 && d.has_cycles ? ", cycle starts dashed" : "") + ", keys gold",
              s, marks, k == 0 ? starts : std::vector<double>(), keys);
    ++*plots;
  }
  return o;
}

std::string CyclePlots(const ReportData& d, int* plots) {
  if (!d.has_cycles)
    return "<p class=\"note\">No gait cycle found: " +
           Escape(d.cycles_note.empty() ? "no complete cycle" : d.cycles_note) + ".</p>\n";
  const CycleAnalysis& c = d.cycles;
  std::ostringstream o;
  o << "<p>Period <b>" << Num(c.period.period) << " frames</b>";
  if (c.fps > 0) o << " = " << Num(c.period_seconds()) << " s at " << c.fps << " fps";
  o << "; cycle starts (local maxima of PC1): " << ListText(c.starts) << "; " << c.num_cycles()
    << " complete cycle(s) resampled to " << c.length << " samples.</p>\n";
  std::vector<double> phase(c.length);
  for (int l = 0; l < c.length; ++l) phase[l] = static_cast<double>(l) / c.length;
  for (int k = 0; k < std::min<int>(2, c.num_dims); ++k) {
    std::vector<Series> s;
    for (int i = 0; i < c.num_cycles(); ++i)
      s.push_back({i ? "" : "cycles", phase, Col(c.cycles[i], k), "#bbb"});
    const Eigen::VectorXd hi = c.mean.col(k) + c.stddev.col(k),
                          lo = c.mean.col(k) - c.stddev.col(k);
    s.push_back({"mean", phase, Col(c.mean, k), kColors[k]});
    s.push_back({"+-1 std", phase, std::vector<double>(hi.data(), hi.data() + hi.size()),
                 kColors[k], true});
    s.push_back(
        {"", phase, std::vector<double>(lo.data(), lo.data() + lo.size()), kColors[k], true});
    o << Plot("Mean cycle of PC" + std::to_string(k + 1) + " over the phase [0, 1)", s, {}, {});
    ++*plots;
  }
  if (c.num_dims >= 2) {  // the cycle in the (PC1, PC2) plane, as fig. 5.8
    o << Plot("Mean cycle in the (PC1, PC2) plane (x: PC1, y: PC2)",
              {{"mean cycle", Col(c.mean, 0), Col(c.mean, 1), kColors[4]}}, {}, {});
    ++*plots;
  }
  o << "<p class=\"note\">Dynamics V<sub>t</sub> = A V<sub>t-1</sub> + b + noise fitted on "
    << c.dynamics.num_pairs << " pairs: R&sup2; = " << Num(c.dynamics.r2) << ".</p>\n";
  return o.str();
}

}  // namespace

Result<std::string> RenderReportHtml(const ReportData& d) {
  std::ostringstream o;
  int plots = 0;
  std::ostringstream body;
  body << "<h1>keyanim report: " << Escape(fs::path(d.model_path).filename().string())
       << "</h1>\n<p>" << d.num_frames << " silhouettes of " << d.width << "&times;" << d.height
       << " px" << (d.fps > 0 ? " at " + Num(d.fps) + " fps" : "") << "; " << d.num_components
       << " principal components kept. Highlighted keys (0-based frames): <b>" << ListText(d.keys)
       << "</b>.</p>\n";
  body << "<h2>Silhouettes (keys framed in gold)</h2>\n<div class=\"sheet\">\n";
  for (size_t i = 0; i < d.thumbnails.size(); ++i) {
    KEYANIM_ASSIGN_OR_RETURN(std::string png, ReadFile(d.thumbnails[i]));
    const int f = d.thumbnail_frames[i];
    const bool key = std::find(d.keys.begin(), d.keys.end(), f) != d.keys.end();
    body << "<figure" << (key ? " class=\"key\"" : "") << "><img alt=\"frame " << f
         << "\" src=\"data:image/png;base64," << Base64(png) << "\"><figcaption>" << f
         << "</figcaption></figure>\n";
  }
  body << "</div>\n<h2>Energy kept by the first k components</h2>\n";
  std::vector<double> k, e;
  for (int i = 0; i < std::min<int>(80, static_cast<int>(d.energy_curve.size())); ++i)
    k.push_back(i + 1), e.push_back(d.energy_curve(i));
  body << Plot("Cumulative energy fraction (x: components)", {{"energy", k, e, kColors[0]}}, {},
               {});
  ++plots;
  body << "<h2>Trajectories of the first components (fig. 4.5, 4.12)</h2>\n"
       << TrajectoryPlots(d, &plots);
  body << "<h2>Key selection</h2>\n<table><tr><th>criterion</th><th>keys</th></tr>"
       << "<tr><td>condition number (cond " << Num(d.condition) << ")</td><td>"
       << ListText(d.condition_keys) << "</td></tr><tr><td>spline fit (extremal points)</td><td>"
       << ListText(d.spline_keys) << "</td></tr></table>\n";
  if (d.raw.cols() >= 2) {
    std::vector<Marker> ck, sk;
    for (int t : d.condition_keys) ck.push_back({d.raw(t, 0), d.raw(t, 1), "#e6a700", false});
    for (int t : d.spline_keys) sk.push_back({d.raw(t, 0), d.raw(t, 1), "#2ca02c", true});
    ck.insert(ck.end(), sk.begin(), sk.end());
    body << Plot("Keys in the (PC1, PC2) plane: condition gold, spline green",
                 {{"trajectory", Col(d.raw, 0), Col(d.raw, 1), "#aaa"}}, ck, {});
    ++plots;
  }
  body << "<h2>Spline fit and clusters of the control points (fig. 5.5)</h2>\n"
       << report::ClusterSection(d, &plots);
  body << "<h2>Error against the number of keys (fig. 4.14)</h2>\n"
       << report::KeyCountSection(d, &plots);
  body << "<h2>Per-joint error of the prediction against the ground truth</h2>\n"
       << report::JointErrorSection(d, &plots);
  body << "<h2>Gait cycles of the PC trajectories (fig. 5.7-5.8)</h2>\n" << CyclePlots(d, &plots);
  body << "<h2>Gait cycles of the predicted poses (10 parameters)</h2>\n"
       << report::ParameterCycleSection(d, &plots);
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>keyanim report"
    << "</title>\n<style>" << kStyle << "</style></head>\n<body data-plots=\"" << plots << "\">\n"
    << body.str() << "<script type=\"application/json\" id=\"report-data\">" << DataJson(d).dump()
    << "</script>\n"
    << kCheckScript << "\n</body></html>\n";
  return o.str();
}

Status ReportOptions::Validate() const {
  if (model.empty()) return InvalidArgument("report: no model given");
  if (out.empty()) return InvalidArgument("report: --out report.html is required");
  if (num_keys < 1) return InvalidArgument("report: --count must be at least 1");
  if (max_thumbnails < 1) return InvalidArgument("report: --max-thumbnails must be at least 1");
  return Status::Ok();
}

Result<ReportResult> RunReport(const ReportOptions& o) {
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  KEYANIM_ASSIGN_OR_RETURN(ReportData d, BuildReportData(o));
  KEYANIM_ASSIGN_OR_RETURN(std::string html, RenderReportHtml(d));
  KEYANIM_RETURN_IF_ERROR(WriteFileAtomic(o.out, html));
  ReportResult r;
  r.out = o.out;
  r.bytes = html.size();
  r.messages.Info(
      Sprintf("report: %d frames, %d thumbnails, keys %s%s -> %s (%.1f KiB)", d.num_frames,
              static_cast<int>(d.thumbnails.size()), ListText(d.keys).c_str(),
              d.has_cycles ? (", period " + Num(d.cycles.period.period) + " frames").c_str() : "",
              o.out.c_str(), html.size() / 1024.0));
  if (!d.spline_note.empty()) r.messages.Info("report: " + d.spline_note);
  return r;
}

}  // namespace keyanim::app
