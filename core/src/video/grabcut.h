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

// A tracked frame: seeded by context.prior (sure animal well inside it, sure
// background well outside). The animal's colour model is learned from the
// masks kept on the anchor and the neighbour frames and held fixed, so the
// band of uncertain pixels cannot teach it the background's colours (the
// drift that lost the horse of DAVIS horsejump-high within 50 frames); the
// background's is learned from the frame itself, which a panning camera
// renews. Falls back to re-learning both from the seed when the context has
// no kept masks. context.prior must be set.
Image GrabCutFromPrior(const Image& frame, const Region& region, const ProposalContext& context);

}  // namespace keyanim::internal
