// keyanim study: the study's protocol (chapter 4) on one test clip with
// ground truth, printed as the Markdown sections of docs/results.md.
//
// Per clip: silhouettes from the exact masks and/or keyanim's own
// segmentation; analysis (all components, raw trajectories); the truth poses
// (gt.csv through clip.json's frame map) serve as the hand-posed keys. Key
// error is mean_joint_error_deg of the predicted animation (anim/evaluate.h);
// the study's err (mean |Euler| error over the rotation parameters) comes from
// keys/optimal.h's exhaustive search, which also gives the optimal keys.
// The span floor of the condition keys (app/span_floor_report.h) says how much
// of each error is the weights' and how much the keys'.
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/ground_truth.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/app/model_input.h"
#include "keyanim/app/span_floor_report.h"
#include "keyanim/app/study.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/cluster.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/spline.h"
#include "keyanim/weights/span_floor.h"

namespace keyanim::app {

namespace fs = std::filesystem;

namespace {

struct ClipData {
  std::string name;
  Rig rig;
  Clip truth;                 // n video frames
  Eigen::MatrixXd reference;  // n x 3 nj: rest-relative Euler of every joint (study's Y)
  std::vector<bool> moving;
};

Result<Silhouettes> ClipSilhouettes(const std::string& clip_dir, bool exact, int limit,
                                    const std::string& tmp) {
  SilhouetteOptions so;
  std::string input = (fs::path(clip_dir) / "clip.mp4").string();
  if (exact) {
    // Exact masks (255 = animal on 0) through background subtraction against
    // a black image: the mask itself, cleaned and cropped like any clip.
    input = (fs::path(clip_dir) / "masks").string();
    KEYANIM_ASSIGN_OR_RETURN(Image first, ReadImage((fs::path(input) / "0000.png").string(), 3));
    const std::string black = (fs::path(tmp) / "black.png").string();
    KEYANIM_RETURN_IF_ERROR(WriteImage(black, Image::Zeros(first.width, first.height, 3)));
    so.method = SilhouetteMethod::kBackground;
    so.background_path = black;
    so.suppress_shadows = false;
  }
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, ExtractSilhouettes(input, so));
  if (limit > 0 && s.size() > limit) {
    s.images.resize(limit);
    s.frames.resize(limit);
  }
  return s;
}

Result<ClipData> LoadClipData(const std::string& clip_dir, int n) {
  ClipData d;
  d.name = fs::path(clip_dir).filename().string();
  KEYANIM_ASSIGN_OR_RETURN(FrameMap map, ReadFrameMap((fs::path(clip_dir) / "clip.json").string()));
  const std::string animal = fs::path(map.source_glb).stem().string();
  const fs::path rigs = fs::path(clip_dir).parent_path().parent_path() / "rigs" / animal;
  KEYANIM_ASSIGN_OR_RETURN(d.rig, ImportRig((rigs / map.source_glb).string()));
  const std::string gt = (rigs / (map.animation + ".gt.csv")).string();
  KEYANIM_ASSIGN_OR_RETURN(NamedClip named, ReadGroundTruthCsv(gt));
  KEYANIM_ASSIGN_OR_RETURN(Clip all, MatchClipToSkeleton(named, d.rig.skeleton, animal));
  KEYANIM_ASSIGN_OR_RETURN(d.truth, ResampleByFrameMap(all, &map, n, gt));
  const Skeleton& sk = d.rig.skeleton;
  d.reference.resize(n, 3 * sk.num_joints());
  for (int f = 0; f < n; ++f)
    for (int j = 0; j < sk.num_joints(); ++j)
      d.reference.block<1, 3>(f, 3 * j) =
          ToEulerXyzDeg(sk.rest_local[j].rotation.conjugate() * d.truth.frames[f][j].rotation)
              .transpose();
  KEYANIM_ASSIGN_OR_RETURN(EvaluationReport self, EvaluateAnimation(sk, d.truth, d.truth));
  for (const JointError& e : self.joints) d.moving.push_back(e.moving);
  return d;
}

// The truth poses at `keys` and the key model's prediction from them.
struct KeyPrediction {
  KeyPoses poses;
  Prediction predicted;
};
Result<KeyPrediction> PredictFromTruthKeys(const ClipData& d, const Eigen::MatrixXd& p,
                                           const std::vector<int>& keys, const std::string& variant,
                                           const std::string& blend, FitOptions* fo) {
  KeyPrediction k;
  KEYANIM_ASSIGN_OR_RETURN(k.poses, KeyPosesFromClip(d.truth, keys, nullptr, d.name));
  KEYANIM_ASSIGN_OR_RETURN(fo->variant, ParseKeyModelVariant(variant));
  KEYANIM_ASSIGN_OR_RETURN(fo->blend, ParseBlendSpace(blend));
  KEYANIM_ASSIGN_OR_RETURN(FittedKeyModel fit, FitKeyModel(p, kDefaultFps, keys, *fo));
  KEYANIM_ASSIGN_OR_RETURN(k.predicted, Predict(fit, TargetOf(d.rig), k.poses));
  return k;
}

// mean_joint_error_deg of the prediction from the truth poses at `keys`.
Result<double> KeyError(const ClipData& d, const Eigen::MatrixXd& p, const std::vector<int>& keys,
                        const std::string& variant, const std::string& blend) {
  FitOptions fo;
  fo.estimator = WeightSource::kKeyModel;  // the study's tables are of its key model
  KEYANIM_ASSIGN_OR_RETURN(KeyPrediction k, PredictFromTruthKeys(d, p, keys, variant, blend, &fo));
  double sum = 0;
  int count = 0;
  for (int f = 0; f < d.truth.num_frames(); ++f)
    for (int j = 0; j < d.rig.skeleton.num_joints(); ++j)
      if (d.moving[j]) {
        sum +=
            AngleBetweenDeg(k.predicted.clip.frames[f][j].rotation, d.truth.frames[f][j].rotation);
        ++count;
      }
  return sum / count;
}

// The plain span floor of the truth poses at `keys` in `blend` (degrees).
Result<double> KeyFloor(const ClipData& d, const std::vector<int>& keys, const std::string& blend) {
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(d.truth, keys, nullptr, d.name));
  SpanFloorOptions fo;
  KEYANIM_ASSIGN_OR_RETURN(fo.blend, ParseBlendSpace(blend));
  fo.rig_size = d.rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(
      SpanFloor floor, ComputeSpanFloor(d.rig.skeleton, d.rig.PelvisJoint(), poses, d.truth, fo));
  return floor.floor_deg();
}

