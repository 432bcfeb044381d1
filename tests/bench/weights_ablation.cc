// Ablation of the key-weight estimators (docs/weights.md): for every
// clip of ../shared/data/clips, silhouettes from the exact masks and from
// keyanim's own segmentation, keys by the condition criterion (affine) for
// 4, 5, 6 and 8 keys, the ground truth's poses at the keys, every estimator's
// mean joint error (quaternion blend, anim/evaluate.h) against the span floor
// of the same keys, and the left/right leg swaps. Prints Markdown.
// With --suggest 1, instead: the next key (keys/next_key.h) after the 4
// condition keys against the condition criterion's own 5 keys, for the
// affine key model and the phase estimator, with the best 5th key the ground
// truth would pick (the oracle) for scale.
// With --criteria condition,phase,phase-best,optimal (and the variants
// phase-residual, phase-window, phase-window-best), instead: per key
// criterion (keys/select_keys.h) its keys, their span floor and the affine
// key model's and the phase estimator's errors. "phase-best" is the phase
// criterion's candidate set (one per offset) of least phase-estimator error
// (phase-residual: of least silhouette residual, keys/next_key.h; phase-window:
// K keys evenly inside one cycle [s, s + T), the window of best coverage, or
// of least error for phase-window-best),
// "optimal" the exhaustive optimum of the affine key model against the
// ground truth's quaternion pose vectors (keys/optimal.h); both need the
// truth (oracles), the optimum also C(n, K) <= --max-combinations.
//
// Usage: weights_ablation [--clips a,b] [--sources exact,own] [--keys 4,8]
//                         [--cache DIR]   (projections and keys are cached there)
//                         [--suggest 1|agreement|agreement-phase|agreement-render]
//                         [--render 1 [--render-prior W] [--render-smooth W]
//                          [--proxies pieces,ellipsoids] [--render-pairs all|active]
//                          [--render-self 1]]  (observations drawn by the generator)
//                         [--criteria a,b] [--max-combinations N]
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ablation_support.h"
#include "keyanim/anim/evaluate.h"
#include "keyanim/anim/ground_truth.h"
#include "keyanim/anim/key_poses.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/next_key.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/phase_keys.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/video/image.h"
#include "keyanim/video/silhouettes.h"
#include "keyanim/weights/leg_swaps.h"
#include "keyanim/weights/span_floor.h"
#include "keyanim/weights/weight_estimator.h"
#include "suggest_rows.h"

namespace fs = std::filesystem;
using namespace keyanim;

