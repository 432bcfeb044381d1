// The study's four key criteria (docs/method.md §8) and the gait-phase one
// (keys/phase_keys.h) behind one call, by name, so that every command choosing
// keys (`keyanim keys`, `keyanim run`, kaSelectKeys) offers the same criteria
// with the same defaults and errors.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/model/key_model.h"

namespace keyanim {

enum class KeyCriterion {
  kCondition,  // least cond(Q_K), exhaustive (keys/condition.h)
  kSpline,     // extremal points of an iterative spline fit (keys/spline.h)
  kCluster,    // spline control points clustered in (PC1, PC2) (keys/cluster.h)
  kOptimal,    // least error against a reference, exhaustive (keys/optimal.h)
  kPhase,      // even coverage of the gait cycle's phase (keys/phase_keys.h)
};

// "condition" | "spline" | "cluster" | "optimal" | "phase"; InvalidArgument
// otherwise, listing the five.
Result<KeyCriterion> ParseKeyCriterion(const std::string& name);
const char* KeyCriterionName(KeyCriterion criterion);  // the names above

// `count` key frames (0-based, increasing) of the n x m trajectories `p`.
// `reference` (n x r pose matrix) is used by kOptimal only and may be empty
// otherwise; `model` by kCondition and kOptimal. Errors: each criterion's own
// (count outside [1, n], too many combinations, ...); InvalidArgument for
// kOptimal without a reference or with one of other than n rows. kPhase
// (default PhaseKeyOptions: the phase estimator's gait phase) on a clip with
// no gait period falls back to kCondition (with `model`) and, when `note` is
// given, says so there ("no gait period: <why>: keys by the condition
// criterion"); `note` is cleared otherwise.
Result<std::vector<int>> SelectKeys(const Eigen::MatrixXd& p, int count, KeyCriterion criterion,
                                    const Eigen::MatrixXd& reference = Eigen::MatrixXd(),
                                    const KeyModelOptions& model = {}, std::string* note = nullptr);

}  // namespace keyanim