// The prediction from the truth poses at `keys` against their span floor, per joint.
Result<SpanFloorComparison> KeyFloorPerJoint(const ClipData& d, const Eigen::MatrixXd& p,
                                             const std::vector<int>& keys,
                                             const std::string& variant, const std::string& blend) {
  FitOptions fo;
  fo.estimator = WeightSource::kKeyModel;  // the study's tables are of its key model
  KEYANIM_ASSIGN_OR_RETURN(KeyPrediction k, PredictFromTruthKeys(d, p, keys, variant, blend, &fo));
  KEYANIM_ASSIGN_OR_RETURN(EvaluationReport achieved,
                           EvaluateAnimation(d.rig.skeleton, k.predicted.clip, d.truth));
  return CompareToSpanFloor(d.rig.skeleton, d.rig.PelvisJoint(), d.rig.Size(), k.poses, d.truth,
                            achieved, fo.blend, EvaluateOptions{});
}

// A failed figure: a singular key set, or an exhaustive search refused as too long.
std::string Fmt(const Result<double>& r) {
  if (r.ok()) return fmt::format("{:.2f}", *r);
  return r.status().message().find("singular") != std::string::npos ? "singular" : "-";
}

Result<std::vector<int>> CriterionKeys(const std::string& criterion, const Eigen::MatrixXd& p,
                                       int nc, const std::string& variant,
                                       const Eigen::MatrixXd& reference) {
  KEYANIM_ASSIGN_OR_RETURN(KeyModelVariant v, ParseKeyModelVariant(variant));
  if (criterion == "condition") {
    ConditionSearchOptions o;
    o.model.variant = v;
    KEYANIM_ASSIGN_OR_RETURN(ConditionSearchResult r, SelectKeysByCondition(p, nc, o));
    return r.keys;
  }
  if (criterion == "spline") {
    KEYANIM_ASSIGN_OR_RETURN(SplineKeyResult r, SelectKeysBySpline(p, nc));
    return r.keys;
  }
  if (criterion == "cluster") {
    KEYANIM_ASSIGN_OR_RETURN(ClusterKeyResult r, SelectKeysByCluster(p, nc));
    return r.keys;
  }
  ExhaustiveSearchOptions o;
  o.model.variant = v;
  o.num_ranked = 1;
  // Each combination costs an n x nc x nr product: keep the study fast.
  o.max_combinations = 200'000;
  KEYANIM_ASSIGN_OR_RETURN(ExhaustiveSearchResult r, SearchAllCombinations(p, reference, nc, o));
  return r.best_by_error.at(0).keys;
}

}  // namespace

