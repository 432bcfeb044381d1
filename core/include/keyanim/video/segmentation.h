// The building blocks of ExtractSilhouettes, exposed for tests and for hosts
// that segment frames themselves. Images are core Images: frames BGR
// (channels 3), masks channels 1 with 0 / 255.
#pragma once

#include <cstdint>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim {

// Translation that maps `from` onto `to`: content at pixel p of `from` is at
// p + (dx, dy) in `to`, frame pixels, sub-pixel. It is the motion of most of
// the frame (the background in a tracking shot), robust to an object that
// covers under half of it: coarse-to-fine Lucas-Kanade per tile, the tiles'
// median. Shifts up to ~16 px (2 px at the coarsest of 4 levels) converge
// from zero. `response` in [0, 1] is the fraction of tiles whose own step
// agrees with the median within 0.5 px. InvalidArgument on differing sizes.
struct Translation {
  double dx = 0, dy = 0;
  double response = 0;
};
Result<Translation> EstimateTranslation(const Image& from, const Image& to);

// Centroid (centre of gravity, pixel centres at +0.5), bounding box and area.
struct MaskMoments {
  double centroid_x = 0, centroid_y = 0;
  int box_x = 0, box_y = 0, box_width = 0, box_height = 0;
  int64_t area = 0;
};
MaskMoments ComputeMaskMoments(const Image& mask);

// Keeps the largest 8-connected component and fills enclosed holes smaller
// than `max_hole_fraction` of its area. An empty mask stays empty.
Image CleanMask(const Image& mask, double max_hole_fraction);

// Foreground where max_c |frame_c - background_c| > threshold; with
// `suppress_shadows`, pixels that are a darker copy of the background
// (brightness ratio in [0.35, 0.95], colour direction within a few degrees)
// are background. Sizes must match.
Result<Image> SubtractBackground(const Image& frame, const Image& background, int threshold,
                                 bool suppress_shadows);

// The window of `mask` of `crop_width` x `crop_height` source pixels centred
// on (cx, cy) (outside the frame = background), resampled to out_width x
// out_height, binarised at 50 %, then Gaussian-blurred with `sigma` output
// pixels (sigma 0: no blur).
Image CropSilhouette(const Image& mask, double cx, double cy, double crop_width, double crop_height,
                     int out_width, int out_height, double sigma);

}  // namespace keyanim
