// core's own image type: no OpenCV in public headers. Row-major, interleaved.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "keyanim/base/status.h"

namespace keyanim {

// An 8-bit image, `channels` = 1 (grey/mask), 3 (BGR) or 4 (BGRA).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<uint8_t> data;  // height * width * channels bytes, row-major

  bool empty() const { return data.empty(); }
  uint8_t& at(int x, int y, int c = 0) {
    return data[(static_cast<size_t>(y) * width + x) * channels + c];
  }
  uint8_t at(int x, int y, int c = 0) const {
    return data[(static_cast<size_t>(y) * width + x) * channels + c];
  }
  static Image Zeros(int width, int height, int channels) {
    Image im;
    im.width = width, im.height = height, im.channels = channels;
    im.data.assign(static_cast<size_t>(width) * height * channels, 0);
    return im;
  }
};

// Reads a PNG/JPEG/... (OpenCV imread); `channels` 1 converts to grey, 3 to BGR.
Result<Image> ReadImage(const std::string& path, int channels = 1);
// Writes atomically (temporary file, then rename). Format from the extension.
Status WriteImage(const std::string& path, const Image& image);

}  // namespace keyanim