namespace {

const char* kVariants[] = {"linear", "affine"};
const char* kBlends[] = {"euler", "quaternion", "logmap"};

std::string Keys(const std::vector<int>& k) { return FormatKeys(k); }

// Variants at `nc` keys: error at the condition keys and at each variant's
// own optimal keys (least study err).
std::string VariantTable(const ClipData& d, const Eigen::MatrixXd& p, int nc) {
  std::string s = fmt::format(
      "\n{} keys, every model variant (mean_joint_error_deg; optimal = least study err; floor = "
      "span floor of the condition keys in that blend):\n\n"
      "| variant | blend | condition keys | error | floor | error / floor | optimal keys | error | "
      "cond / opt |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      nc);
  for (const char* v : kVariants) {
    Result<std::vector<int>> ck = CriterionKeys("condition", p, nc, v, d.reference);
    Result<std::vector<int>> ok = CriterionKeys("optimal", p, nc, v, d.reference);
    for (const char* b : kBlends) {
      Result<double> ce = ck.ok() ? KeyError(d, p, *ck, v, b) : Result<double>(ck.status());
      Result<double> oe = ok.ok() ? KeyError(d, p, *ok, v, b) : Result<double>(ok.status());
      Result<double> cf = ck.ok() ? KeyFloor(d, *ck, b) : Result<double>(ck.status());
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", v, b,
                       ck.ok() ? Keys(*ck) : "-", Fmt(ce), Fmt(cf),
                       ce.ok() && cf.ok() && *cf > 0 ? fmt::format("{:.2f}", *ce / *cf) : "-",
                       ok.ok() ? Keys(*ok) : "(too many combinations)", Fmt(oe),
                       ce.ok() && oe.ok() ? fmt::format("{:.2f}", *ce / *oe) : "-");
    }
  }
  return s;
}

// Per joint at the `nc` condition keys (affine, quaternion: the defaults).
std::string JointFloorTable(const ClipData& d, const Eigen::MatrixXd& p, int nc) {
  Result<std::vector<int>> k = CriterionKeys("condition", p, nc, "affine", d.reference);
  Result<SpanFloorComparison> c = k.ok() ? KeyFloorPerJoint(d, p, *k, "affine", "quaternion")
                                         : Result<SpanFloorComparison>(k.status());
  if (!c.ok()) return "\nSpan floor per joint: " + c.status().message() + "\n";
  auto ratio = [](double r) { return std::isinf(r) ? std::string("-") : fmt::format("{:.2f}", r); };
  std::string s = fmt::format(
      "\nPer joint at the {} condition keys {} (affine, quaternion; mean angle error in degrees): "
      "error {:.2f}, span floor {:.2f}, error / floor {}\n\n"
      "| joint | error | floor | error / floor |\n|---|---|---|---|\n",
      nc, Keys(*k), c->error_deg, c->floor_deg, ratio(c->ratio()));
  for (const JointFloor& j : c->joints)
    s += fmt::format("| {} | {:.2f} | {:.2f} | {} |\n", j.name, j.error_deg, j.floor_deg,
                     ratio(j.ratio()));
  return s;
}

std::string CriteriaTable(const ClipData& d, const Eigen::MatrixXd& p, const std::string& v,
                          int max_keys) {
  std::string s = fmt::format(
      "\nError against key count per criterion ({} model, Euler blend; mean_joint_error_deg, "
      "ratio to optimal in brackets):\n\n| keys | condition | spline | cluster | optimal |\n"
      "|---|---|---|---|---|\n",
      v);
  const int first = v == std::string("affine") ? 2 : 1;
  for (int nc = first; nc <= max_keys; ++nc) {
    Result<std::vector<int>> opt = CriterionKeys("optimal", p, nc, v, d.reference);
    Result<double> oe = opt.ok() ? KeyError(d, p, *opt, v, "euler") : Result<double>(opt.status());
    s += fmt::format("| {} |", nc);
    for (const char* c : {"condition", "spline", "cluster"}) {
      Result<std::vector<int>> k = CriterionKeys(c, p, nc, v, d.reference);
      Result<double> e = k.ok() ? KeyError(d, p, *k, v, "euler") : Result<double>(k.status());
      s += " " + Fmt(e);
      if (e.ok() && oe.ok()) s += fmt::format(" ({:.2f}x)", *e / *oe);
      if (k.ok()) s += " " + Keys(*k);
      s += " |";
    }
    s += " " + Fmt(oe) + (opt.ok() ? " " + Keys(*opt) : "") + " |\n";
  }
  return s;
}

// Fig. 4.7 (statistics of the study's err over every combination, per key
// count) and tables 4.1-4.2 at 4 keys.
std::string StatsTables(const ClipData& d, const Eigen::MatrixXd& p, const std::string& v) {
  KeyModelVariant variant = v == "linear" ? KeyModelVariant::kLinear : KeyModelVariant::kAffine;
  const int n = static_cast<int>(p.rows());
  const double entries = static_cast<double>(n) * d.reference.cols();
  std::string s = fmt::format(
      "\nFig. 4.7 ({} model): the study's err = Σ|Ŷ − Y_ref| over every rotation parameter "
      "(degrees; mean per parameter in brackets), over all key combinations:\n\n"
      "| keys | combinations | singular | min | max | std | mean "
      "|\n|---|---|---|---|---|---|---|\n",
      v);
  ExhaustiveSearchResult four;
  for (int nc = 1; nc <= n; ++nc) {
    ExhaustiveSearchOptions o;
    o.model.variant = variant;
    o.num_ranked = 8;
    Result<ExhaustiveSearchResult> r = SearchAllCombinations(p, d.reference, nc, o);
    if (!r.ok()) continue;
    const KeyCountStats& st = r->stats;
    s += fmt::format("| {} | {} | {} | {:.1f} ({:.3f}) | {:.3g} | {:.3g} | {:.1f} ({:.3f}) |\n", nc,
                     st.combinations, st.singular, st.min, st.min / entries, st.max, st.stddev,
                     st.mean, st.mean / entries);
    if (nc == 4) four = *r;
  }
  auto table = [&](const std::string& title, const std::vector<CombinationScore>& rows) {
    std::string t =
        "\n" + title + "\n\n| keys | err | condition | mean_joint_error_deg |\n|---|---|---|---|\n";
    for (const CombinationScore& c : rows)
      t += fmt::format("| {} | {:.1f} | {:.3g} | {} |\n", Keys(c.keys), c.error, c.condition,
                       Fmt(KeyError(d, p, c.keys, v, "euler")));
    return t;
  };
  s += table(fmt::format("Table 4.1 ({}, 4 keys): the best combinations by err", v),
             four.best_by_error);
  s += table(fmt::format("Table 4.2 ({}, 4 keys): the best-conditioned combinations", v),
             four.best_by_condition);
  return s;
}

}  // namespace

