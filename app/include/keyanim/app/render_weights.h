// The render estimator (WeightSource::kRender, `--estimator render`): the
// phase weights refined by rendering the blended key poses with the rig's
// proxies and comparing them with the observed silhouettes
// (weights/render_compare.h; docs/weights.md "Render and compare", which
// measures it a few tenths of a degree from the phase weights it starts from).
// It needs what FitKeyModel does not see: the rig, the key poses and the
// silhouettes, so predict and run call it between FitKeyModel and Predict.
#pragma once

#include <string>

#include "keyanim/anim/key_poses.h"
#include "keyanim/app/key_model_fit.h"
#include "keyanim/base/status.h"
#include "keyanim/rig/rig.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::app {

// The silhouettes folder behind `model_path`: the folder itself
// (keyanim silhouettes --out DIR), or the folder the model file was analysed
// from (its source_folder: as recorded, else beside the model file when
// relative). NotFound when there is none.
Result<std::string> SilhouettesFolderOf(const std::string& model_path);

// Refines fit->weights (n x K, the start: phase, or the key model after
// phase's fallback) against `silhouettes` (n frames, the ones the fit's
// projections came from), for `poses` on `rig`. Sets *summary to the fitted
// view and the silhouette agreement before and after ("view yaw ..."). Errors: a frame count
// not the fit's (naming silhouettes.source), a rig whose proxies cannot be
// built.
Status RefineByRendering(const Rig& rig, const KeyPoses& poses, const Silhouettes& silhouettes,
                         FittedKeyModel* fit, std::string* summary);

// The same on the silhouettes folder `silhouettes_dir` (its read errors name it).
Status RefineByRendering(const Rig& rig, const KeyPoses& poses, const std::string& silhouettes_dir,
                         FittedKeyModel* fit, std::string* summary);

}  // namespace keyanim::app
