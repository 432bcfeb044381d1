// The next key and the frames to check (keys/next_key.h) for the weights a
// command's FitOptions choose: `keyanim keys --suggest` and `keyanim run`.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/app/key_model_fit.h"
#include "keyanim/base/status.h"
#include "keyanim/keys/next_key.h"

namespace keyanim::app {

// The estimator behind `source` (the key model of `variant`, rbf, phase).
WeightEstimator EstimatorOf(WeightSource source, KeyModelVariant variant);
// "affine key model", "linear key model", "rbf", "phase".
const char* WeightsName(WeightSource source, KeyModelVariant variant);
// The same for the estimator a suggestion used (NextKeySuggestion::used,
// which differs from the request after phase's fallback).
const char* WeightsName(WeightEstimator used);

// SuggestNextKey on `projections` (n x nv) for `keys` with those weights.
Result<NextKeySuggestion> SuggestNextKeyFor(const Eigen::MatrixXd& projections,
                                            const std::vector<int>& keys, WeightSource source,
                                            KeyModelVariant variant);

// The `count` frames of largest residual, largest first (ties: the earlier
// frame), never one of `keys`.
std::vector<int> FramesToCheck(const NextKeySuggestion& s, const std::vector<int>& keys,
                               int count = 5);

}  // namespace keyanim::app
