// Private to core/src/video: the background models behind ExtractSilhouettes
// (implemented with OpenCV in opencv_background.cc).
#pragma once

#include <array>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim::internal {

// A fixed background prepared for subtracting it from many frames: its 3x3
// per-channel range (computed once, not per frame) and a per-pixel threshold.
struct Subtractor {
  Image background;  // BGR
  Image lo, hi;      // per-channel minimum / maximum over the 3x3 neighbourhood
  Image threshold;   // channels 1: a pixel is foreground when its difference exceeds this
};
Subtractor MakeSubtractor(const Image& background, int threshold);
// Foreground mask of `frame` (same size as the background), by the rule of
// SubtractBackground in segmentation.h with the subtractor's thresholds.
Image Subtract(const Image& frame, const Subtractor& s, bool suppress_shadows);
// Raises the threshold where the background itself differs from how the
// video shows it (a sharp edge the codec smears, the horizon line): per
// pixel, a high percentile of the difference over the sampled frames in
// which the pixel is away from the animal (found with `first_threshold`), plus
// a small margin. Pixels the animal always covers keep the base threshold.
void LearnNoiseFloor(const std::vector<const Image*>& frames, int first_threshold,
                     double max_hole_fraction, Subtractor* s);

// Per-pixel median (per channel) of same-sized BGR frames.
Image MedianImage(const std::vector<const Image*>& frames);

// A background mosaic: frames registered by their camera offsets (frame
// pixel p is at mosaic p + offset - origin), per-pixel median of the frames
// covering each mosaic pixel.
struct Mosaic {
  Image image;                        // BGR
  double origin_x = 0, origin_y = 0;  // mosaic coordinates of camera offset (0, 0)
};
Mosaic BuildMosaic(const std::vector<const Image*>& frames,
                   const std::vector<std::array<double, 2>>& offsets);
// The frame-sized window of the mosaic seen at camera offset (x, y), bilinear.
Image MosaicWindow(const Mosaic& mosaic, double x, double y, int width, int height);

// k-means colour model (Lab, Euclidean): the cluster centres and which one
// is the animal.
struct ColorModel {
  std::vector<std::array<float, 3>> centres;
  int animal = 0;
};
// Clusters the colours of `frame` into k groups (fixed seed). The animal's
// cluster: nearest to `hint_bgr` if given (hint_bgr[0] >= 0), else the one
// holding pixel (hint_x, hint_y) if hint_x >= 0, else the cluster least
// present on the frame border (relative to its size).
Result<ColorModel> FitColorModel(const Image& frame, int k, const int hint_bgr[3], int hint_x,
                                 int hint_y);
// 255 where a pixel's nearest centre is the animal's.
Image ColorMask(const Image& frame, const ColorModel& model);

}  // namespace keyanim::internal
