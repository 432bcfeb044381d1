#include <fmt/printf.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "keyanim/app/key_selection.h"
#include "keyanim/app/next_key.h"
#include "keyanim/base/file_util.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/select_keys.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/model/key_model.h"
#include "keyanim/model/pose_matrix.h"

namespace keyanim::app {

namespace {

using nlohmann::json;

struct Chosen {
  std::vector<int> keys;
  double condition = 0.0;
  std::string note;  // why the criterion fell back to another, else empty
};

Result<Chosen> Choose(const KeysOptions& o, const Eigen::MatrixXd& p, const Eigen::MatrixXd& ref,
                      const KeyModelOptions& km) {
  if (!o.current.empty()) {
    KEYANIM_RETURN_IF_ERROR(ValidateKeys(o.current, static_cast<int>(p.rows())));
    Chosen c{o.current, 0.0, ""};
    KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd q,
                             KeyDesignMatrix(p, static_cast<int>(c.keys.size()), km));
    c.condition = ConditionNumber(SelectRows(q, c.keys));
    return c;
  }
  if (o.criterion == KeyCriterion::kOptimal && ref.size() == 0)
    return InvalidArgument("keys: --criterion optimal needs --reference POSES");
  Chosen c;
  KEYANIM_ASSIGN_OR_RETURN(c.keys, SelectKeys(p, o.count, o.criterion, ref, km, &c.note));
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd q, KeyDesignMatrix(p, o.count, km));
  c.condition = ConditionNumber(SelectRows(q, c.keys));
  return c;
}

json ScoresJson(const std::vector<CombinationScore>& v) {
  json a = json::array();
  for (const auto& s : v)
    a.push_back({{"keys", s.keys}, {"condition", s.condition}, {"error", s.error}});
  return a;
}

void PrintRanked(std::string* text, const char* title, const std::vector<CombinationScore>& v) {
  *text += fmt::sprintf("\n%s\n%-24s %16s %16s\n", title, "keys (0-based)", "condition", "error");
  for (const auto& s : v)
    *text += fmt::sprintf("%-24s %16.6f %16.6f\n", FormatKeys(s.keys), s.condition, s.error);
}

// Fig. 4.7 for key counts 1..max_count, then tables 4.1-4.4 for --count.
Result<json> Stats(const KeysOptions& o, const Eigen::MatrixXd& p, const Eigen::MatrixXd& ref,
                   const KeyModelOptions& km, std::string* text) {
  ExhaustiveSearchOptions eo;
  eo.model = km;
  json rows = json::array();
  if (!o.json)
    *text += fmt::sprintf("\n%-8s %14s %14s %14s %14s %12s %9s\n", "nb keys", "min", "max",
                          "std dev", "mean", "combinations", "singular");
  const int top = std::min<int>(o.max_count, static_cast<int>(p.rows()));
  for (int k = 1; k <= top; ++k) {
    auto r = SearchAllCombinations(p, ref, k, eo);
    if (!r.ok()) {
      if (!o.json) *text += fmt::sprintf("%-8d skipped: %s\n", k, r.status().message());
      rows.push_back({{"num_keys", k}, {"skipped", r.status().message()}});
      continue;
    }
    const KeyCountStats& s = r->stats;
    if (!o.json)
      *text += fmt::sprintf("%-8d %14.6f %14.6f %14.6f %14.6f %12lld %9lld\n", k, s.min, s.max,
                            s.stddev, s.mean, static_cast<long long>(s.combinations),
                            static_cast<long long>(s.singular));
    rows.push_back({{"num_keys", k},
                    {"min", s.min},
                    {"max", s.max},
                    {"stddev", s.stddev},
                    {"mean", s.mean},
                    {"combinations", s.combinations},
                    {"singular", s.singular}});
  }
  KEYANIM_ASSIGN_OR_RETURN(ExhaustiveSearchResult r, SearchAllCombinations(p, ref, o.count, eo));
  if (!o.json) {
    PrintRanked(text, "least error (table 4.1)", r.best_by_error);
    PrintRanked(text, "best conditioned (table 4.2)", r.best_by_condition);
    PrintRanked(text, "largest error (table 4.3)", r.worst_by_error);
    PrintRanked(text, "worst conditioned (table 4.4)", r.worst_by_condition);
  }
  return json{{"per_key_count", rows},
              {"best_by_error", ScoresJson(r.best_by_error)},
              {"best_by_condition", ScoresJson(r.best_by_condition)},
              {"worst_by_error", ScoresJson(r.worst_by_error)},
              {"worst_by_condition", ScoresJson(r.worst_by_condition)}};
}

// The next key after `keys` (next_key.h), into `out` and `text`.
Status Suggest(const KeysOptions& o, const Eigen::MatrixXd& p, const std::vector<int>& keys,
               json* out, std::string* text, KeysResult* result) {
  Result<NextKeySuggestion> s = SuggestNextKeyFor(p, keys, o.estimator, o.variant);
  if (!s.ok()) return s.status().WithContext(BaseName(o.model));
  const std::vector<int> order = FramesToCheck(*s, keys);
  const bool fallback = s->used != EstimatorOf(o.estimator, o.variant);
  const std::string estimator = WeightsName(s->used);
  (*out)["suggest"] = {{"frame", s->frame},
                       {"estimator", estimator},
                       {"fallback", fallback},
                       {"mean_residual", s->mean_residual},
                       {"mean_residual_after", s->mean_residual_after},
                       {"frames_to_check", order},
                       {"residual", std::vector<double>(s->residual.data(),
                                                        s->residual.data() + s->residual.size())}};
  if (!o.json) {
    *text += fmt::sprintf(
        "suggested next key: frame %d (%s weights; mean residual of the silhouette coordinates "
        "%.6f -> %.6f)\nframes to check (largest residual):",
        s->frame, estimator, s->mean_residual, s->mean_residual_after);
    for (int f : order) *text += fmt::sprintf(" %d (%.6f)", f, s->residual[f]);
    *text += "\n";
    if (fallback) *text += "note: no gait period, the affine key model's weights were used\n";
  }
  result->suggested = s->frame;
  result->frame_residual = s->residual;
  return Status::Ok();
}

}  // namespace

