// The video inset with the segmentation over it (keyanim/viewer/mask_overlay.h),
// as the window's panel and the headless screenshot show it, and the switch
// of the overlay: --mask-overlay, the M key, the console's `masks`.
// Private to viewer/.
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"
#include "viewer_ui.h"

namespace keyanim::viewer {

// On: reads the masks of s.silhouettes_dir once (ReadMaskTrack) and checks
// them against the video; off always succeeds. Errors (the overlay then
// stays off): no video, no silhouettes folder, ReadMaskTrack's, masks of
// another count or size than the video's frames.
Status SetMaskOverlay(ViewerScene& s, bool on);

// The console word `masks [on|off]` (alone: toggles); its result says what
// is shown.
Result<std::string> MasksWord(ViewerScene& s, const std::string& args);

// The video inset at `frame`, top to bottom: the frame (with its mask over
// it when s.show_masks), then, with the overlay, an inset_width x
// kStripHeight strip of the clip's confidence with the frame's caption.
// `inset_width` (pixels) sets the outline's thickness so it stays visible
// when the frame is scaled down to it. Empty without a video.
constexpr int kStripHeight = 44;  // a 17-pixel caption band over 27 rows of bars
std::vector<Image> VideoInset(const ViewerScene& s, int frame, int inset_width);

}  // namespace keyanim::viewer
