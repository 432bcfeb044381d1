// Streaming frame source: a video file (anything OpenCV's FFmpeg backend
// decodes: H.264 mp4, ...) or a folder of images read in sorted file-name
// order. Frames come one at a time as 8-bit BGR core Images; only the current
// frame is held, so memory does not grow with the clip's length.
#pragma once

#include <memory>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim {

class FrameSource {
 public:
  // Opens `path`: a directory -> image sequence (extensions png, jpg, jpeg,
  // bmp, tif, tiff, ppm, pgm; case-insensitive), anything else -> video.
  // Errors (message names `path`): NotFound (no such file), DataLoss (cannot
  // be opened/decoded), FailedPrecondition (no frames: an empty folder or a
  // video whose first frame cannot be decoded).
  static Result<std::unique_ptr<FrameSource>> Open(const std::string& path);

  virtual ~FrameSource() = default;

  // Decodes the next frame into `*frame` (BGR, channels = 3, size width() x
  // height()). Returns false at the end of the clip. Errors: DataLoss naming
  // the file and frame (an unreadable image, a frame of another size).
  virtual Result<bool> Next(Image* frame) = 0;

  // Starts again at frame 0 (a video is re-opened), for two-pass jobs.
  virtual Status Rewind() = 0;

  // Size of every frame, known after Open (the first frame is probed).
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Number of frames if the container says so (a video's header may be
  // wrong or absent: then -1); exact for an image folder.
  virtual int frame_count_hint() const = 0;
  // Index of the frame the next Next() returns (0-based).
  virtual int position() const = 0;
  // The path given to Open, for messages.
  virtual const std::string& path() const = 0;
  // Name of frame `index` for messages: "clip.mp4 frame 12" or "0012.png".
  virtual std::string FrameName(int index) const = 0;
};

}  // namespace keyanim
