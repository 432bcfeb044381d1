// overlay_check OVERLAY.png PLAIN.png MASK.png: does the viewer's headless
// screenshot with --mask-overlay draw the frame's mask (MASK.png, the
// full-frame mask of `keyanim silhouettes`) where the mask is, on the video
// inset, and the same shot without the overlay not?
//
// The video inset is drawn at (8, 8) from the top left, w / 4 wide, scaled
// from the frame (viewer/src/frame_image.cc), so a mask pixel (x, y) lands at
// (8 + x * s, 8 + y * s) with s = (w / 4) / frame width. The overlay's
// outline is the tint (B, G, R) = (80, 220, 60) at full strength
// (keyanim/viewer/mask_overlay.h), several source pixels thick so it
// survives the downscale: a "tint" pixel of the screenshot has G >= 180 and
// G - max(B, R) >= 100. The rig (brown), the background and the grid (grey)
// never do. Only the video inset is searched (the confidence strip below it
// has bars of the same green). Passes when the overlay shot has >= 20 tint
// pixels there, >= 95 % of
// them inside the mask's bounding box mapped into the inset (grown by 2
// pixels for the scaling's blur), and the plain shot none. Prints one verdict
// line; exit 1 otherwise.
#include <algorithm>
#include <cstdio>

#include "keyanim/video/image.h"

namespace {

bool Tint(const keyanim::Image& im, int x, int y) {
  const int b = im.at(x, y, 0), g = im.at(x, y, 1), r = im.at(x, y, 2);
  return g >= 180 && g - std::max(b, r) >= 100;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: overlay_check OVERLAY.png PLAIN.png MASK.png\n");
    return 2;
  }
  auto over = keyanim::ReadImage(argv[1], 3);
  auto plain = keyanim::ReadImage(argv[2], 3);
  auto mask = keyanim::ReadImage(argv[3], 1);
  for (const auto* r : {&over, &plain, &mask})
    if (!r->ok()) {
      std::printf("no overlay: %s\n", r->status().message().c_str());
      return 1;
    }
  int x0 = mask->width, y0 = mask->height, x1 = -1, y1 = -1;
  for (int y = 0; y < mask->height; ++y)
    for (int x = 0; x < mask->width; ++x)
      if (mask->at(x, y) >= 128)
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  if (x1 < 0) {
    std::printf("no overlay: %s is empty\n", argv[3]);
    return 1;
  }
  const double s = static_cast<double>(over->width / 4) / mask->width;
  const double bx0 = 8 + x0 * s - 2, by0 = 8 + y0 * s - 2;
  const double bx1 = 8 + (x1 + 1) * s + 2, by1 = 8 + (y1 + 1) * s + 2;
  const int iw = over->width / 4, ih = iw * mask->height / mask->width;
  long tint = 0, inside = 0, plain_tint = 0;
  for (int y = 8; y < std::min(8 + ih, over->height); ++y)
    for (int x = 8; x < std::min(8 + iw, over->width); ++x) {
      if (Tint(*over, x, y)) {
        ++tint;
        inside += x >= bx0 && x <= bx1 && y >= by0 && y <= by1;
      }
      if (y < plain->height && x < plain->width && Tint(*plain, x, y)) ++plain_tint;
    }
  const double share = tint > 0 ? 100.0 * inside / tint : 0;
  const bool ok = tint >= 20 && share >= 95 && plain_tint == 0;
  std::printf("%s: %ld tint pixels, %.1f %% inside the mask's box, %ld without the overlay\n",
              ok ? "overlay on the mask" : "no overlay", tint, share, plain_tint);
  return ok ? 0 : 1;
}
