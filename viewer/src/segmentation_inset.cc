#include "segmentation_inset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "keyanim/viewer/mask_overlay.h"
#include "keyanim/viewer/mask_track.h"
#include "text_stamp.h"

namespace keyanim::viewer {
namespace {

std::string Caption(const MaskTrack& t, int frame) {
  char text[96];
  if (t.confidence.empty()) {
    std::snprintf(text, sizeof(text), "frame %d  (no confidence recorded)", frame);
  } else if (t.Low(frame)) {
    std::snprintf(text, sizeof(text), "frame %d  confidence %.2f < %.2f: LOW", frame,
                  t.confidence[frame], t.low_confidence);
  } else {
    std::snprintf(text, sizeof(text), "frame %d  confidence %.2f", frame, t.confidence[frame]);
  }
  return text;
}

}  // namespace

Status SetMaskOverlay(ViewerScene& s, bool on) {
  if (!on) {
    s.show_masks = false;
    return Status::Ok();
  }
  if (s.video.empty()) return FailedPrecondition("no video in the inset to overlay the masks on");
  if (s.silhouettes_dir.empty())
    return FailedPrecondition(
        "no silhouettes folder to take the masks from (give --silhouettes DIR, the folder of "
        "`keyanim silhouettes VIDEO --out DIR`)");
  if (s.masks.dir != s.silhouettes_dir) {
    KEYANIM_ASSIGN_OR_RETURN(MaskTrack track, ReadMaskTrack(s.silhouettes_dir));
    const Image& v = s.video.front();
    const Image& m = track.masks.front();
    if (track.masks.size() != s.video.size() || m.width != v.width || m.height != v.height)
      return FailedPrecondition(track.dir + "/masks: " + std::to_string(track.masks.size()) +
                                " masks of " + std::to_string(m.width) + "x" +
                                std::to_string(m.height) + ", the video has " +
                                std::to_string(s.video.size()) + " frames of " +
                                std::to_string(v.width) + "x" + std::to_string(v.height));
    s.masks = std::move(track);
  }
  s.show_masks = true;
  return Status::Ok();
}

Result<std::string> MasksWord(ViewerScene& s, const std::string& args) {
  bool on = !s.show_masks;
  if (args == "on") {
    on = true;
  } else if (args == "off") {
    on = false;
  } else if (!args.empty()) {
    return InvalidArgument("'" + args + "': expected on, off or nothing (toggle)");
  }
  KEYANIM_RETURN_IF_ERROR(SetMaskOverlay(s, on));
  if (!on) return std::string("mask overlay off");
  return "mask overlay on: " + s.masks.dir + "/masks (" + std::to_string(s.masks.masks.size()) +
         " frames" + (s.masks.confidence.empty() ? ", no confidence recorded)" : ")");
}

std::vector<Image> VideoInset(const ViewerScene& s, int frame, int inset_width) {
  if (s.video.empty()) return {};
  const int f = std::clamp(frame, 0, static_cast<int>(s.video.size()) - 1);
  const Image& im = s.video[f];
  if (!s.show_masks || f >= static_cast<int>(s.masks.masks.size())) return {im};
  MaskOverlayStyle style;
  const double scale = static_cast<double>(im.width) / std::max(inset_width, 1);
  style.outline_px = std::max(1, static_cast<int>(std::lround(1.5 * scale)));
  Result<Image> over = OverlayMask(im, s.masks.masks[f], s.masks.Low(f), style);
  std::vector<Image> out{over.ok() ? std::move(*over) : im};
  // The caption on a band of its own above the bars, so a full bar never
  // hides it.
  const int width = std::clamp(inset_width, 1, 8192), band = TextHeight() + 4;
  Result<Image> bars = ConfidenceStrip(s.masks.confidence, f, s.masks.low_confidence, width,
                                       kStripHeight - band, style);
  if (bars.ok()) {
    Image strip = Image::Zeros(width, kStripHeight, 3);
    std::fill(strip.data.begin(), strip.data.end(), 30);
    std::copy(bars->data.begin(), bars->data.end(),
              strip.data.begin() + static_cast<std::ptrdiff_t>(band) * width * 3);
    const uint8_t white[3] = {235, 235, 235};
    StampText(strip, 4, 2, Caption(s.masks, f), s.masks.Low(f) ? style.low : white);
    out.push_back(std::move(strip));
  }
  return out;
}

}  // namespace keyanim::viewer