namespace {

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string t; std::getline(in, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

struct Config {
  std::string name;
  WeightEstimatorOptions options;
};

std::vector<Config> Configs() {
  std::vector<Config> c;
  WeightEstimatorOptions o;
  o.estimator = WeightEstimator::kLinear;
  c.push_back({"linear", o});
  o.estimator = WeightEstimator::kAffine;
  c.push_back({"affine", o});
  o.estimator = WeightEstimator::kRbf;
  c.push_back({"rbf", o});
  o.estimator = WeightEstimator::kPhase;
  c.push_back({"phase", o});
  WeightEstimatorOptions s = o;
  s.phase.phase.source = PhaseSource::kCycleStarts;
  c.push_back({"phase-starts", s});
  WeightEstimatorOptions fold = o;
  fold.phase.phase.refinement = PeriodRefinement::kFold;
  c.push_back({"phase-fold", fold});
  WeightEstimatorOptions cr = o;
  cr.phase.interpolation = PeriodicInterpolation::kCubic;
  c.push_back({"phase-cubic", cr});
  return c;
}

struct Score {
  double error = 0;
  int swapped = 0, counted = 0;
};

Result<Score> Evaluate(const ClipTruth& d, const KeyPoses& poses, const Eigen::MatrixXd& w) {
  PredictOptions po;
  po.blend = BlendSpace::kQuaternion;
  po.rig_size = d.rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(Prediction p,
                           PredictFromWeights(d.rig.skeleton, d.rig.PelvisJoint(), poses, w, po));
  KEYANIM_ASSIGN_OR_RETURN(EvaluationReport r, EvaluateAnimation(d.rig.skeleton, p.clip, d.truth));
  KEYANIM_ASSIGN_OR_RETURN(LegSwapReport s, CountLegSwaps(d.rig.skeleton, p.clip, d.truth));
  return Score{r.mean_joint_error_deg, s.swapped_frames, s.counted_frames};
}

Result<double> KeyError(const ClipTruth& d, const Eigen::MatrixXd& p, const std::vector<int>& keys,
                        const WeightEstimatorOptions& o) {
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, KeyPosesFromClip(d.truth, keys, nullptr, "truth"));
  KEYANIM_ASSIGN_OR_RETURN(WeightEstimate w, EstimateWeights(p, keys, o));
  KEYANIM_ASSIGN_OR_RETURN(Score s, Evaluate(d, poses, w.weights));
  return s.error;
}

// One row per estimator: 4 condition keys, + the suggested 5th, the condition
// criterion's 5, + the oracle's 5th (least true error over every frame).
void SuggestRows(const std::string& clip, const std::string& source, const ClipTruth& d,
                 const Eigen::MatrixXd& p, const fs::path& cache) {
  Result<std::vector<int>> k4 = ConditionKeys(p, 4, clip + "." + source, cache);
  Result<std::vector<int>> k5 = ConditionKeys(p, 5, clip + "." + source, cache);
  if (!k4.ok() || !k5.ok()) return;
  for (WeightEstimator e : {WeightEstimator::kAffine, WeightEstimator::kPhase}) {
    NextKeyOptions no;
    no.estimator.estimator = e;
    Result<NextKeySuggestion> s = SuggestNextKey(p, *k4, no);
    Result<double> e4 = KeyError(d, p, *k4, no.estimator);
    Result<double> e5 = KeyError(d, p, *k5, no.estimator);
    if (!s.ok() || !e4.ok() || !e5.ok()) continue;
    std::vector<int> ks = *k4;
    ks.push_back(s->frame);
    Result<double> es = KeyError(d, p, ks, no.estimator);
    double oracle = 1e9;
    int oracle_frame = -1;
    for (int c = 0; c < p.rows(); ++c) {
      if (std::find(k4->begin(), k4->end(), c) != k4->end()) continue;
      ks.back() = c;
      Result<double> ec = KeyError(d, p, ks, no.estimator);
      if (ec.ok() && *ec < oracle) oracle = *ec, oracle_frame = c;
    }
    const double esv = es.ok() ? *es : 1e9;
    std::printf("| %s | %s | %s | %s | %.2f | %d | %.2f | %s | %.2f | %s | %d | %.2f |\n",
                clip.c_str(), source.c_str(), WeightEstimatorName(e), FormatKeys(*k4).c_str(), *e4,
                s->frame, esv, FormatKeys(*k5).c_str(), *e5, esv < *e5 ? "yes" : "no", oracle_frame,
                oracle);
    std::fflush(stdout);
  }
}

Result<std::vector<int>> CachedKeys(const std::string& cached) {
  Eigen::MatrixXd m;
  if (!LoadMatrix(cached, &m)) return NotFound(cached);
  std::vector<int> k;
  for (int i = 0; i < m.cols(); ++i) k.push_back(static_cast<int>(m(0, i)));
  return k;
}

void SaveKeys(const std::string& cached, const std::vector<int>& keys) {
  Eigen::MatrixXd m(1, keys.size());
  for (size_t i = 0; i < keys.size(); ++i) m(0, i) = keys[i];
  SaveMatrix(cached, m);
}

// The truth as quaternion pose vectors (the layout the predictor blends in).
Result<Eigen::MatrixXd> TruthPoseMatrix(const ClipTruth& d) {
  PoseLayoutOptions lo;
  lo.blend = BlendSpace::kQuaternion;
  lo.size = d.rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(PoseLayout layout,
                           MakePoseLayout(d.rig.skeleton, d.rig.PelvisJoint(), d.truth.frames, lo));
  Eigen::MatrixXd ref;
  for (int f = 0; f < d.truth.num_frames(); ++f) {
    const Eigen::RowVectorXd row = EncodePose(layout, d.rig.skeleton, d.truth.frames[f]);
    if (f == 0) ref.resize(d.truth.num_frames(), row.size());
    ref.row(f) = row;
  }
  return ref;
}

// K keys evenly inside one cycle [s, s + T): the window of best coverage
// (images only) or, by_error, of least phase-estimator error (an oracle).
Result<std::vector<int>> WindowKeys(const ClipTruth& d, const Eigen::MatrixXd& p, int nc, double t,
                                    bool by_error) {
  WeightEstimatorOptions o;
  o.estimator = WeightEstimator::kPhase;
  const Eigen::MatrixXd x = p.leftCols(std::min<int>(8, static_cast<int>(p.cols())));
  double best = 1e18;
  std::vector<int> keys;
  for (int start = 0; start + t <= p.rows() + 1e-9; ++start) {
    std::vector<int> c;
    for (int k = 0; k < nc; ++k)
      c.push_back(std::min<int>(static_cast<int>(p.rows()) - 1,
                                static_cast<int>(std::lround(start + k * t / nc))));
    if (std::adjacent_find(c.begin(), c.end()) != c.end()) continue;
    double score = 0;
    if (by_error) {
      Result<double> e = KeyError(d, p, c, o);
      if (!e.ok()) continue;
      score = *e;
    } else {
      for (int f = 0; f < x.rows(); ++f) {
        double m = 1e18;
        for (int k : c) m = std::min(m, (x.row(f) - x.row(k)).norm());
        score += m;
      }
    }
    if (score < best) best = score, keys = c;
  }
  if (keys.empty()) return NotFound("no window");
  return keys;
}

// The keys of one criterion; NotFound / Unavailable when not measured.
Result<std::vector<int>> CriterionKeys(const std::string& criterion, const ClipTruth& d,
                                       const Eigen::MatrixXd& p, int nc, const std::string& tag,
                                       const fs::path& cache, std::int64_t max_combinations) {
  const int n = static_cast<int>(p.rows());
  if (criterion == "condition") {
    // The exhaustive condition search for 8 of 69-120 frames takes hours:
    // only cached or small searches.
    Result<std::vector<int>> k =
        CachedKeys((cache / fmt::format("{}.keys{}.bin", tag, nc)).string());
    if (k.ok() || Binomial(n, nc) > 50'000'000) return k;
    return ConditionKeys(p, nc, tag, cache);
  }
  if (criterion.rfind("phase", 0) == 0) {
    KEYANIM_ASSIGN_OR_RETURN(PhaseKeyResult r, SelectKeysByPhase(p, nc));
    if (criterion == "phase") return r.keys;
    if (criterion.rfind("phase-window", 0) == 0)
      return WindowKeys(d, p, nc, r.phase.period, criterion == "phase-window-best");
    WeightEstimatorOptions o;
    o.estimator = WeightEstimator::kPhase;
    double best = 1e9;
    std::vector<int> keys;
    for (const std::vector<int>& c : r.candidates) {
      Result<double> e = KeyError(d, p, c, o);
      if (criterion == "phase-residual") {  // images only: next_key.h's measure
        Result<WeightEstimate> w = EstimateWeights(p, c, o);
        e = w.ok() ? Result<double>(BlendResiduals(p, c, w->weights).mean())
                   : Result<double>(w.status());
      }
      if (e.ok() && *e < best) best = *e, keys = c;
    }
    return keys;
  }
  const std::string cached = (cache / fmt::format("{}.optimal{}.bin", tag, nc)).string();
  if (Result<std::vector<int>> k = CachedKeys(cached); k.ok()) return k;
  if (Binomial(n, nc) > max_combinations) return NotFound("too many combinations");
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd ref, TruthPoseMatrix(d));
  ExhaustiveSearchOptions eo;
  eo.model.variant = KeyModelVariant::kAffine;
  eo.num_ranked = 1;
  eo.max_combinations = max_combinations;
  KEYANIM_ASSIGN_OR_RETURN(ExhaustiveSearchResult r, SearchAllCombinations(p, ref, nc, eo));
  SaveKeys(cached, r.best_by_error[0].keys);
  return r.best_by_error[0].keys;
}

