// Silhouettes from whole-clip masks: the tracked methods (kLearned,
// kGrabCut) and imported masks (SilhouetteOptions::masks_dir). The masks are
// measured, cropped and blurred exactly as ExtractSilhouettes does for the
// streaming methods, so a silhouette depends only on the mask.
#pragma once

#include <string>

#include "keyanim/video/silhouettes.h"

namespace keyanim::internal {

// True when `options` asks for one of the paths below.
bool UsesFrameMasks(const SilhouetteOptions& options);

// ExtractSilhouettes for those paths (options already validated). Errors:
// the model's (see saliency_model.h), a mask file's (mask_import.h), a
// prompt outside the clip, "frame N: no animal found", a clip whose frames
// do not fit in memory (the tracker holds every frame: at most 2 GiB).
Result<Silhouettes> ExtractFromFrameMasks(const std::string& input,
                                          const SilhouetteOptions& options,
                                          const ProgressFn& progress);

// The learned model kLearned reads: options.model_path, or the one
// scripts/setup_learned.sh installs (DefaultSaliencyModelPath()).
std::string LearnedModelPath(const SilhouetteOptions& options);

// The default model input's longer side for kLearned on a box prompt's
// region (the whole frame is searched at 1024, ISNet's training size): in a
// crop around the box 512 keeps the animal's outline (horse jump: the seed it
// gives takes frame 0 from 0.41 to 0.68 IoU) at ~0.6 s on 2 cores, a quarter
// of 1024's cost.
constexpr int kDefaultLearnedSize = 512;

}  // namespace keyanim::internal
