// The per-frame proposers TrackAnimal drives (animal_tracker.h).
#pragma once

#include <memory>
#include <string>

#include "animal_tracker.h"
#include "video/saliency_model.h"
#include "saliency_cache.h"

namespace keyanim::internal {

// Learned saliency where nothing is known yet, GrabCut (grabcut.h) once the
// tracker has a prior. On the prompt's frame the model sees the region around
// the box (resized so that its longer side is `size`, a multiple of 64) and
// its map sharpens GrabCut's seed; without a prompt it sees the whole frame at
// 1024 and its map, thresholded between a sixth and half its range, is the
// first mask. Maps come from `cache` when it
// has them; the model (SaliencyModel::Load(model_path, threads)) is read on
// the first map the cache lacks, and its errors are Propose's.
std::unique_ptr<MaskProposer> MakeLearnedProposer(const std::string& model_path, int threads,
                                                     SaliencyCache cache, int size);

// GrabCut alone (grabcut.h): the prompt on its frame, the prior afterwards.
std::unique_ptr<MaskProposer> MakeGrabCutProposer();

}  // namespace keyanim::internal
