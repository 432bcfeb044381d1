// Private to core/src/video: how much of the frame a mask's box covers, as a
// confidence. On real footage the subtraction methods fail by marking most of
// the frame (parallax, light, a camera the mosaic cannot follow): on the DAVIS
// clips `pan`'s median box is 98-100 % of the frame, where every rendered
// test clip's is at most 28 %. A box over more than half the frame is no
// longer an animal the crop can follow, whatever made the mask.
#pragma once

#include <vector>

#include "keyanim/video/silhouettes.h"

namespace keyanim::internal {

// 1 while the box covers at most half of the frame, then falling linearly to
// 0 for a box that is the whole frame. frame_width, frame_height > 0.
double SpreadConfidence(const SilhouetteFrame& f, int frame_width, int frame_height);

// Lowers each frame's confidence to its SpreadConfidence where that is lower.
void RateSpread(Silhouettes* s);

// The median of the frames' confidences (the upper one of an even count; 1
// for no frames). Method auto
// answers a median under kLowSpreadConfidence (most boxes over 3/4 of the
// frame) with another method.
inline constexpr double kLowSpreadConfidence = 0.5;
double MedianConfidence(const Silhouettes& s);

}  // namespace keyanim::internal
