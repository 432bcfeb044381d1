// GrabCut (Rother et al. 2004) in the region around the animal, the two ways
// the tracker needs it. Frames BGR (channels 3); masks frame-sized, channels
// 1, 0 / 255, 0 outside the region. The region is scaled so that its longer
// side is at most 400 px: GrabCut's cost grows with the pixels it sees.
#pragma once

#include "animal_tracker.h"
#include "keyanim/video/image.h"
#include "keyanim/video/prompt.h"

namespace keyanim::internal {

// The prompt's frame: the box is probably animal (a point: a box 0.4 of the
// frame's height around it, its centre surely animal), the rest of the
// region background. `saliency` (region-sized, channels 1, 0..255; may be
// null) sharpens a box: where the learned model sees a salient object
// covering a plausible share of the box (15-90 %), the box's clearly
// non-salient pixels (below 10 %) are seeded as probably background. That is
// what keeps a dark tree line inside a rider's box out of the horse.
Image GrabCutFromPrompt(const Image& frame, const Region& region, const SilhouettePrompt& prompt,
                        const Image* saliency);

// Where a tracked frame's animal colours come from.
enum class AnimalModel {
  // Re-learnt with the background's from the seed, GrabCut's own way: the
  // colour models follow the animal as its look changes, but learn from the
  // band of uncertain pixels around the prior too.
  kRelearnt,
  // Learned from the masks kept on the anchor and the neighbour frames and
  // held fixed (the background's still learned from the frame, which a
  // panning camera renews), so the band cannot teach the animal model the
  // background's colours. Worth it when the anchor's mask is trustworthy: the
  // learned model's seed on DAVIS horsejump-high, 0.53 -> 0.75 mean IoU,
  // where GrabCut's re-learning drifts onto the trees. From a box alone the
  // anchor's mask carries its own errors, which freezing keeps: a low-contrast
  // wolf render, 0.92 re-learnt -> 0.84 kept.
  kKeptColours,
};

// A tracked frame: seeded by context.prior (sure animal well inside it, sure
// background well outside), the animal's colours from `model` (kKeptColours
// falls back to kRelearnt when the context has no kept masks).
// context.prior must be set.
Image GrabCutFromPrior(const Image& frame, const Region& region, const ProposalContext& context,
                       AnimalModel model);

}  // namespace keyanim::internal
