// The analysis model as the key model sees it: per-frame projections.
#include <filesystem>

#include "keyanim/model/analysis_model.h"
#include "predict_internal.h"

namespace keyanim {

namespace {

ModelInput FromModel(const AnalysisModel& model, bool fourier) {
  ModelInput in;
  in.projections = model.KeyProjections(fourier);
  in.fps = model.fps > 0 ? model.fps : 30.0;
  return in;
}

}  // namespace

AnalysisOptions KeyModelAnalysisOptions() {
  AnalysisOptions options;
  // Every non-degenerate component: the key model uses the leading nc (linear)
  // or nc - 1 (affine) whatever the energy cut, so any key count works.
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
    return FromModel(model, fourier);
  }
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, LoadAnalysisModel(model_path));
  return FromModel(model, fourier);
}

Result<ModelInput> ModelInputFromSilhouettes(const Silhouettes& s, bool fourier,
                                             AnalysisModel* model_out) {
  if (s.size() < 2) return FailedPrecondition(s.source + ": fewer than 2 silhouettes");
  Eigen::MatrixXd x(s.size(), static_cast<Eigen::Index>(s.width) * s.height);
  for (int i = 0; i < s.size(); ++i)
    for (size_t p = 0; p < s.images[i].data.size(); ++p) x(i, p) = s.images[i].data[p] / 255.0;
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model,
                           AnalyzeFrames(x, s.width, s.height, KeyModelAnalysisOptions()));
  ModelInput in = FromModel(model, fourier);
  if (model_out) *model_out = std::move(model);
  return in;
}

}  // namespace keyanim
