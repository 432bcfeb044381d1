// Private to core/src/video: how `auto` recognises a fixed-camera clip whose
// animal stays where it is (a Muybridge plate sequence, a treadmill, a camera
// that follows the animal before a backdrop with nothing to track). There the
// median of the frames holds the animal itself and is no background: `auto`
// then runs GrabCut from the animal's box on the first frame instead.
#pragma once

#include <string>
#include <vector>

#include "keyanim/video/image.h"
#include "keyanim/video/prompt.h"

namespace keyanim::internal {

struct InPlaceAnimal {
  bool in_place = false;
  // The share of the frames' mean border-contrast area (border_contrast.h)
  // that stays foreground in at least half of the frames: near 1 for an
  // animal that does not move from its place, near 0 for one that crosses
  // the frame.
  double persistence = 0;
  double area_fraction = 0;  // the first frame's mask area / the frame's area
  int animal_width = 0;      // the first frame's mask box width, frame pixels
  // On frame `box.frame`: the box of the sampled frames' masks together (the
  // animal's reach over its stride: one frame's marks miss the parts of the
  // backdrop's colour), each edge at its 10th / 90th percentile over the
  // frames, grown by a fifth on every side.
  SilhouettePrompt box;
};

// `sampled`: frames spread over the clip (the scan's FrameSampler), with their
// clip indices; the first is the box's frame. `motion_px`: the range of the
// camera's offsets over the clip (scan_pass.h). In place when persistence >=
// kMinPersistence, the first frame's mask covers at least
// `min_area_fraction` of the frame, and the camera moves less than the
// animal is wide: a background that slides by less than the animal does not
// show behind it in most frames, so neither the median nor the pan's mosaic
// can learn it there.
inline constexpr double kMinPersistence = 0.5;
InPlaceAnimal FindInPlaceAnimal(const std::vector<const Image*>& sampled,
                                const std::vector<int>& indices, double motion_px,
                                double min_area_fraction);

// One line for the messages: what was measured (the camera's motion range,
// frame pixels, and whether it counts as a pan) and what auto picked.
std::string DescribeInPlace(const InPlaceAnimal& a, double motion_px, bool pan);

}  // namespace keyanim::internal
