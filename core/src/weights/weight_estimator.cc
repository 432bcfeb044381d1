#include "keyanim/weights/weight_estimator.h"

namespace keyanim {

namespace {

Result<WeightEstimate> KeyModel(const Eigen::MatrixXd& coords, const std::vector<int>& keys,
                                KeyModelOptions km, WeightEstimator e) {
  km.variant = e == WeightEstimator::kLinear ? KeyModelVariant::kLinear : KeyModelVariant::kAffine;
  KEYANIM_ASSIGN_OR_RETURN(KeyWeights w, ComputeKeyWeights(coords, keys, km));
  WeightEstimate out;
  out.weights = std::move(w.weights);
  out.used = e;
  out.condition = w.condition;
  return out;
}

}  // namespace

const char* WeightEstimatorName(WeightEstimator e) {
  switch (e) {
    case WeightEstimator::kLinear:
      return "linear";
    case WeightEstimator::kAffine:
      return "affine";
    case WeightEstimator::kRbf:
      return "rbf";
    case WeightEstimator::kPhase:
      return "phase";
  }
  return "?";
}

Result<WeightEstimator> ParseWeightEstimator(const std::string& name) {
  for (WeightEstimator e : {WeightEstimator::kLinear, WeightEstimator::kAffine,
                            WeightEstimator::kRbf, WeightEstimator::kPhase})
    if (name == WeightEstimatorName(e)) return e;
  return InvalidArgument("unknown estimator '" + name + "' (linear, affine, rbf or phase)");
}

Status WeightEstimatorOptions::Validate() const {
  KEYANIM_RETURN_IF_ERROR(key_model.Validate());
  KEYANIM_RETURN_IF_ERROR(rbf.Validate());
  return phase.Validate();
}

Result<WeightEstimate> EstimateWeights(const Eigen::MatrixXd& coords, const std::vector<int>& keys,
                                       const WeightEstimatorOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  KEYANIM_RETURN_IF_ERROR(ValidateKeys(keys, static_cast<int>(coords.rows())));
  if (!coords.allFinite()) return InvalidArgument("key weights: coordinates are not finite");
  WeightEstimate out;
  switch (options.estimator) {
    case WeightEstimator::kLinear:
    case WeightEstimator::kAffine: {
      KEYANIM_ASSIGN_OR_RETURN(out, KeyModel(coords, keys, options.key_model, options.estimator));
      break;
    }
    case WeightEstimator::kRbf: {
      KEYANIM_ASSIGN_OR_RETURN(out.weights, RbfWeights(coords, keys, options.rbf));
      out.used = WeightEstimator::kRbf;
      break;
    }
    case WeightEstimator::kPhase: {
      Result<GaitPhase> phase = EstimateGaitPhase(coords, options.phase.phase);
      if (!phase.ok()) {
        if (!options.phase_fallback || phase.status().code() != StatusCode::kFailedPrecondition)
          return phase.status();
        KEYANIM_ASSIGN_OR_RETURN(
            out, KeyModel(coords, keys, options.key_model, WeightEstimator::kAffine));
        out.note = phase.status().message() + "; used the affine key model";
        break;
      }
      KEYANIM_ASSIGN_OR_RETURN(out.weights,
                               PhaseInterpolationWeights(phase->phase, keys, options.phase));
      out.used = WeightEstimator::kPhase;
      out.phase = std::move(*phase);
      break;
    }
  }
  for (size_t i = 0; i < keys.size(); ++i) {
    out.weights.row(keys[i]).setZero();
    out.weights(keys[i], static_cast<int>(i)) = 1.0;
  }
  return out;
}

Result<Eigen::MatrixXd> ReestimateWeights(const Eigen::MatrixXd& coords,
                                          const std::vector<int>& keys,
                                          const WeightEstimatorOptions& options,
                                          const WeightEstimate& estimate) {
  if (estimate.used != WeightEstimator::kPhase) {
    WeightEstimatorOptions o = options;
    o.estimator = estimate.used;
    KEYANIM_ASSIGN_OR_RETURN(WeightEstimate e, EstimateWeights(coords, keys, o));
    return std::move(e.weights);
  }
  KEYANIM_ASSIGN_OR_RETURN(Eigen::MatrixXd w,
                           PhaseInterpolationWeights(estimate.phase.phase, keys, options.phase));
  for (size_t i = 0; i < keys.size(); ++i) {
    w.row(keys[i]).setZero();
    w(keys[i], static_cast<int>(i)) = 1.0;
  }
  return w;
}

}  // namespace keyanim
