// Private to core/src/video: the background models behind ExtractSilhouettes
// (implemented with OpenCV in opencv_background.cc).
#pragma once

#include <array>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim::internal {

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
