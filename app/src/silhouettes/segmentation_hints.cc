#include "keyanim/app/segmentation_hints.h"

#include <string>
#include <vector>

#include "keyanim/app/frame_size.h"

namespace keyanim::app {

Status ApplySegmentationHints(const SegmentationHints& h, SilhouetteOptions* o) {
  std::vector<int> v;
  if (!h.box.empty() && !h.point.empty()) return InvalidArgument("--box and --point: give one");
  if (!h.box.empty()) {
    if (!ParseIntTuple(h.box, ',', &v) || v.size() != 4)
      return InvalidArgument("--box '" + h.box + "': expected X,Y,W,H");
    o->prompt = {SilhouettePrompt::Kind::kBox, v[0], v[1], v[2], v[3], h.prompt_frame};
  } else if (!h.point.empty()) {
    if (!ParseIntTuple(h.point, ',', &v) || v.size() != 2)
      return InvalidArgument("--point '" + h.point + "': expected X,Y");
    o->prompt = {SilhouettePrompt::Kind::kPoint, v[0], v[1], 0, 0, h.prompt_frame};
  }
  // Core checks it too, but cannot name the flag.
  if (h.learned_size < 0 || h.learned_size % 64 != 0 || h.learned_size > 1024)
    return InvalidArgument("--learned-size " + std::to_string(h.learned_size) +
                           ": expected a multiple of 64 in 64..1024 (0: the default)");
  o->masks_dir = h.masks, o->model_path = h.model, o->learned_size = h.learned_size;
  return Status::Ok();
}

}  // namespace keyanim::app
