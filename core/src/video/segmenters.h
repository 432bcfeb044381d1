// The per-frame segmenters TrackAnimal drives (animal_tracker.h).
#pragma once

#include <memory>
#include <string>

#include "animal_tracker.h"
#include "video/saliency_model.h"
#include "saliency_cache.h"

namespace keyanim::internal {

// Learned saliency thresholded at half its range (a fifth on the prior),
// inside the region: the region (resized so that its longer side is `size`,
// a multiple of 64) is what the model sees. Maps come from `cache` when it
// has them; the model (SaliencyModel::Load(model_path, threads)) is read on
// the first map the cache lacks, and its errors are Propose's.
std::unique_ptr<FrameSegmenter> MakeLearnedSegmenter(const std::string& model_path, int threads,
                                                     SaliencyCache cache, int size);

// GrabCut in the region (at most 400 px on its longer side), its colour
// models seeded by the prior (sure animal well inside it, sure background
// well outside) or, on the prompt's frame, by the prompt's box or point.
std::unique_ptr<FrameSegmenter> MakeGrabCutSegmenter();

}  // namespace keyanim::internal
