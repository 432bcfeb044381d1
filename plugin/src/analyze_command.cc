#include <cstdio>

#include "keyanim/base/file_util.h"
#include "keyanim/model/analysis_model.h"
#include "keyanim/plugin/model_commands.h"

namespace keyanim {

Status RunAnalyzeCommand(const AnalyzeCommandOptions& o) {
  if (o.out.empty()) return InvalidArgument("analyze: --out MODEL is required");
  AnalysisOptions ao;
  ao.pca.energy_fraction = o.energy;
  ao.pca.min_components = o.min_components;
  ao.fourier_filter = !o.no_filter;
  KEYANIM_RETURN_IF_ERROR(ao.Validate().WithContext("analyze"));
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, AnalyzeSilhouetteFolder(o.silhouettes_dir, ao));
  KEYANIM_RETURN_IF_ERROR(SaveAnalysisModel(o.out, model));
  if (!o.quiet) {
    std::printf("%d frames of %dx%d px: %d components keep %.1f%% of the energy\n",
                model.num_frames, model.width, model.height, model.num_components(),
                100 * model.energy_kept);
    if (ao.fourier_filter)
      std::printf("Fourier filter (2 peaks per trajectory) keeps r = %.1f%% of the signal\n",
                  100 * model.filter_total_energy_kept);
    std::printf("wrote %s and %s\n", o.out.c_str(), ModelArraysPath(o.out).c_str());
  }
  return Status::Ok();
}

}  // namespace keyanim
