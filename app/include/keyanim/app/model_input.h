// The analysis model as the key model sees it: the per-frame projections P
// (n x nv, n frames, nv components) and the frame rate.
#pragma once

#include <Eigen/Core>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::app {

// The frame rate assumed when neither the model nor its video records one.
inline constexpr double kDefaultFps = 30.0;

// model.fps when > 0, else kDefaultFps.
double ModelFps(const AnalysisModel& model);

struct ModelInput {
  Eigen::MatrixXd projections;  // n x nv
  double fps = kDefaultFps;
};

// `fourier`: the Fourier-filtered trajectories when the model has them,
// else the raw ones (AnalysisModel::KeyProjections).
ModelInput ModelInputOf(const AnalysisModel& model, bool fourier);

// Analysis options for the key model of a clip of `num_frames` frames (0:
// unknown): every non-degenerate component kept, so any key count works
// whatever the energy cut; past kDensePcaMaxFrames frames (the partial PCA)
// the usual energy cut (AnalysisOptions' default) with at least
// kPartialComponents components, so up to that many keys (one more for the
// affine variant) always work.
AnalysisOptions KeyModelAnalysisOptions(int num_frames = 0);

// `model_path`: a model file (keyanim analyze) or a silhouettes folder
// (keyanim silhouettes --out DIR), analysed with KeyModelAnalysisOptions().
// NotFound when neither exists; the loader's errors otherwise.
Result<ModelInput> LoadModelInput(const std::string& model_path, bool fourier);

// The same from silhouettes in memory; the whole model in *model_out if set.
// FailedPrecondition for fewer than 2 silhouettes.
Result<ModelInput> ModelInputFromSilhouettes(const Silhouettes& silhouettes, bool fourier,
                                             AnalysisModel* model_out);

}  // namespace keyanim::app