void CriteriaRows(const std::string& clip, const std::string& source, const ClipTruth& d,
                  const Eigen::MatrixXd& p, const std::vector<int>& key_counts,
                  const std::vector<std::string>& criteria, const fs::path& cache,
                  std::int64_t max_combinations) {
  for (int nc : key_counts) {
    for (const std::string& criterion : criteria) {
      const auto t0 = std::chrono::steady_clock::now();
      Result<std::vector<int>> keys =
          CriterionKeys(criterion, d, p, nc, clip + "." + source, cache, max_combinations);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!keys.ok()) {
        std::printf("| %s | %s | %d | %s | not measured (%s) | | | | |\n", clip.c_str(),
                    source.c_str(), nc, criterion.c_str(), keys.status().message().c_str());
        continue;
      }
      Result<KeyPoses> poses = KeyPosesFromClip(d.truth, *keys, nullptr, clip);
      if (!poses.ok()) continue;
      SpanFloorOptions fo;
      fo.rig_size = d.rig.Size();
      Result<SpanFloor> floor =
          ComputeSpanFloor(d.rig.skeleton, d.rig.PelvisJoint(), *poses, d.truth, fo);
      std::string errors;
      double phase_error = 0;
      for (WeightEstimator e : {WeightEstimator::kAffine, WeightEstimator::kPhase}) {
        WeightEstimatorOptions o;
        o.estimator = e;
        Result<double> err = KeyError(d, p, *keys, o);
        errors += err.ok() ? fmt::format(" {:.2f} |", *err) : std::string(" - |");
        if (e == WeightEstimator::kPhase && err.ok()) phase_error = *err;
      }
      const double fl = floor.ok() ? floor->floor_deg() : 0;
      std::printf("| %s | %s | %d | %s | %s | %.2f |%s %.2f | %.1f s |\n", clip.c_str(),
                  source.c_str(), nc, criterion.c_str(), FormatKeys(*keys).c_str(), fl,
                  errors.c_str(), fl > 0 ? phase_error / fl : 0.0, seconds);
      std::fflush(stdout);
    }
  }
}

