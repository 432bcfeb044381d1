#include "keyanim/app/model_input.h"

#include <filesystem>

namespace keyanim::app {

double ModelFps(const AnalysisModel& model) { return model.fps > 0 ? model.fps : kDefaultFps; }

ModelInput ModelInputOf(const AnalysisModel& model, bool fourier) {
  ModelInput in;
  in.projections = model.KeyProjections(fourier);
  in.fps = ModelFps(model);
  return in;
}

AnalysisOptions KeyModelAnalysisOptions(int num_frames) {
  AnalysisOptions options;
  // The key model uses the leading nc (linear) or nc - 1 (affine) components.
  if (num_frames > kDensePcaMaxFrames) {
    // Every component of a long clip would be min(n, p) of them: the partial
    // solver's Lanczos run grows to a full decomposition (over a minute at
    // 10,000 frames instead of ~3 s) and the trajectories to a second n x p
    // matrix. The energy cut, but never fewer than the solver's first try.
    options.pca.min_components = kPartialComponents;
    return options;
  }
  options.pca.energy_fraction = 1.0;
  return options;
}

Result<ModelInput> LoadModelInput(const std::string& model_path, bool fourier) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(model_path, ec)) return NotFound(model_path + ": no such model file or folder");
  if (fs::is_directory(model_path, ec)) {
    KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model,
                             AnalyzeSilhouetteFolder(model_path, KeyModelAnalysisOptions()));
    return ModelInputOf(model, fourier);
  }
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, LoadAnalysisModel(model_path));
  return ModelInputOf(model, fourier);
}

Result<ModelInput> ModelInputFromSilhouettes(const Silhouettes& s, bool fourier,
                                             AnalysisModel* model_out) {
  if (s.size() < 2) return FailedPrecondition(s.source + ": fewer than 2 silhouettes");
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, AnalyzeFrames(SilhouetteRows(s), s.width, s.height,
                                                              KeyModelAnalysisOptions(s.size())));
  ModelInput in = ModelInputOf(model, fourier);
  if (model_out) *model_out = std::move(model);
  return in;
}

}  // namespace keyanim::app
