// The segmentation drawn over the video, so a user sees at once where it
// failed: the frame's mask tinted over the frame with its outline, and the
// clip's per-frame confidence as a strip of bars. Plain images, no GL: the
// window's inset and the headless screenshot show the same pixels.
#pragma once

#include <cstdint>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim::viewer {

// Colours are BGR, as core's Image.
struct MaskOverlayStyle {
  // Weight of the tint inside the mask: pixel = (1 - alpha) * frame + alpha * tint.
  double alpha = 0.4;
  // A frame whose confidence is at or above the threshold is tinted `ok`,
  // below it `low`, so a failed frame reads as a different colour.
  uint8_t ok[3] = {80, 220, 60};
  uint8_t low[3] = {40, 40, 255};
  // The outline: mask pixels within this many pixels (square neighbourhood)
  // of a pixel inside the frame that is not in the mask, drawn in the tint
  // at full strength. 0 draws no outline. The caller sets it from the inset's
  // scale so the line survives the downscale.
  int outline_px = 1;
};

// `frame`: w x h, 1 (grey) or 3 (BGR) channels; `mask`: w x h, 1 channel, a
// pixel >= 128 is the animal (as MaskIoU). Returns a w x h BGR image: the
// frame with the mask's pixels tinted and its outline drawn. InvalidArgument
// when the sizes differ or a channel count is not supported.
Result<Image> OverlayMask(const Image& frame, const Image& mask, bool low_confidence,
                          const MaskOverlayStyle& style = {});

// The clip's confidence (0..1 per frame, clamped) as a width x height BGR
// strip, so the failed stretches of a clip stand out. Drawn in this order:
// the ground (30, 30, 30); the threshold line, a grey (128) row at
// y = height - 1 - round(threshold * (height - 1)); frame i's bar, columns
// [i * width / n, (i + 1) * width / n), rows from height - 1 - round(c_i *
// (height - 1)) to the bottom (a bar at the threshold reaches the line; a
// frame at 0 still shows one row), `ok` at or above the threshold and `low`
// below it; the current frame's centre column, (2 * current + 1) * width /
// (2n), in white. n == 0 gives the ground and the line. InvalidArgument when
// width or height is not in 1..8192.
Result<Image> ConfidenceStrip(const std::vector<double>& confidence, int current, double threshold,
                              int width, int height, const MaskOverlayStyle& style = {});

}  // namespace keyanim::viewer