// The default table's rows of one clip and source: every estimator on the
// condition keys of each count, beside the span floor.
void AblationRows(const std::string& clip, const std::string& source, const ClipTruth& d,
                  const Eigen::MatrixXd& p, const std::vector<int>& key_counts,
                  const std::vector<Config>& configs, const fs::path& cache) {
  for (int nc : key_counts) {
    Result<std::vector<int>> keys = ConditionKeys(p, nc, clip + "." + source, cache);
    if (!keys.ok()) continue;
    Result<KeyPoses> poses = KeyPosesFromClip(d.truth, *keys, nullptr, clip);
    if (!poses.ok()) continue;
    SpanFloorOptions fo;
    fo.rig_size = d.rig.Size();
    Result<SpanFloor> floor =
        ComputeSpanFloor(d.rig.skeleton, d.rig.PelvisJoint(), *poses, d.truth, fo);
    fo.refine_iterations = 20;
    Result<SpanFloor> floor_irls =
        ComputeSpanFloor(d.rig.skeleton, d.rig.PelvisJoint(), *poses, d.truth, fo);
    if (!floor.ok() || !floor_irls.ok()) continue;
    std::printf("| %s | %s | %d %s | %.2f | %.2f |", clip.c_str(), source.c_str(), nc,
                FormatKeys(*keys).c_str(), floor->floor_deg(), floor_irls->floor_deg());
    double best = 1e9, period = 0;
    std::string swaps;
    for (const Config& c : configs) {
      Result<WeightEstimate> w = EstimateWeights(p, *keys, c.options);
      Result<Score> s = w.ok() ? Evaluate(d, *poses, w->weights) : Result<Score>(w.status());
      if (!s.ok()) {
        std::printf(" - |");
        continue;
      }
      best = std::min(best, s->error);
      if (c.name == "phase" && w->used == WeightEstimator::kPhase) period = w->phase.period;
      std::printf(" %.2f%s |", s->error, w->note.empty() ? "" : "*");
      swaps += fmt::format("{}{}", swaps.empty() ? "" : " ", s->swapped);
    }
    std::printf(" %.2f | %s | %.2f |\n", best / floor->floor_deg(), swaps.c_str(), period);
    std::fflush(stdout);
  }
}

