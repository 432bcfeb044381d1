// Private to core/src/video: where a frame differs from the colours of its own
// border. On a clip whose background is what surrounds the animal (a
// Muybridge plate's white backdrop, a flat sky and ground) this finds the
// animal with neither a clean plate nor camera motion to learn a background
// from; `auto` uses it to place a GrabCut box (in_place_animal.h).
#pragma once

#include "keyanim/video/image.h"

namespace keyanim::internal {

struct BorderContrastParams {
  int clusters = 6;                // k-means colours of the border band (fixed seed)
  double band_fraction = 0.04;     // band width, a fraction of the frame's shorter side (>= 2 px)
  double threshold = 28;           // Lab distance (OpenCV's 8-bit scaling) from the nearest
                                   // border colour above which a pixel is not background
  double max_hole_fraction = 0.5;  // holes filled, as CleanMask
  // The mask is made on the frame shrunk by this integer factor (area
  // averaging) and returned at that size: it only has to place a box, and a
  // full-resolution k-means over 32 frames would cost more than the pan.
  int downscale = 1;
};

// 255 where the BGR `frame`'s pixel (of the frame shrunk by
// params.downscale: ceil(width / downscale) x ceil(height / downscale)) is
// farther than params.threshold from every border colour, cleaned to its
// largest component with holes filled (CleanMask). An all-zero mask when
// nothing stands out.
Image BorderContrastMask(const Image& frame, const BorderContrastParams& params);

}  // namespace keyanim::internal
