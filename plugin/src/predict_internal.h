// Pieces shared by the predict, evaluate and run commands (not a public API).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "keyanim/anim/key_poses.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/plugin/predict_command.h"
#include "keyanim/rig/rig.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim {

// What the key model needs from an analysis model: the per-frame
// projections P (n x nv) and the fps. `fourier`: the Fourier-filtered
// trajectories (when the model has them) instead of the raw ones.
struct ModelInput {
  Eigen::MatrixXd projections;
  double fps = 30.0;
};
// Analysis options for the key model: every non-degenerate component kept.
AnalysisOptions KeyModelAnalysisOptions();
// `model_path`: a model file (keyanim analyze) or a silhouettes folder
// (keyanim silhouettes --out DIR), analysed with KeyModelAnalysisOptions().
Result<ModelInput> LoadModelInput(const std::string& model_path, bool fourier);
// The same from silhouettes in memory; the whole model in *model_out if set.
Result<ModelInput> ModelInputFromSilhouettes(const Silhouettes& silhouettes, bool fourier,
                                             AnalysisModel* model_out);

struct PredictionOutputs {
  Prediction prediction;
  double condition = 0;  // of the key set's design block
};

// Key weights (model/key_model.h) then the blend of the key poses.
Result<PredictionOutputs> BuildPrediction(const Rig& rig, const Eigen::MatrixXd& projections,
                                          const KeyPoses& keys, const std::string& variant,
                                          const std::string& blend, double fps);

// The text of OUT.params.json (the 10-parameter form, anim/ten_parameters.h),
// for every writer of it (predict, run, the scene command kaExport).
std::string PredictionParamsJson(const Prediction& prediction, const KeyPoses& keys, const Rig& rig,
                                 const PredictCommandOptions& options, double condition);

// OUT.glb, OUT.bvh, OUT.params.json, OUT.params.csv; on error none is left.
Status WritePredictionFiles(const std::string& out, const Rig& rig, const PredictionOutputs& result,
                            const KeyPoses& keys, const PredictCommandOptions& options,
                            std::vector<std::string>* written);

}  // namespace keyanim