// Calls fn(clip, source, truth, projections) for every clip and source whose
// truth and projections load; with `report`, says on stderr which did not.
template <class Fn>
void ForEachClipSource(const std::vector<std::string>& clips,
                       const std::vector<std::string>& sources, const fs::path& data,
                       const fs::path& cache, bool report, Fn fn) {
  for (const std::string& clip : clips) {
    int n = 0;
    Result<ClipTruth> d = LoadTruth(data / "clips" / clip, &n);
    if (!d.ok()) {
      if (report) std::fprintf(stderr, "%s: %s\n", clip.c_str(), d.status().message().c_str());
      continue;
    }
    for (const std::string& source : sources) {
      Result<Eigen::MatrixXd> p = Projections(data / "clips" / clip, source, cache);
      if (!p.ok()) {
        if (report)
          std::fprintf(stderr, "%s %s: %s\n", clip.c_str(), source.c_str(),
                       p.status().message().c_str());
        continue;
      }
      fn(clip, source, *d, *p);
    }
  }
}

// --render: render and compare against phase and the floor (ablation_support.h).
int RenderTable(std::map<std::string, std::string>& args, const std::vector<std::string>& clips,
                const std::vector<std::string>& sources, const fs::path& data,
                const fs::path& cache, const std::vector<int>& key_counts) {
  RenderCompareOptions ro;
  if (args.count("--render-prior")) ro.prior_weight = std::stod(args["--render-prior"]);
  if (args.count("--render-pairs")) ro.all_key_pairs = args["--render-pairs"] == "all";
  if (args.count("--render-residuals")) ro.key_residuals = args["--render-residuals"] == "1";
  if (args.count("--render-smooth")) ro.smooth_weight = std::stod(args["--render-smooth"]);
  std::vector<ProxyGeometry> geometries;
  for (const std::string& g : Split(args.count("--proxies") ? args["--proxies"] : "pieces"))
    geometries.push_back(g == "ellipsoids" ? ProxyGeometry::kEllipsoids : ProxyGeometry::kPieces);
  std::printf(
      "| clip | source | keys (phase criterion) | proxy | floor | phase | **render** | "
      "render / floor | IoU phase → render | view yaw / pitch, key IoU | time (silhouettes) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n");
  ForEachClipSource(clips, sources, data, cache, /*report=*/true,
                    [&](const std::string& clip, const std::string& source, const ClipTruth& d,
                        const Eigen::MatrixXd& p) {
                      Result<Eigen::MatrixXd> x = Crops(data / "clips" / clip, source, cache);
                      if (x.ok())
                        RenderRows(clip, source, d.rig, d.truth, p, *x, CropGrid{}, key_counts,
                                   geometries, ro, args.count("--render-self") > 0);
                    });
  return 0;
}

