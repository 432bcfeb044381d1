#include "keyanim/viewer/mask_overlay.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keyanim::viewer {
namespace {

std::string Size(const Image& im) {
  return std::to_string(im.width) + "x" + std::to_string(im.height);
}

// Pixels within `r` (square neighbourhood) of a background pixel inside the
// image: a horizontal then a vertical pass of "distance to the nearest
// background pixel", the row distance capped at r + 1: O(w h r).
std::vector<uint8_t> NearBackground(const std::vector<uint8_t>& in_mask, int w, int h, int r) {
  const int far = r + 1;
  std::vector<int> row(in_mask.size(), far);
  for (int y = 0; y < h; ++y) {
    int d = far;
    for (int x = 0; x < w; ++x) {
      d = in_mask[y * w + x] ? std::min(d + 1, far) : 0;
      row[y * w + x] = d;
    }
    d = far;
    for (int x = w - 1; x >= 0; --x) {
      d = in_mask[y * w + x] ? std::min(d + 1, far) : 0;
      row[y * w + x] = std::min(row[y * w + x], d);
    }
  }
  std::vector<uint8_t> near(in_mask.size(), 0);
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < h; ++y) {
      int best = far;
      for (int dy = -r; dy <= r && best > r; ++dy) {
        const int yy = y + dy;
        if (yy >= 0 && yy < h) best = std::min(best, row[yy * w + x]);
      }
      near[y * w + x] = best <= r;
    }
  return near;
}

}  // namespace

Result<Image> OverlayMask(const Image& frame, const Image& mask, bool low_confidence,
                          const MaskOverlayStyle& style) {
  if (frame.width != mask.width || frame.height != mask.height)
    return InvalidArgument("the mask is " + Size(mask) + ", the video frame " + Size(frame));
  if ((frame.channels != 1 && frame.channels != 3) || mask.channels != 1)
    return InvalidArgument("overlay: expected a grey or BGR frame and a one-channel mask");
  const int w = frame.width, h = frame.height;
  Image out = Image::Zeros(w, h, 3);
  std::vector<uint8_t> in_mask(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) in_mask[y * w + x] = mask.at(x, y) >= 128;
  std::vector<uint8_t> outline;
  if (style.outline_px > 0) outline = NearBackground(in_mask, w, h, style.outline_px);
  const uint8_t* tint = low_confidence ? style.low : style.ok;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      for (int c = 0; c < 3; ++c) {
        const double v = frame.at(x, y, frame.channels == 1 ? 0 : c);
        double o = v;
        if (in_mask[i])
          o = outline.empty() || !outline[i] ? (1 - style.alpha) * v + style.alpha * tint[c]
                                             : tint[c];
        out.at(x, y, c) = static_cast<uint8_t>(std::lround(std::clamp(o, 0.0, 255.0)));
      }
    }
  return out;
}

Result<Image> ConfidenceStrip(const std::vector<double>& confidence, int current, double threshold,
                              int width, int height, const MaskOverlayStyle& style) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    return InvalidArgument("confidence strip: size " + std::to_string(width) + "x" +
                           std::to_string(height) + " is not in 1..8192");
  Image im = Image::Zeros(width, height, 3);
  std::fill(im.data.begin(), im.data.end(), 30);
  const auto row_of = [height](double c) {
    return height - 1 - static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * (height - 1)));
  };
  const int line = row_of(threshold);
  for (int x = 0; x < width; ++x)
    for (int c = 0; c < 3; ++c) im.at(x, line, c) = 128;
  const int64_t n = static_cast<int64_t>(confidence.size());
  for (int64_t i = 0; i < n; ++i) {
    const uint8_t* colour = confidence[i] < threshold ? style.low : style.ok;
    const int x0 = static_cast<int>(i * width / n), x1 = static_cast<int>((i + 1) * width / n);
    for (int y = row_of(confidence[i]); y < height; ++y)
      for (int x = x0; x < x1; ++x)
        for (int c = 0; c < 3; ++c) im.at(x, y, c) = colour[c];
  }
  if (current >= 0 && current < n) {
    const int x = static_cast<int>((2 * int64_t{current} + 1) * width / (2 * n));
    for (int y = 0; y < height; ++y)
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = 255;
  }
  return im;
}

}  // namespace keyanim::viewer
