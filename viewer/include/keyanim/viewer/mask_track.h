// The segmentation of a `keyanim silhouettes VIDEO --out DIR` folder, as the
// viewer overlays it on the video: the full-frame masks DIR/masks/%04d.png
// and each frame's confidence from DIR/silhouettes.json (docs/formats.md).
#pragma once

#include <string>
#include <vector>

#include "keyanim/app/silhouettes.h"
#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim::viewer {

struct MaskTrack {
  std::string dir;  // the silhouettes folder, as given
  // One per frame ("count" of silhouettes.json), frame_width x frame_height,
  // 1 channel, 255 = the animal.
  std::vector<Image> masks;
  // One per frame, 0..1; empty when the file records none (a folder written
  // before keyanim recorded it).
  std::vector<double> confidence;
  // Below this a frame is flagged: the threshold of the command's warning.
  double low_confidence = app::kLowSilhouetteConfidence;

  bool Low(int frame) const {
    return frame >= 0 && frame < static_cast<int>(confidence.size()) &&
           confidence[frame] < low_confidence;
  }
};

// Errors, one line naming the path: NotFound "DIR/masks: no masks folder
// (`keyanim silhouettes VIDEO --out DIR` writes it)" or DIR/silhouettes.json
// missing; DataLoss for an unreadable record, a missing or unreadable mask
// (DIR/masks/0007.png), a mask that is not frame_width x frame_height, or a
// confidence list of the wrong length.
Result<MaskTrack> ReadMaskTrack(const std::string& dir);

}  // namespace keyanim::viewer
