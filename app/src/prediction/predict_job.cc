#include <fmt/format.h>

#include <algorithm>

#include "keyanim/app/model_input.h"
#include "keyanim/app/predict.h"
#include "keyanim/app/prediction_files.h"
#include "keyanim/app/render_weights.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"

namespace keyanim::app {

Status PredictOptions::Validate() const {
  if (keys.empty()) return InvalidArgument("--keys: no key frames given");
  if (keys.size() == 1)
    return InvalidArgument("--keys " + std::to_string(keys[0]) +
                           ": one key blends nothing (every frame would get its pose); give at "
                           "least 2");
  if (out.empty()) return InvalidArgument("--out is required");
  if (model.empty()) return InvalidArgument("predict: no model given");
  if (rig.empty()) return InvalidArgument("--rig is required");
  if (poses.path.empty()) return InvalidArgument("--poses is required");
  return Status::Ok();
}

Result<PredictResult> RunPredict(const PredictOptions& o) {
  KEYANIM_RETURN_IF_ERROR(o.Validate());
  KEYANIM_ASSIGN_OR_RETURN(ModelInput model, LoadModelInput(o.model, o.fit.fourier));
  KEYANIM_RETURN_IF_ERROR(ValidateKeys(o.keys, static_cast<int>(model.projections.rows()))
                              .WithContext(BaseName(o.model)));
  // The key model and the pose files list keys in clip order; a user's
  // order is taken as it is meant, and said.
  std::vector<int> keys = o.keys;
  std::sort(keys.begin(), keys.end());
  PredictResult r;
  if (keys != o.keys) r.messages.Info("predict: keys sorted into clip order: " + FormatKeys(keys));
  KEYANIM_ASSIGN_OR_RETURN(Rig rig, ImportRig(o.rig));
  KEYANIM_ASSIGN_OR_RETURN(KeyPoses poses, LoadKeyPoses(o.poses, rig, keys));
  Result<FittedKeyModel> fit = FitKeyModel(model.projections, model.fps, poses.key_frames, o.fit);
  if (!fit.ok()) return fit.status().WithContext(BaseName(o.model));
  if (fit->estimator == WeightSource::kRender) {
    KEYANIM_ASSIGN_OR_RETURN(const std::string folder, SilhouettesFolderOf(o.model));
    std::string summary;
    KEYANIM_RETURN_IF_ERROR(
        RefineByRendering(rig, poses, folder, &*fit, &summary).WithContext(BaseName(o.model)));
    r.messages.Info("render: " + summary);
  }
  Result<Prediction> prediction = Predict(*fit, TargetOf(rig), poses);
  if (!prediction.ok()) return prediction.status().WithContext(BaseName(o.model));
  PredictionFileOptions fo;
  fo.bvh_order = o.bvh_order;
  fo.provenance = {o.rig, o.model, o.poses.path, KeyModelVariantName(fit->variant),
                   WeightSourceName(fit->estimator)};
  fo.condition = fit->condition;
  KEYANIM_ASSIGN_OR_RETURN(r.written, WritePredictionFiles(o.out, rig, *prediction, poses, fo));
  r.frames = static_cast<int>(model.projections.rows());
  r.keys = poses.num_keys();
  r.condition = fit->condition;
  if (!fit->note.empty()) r.messages.Info("note: " + fit->note);
  r.messages.Info(fmt::format("predicted {} frames from {} keys (weights: {})", r.frames, r.keys,
                              WeightsSummary(*fit)));
  for (const std::string& f : r.written) r.messages.Info("wrote " + f);
  return r;
}

}  // namespace keyanim::app
