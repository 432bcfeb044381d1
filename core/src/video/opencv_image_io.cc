// OpenCV adapter for core's Image: one of the few files that include OpenCV.
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "keyanim/base/file_util.h"
#include "keyanim/video/image.h"
#include "opencv_image.h"

namespace keyanim {

Result<Image> ReadImage(const std::string& path, int channels) {
  if (!std::filesystem::exists(path)) return NotFound(path + ": no such file");
  cv::Mat m = cv::imread(path, channels == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  if (m.empty()) return DataLoss(path + ": not a readable image");
  if (channels == 4) cv::cvtColor(m, m, cv::COLOR_BGR2BGRA);
  return internal::FromMat(m);
}

Status WriteImage(const std::string& path, const Image& image) {
  if (image.empty()) return InvalidArgument(path + ": refusing to write an empty image");
  const cv::Mat m = internal::View(image);
  return WriteAtomically(path, [&](const std::string& tmp) -> Status {
    // imwrite picks the codec from the extension; the temp name keeps it.
    try {
      if (!cv::imwrite(tmp, m)) return IoError(path + ": cannot write image");
    } catch (const cv::Exception& e) {
      return IoError(path + ": cannot write image: " + e.what());
    }
    return Status::Ok();
  });
}

}  // namespace keyanim
