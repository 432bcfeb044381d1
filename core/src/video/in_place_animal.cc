#include "in_place_animal.h"

#include <algorithm>
#include <cstdio>

#include "keyanim/video/segmentation.h"
#include "video/segmentation/border_contrast.h"

namespace keyanim::internal {
namespace {

// The box grows by this share of its size on every side: GrabCut labels
// everything outside it background, and the border contrast misses the
// animal's parts of the backdrop's colour (a horse's white legs on white,
// a grey wolf's pale belly before a grey sky).
constexpr double kBoxMargin = 0.2;

SilhouettePrompt GrownBox(const MaskMoments& m, int width, int height, int frame) {
  const int dx = static_cast<int>(kBoxMargin * m.box_width + 0.5);
  const int dy = static_cast<int>(kBoxMargin * m.box_height + 0.5);
  SilhouettePrompt p;
  p.kind = SilhouettePrompt::Kind::kBox;
  p.x = std::max(0, m.box_x - dx), p.y = std::max(0, m.box_y - dy);
  p.width = std::min(width, m.box_x + m.box_width + dx) - p.x;
  p.height = std::min(height, m.box_y + m.box_height + dy) - p.y;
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
  const int w = first.width, h = first.height;
  std::vector<int> votes(static_cast<size_t>(w) * h, 0);
  double mean_area = 0;
  MaskMoments first_moments;
  int ux0 = w, uy0 = h, ux1 = -1, uy1 = -1;
  for (size_t i = 0; i < sampled.size(); ++i) {
    const Image mask = BorderContrastMask(*sampled[i], BorderContrastParams());
    const MaskMoments m = ComputeMaskMoments(mask);
    if (i == 0) first_moments = m;
    if (m.area > 0) {
      ux0 = std::min(ux0, m.box_x), uy0 = std::min(uy0, m.box_y);
      ux1 = std::max(ux1, m.box_x + m.box_width), uy1 = std::max(uy1, m.box_y + m.box_height);
    }
    mean_area += static_cast<double>(m.area) / sampled.size();
    for (size_t p = 0; p < votes.size(); ++p) votes[p] += mask.data[p] != 0;
  }
  const int half = static_cast<int>((sampled.size() + 1) / 2);
  const double persistent = static_cast<double>(
      std::count_if(votes.begin(), votes.end(), [half](int v) { return v >= half; }));
  a.persistence = mean_area > 0 ? persistent / mean_area : 0;
  a.area_fraction = static_cast<double>(first_moments.area) / (static_cast<double>(w) * h);
  a.animal_width = first_moments.box_width;
  a.in_place = a.persistence >= kMinPersistence && a.area_fraction >= min_area_fraction &&
               first_moments.area > 0 && motion_px < a.animal_width;
  if (a.in_place) {
    MaskMoments reach = first_moments;
    reach.box_x = ux0, reach.box_y = uy0, reach.box_width = ux1 - ux0, reach.box_height = uy1 - uy0;
    a.box = GrownBox(reach, w, h, indices.empty() ? 0 : indices.front());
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
