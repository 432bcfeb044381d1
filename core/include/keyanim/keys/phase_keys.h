// Key selection by gait-phase coverage (docs/weights.md "Phase keys"): keys
// spread evenly over the gait cycle, for the phase estimator
// (weights/phase_weights.h), which interpolates the key poses over the phase
// and so gains most from knots spaced evenly around the loop. Needs the
// images only (the silhouettes' PCA trajectories), no poses.
//
// Each frame's phase φ_f = frac(phase_f) comes from EstimateGaitPhase with the
// phase estimator's options (gait_phase.h), T its period in frames. Then:
//  * typicality: S_f = the frames whose phase is within half a frame of φ_f
//    (|φ_g − φ_f| ≤ 0.5 / T cyclically; the same instant of every cycle) and
//    a_f = ‖x_f − median(S_f)‖ (component-wise median, x the leading
//    `num_dims` coordinates): how far the frame's silhouette is from the
//    other cycles at the same phase (a badly segmented or irregular stride is
//    far, so it makes a poor key). 0 when the frame is alone at its phase
//    (a single-cycle clip);
//  * for an offset o in [0, 1/K), the K target phases θ_k = o + k / K; per
//    target, the frame of least a_f among the unused frames within half a
//    frame of θ_k (ties to the smaller frame), or, if none, the unused frame
//    nearest in phase;
//  * the offset: every candidate o = φ_f mod 1/K (one per frame) is scored by
//    how well its keys cover the loop plus their atypicality,
//      score(o) = mean_f min_k ‖x_f − x_key_k‖ + mean_k a_key_k   (PCA units),
//    and the least wins (ties to the smaller o): keys that every frame is
//    near, on the typical strides.
// A circle sampled at 40 frames a cycle gives, for 4 keys, frames at phases
// 0, 1/4, 1/2, 3/4 (frames 0, 10, 20, 30).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/weights/gait_phase.h"

namespace keyanim {

struct PhaseKeyOptions {
  GaitPhaseOptions phase;  // as the phase estimator's (PhaseWeightOptions::phase)
  int num_dims = 8;        // leading coordinates for typicality and coverage; 0 = all
  Status Validate() const;
};

struct PhaseKeyResult {
  std::vector<int> keys;          // K frames, 0-based, increasing
  std::vector<double> key_phase;  // K: frac(phase) of each key, in [0, 1)
  double offset = 0;              // the chosen o, in [0, 1/K)
  double coverage = 0;            // mean_f min_k ‖x_f − x_key_k‖ (PCA units)
  double atypicality = 0;         // mean_k a_key_k (PCA units)
  GaitPhase phase;                // the gait phase the keys were chosen on
  // Every candidate offset's keys (increasing), in increasing offset: the
  // family the score chose from, for diagnostics (docs/weights.md).
  std::vector<std::vector<int>> candidates;
};

// `count` keys of the n x p trajectories `p`. InvalidArgument for count
// outside [1, n] or bad options, EstimateGaitPhase's errors otherwise, in
// particular FailedPrecondition "no gait period: ..." for a clip with no
// repeating motion (SelectKeys falls back to the condition criterion then).
Result<PhaseKeyResult> SelectKeysByPhase(const Eigen::MatrixXd& p, int count,
                                         const PhaseKeyOptions& options = {});

}  // namespace keyanim
