// Run-length encoding of a mask (run_length_mask.h).
#include "video/mask/run_length_mask.h"

#include <algorithm>
#include <cstring>

namespace keyanim::internal {

RunLengthMask RunLengthMask::Encode(const Image& mask) {
  RunLengthMask r;
  r.width_ = mask.width, r.height_ = mask.height;
  const size_t n = mask.data.size();
  const uint8_t* p = mask.data.data();
  // One pass, 8 bytes at a time through the runs (every frame's mask is
  // encoded on the thread that records the frames, so it must stay cheap).
  bool binary = mask.channels == 1 && n <= UINT32_MAX;
  uint8_t value = 0;
  uint64_t word_of_value = 0;
  for (size_t i = 0; binary && i < n;) {
    for (uint64_t w; i + 8 <= n; i += 8) {
      std::memcpy(&w, p + i, 8);
      if (w != word_of_value) break;
    }
    while (i < n && p[i] == value) ++i;
    if (i == n) break;
    binary = p[i] == 255 - value;  // 0 <-> 255; anything else is kept raw
    r.changes_.push_back(static_cast<uint32_t>(i));
    value = p[i], word_of_value = ~word_of_value;
  }
  if (!binary) {
    r.changes_ = {};
    r.raw_ = mask;
    return r;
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
