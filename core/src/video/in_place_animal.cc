#include "in_place_animal.h"

#include <algorithm>
#include <cstdio>

#include "keyanim/video/segmentation.h"
#include "video/segmentation/border_contrast.h"

namespace keyanim::internal {
namespace {

// The border contrast works on frames shrunk to about this width: it only
// places a box, and GrabCut then draws the outline at full resolution.
constexpr int kWorkWidth = 320;

// The box grows by this share of its size on every side: GrabCut labels
// everything outside it background, and the border contrast misses the
// animal's parts of the backdrop's colour (a horse's white legs on white,
// a grey wolf's pale belly before a grey sky).
constexpr double kBoxMargin = 0.2;

// The animal's reach is the frames' boxes together, less the outermost tenth
// of each edge: one frame whose mask ran into a textured backdrop would
// otherwise stretch the box over the whole frame.
constexpr double kReachTail = 0.1;

// The q-quantile (0..1) of *v, by the nearest rank below (v not empty).
int Percentile(std::vector<int>* v, double q) {
  std::sort(v->begin(), v->end());
  return (*v)[static_cast<size_t>(q * (v->size() - 1) + 0.5)];
}

// The box `m` of a mask made at 1/`scale` of the frame, in frame pixels,
// grown by kBoxMargin and clipped to the width x height frame.
SilhouettePrompt GrownBox(const MaskMoments& m, int scale, int width, int height, int frame) {
  const int x0 = m.box_x * scale, y0 = m.box_y * scale;
  const int bw = m.box_width * scale, bh = m.box_height * scale;
  const int dx = static_cast<int>(kBoxMargin * bw + 0.5);
  const int dy = static_cast<int>(kBoxMargin * bh + 0.5);
  SilhouettePrompt p;
  p.kind = SilhouettePrompt::Kind::kBox;
  p.x = std::max(0, x0 - dx), p.y = std::max(0, y0 - dy);
  p.width = std::min(width, x0 + bw + dx) - p.x;
  p.height = std::min(height, y0 + bh + dy) - p.y;
  p.frame = frame;
  return p;
}

}  // namespace

InPlaceAnimal FindInPlaceAnimal(const std::vector<const Image*>& sampled,
                                const std::vector<int>& indices, double motion_px,
                                double min_area_fraction) {
  InPlaceAnimal a;
  if (sampled.empty()) return a;
  const Image& first = *sampled.front();
  BorderContrastParams params;
  params.downscale = std::max(1, (first.width + kWorkWidth - 1) / kWorkWidth);
  // The masks' size: the frame shrunk by the factor, rounded up.
  const int w = (first.width + params.downscale - 1) / params.downscale;
  const int h = (first.height + params.downscale - 1) / params.downscale;
  std::vector<int> votes(static_cast<size_t>(w) * h, 0);
  double mean_area = 0;
  MaskMoments first_moments;
  std::vector<int> x0s, y0s, x1s, y1s;  // the frames' box edges
  for (size_t i = 0; i < sampled.size(); ++i) {
    const Image mask = BorderContrastMask(*sampled[i], params);
    if (mask.width != w || mask.height != h) return InPlaceAnimal();  // frames of mixed sizes
    const MaskMoments m = ComputeMaskMoments(mask);
    if (i == 0) first_moments = m;
    if (m.area > 0) {
      x0s.push_back(m.box_x), y0s.push_back(m.box_y);
      x1s.push_back(m.box_x + m.box_width), y1s.push_back(m.box_y + m.box_height);
    }
    mean_area += static_cast<double>(m.area) / sampled.size();
    for (size_t p = 0; p < votes.size(); ++p) votes[p] += mask.data[p] != 0;
  }
  const int half = static_cast<int>((sampled.size() + 1) / 2);
  const double persistent = static_cast<double>(
      std::count_if(votes.begin(), votes.end(), [half](int v) { return v >= half; }));
  a.persistence = mean_area > 0 ? persistent / mean_area : 0;
  a.area_fraction = static_cast<double>(first_moments.area) / (static_cast<double>(w) * h);
  a.animal_width = first_moments.box_width * params.downscale;
  a.in_place = a.persistence >= kMinPersistence && a.area_fraction >= min_area_fraction &&
               first_moments.area > 0 && motion_px < a.animal_width;
  if (a.in_place) {
    MaskMoments reach = first_moments;
    const int x0 = Percentile(&x0s, kReachTail), y0 = Percentile(&y0s, kReachTail);
    const int x1 = Percentile(&x1s, 1 - kReachTail), y1 = Percentile(&y1s, 1 - kReachTail);
    reach.box_x = x0, reach.box_y = y0, reach.box_width = x1 - x0, reach.box_height = y1 - y0;
    a.box = GrownBox(reach, params.downscale, first.width, first.height,
                     indices.empty() ? 0 : indices.front());
  }
  return a;
}

std::string DescribeInPlace(const InPlaceAnimal& a, double motion_px, bool pan) {
  char camera[128], line[384];
  if (pan && a.in_place)
    std::snprintf(camera, sizeof(camera),
                  "the camera moves %.0f px over the clip, less than the animal's width (%d px)",
                  motion_px, a.animal_width);
  else if (pan)
    std::snprintf(camera, sizeof(camera), "the camera moves (%.0f px over the clip)", motion_px);
  else
    std::snprintf(camera, sizeof(camera), "fixed camera, no background image");
  const double p = 100 * a.persistence;
  if (a.in_place)
    std::snprintf(line, sizeof(line),
                  "%s, and the animal stays in place before the border's colours (%.0f%% of it "
                  "in the same pixels over the clip): grabcut from its box %d,%d,%d,%d on frame %d",
                  camera, p, a.box.x, a.box.y, a.box.width, a.box.height, a.box.frame);
  else if (pan)
    std::snprintf(line, sizeof(line), "%s: background mosaic of the pan", camera);
  else
    std::snprintf(line, sizeof(line),
                  "%s, and the animal moves (%.0f%% of it in the same pixels over the clip): the "
                  "median of the frames is the background",
                  camera, p);
  return line;
}

}  // namespace keyanim::internal
