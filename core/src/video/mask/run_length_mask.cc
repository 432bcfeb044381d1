// Run-length encoding of a mask (run_length_mask.h).
#include "video/mask/run_length_mask.h"

#include <algorithm>

namespace keyanim::internal {

RunLengthMask RunLengthMask::Encode(const Image& mask) {
  RunLengthMask r;
  r.width_ = mask.width, r.height_ = mask.height;
  const size_t n = mask.data.size();
  // A mask that is not 0 / 255 (or not one channel), or whose raster
  // positions do not fit 32 bits, is kept raw.
  const bool binary =
      mask.channels == 1 && n <= UINT32_MAX &&
      std::all_of(mask.data.begin(), mask.data.end(), [](uint8_t v) { return v == 0 || v == 255; });
  if (!binary) {
    r.raw_ = mask;
    return r;
  }
  uint8_t value = 0;
  for (size_t i = 0; i < n; ++i)
    if (mask.data[i] != value) {
      r.changes_.push_back(static_cast<uint32_t>(i));
      value = mask.data[i];
    }
  r.changes_.shrink_to_fit();
  return r;
}

Image RunLengthMask::Decode() const {
  if (!raw_.empty() || width_ == 0 || height_ == 0) {
    Image out = raw_;
    out.width = width_, out.height = height_;
    return out;
  }
  Image out = Image::Zeros(width_, height_, 1);
  const size_t n = out.data.size();
  // changes_[2k] .. changes_[2k + 1] (or the end) are the 255 runs.
  for (size_t k = 0; k < changes_.size(); k += 2) {
    const size_t end = k + 1 < changes_.size() ? changes_[k + 1] : n;
    std::fill(out.data.begin() + changes_[k], out.data.begin() + end, uint8_t{255});
  }
  return out;
}

size_t RunLengthMask::bytes() const {
  return changes_.capacity() * sizeof(uint32_t) + raw_.data.capacity();
}

}  // namespace keyanim::internal
