// Private to the video module: the learned salient-object model (ISNet, DIS;
// Qin et al. 2022) run through OpenCV DNN. The model is optional and
// AGPL-3.0: scripts/setup_learned.sh fetches it into the user's cache;
// keyanim never ships it.
#pragma once

#include <memory>
#include <string>

#include "keyanim/base/status.h"
#include "keyanim/video/image.h"

namespace keyanim {

// ${XDG_CACHE_HOME:-$HOME/.cache}/keyanim, where the model and the saliency
// cache live ("" when neither variable is set).
std::string KeyanimCacheDir();
// KeyanimCacheDir()/isnet_medium_fp32.onnx: what setup_learned.sh writes.
std::string DefaultSaliencyModelPath();

class SaliencyModel {
 public:
  // Reads the ONNX graph. Errors, each one line naming `path` and the setup
  // command: NotFound (no file: "no learned model"), DataLoss (not a graph
  // OpenCV can read). `threads` > 0: OpenCV's thread count while the model
  // runs (restored after each Run); 0: OpenCV's default (every core).
  static Result<std::unique_ptr<SaliencyModel>> Load(const std::string& path, int threads);
  ~SaliencyModel();

  // Saliency of a BGR image (channels 3) resized to in_width x in_height
  // (multiples of 64, 64..2048): RGB, ImageNet mean / std, output 0
  // min-max normalised to 0..255, returned at in_width x in_height (channels
  // 1). DataLoss naming the model when it fails to run or its output is not
  // 1 x 1 x in_height x in_width (a model of the wrong shape).
  Result<Image> Run(const Image& bgr, int in_width, int in_height);

  const std::string& path() const { return path_; }

 private:
  struct Net;
  SaliencyModel(std::string path, std::unique_ptr<Net> net);
  std::string path_;
  std::unique_ptr<Net> net_;
};

}  // namespace keyanim