const char* StudySourceName(StudySource source) {
  return source == StudySource::kExact ? "exact" : "own";
}

Status StudyOptions::Validate() const {
  if (clip_dir.empty()) return InvalidArgument("study: no clip folder given");
  if (frames < 0) return InvalidArgument("study: --frames must be >= 0");
  if (max_keys < 1) return InvalidArgument("study: --max-keys must be at least 1");
  if (sources.empty()) return InvalidArgument("study: --sources names no source");
  return Status::Ok();
}

Result<StudyResult> RunStudy(const StudyOptions& o) {
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  KEYANIM_ASSIGN_OR_RETURN(FrameMap map,
                           ReadFrameMap((fs::path(o.clip_dir) / "clip.json").string()));
  const int n = o.frames > 0 ? std::min(o.frames, map.num_frames()) : map.num_frames();
  KEYANIM_ASSIGN_OR_RETURN(ClipData d, LoadClipData(o.clip_dir, n));
  std::error_code ec;
  const fs::path tmp = fs::temp_directory_path() / fmt::format("keyanim_study_{}", getpid());
  fs::create_directories(tmp, ec);
  std::string md = fmt::format("\n## {} ({} frames{})\n", d.name, n,
                               n < map.num_frames() ? fmt::format(" of {}", map.num_frames()) : "");
  for (const StudySource src : o.sources) {
    const std::string source = StudySourceName(src);
    Result<Silhouettes> s =
        ClipSilhouettes(o.clip_dir, src == StudySource::kExact, n, tmp.string());
    if (!s.ok()) {
      md += "\n" + source + " silhouettes: " + s.status().message() + "\n";
      continue;
    }
    KEYANIM_ASSIGN_OR_RETURN(ModelInput in, ModelInputFromSilhouettes(*s, false, nullptr));
    md += fmt::format("\n### Silhouettes from {} ({}; {} components)\n",
                      source == "exact" ? "the exact masks" : "keyanim's own segmentation",
                      MethodName(s->method), in.projections.cols());
    md += VariantTable(d, in.projections, 4);
    md += JointFloorTable(d, in.projections, 4);
    Result<ModelInput> filtered = ModelInputFromSilhouettes(*s, true, nullptr);
    if (filtered.ok()) {
      Result<std::vector<int>> k =
          CriterionKeys("condition", filtered->projections, 4, "affine", d.reference);
      md += fmt::format(
          "\nWith Fourier-filtered trajectories (affine, Euler, condition keys {}): {}\n",
          k.ok() ? Keys(*k) : "-",
          k.ok() ? Fmt(KeyError(d, filtered->projections, *k, "affine", "euler"))
                 : k.status().message());
    }
    for (const char* v : kVariants) md += CriteriaTable(d, in.projections, v, o.max_keys);
    if (o.stats)
      for (const char* v : kVariants) md += StatsTables(d, in.projections, v);
  }
  fs::remove_all(tmp, ec);
  StudyResult r;
  r.markdown = md;
  r.messages.Output(std::move(md));
  return r;
}

}  // namespace keyanim::app
