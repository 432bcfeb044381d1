// The key model fit: every frame's key weights W (n x nc) from the analysis's
// projections P and the chosen key frames (model/key_model.h), and the
// prediction those weights give over the animator's key poses
// (anim/key_poses.h). The one fit path of `keyanim predict`, `keyanim run`,
// `keyanim study`, the keyModel node (kaPredict) and every host above them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/anim/key_poses.h"
#include "keyanim/anim/pose_blend.h"
#include "keyanim/base/status.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/model/key_model.h"
#include "keyanim/rig/rig.h"

namespace keyanim::app {

// Defaults of the key model, chosen by measurement (docs/results.md).
inline constexpr KeyModelVariant kDefaultVariant = KeyModelVariant::kAffine;
inline constexpr BlendSpace kDefaultBlend = BlendSpace::kQuaternion;

// Where the weights W come from. kKeyModel: the study's key model (the
// variant below). kRbf, kPhase: the estimators of weights/weight_estimator.h
// (RBF interpolation over the PCA coordinates; gait-phase interpolation of
// the key poses), exact at the key frames too. kRender: the phase weights,
// refined by rendering the key poses' blend against the silhouettes
// (app/render_weights.h; FitKeyModel gives the phase start, RefineByRendering
// the rest). docs/weights.md compares them.
enum class WeightSource { kKeyModel, kRbf, kPhase, kRender };

// The default estimator, chosen by the ablation of docs/weights.md: phase has
// the lowest mean error at every key count, on the tuning clips and on the
// held-out ones. A clip without a gait period falls back to the affine key
// model, and FittedKeyModel says so.
inline constexpr WeightSource kDefaultEstimator = WeightSource::kPhase;

// "key-model", "rbf", "phase", "render": the names of the command line and of OUT.params.json.
const char* WeightSourceName(WeightSource source);

struct FitOptions {
  WeightSource estimator = kDefaultEstimator;
  KeyModelVariant variant = kDefaultVariant;
  BlendSpace blend = kDefaultBlend;  // how Predict() blends the key poses
  bool fourier = false;              // on the Fourier-filtered trajectories
};

// The fitted key model: the key weights of every frame.
struct FittedKeyModel {
  // The estimator used: kKeyModel (affine) after kPhase found no gait period.
  WeightSource estimator = kDefaultEstimator;
  KeyModelVariant variant = kDefaultVariant;
  BlendSpace blend = kDefaultBlend;
  bool fourier = false;     // fitted on the Fourier-filtered trajectories
  std::vector<int> keys;    // the key frames (0-based) it was fitted for
  Eigen::MatrixXd weights;  // W, n x nc
  double condition = 0;     // condition number of the keys' design block Q_K (key model only)
  double fps = 30.0;        // frames per second of the video
  std::string note;         // why the estimator differs from the request, else empty
  int num_frames() const { return static_cast<int>(weights.rows()); }
};

// ComputeKeyWeights (or EstimateWeights for kRbf, kPhase) on `projections`
// (n x nv) for `keys`. Errors: keys out of range or repeated, a singular key
// set (for the key model, also after kPhase's fallback), too few components.
Result<FittedKeyModel> FitKeyModel(const Eigen::MatrixXd& projections, double fps,
                                   const std::vector<int>& keys, const FitOptions& options);

// The same on an analysis: its KeyProjections(options.fourier), at ModelFps().
Result<FittedKeyModel> FitKeyModel(const AnalysisModel& analysis, const std::vector<int>& keys,
                                   const FitOptions& options);

// "phase", "rbf" or "affine key model, condition number 12.3": for messages.
std::string WeightsSummary(const FittedKeyModel& fit);

// Where the key poses sit on the rig: what PredictFromWeights needs of it.
struct PoseTarget {
  const Skeleton* skeleton = nullptr;
  int pelvis = 0;         // Rig::PelvisJoint()
  double rig_size = 1.0;  // Rig::Size(): the pose layout's translation tolerance scale
};
PoseTarget TargetOf(const Rig& rig);

// decode(W Y) per frame on the pose layout of `poses` (the fit's blend and
// fps): the animation every writer bakes. Errors: poses for other keys than
// the fit's, PredictFromWeights' errors.
Result<Prediction> Predict(const FittedKeyModel& fit, const PoseTarget& target,
                           const KeyPoses& poses);

}  // namespace keyanim::app
