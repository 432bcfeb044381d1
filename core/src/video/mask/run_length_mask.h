// Private to core/src/video: a single-channel mask kept run-length encoded,
// so that every frame's cleaned mask can wait, at a small fraction of its
// size, for the clip's crop size (which needs all frames) before it is
// cropped. Lossless: Decode() gives back the encoded image byte for byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "keyanim/video/image.h"

namespace keyanim::internal {

class RunLengthMask {
 public:
  RunLengthMask() = default;
  // Encodes `mask` (channels 1). A 0 / 255 mask keeps only the raster
  // positions (row-major, y * width + x) where the value changes: 4 bytes a
  // change, i.e. about 8 bytes per row a blob crosses, whatever its width.
  // Any other value keeps the image as it is (still lossless).
  static RunLengthMask Encode(const Image& mask);
  // The image Encode was given (an empty 0 x 0 image for a default object).
  Image Decode() const;

  int width() const { return width_; }
  int height() const { return height_; }
  // Heap bytes held (the change positions, or the raw image's pixels).
  size_t bytes() const;

 private:
  int width_ = 0, height_ = 0;
  // Raster positions where the value flips between 0 and 255, increasing;
  // the first run (before changes_[0]) is 0.
  std::vector<uint32_t> changes_;
  Image raw_;  // non-empty: the mask was not 0 / 255, kept raw
};

}  // namespace keyanim::internal
