#include "mask_spread.h"

#include <algorithm>

namespace keyanim::internal {

double SpreadConfidence(const SilhouetteFrame& f, int frame_width, int frame_height) {
  const double covered = static_cast<double>(f.box_width) * f.box_height /
                         (static_cast<double>(frame_width) * frame_height);
  return std::clamp(2 * (1 - covered), 0.0, 1.0);
}

void RateSpread(Silhouettes* s) {
  if (s->frame_width <= 0 || s->frame_height <= 0) return;
  for (SilhouetteFrame& f : s->frames)
    f.confidence = std::min(f.confidence, SpreadConfidence(f, s->frame_width, s->frame_height));
}

double MedianConfidence(const Silhouettes& s) {
  if (s.frames.empty()) return 1;
  std::vector<double> c;
  c.reserve(s.frames.size());
  for (const SilhouetteFrame& f : s.frames) c.push_back(f.confidence);
  std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
  return c[c.size() / 2];
}

}  // namespace keyanim::internal
