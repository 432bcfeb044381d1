// Per-frame key weights from the analysis model's coordinates (docs/weights.md): the
// selectable estimators of W (n x K) in Ŷ = W Y (anim/key_poses.h
// PredictFromWeights blends the key poses with them).
//
// Contract, for every estimator: `coords` is the analysis model's per-frame
// PCA projections P (n x p, rows = video frames, raw or Fourier-filtered as
// the caller chooses), `keys` K distinct frames in [0, n) in the order of the
// key poses; the result is n x K, column k = key keys[k], and row keys[k] is
// exactly the one-hot e_k (each key frame reproduces its key pose; rows the
// estimators give as one-hot up to rounding are set exactly).
//
// Estimators:
//  * kLinear, kAffine: the study's key model (model/key_model.h), rows of the
//    affine variant sum to 1, the linear variant's do not (residual to rest);
//  * kRbf: RBF interpolation of the one-hot weights from the PCA coordinates
//    (rbf_weights.h); rows sum to 1;
//  * kPhase: gait-phase interpolation (gait_phase.h, phase_weights.h): a
//    periodic spline of the key poses over each frame's phase; rows sum to 1.
//    A clip without a gait period (FailedPrecondition from EstimateGaitPhase)
//    falls back to kAffine when phase_fallback is set (WeightEstimate says so).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/model/key_model.h"
#include "keyanim/weights/gait_phase.h"
#include "keyanim/weights/phase_weights.h"
#include "keyanim/weights/rbf_weights.h"

namespace keyanim {

enum class WeightEstimator { kLinear, kAffine, kRbf, kPhase };

const char* WeightEstimatorName(WeightEstimator e);  // "linear", "affine", "rbf", "phase"
// Parses the names above. InvalidArgument "unknown estimator 'x' (linear,
// affine, rbf or phase)".
Result<WeightEstimator> ParseWeightEstimator(const std::string& name);

struct WeightEstimatorOptions {
  WeightEstimator estimator = WeightEstimator::kPhase;
  KeyModelOptions key_model;  // its variant is set from `estimator` (kLinear / kAffine)
  RbfWeightOptions rbf;
  PhaseWeightOptions phase;
  bool phase_fallback = true;
  Status Validate() const;
};

struct WeightEstimate {
  Eigen::MatrixXd weights;                         // n x K
  WeightEstimator used = WeightEstimator::kPhase;  // differs from the request after a fallback
  double condition = 0;                            // cond(Q_K) of the key model; 0 for the others
  GaitPhase phase;                                 // kPhase only
  std::string note;                                // why a fallback happened, else empty
};

// Errors: ValidateKeys', non-finite coordinates, bad options, and each
// estimator's own (a singular key set for the key model, coinciding centres
// for kRbf, no period for kPhase without fallback).
Result<WeightEstimate> EstimateWeights(const Eigen::MatrixXd& coords, const std::vector<int>& keys,
                                       const WeightEstimatorOptions& options = {});

// The weights (n x K) of `estimate.used` for another key set `keys` of the
// same clip (e.g. the keys plus a candidate): the phase estimator reuses
// estimate.phase, which does not depend on the keys; the others are refitted
// with `options`. Key rows exactly one-hot. Errors: EstimateWeights'.
Result<Eigen::MatrixXd> ReestimateWeights(const Eigen::MatrixXd& coords,
                                          const std::vector<int>& keys,
                                          const WeightEstimatorOptions& options,
                                          const WeightEstimate& estimate);

}  // namespace keyanim
