// What a user can tell the segmentation besides its method: where the animal
// is on one frame (a prompt), masks they made elsewhere, the learned model.
// `silhouettes` and `run` take the same hints (shared_flags.h declares their
// flags once).
#pragma once

#include <string>

#include "keyanim/base/status.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::app {

struct SegmentationHints {
  std::string box;       // prompt "X,Y,W,H" on prompt_frame, source pixels
  std::string point;     // prompt "X,Y" on prompt_frame, source pixels
  int prompt_frame = 0;  // frame of the prompt, 0-based
  std::string masks;     // the user's masks %04d.png (method masks): no segmentation
  std::string model;     // learned model (empty: the one scripts/setup_learned.sh caches)
  int learned_size = 0;  // learned model input's longer side (0: the default)
};

// Sets o's prompt, masks folder and learned model from `hints`.
// InvalidArgument naming the flag: both --box and --point, a malformed box
// or point, a learned size that is not a multiple of 64 in 0..1024. (The
// prompt's place in the frame is checked against the video.)
Status ApplySegmentationHints(const SegmentationHints& hints, SilhouetteOptions* o);

}  // namespace keyanim::app
