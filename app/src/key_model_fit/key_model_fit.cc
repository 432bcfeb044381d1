#include "keyanim/app/key_model_fit.h"

#include <fmt/format.h>

#include "keyanim/app/model_input.h"
#include "keyanim/weights/weight_estimator.h"

namespace keyanim::app {

const char* WeightSourceName(WeightSource source) {
  switch (source) {
    case WeightSource::kRbf:
      return "rbf";
    case WeightSource::kPhase:
      return "phase";
    case WeightSource::kRender:
      return "render";
    case WeightSource::kKeyModel:
      break;
  }
  return "key-model";
}

Result<FittedKeyModel> FitKeyModel(const Eigen::MatrixXd& projections, double fps,
                                   const std::vector<int>& keys, const FitOptions& options) {
  KeyModelOptions km;
  km.variant = options.variant;
  KeyWeights w;
  std::string fallback;
  if (options.estimator == WeightSource::kKeyModel) {
    KEYANIM_ASSIGN_OR_RETURN(w, ComputeKeyWeights(projections, keys, km));
  } else {
    WeightEstimatorOptions eo;
    eo.estimator =
        options.estimator == WeightSource::kRbf ? WeightEstimator::kRbf : WeightEstimator::kPhase;
    eo.key_model = km;
    // A clip without a gait period falls back to the affine key model; the
    // note travels to the hosts, which print it.
    eo.phase_fallback = true;
    KEYANIM_ASSIGN_OR_RETURN(WeightEstimate e, EstimateWeights(projections, keys, eo));
    w.weights = std::move(e.weights);
    w.condition = e.condition;
    if (e.used != eo.estimator) fallback = std::move(e.note);
  }
  FittedKeyModel m;
  const bool fell_back = !fallback.empty();
  // kRender keeps its name: RefineByRendering refines whichever start it gets.
  m.estimator = !fell_back || options.estimator == WeightSource::kRender ? options.estimator
                                                                         : WeightSource::kKeyModel;
  m.variant = fell_back ? KeyModelVariant::kAffine : options.variant;
  if (fell_back && options.estimator == WeightSource::kRender)
    fallback += " (the start of the render refinement)";
  m.note = std::move(fallback);
  m.blend = options.blend;
  m.fourier = options.fourier;
  m.keys = keys;
  m.weights = std::move(w.weights);
  m.condition = w.condition;
  m.fps = fps;
  return m;
}

Result<FittedKeyModel> FitKeyModel(const AnalysisModel& analysis, const std::vector<int>& keys,
                                   const FitOptions& options) {
  const ModelInput in = ModelInputOf(analysis, options.fourier);
  KEYANIM_ASSIGN_OR_RETURN(FittedKeyModel m, FitKeyModel(in.projections, in.fps, keys, options));
  m.fourier = options.fourier && analysis.filtered_trajectories.size() > 0;
  return m;
}

std::string WeightsSummary(const FittedKeyModel& fit) {
  if (fit.estimator != WeightSource::kKeyModel) return WeightSourceName(fit.estimator);
  return fmt::format("{} key model, condition number {:.3g}", KeyModelVariantName(fit.variant),
                     fit.condition);
}

PoseTarget TargetOf(const Rig& rig) {
  return PoseTarget{&rig.skeleton, rig.PelvisJoint(), rig.Size()};
}

Result<Prediction> Predict(const FittedKeyModel& fit, const PoseTarget& target,
                           const KeyPoses& poses) {
  if (poses.key_frames != fit.keys)
    return FailedPrecondition("the key poses are for keys " + FormatKeys(poses.key_frames) +
                              ", the key model for " + FormatKeys(fit.keys));
  keyanim::PredictOptions po;
  po.blend = fit.blend;
  po.fps = fit.fps;
  po.rig_size = target.rig_size;
  return PredictFromWeights(*target.skeleton, target.pelvis, poses, fit.weights, po);
}

}  // namespace keyanim::app
