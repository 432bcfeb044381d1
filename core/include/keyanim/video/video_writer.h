// Writing a sequence of core Images as a video file (OpenCV's FFmpeg backend
// in core/src/video/opencv_video_writer.cc; no OpenCV type here).
#pragma once

#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim {

// Writes `frames` (all one size, 1 or 3 channels; grey is written as BGR) at
// `fps` frames per second. Codec from the extension: .mp4 -> MPEG-4 part 2
// ("mp4v", always available in Debian's OpenCV), .avi -> Motion JPEG.
// Atomic: encoded to a temporary file next to `path`, renamed on success.
// Errors naming `path`: no frames, mixed sizes or channel counts, unknown
// extension, fps <= 0, the encoder failing to open or write.
Status WriteVideo(const std::string& path, const std::vector<Image>& frames, double fps);

}  // namespace keyanim
