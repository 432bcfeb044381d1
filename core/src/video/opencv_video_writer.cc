// OpenCV adapter: cv::VideoWriter behind core's WriteVideo.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "keyanim/base/file_util.h"
#include "keyanim/video/video_writer.h"

namespace keyanim {

Status WriteVideo(const std::string& path, const std::vector<Image>& frames, double fps) {
  if (frames.empty()) return InvalidArgument(path + ": no frames to write");
  if (!(fps > 0)) return InvalidArgument(path + ": frame rate must be positive");
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  int fourcc = 0;
  if (ext == ".mp4" || ext == ".m4v" || ext == ".mov")
    fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  else if (ext == ".avi")
    fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else
    return InvalidArgument(path + ": unknown video extension '" + ext + "' (use .mp4 or .avi)");
  const Image& first = frames.front();
  for (size_t i = 0; i < frames.size(); ++i) {
    const Image& f = frames[i];
    if (f.width != first.width || f.height != first.height || f.channels != first.channels ||
        (f.channels != 1 && f.channels != 3) || f.empty())
      return InvalidArgument(path + ": frame " + std::to_string(i) +
                             " differs in size or channels from frame 0 (or is not 1/3-channel)");
  }
  return WriteAtomically(path, [&](const std::string& tmp) -> Status {
    try {
      cv::VideoWriter writer(tmp, cv::CAP_FFMPEG, fourcc, fps, cv::Size(first.width, first.height),
                             true);
      if (!writer.isOpened()) return IoError(path + ": cannot open a video encoder");
      cv::Mat bgr;
      for (const Image& f : frames) {
        cv::Mat m(f.height, f.width, f.channels == 1 ? CV_8UC1 : CV_8UC3,
                  const_cast<uint8_t*>(f.data.data()));
        if (f.channels == 1)
          cv::cvtColor(m, bgr, cv::COLOR_GRAY2BGR);
        else
          bgr = m;
        writer.write(bgr);
      }
      writer.release();
    } catch (const cv::Exception& e) {
      return IoError(path + ": video encoding failed: " + e.what());
    }
    if (!std::filesystem::exists(tmp) || std::filesystem::file_size(tmp) == 0)
      return IoError(path + ": the encoder wrote nothing");
    return Status::Ok();
  });
}

}  // namespace keyanim
