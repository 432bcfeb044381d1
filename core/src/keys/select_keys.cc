#include "keyanim/keys/select_keys.h"

#include "keyanim/keys/cluster.h"
#include "keyanim/keys/condition.h"
#include "keyanim/keys/optimal.h"
#include "keyanim/keys/phase_keys.h"
#include "keyanim/keys/spline.h"

namespace keyanim {

Result<KeyCriterion> ParseKeyCriterion(const std::string& name) {
  if (name == "condition") return KeyCriterion::kCondition;
  if (name == "spline") return KeyCriterion::kSpline;
  if (name == "cluster") return KeyCriterion::kCluster;
  if (name == "optimal") return KeyCriterion::kOptimal;
  if (name == "phase") return KeyCriterion::kPhase;
  return InvalidArgument("unknown key criterion '" + name +
                         "' (expected condition, spline, cluster, optimal or phase)");
}

const char* KeyCriterionName(KeyCriterion criterion) {
  static const char* const kNames[] = {"condition", "spline", "cluster", "optimal",
                                       "phase"};  // enum order
  return kNames[static_cast<int>(criterion)];
}

Result<std::vector<int>> SelectKeys(const Eigen::MatrixXd& p, int count, KeyCriterion criterion,
                                    const Eigen::MatrixXd& reference, const KeyModelOptions& model,
                                    std::string* note) {
  if (note) note->clear();
  switch (criterion) {
    case KeyCriterion::kPhase: {
      Result<PhaseKeyResult> r = SelectKeysByPhase(p, count);
      if (r.ok()) return r->keys;
      if (r.status().code() != StatusCode::kFailedPrecondition) return r.status();
      if (note) *note = r.status().message() + ": keys by the condition criterion";
      return SelectKeys(p, count, KeyCriterion::kCondition, reference, model);
    }
    case KeyCriterion::kCondition: {
      ConditionSearchOptions o;
      o.model = model;
      KEYANIM_ASSIGN_OR_RETURN(ConditionSearchResult r, SelectKeysByCondition(p, count, o));
      return r.keys;
    }
    case KeyCriterion::kSpline: {
      KEYANIM_ASSIGN_OR_RETURN(SplineKeyResult r, SelectKeysBySpline(p, count));
      return r.keys;
    }
    case KeyCriterion::kCluster: {
      KEYANIM_ASSIGN_OR_RETURN(ClusterKeyResult r, SelectKeysByCluster(p, count));
      return r.keys;
    }
    case KeyCriterion::kOptimal:
      break;
  }
  if (reference.size() == 0)
    return InvalidArgument("the optimal criterion needs a reference pose matrix");
  if (reference.rows() != p.rows())
    return InvalidArgument("the reference has " + std::to_string(reference.rows()) +
                           " pose rows, the clip " + std::to_string(p.rows()) + " frames");
  ExhaustiveSearchOptions o;
  o.model = model;
  o.num_ranked = 1;
  KEYANIM_ASSIGN_OR_RETURN(ExhaustiveSearchResult r, SearchAllCombinations(p, reference, count, o));
  return r.best_by_error[0].keys;
}

}  // namespace keyanim
