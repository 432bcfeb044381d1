// The analysis model as the key model sees it: per-frame projections.
#include <cstdlib>
#include <filesystem>

#include "keyanim/base/file_util.h"
#include "keyanim/model/fourier.h"
#include "keyanim/model/pca.h"
#include "keyanim/video/silhouettes.h"
#include "predict_internal.h"

#if __has_include("keyanim/model/analysis_model.h")
#include "keyanim/model/analysis_model.h"
#define KEYANIM_HAVE_ANALYSIS_MODEL 1
#endif

namespace keyanim {

Result<ModelInput> ModelInputFromSilhouettes(const Silhouettes& s, bool fourier) {
  if (s.size() < 2) return FailedPrecondition(s.source + ": fewer than 2 silhouettes");
  Eigen::MatrixXd x(s.size(), static_cast<Eigen::Index>(s.width) * s.height);
  for (int i = 0; i < s.size(); ++i)
    for (size_t p = 0; p < s.images[i].data.size(); ++p) x(i, p) = s.images[i].data[p] / 255.0;
  KEYANIM_ASSIGN_OR_RETURN(PcaResult pca, ComputePca(x));
  ModelInput in;
  in.projections = pca.trajectories;
  if (fourier) {
    KEYANIM_ASSIGN_OR_RETURN(FourierFilterResult f, FourierFilter(pca.trajectories));
    in.projections = f.filtered;
  }
  return in;
}

Result<ModelInput> LoadModelInput(const std::string& model_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(model_path, ec)) return NotFound(model_path + ": no such model file or folder");
  if (fs::is_directory(model_path, ec) && fs::exists(fs::path(model_path) / "silhouettes.json")) {
    KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, ReadSilhouettes(model_path));
    return ModelInputFromSilhouettes(s, std::getenv("KEYANIM_FOURIER") != nullptr);
  }
#ifdef KEYANIM_HAVE_ANALYSIS_MODEL
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, LoadAnalysisModel(model_path));
  ModelInput in;
  in.projections = model.KeyProjections();
  in.fps = model.fps > 0 ? model.fps : 30.0;
  return in;
#else
  return InvalidArgument(model_path +
                         ": not a silhouettes folder (model files need keyanim analyze)");
#endif
}

}  // namespace keyanim
