// SaliencyModel over cv::dnn. OpenCV's own logging is silenced while the
// graph is read and run: a bad file must give one line, not a trace.
#include <cstdlib>
#include <filesystem>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "saliency_model.h"
#include "opencv_image.h"

namespace keyanim {

namespace fs = std::filesystem;

struct SaliencyModel::Net {
  cv::dnn::Net net;
  int threads = 0;  // > 0: OpenCV's thread count while the model runs
};

namespace {

constexpr char kSetup[] = "run scripts/setup_learned.sh";

class QuietOpenCV {
 public:
  QuietOpenCV() : level_(cv::utils::logging::getLogLevel()) {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  }
  ~QuietOpenCV() { cv::utils::logging::setLogLevel(level_); }

 private:
  cv::utils::logging::LogLevel level_;
};

std::string Shape(const cv::Mat& m) {
  std::string s;
  for (int d = 0; d < m.dims; ++d) s += (d ? "x" : "") + std::to_string(m.size[d]);
  return s;
}

}  // namespace

std::string KeyanimCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "keyanim").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".cache" / "keyanim").string();
  return "";
}

std::string DefaultSaliencyModelPath() {
  const std::string dir = KeyanimCacheDir();
  return dir.empty() ? std::string("isnet_medium_fp32.onnx")
                     : (fs::path(dir) / "isnet_medium_fp32.onnx").string();
}

SaliencyModel::SaliencyModel(std::string path, std::unique_ptr<Net> net)
    : path_(std::move(path)), net_(std::move(net)) {}
SaliencyModel::~SaliencyModel() = default;

Result<std::unique_ptr<SaliencyModel>> SaliencyModel::Load(const std::string& path, int threads) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return NotFound(path + ": no learned model; " + kSetup);
  auto net = std::make_unique<Net>();
  {
    const QuietOpenCV quiet;
    try {
      net->net = cv::dnn::readNetFromONNX(path);
    } catch (const cv::Exception&) {
      return DataLoss(path + ": not a model OpenCV can read; " + kSetup);
    }
  }
  if (net->net.empty()) return DataLoss(path + ": not a model OpenCV can read; " + kSetup);
  net->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  net->threads = threads;
  return std::unique_ptr<SaliencyModel>(new SaliencyModel(path, std::move(net)));
}

Result<Image> SaliencyModel::Run(const Image& bgr, int in_width, int in_height) {
  if (bgr.channels != 3 || bgr.empty()) return InvalidArgument("saliency: expected a BGR image");
  if (in_width % 64 || in_height % 64 || in_width < 64 || in_height < 64 || in_width > 2048 ||
      in_height > 2048)
    return InvalidArgument("saliency: input " + std::to_string(in_width) + "x" +
                           std::to_string(in_height) + " is not a multiple of 64 in 64..2048");
  cv::Mat blob = cv::dnn::blobFromImage(internal::View(bgr), 1.0 / 255,
                                        cv::Size(in_width, in_height), cv::Scalar(),
                                        /*swapRB=*/true, /*crop=*/false, CV_32F);
  static constexpr double kMean[3] = {0.485, 0.456, 0.406}, kStd[3] = {0.229, 0.224, 0.225};
  for (int c = 0; c < 3; ++c) {
    cv::Mat plane(in_height, in_width, CV_32F, blob.ptr<float>(0, c));
    plane = (plane - kMean[c]) / kStd[c];
  }
  cv::Mat out;
  {
    const QuietOpenCV quiet;
    const int previous = cv::getNumThreads();
    if (net_->threads > 0) cv::setNumThreads(net_->threads);
    struct Restore {
      int n;
      ~Restore() { cv::setNumThreads(n); }
    } restore{previous};
    try {
      net_->net.setInput(blob);
      out = net_->net.forward();
    } catch (const cv::Exception&) {
      return DataLoss(path_ + ": the model does not run on a 1x3x" + std::to_string(in_height) +
                      "x" + std::to_string(in_width) + " image; " + kSetup);
    }
  }
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1 || out.size[2] != in_height ||
      out.size[3] != in_width || out.depth() != CV_32F)
    return DataLoss(path_ + ": model output is " + Shape(out) + ", expected 1x1x" +
                    std::to_string(in_height) + "x" + std::to_string(in_width) + "; " + kSetup);
  cv::Mat map(in_height, in_width, CV_32F, out.ptr<float>());
  double lo = 0, hi = 0;
  cv::minMaxLoc(map, &lo, &hi);
  cv::Mat u8;
  const double scale = hi > lo ? 255.0 / (hi - lo) : 0.0;
  map.convertTo(u8, CV_8U, scale, -lo * scale);
  return internal::FromMat(u8);
}

}  // namespace keyanim