// --suggest agreement|agreement-phase|agreement-render: the rendered
// agreement's next key after the 4 condition (or phase-criterion) keys, with
// the phase (or render) estimator (ablation_support.h).
int AgreementTable(const std::string& mode, const std::vector<std::string>& clips,
                   const std::vector<std::string>& sources, const fs::path& data,
                   const fs::path& cache) {
  PrintSuggestHeader(mode);
  ForEachClipSource(clips, sources, data, cache, /*report=*/true,
                    [&](const std::string& clip, const std::string& source, const ClipTruth& d,
                        const Eigen::MatrixXd& p) {
                      const std::string tag = clip + "." + source;
                      Result<std::vector<int>> k4 = ConditionKeys(p, 4, tag, cache);
                      Result<std::vector<int>> k5 = ConditionKeys(p, 5, tag, cache);
                      Result<Eigen::MatrixXd> x = Crops(data / "clips" / clip, source, cache);
                      if (!k4.ok() || !k5.ok() || !x.ok()) return;
                      std::string base = "condition";
                      if (mode == "agreement-phase") {
                        Result<PhaseKeyResult> pk = SelectKeysByPhase(p, 4);
                        if (!pk.ok()) return;
                        *k4 = pk->keys, base = "phase";
                      }
                      if (mode == "agreement-render")
                        RenderSuggestRow(clip, source, d.rig, d.truth, p, *x, *k4, *k5);
                      else
                        AgreementSuggestRow(clip, source, base, d.rig, d.truth, p, *x, *k4, *k5);
                    });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  const fs::path data =
      std::getenv("KEYANIM_DATA_DIR") ? std::getenv("KEYANIM_DATA_DIR") : KEYANIM_TEST_DATA_DIR;
  const fs::path cache = args.count("--cache") ? args["--cache"] : "/tmp/keyanim_weights_cache";
  fs::create_directories(cache);
  std::vector<std::string> clips;
  if (args.count("--clips")) {
    clips = Split(args["--clips"]);
  } else {
    for (const auto& e : fs::directory_iterator(data / "clips"))
      clips.push_back(e.path().filename());
    std::sort(clips.begin(), clips.end());
  }
  const std::vector<std::string> sources =
      Split(args.count("--sources") ? args["--sources"] : "exact,own");
  std::vector<int> key_counts;
  for (const std::string& k : Split(args.count("--keys") ? args["--keys"] : "4,5,6,8"))
    key_counts.push_back(std::stoi(k));
  if (args.count("--criteria")) {
    const std::vector<std::string> criteria = Split(args["--criteria"]);
    const std::int64_t max_combinations =
        args.count("--max-combinations") ? std::stoll(args["--max-combinations"]) : 9'000'000;
    std::printf(
        "| clip | source | keys | criterion | key frames | span floor | affine | phase | "
        "phase / floor | time |\n|---|---|---|---|---|---|---|---|---|---|\n");
    ForEachClipSource(clips, sources, data, cache, /*report=*/false,
                      [&](const std::string& clip, const std::string& source, const ClipTruth& d,
                          const Eigen::MatrixXd& p) {
                        CriteriaRows(clip, source, d, p, key_counts, criteria, cache,
                                     max_combinations);
                      });
    return 0;
  }
  if (args.count("--render")) return RenderTable(args, clips, sources, data, cache, key_counts);
  if (args.count("--suggest") && args["--suggest"] != "1")
    return AgreementTable(args["--suggest"], clips, sources, data, cache);
  if (args.count("--suggest")) {
    std::printf(
        "| clip | source | estimator | 4 condition keys | error | suggested 5th | error | "
        "5 condition keys | error | suggested better | oracle 5th | error |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    ForEachClipSource(clips, sources, data, cache, /*report=*/false,
                      [&](const std::string& clip, const std::string& source, const ClipTruth& d,
                          const Eigen::MatrixXd& p) { SuggestRows(clip, source, d, p, cache); });
    return 0;
  }
  const std::vector<Config> configs = Configs();
  std::printf("| clip | source | keys | floor | floor (refined) |");
  for (const Config& c : configs) std::printf(" %s |", c.name.c_str());
  std::printf(" best / floor | swaps (frames) | period |\n|---|---|---|---|---|");
  for (size_t i = 0; i < configs.size(); ++i) std::printf("---|");
  std::printf("---|---|---|\n");
  ForEachClipSource(clips, sources, data, cache, /*report=*/true,
                    [&](const std::string& clip, const std::string& source, const ClipTruth& d,
                        const Eigen::MatrixXd& p) {
                      AblationRows(clip, source, d, p, key_counts, configs, cache);
                    });
  return 0;
}
