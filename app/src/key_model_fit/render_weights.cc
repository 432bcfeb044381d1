#include "keyanim/app/render_weights.h"

#include <fmt/format.h>

#include <filesystem>

#include "keyanim/model/analysis_model.h"
#include "keyanim/rig/build_pieces.h"
#include "keyanim/video/silhouettes.h"
#include "keyanim/weights/render_compare.h"

namespace keyanim::app {

namespace fs = std::filesystem;

Result<std::string> SilhouettesFolderOf(const std::string& model_path) {
  std::error_code ec;
  if (fs::is_directory(model_path, ec)) return model_path;
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel model, LoadAnalysisModel(model_path));
  // A relative folder is as `analyze` was given it, from where it ran; failing
  // that, it is looked for beside the model file.
  const fs::path folder = model.source_folder;
  if (!folder.empty() && fs::is_directory(folder, ec)) return folder.string();
  const fs::path beside = fs::path(model_path).parent_path() / folder;
  if (!folder.empty() && folder.is_relative() && fs::is_directory(beside, ec))
    return beside.string();
  return NotFound(model_path + ": --estimator render needs the silhouettes the model was made " +
                  "from, and its source folder '" + model.source_folder + "' is not there");
}

Status RefineByRendering(const Rig& rig, const KeyPoses& poses, const std::string& silhouettes_dir,
                         FittedKeyModel* fit, std::string* summary) {
  KEYANIM_ASSIGN_OR_RETURN(const Silhouettes s, ReadSilhouettes(silhouettes_dir));
  return RefineByRendering(rig, poses, s, fit, summary);
}

Status RefineByRendering(const Rig& rig, const KeyPoses& poses, const Silhouettes& s,
                         FittedKeyModel* fit, std::string* summary) {
  if (s.size() != fit->num_frames())
    return FailedPrecondition(fmt::format("{}: {} silhouettes, the model has {} frames", s.source,
                                          s.size(), fit->num_frames()));
  Result<RigPieces> pieces = BuildRigPieces(rig);
  if (!pieces.ok()) return pieces.status().WithContext("--estimator render");
  RenderCompareOptions ro;
  ro.grid.width = s.width, ro.grid.height = s.height, ro.grid.blur_sigma = s.blur_sigma;
  ro.blend = fit->blend;
  ro.rig_size = rig.Size();
  const Eigen::MatrixXd observed = SilhouetteMatrix(s);
  KEYANIM_ASSIGN_OR_RETURN(RenderCompareResult r,
                           RefineWeightsByRendering(rig.skeleton, rig.PelvisJoint(), *pieces, poses,
                                                    observed, fit->weights, ro));
  fit->weights = std::move(r.weights);
  *summary = fmt::format(
      "view yaw {:.0f}°, pitch {:.0f}° (silhouette agreement at the keys {:.3f}); "
      "mean agreement {:.3f} -> {:.3f} over {} frames, {} silhouettes rendered",
      r.view.view.yaw_deg, r.view.view.pitch_deg, r.view.key_iou, r.start_iou.mean(),
      r.refined_iou.mean(), fit->num_frames(), r.evaluations);
  return Status::Ok();
}

}  // namespace keyanim::app
