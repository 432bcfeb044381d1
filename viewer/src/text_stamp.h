// Text drawn into a core Image on the CPU, with Dear ImGui's built-in font
// (ProggyClean, 13 px), so the headless screenshot, which has no UI, shows
// the same captions as the window. Private to viewer/.
#pragma once

#include <cstdint>
#include <string>

#include "keyanim/video/image.h"

namespace keyanim::viewer {

// The text's height in pixels (one line).
int TextHeight();
// Draws `text` (ASCII, one line) with its top-left corner at (x, y) in `im`
// (3 channels, BGR), blending `bgr` by the glyphs' coverage; pixels outside
// `im` are skipped. Returns the x after the last glyph.
int StampText(Image& im, int x, int y, const std::string& text, const uint8_t bgr[3]);

}  // namespace keyanim::viewer
