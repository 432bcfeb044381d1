// The report's data beyond the model: what keyanim run recorded, the fig. 5.5
// cluster fit, and with a ground truth the error against key count (fig. 4.14)
// and the prediction's per-joint errors.
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "keyanim/anim/ground_truth.h"
#include "keyanim/anim/ten_parameters.h"
#include "keyanim/app/evaluate.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/cluster.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/spline.h"
#include "keyanim/model/key_model.h"
#include "report/report_internal.h"

namespace keyanim::app::report {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void ApplyRunRecord(ReportOptions* o) {
  const fs::path folder = fs::path(o->model).parent_path();
  std::error_code ec;
  Result<std::string> text = ReadFile((folder / "run.json").string());
  if (!text.ok()) return;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  // The type first: value() would throw on a "format" that is not a string.
  if (j.is_discarded() || !j.is_object() || !j.contains("format") || j["format"] != "keyanim.run")
    return;
  // The record only fills in what the user left out: a field of another type
  // (a damaged file) counts as absent, never as an exception.
  auto text_field = [&j](const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  auto path = [&](const char* key) {
    const std::string v = text_field(key);
    return v.empty() || fs::path(v).is_absolute() ? v : (folder / v).string();
  };
  const std::string poses = path("poses");
  if (o->truth.empty() && fs::path(poses).extension() == ".csv") o->truth = poses;
  if (o->frame_map.empty() && o->truth == poses) o->frame_map = path("frame_map");
  if (o->rig.empty()) o->rig = path("rig");
  if (!o->variant)
    if (Result<KeyModelVariant> v = ParseKeyModelVariant(text_field("variant")); v.ok())
      o->variant = *v;
  const auto fourier = j.find("fourier");
  o->fourier = o->fourier || (fourier != j.end() && fourier->is_boolean() && fourier->get<bool>());
  if (o->params.empty() && fs::is_regular_file(folder / "animation.params.json", ec) &&
      !poses.empty())
    o->params = (folder / "animation.params.json").string();
  if (o->anim.empty() && fs::is_regular_file(folder / "animation.glb", ec) && !poses.empty())
    o->anim = (folder / "animation.glb").string();
  if (o->keys.empty())
    if (Result<std::vector<int>> k = ReadKeyFramesJson((folder / "keys.json").string()); k.ok())
      o->keys = *k;
}

Result<ClusterFitData> ClusterFit(const Eigen::MatrixXd& x, int num_keys) {
  ClusterKeyOptions co;
  KEYANIM_ASSIGN_OR_RETURN(ClusterKeyResult r, SelectKeysByCluster(x, num_keys, co));
  ClusterFitData c;
  c.control_points = r.control_points, c.labels = r.labels, c.keys = r.keys;
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd s,
                           EvaluateSplineFit(x, r.control_points, c.samples_per_frame, co.spline));
  c.spline = s.leftCols(2);
  int classes = 0;
  for (int l : r.labels) classes = std::max(classes, l + 1);
  c.centroids = Eigen::MatrixXd::Zero(classes, 2);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(classes);
  for (size_t i = 0; i < r.labels.size(); ++i) {
    c.centroids.row(r.labels[i]) += x.row(r.control_points[i]).leftCols(2);
    count(r.labels[i]) += 1;
  }
  for (int k = 0; k < classes; ++k)
    if (count(k) > 0) c.centroids.row(k) /= count(k);
  return c;
}

namespace {

// Keys of one criterion at nc, or an empty vector when not computed.
std::vector<int> CriterionKeys(const std::string& criterion, const Eigen::MatrixXd& p,
                               const Eigen::MatrixXd& ref, int nc, const KeyModelOptions& km,
                               const ReportOptions& o, double* mean_all) {
  const double combos = static_cast<double>(Binomial(static_cast<int>(p.rows()), nc));
  if (criterion == "condition") {
    if (combos > o.max_condition_combinations) return {};
    ConditionSearchOptions co;
    co.model = km;
    Result<ConditionSearchResult> r = SelectKeysByCondition(p, nc, co);
    return r.ok() ? r->keys : std::vector<int>();
  }
  if (criterion == "spline") {
    Result<SplineKeyResult> r = SelectKeysBySpline(p, nc);
    return r.ok() ? r->keys : std::vector<int>();
  }
  if (criterion == "cluster") {
    Result<ClusterKeyResult> r = SelectKeysByCluster(p, nc);
    return r.ok() ? r->keys : std::vector<int>();
  }
  if (combos > o.max_exhaustive_combinations) return {};
  ExhaustiveSearchOptions eo;
  eo.model = km;
  eo.num_ranked = 1;
  eo.max_combinations = static_cast<std::int64_t>(o.max_exhaustive_combinations);
  Result<ExhaustiveSearchResult> r = SearchAllCombinations(p, ref, nc, eo);
  if (!r.ok() || r->best_by_error.empty()) return {};
  *mean_all = r->stats.mean / static_cast<double>(ref.size());
  return r->best_by_error[0].keys;
}

}  // namespace

Result<KeyCountErrorData> KeyCountErrors(const Eigen::MatrixXd& p, const Eigen::MatrixXd& ref,
                                         const ReportOptions& o) {
  if (ref.rows() != p.rows())
    return InvalidArgument("report: the reference has " + std::to_string(ref.rows()) +
                           " frames, the model " + std::to_string(p.rows()));
  KeyCountErrorData e;
  KeyModelOptions km;
  km.variant = o.variant.value_or(kDefaultVariant);
  e.variant = KeyModelVariantName(km.variant);
  e.num_parameters = static_cast<int>(ref.cols());
  e.criteria = {"condition", "spline", "cluster", "optimal"};
  e.error.assign(e.criteria.size(), {});
  e.keys.assign(e.criteria.size(), {});
  const int top = std::min<int>(static_cast<int>(p.rows()), o.error_max_keys);
  for (int nc = 1; nc <= top; ++nc) {
    e.num_keys.push_back(nc);
    double mean_all = kNaN;
    for (size_t c = 0; c < e.criteria.size(); ++c) {
      const std::vector<int> keys = CriterionKeys(e.criteria[c], p, ref, nc, km, o, &mean_all);
      double err = kNaN;
      if (!keys.empty())
        if (Result<KeyPrediction> pr = PredictPoses(p, keys, SelectRows(ref, keys), km); pr.ok())
          err = MeanAbsPoseError(pr->poses, ref).value();
      e.error[c].push_back(err);
      e.keys[c].push_back(keys);
    }
    e.mean_all.push_back(mean_all);
  }
  return e;
}

namespace {

// The study's Y_ref: rest-relative XYZ Euler degrees of the moving joints.
Eigen::MatrixXd ReferenceMatrix(const Skeleton& sk, const Clip& truth,
                                const std::vector<bool>& moving) {
  int cols = 0;
  for (bool m : moving) cols += m ? 3 : 0;
  Eigen::MatrixXd y(truth.num_frames(), cols);
  for (int f = 0; f < truth.num_frames(); ++f)
    for (int j = 0, c = 0; j < sk.num_joints(); ++j)
      if (moving[j]) {
        y.block<1, 3>(f, c) =
            ToEulerXyzDeg(sk.rest_local[j].rotation.conjugate() * truth.frames[f][j].rotation)
                .transpose();
        c += 3;
      }
  return y;
}

}  // namespace

Status AddTruthSections(const ReportOptions& o, const AnalysisModel& m, ReportData* d) {
  if (o.truth.empty()) {
    d->truth_note = "no ground truth given (keyanim run --poses GT.csv records one)";
    return Status::Ok();
  }
  d->truth_path = o.truth;
  const std::string skeleton_file = !o.rig.empty() ? o.rig : o.anim;
  if (skeleton_file.empty()) {
    d->truth_note = "a ground truth needs the rig (or the predicted animation) to be read";
    return Status::Ok();
  }
  RigImportOptions io;
  io.require_skin = false;
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(skeleton_file, io));
  KEYANIM_ASSIGN_OR_RETURN(NamedClip named, ReadGroundTruthCsv(o.truth));
  KEYANIM_ASSIGN_OR_RETURN(Clip all,
                           MatchClipToSkeleton(named, rig.skeleton, BaseName(skeleton_file)));
  std::optional<FrameMap> map;
  if (!o.frame_map.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(FrameMap fm, ReadFrameMap(o.frame_map));
    map = std::move(fm);
  }
  KEYANIM_ASSIGN_OR_RETURN(Clip truth,
                           ResampleByFrameMap(all, map ? &*map : nullptr, m.num_frames, o.truth));
  KEYANIM_ASSIGN_OR_RETURN(EvaluationReport self, EvaluateAnimation(rig.skeleton, truth, truth));
  std::vector<bool> moving;
  for (const JointError& e : self.joints) moving.push_back(e.moving);
  const Eigen::MatrixXd ref = ReferenceMatrix(rig.skeleton, truth, moving);
  KEYANIM_ASSIGN_OR_RETURN(d->key_count_errors,
                           KeyCountErrors(m.KeyProjections(o.fourier), ref, o));
  d->has_key_count_errors = true;
  if (!o.anim.empty()) {
    d->anim_path = o.staged.Recorded(o.anim);
    EvaluateJobOptions eo;
    eo.anim = o.anim;
    eo.truth = o.truth;
    eo.frame_map = o.frame_map;
    KEYANIM_ASSIGN_OR_RETURN(EvaluateResult evaluated, RunEvaluate(eo));
    d->evaluation = std::move(evaluated.report);
    d->has_evaluation = true;
  } else {
    d->truth_note = "no predicted animation: per-joint errors left out";
  }
  return Status::Ok();
}

}  // namespace keyanim::app::report