const char* TrajectoriesName(Trajectories t) {
  return t == Trajectories::kFiltered ? "filtered" : "raw";
}

Status KeysOptions::Validate() const {
  if (model.empty()) return InvalidArgument("keys: no model given");
  if (stats && reference.empty()) return InvalidArgument("keys: --stats needs --reference POSES");
  if (max_count < 1) return InvalidArgument("keys: --max-count must be at least 1");
  if (!current.empty() && !suggest)
    return InvalidArgument("keys: --keys (the current keys) goes with --suggest");
  // The default cannot be told from a repeated --estimator phase; any other
  // estimator without --suggest would be ignored, which is refused.
  if (estimator != kDefaultEstimator && !suggest)
    return InvalidArgument(
        "keys: --estimator goes with --suggest (the criteria choose keys "
        "without weights)");
  return Status::Ok();
}

namespace {

// The reference poses (--reference), one row per model frame; empty without.
Result<Eigen::MatrixXd> LoadReference(const KeysOptions& o, int num_frames) {
  if (o.reference.empty()) return Eigen::MatrixXd();
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd ref, LoadPoseMatrixCsv(o.reference));
  if (ref.rows() != num_frames)
    return InvalidArgument(o.reference + ": " + std::to_string(ref.rows()) +
                           " pose rows, the model has " + std::to_string(num_frames) + " frames");
  return ref;
}

Result<std::string> KeysText(const KeysOptions& o, KeysResult* result) {
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, LoadAnalysisModel(o.model));
  const KeyModelVariant variant = o.variant;
  const bool filtered = o.trajectories == Trajectories::kFiltered;
  const std::string criterion_name = o.current.empty() ? KeyCriterionName(o.criterion) : "given";
  const std::string variant_name = KeyModelVariantName(o.variant);
  const std::string trajectories_name = TrajectoriesName(o.trajectories);
  if (filtered && model.filtered_trajectories.size() == 0)
    return FailedPrecondition(
        o.model + ": the model has no filtered trajectories (analyzed with --no-filter)");
  if (o.current.empty() && (o.count < 1 || o.count > model.num_frames))
    return InvalidArgument("keys: --count " + std::to_string(o.count) + " for a model of " +
                           std::to_string(model.num_frames) + " frames");
  if (o.stats && o.reference.empty())
    return InvalidArgument("keys: --stats needs --reference POSES");
  const Eigen::MatrixXd& p = model.KeyProjections(filtered);
  KEYANIM_ASSIGN_OR_RETURN(const Eigen::MatrixXd ref, LoadReference(o, model.num_frames));
  KeyModelOptions km;
  km.variant = variant;
  Result<Chosen> chosen = Choose(o, p, ref, km);
  if (!chosen.ok()) return chosen.status().WithContext(BaseName(o.model));
  const Chosen& c = *chosen;
  json out = {{"keys", c.keys},
              {"indexing", "0-based frames"},
              {"criterion", criterion_name},
              {"variant", variant_name},
              {"trajectories", trajectories_name},
              {"condition", c.condition},
              {"num_frames", model.num_frames}};
  if (!c.note.empty()) out["note"] = c.note;
  if (ref.size()) {
    KEYANIM_ASSIGN_OR_RETURN(KeyPrediction pred,
                             PredictPoses(p, c.keys, SelectRows(ref, c.keys), km));
    const double err = PoseError(pred.poses, ref).value();
    out["error"] = err;
    out["mean_abs_error"] = err / static_cast<double>(ref.size());
  }
  std::string text;
  if (!o.json) {
    text += "keys (0-based frames):";
    for (int k : c.keys) text += " " + std::to_string(k);
    text += fmt::sprintf("\ncriterion %s, %s model, %s trajectories: condition number %.6f\n",
                         criterion_name, variant_name, trajectories_name, c.condition);
    if (!c.note.empty()) text += "note: " + c.note + "\n";
    if (ref.size())
      text += fmt::sprintf("error vs reference: %.6f (sum |Y - Yref|), mean abs %.6f\n",
                           out["error"].get<double>(), out["mean_abs_error"].get<double>());
  }
  if (o.suggest) KEYANIM_RETURN_IF_ERROR(Suggest(o, p, c.keys, &out, &text, result));
  if (o.stats) {
    KEYANIM_ASSIGN_OR_RETURN(json stats, Stats(o, p, ref, km, &text));
    out["stats"] = stats;
  }
  if (o.json) text += out.dump(1) + "\n";
  result->keys = c.keys;
  result->condition = c.condition;
  return text;
}

}  // namespace

Result<KeysResult> RunKeys(const KeysOptions& o) {
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  KeysResult r;
  KEYANIM_ASSIGN_OR_RETURN(std::string text, KeysText(o, &r));
  r.messages.Output(std::move(text));
  return r;
}

}  // namespace keyanim::app
