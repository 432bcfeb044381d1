// Private to core: the table through which keyanim_core reaches the video
// module (libkeyanim_video.so). The module holds everything that decodes,
// segments or writes images and videos, and with it OpenCV and the ~250
// shared libraries of its video stack; keyanim_core only holds forwarders
// (forwarders.cc) that load the module on their first call. A command that
// reads no video (`keyanim --help`, `rig info`) thus never loads OpenCV.
//
// The table is plain function pointers to the module's definitions of the
// public functions declared in include/keyanim/video/*.h, with the same
// signatures. Both sides are built from one tree by one compiler, so C++
// types cross it as they are; `version` and `size` still guard against a
// module from another build.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/image.h"
#include "keyanim/video/segmentation.h"
#include "keyanim/video/silhouettes.h"

namespace keyanim::internal {

// Bumped whenever the table below changes.
inline constexpr int kVideoModuleApiVersion = 1;
// The module's one exported symbol: extern "C" const VideoModuleApi* <name>().
inline constexpr char kVideoModuleEntry[] = "keyanim_video_module_api";
// Its file name, looked up beside the binary or library holding keyanim_core.
inline constexpr char kVideoModuleFileName[] = "libkeyanim_video.so";

struct VideoModuleApi {
  int version;
  size_t size;  // sizeof(VideoModuleApi) as the module was built
  Result<std::unique_ptr<FrameSource>> (*open_frame_source)(const std::string& path);
  Result<Image> (*read_image)(const std::string& path, int channels);
  Status (*write_image)(const std::string& path, const Image& image);
  Result<Image> (*read_mask)(const std::string& path);
  Status (*write_video)(const std::string& path, const std::vector<Image>& frames, double fps);
  Result<Silhouettes> (*extract_silhouettes)(const std::string& input,
                                             const SilhouetteOptions& options,
                                             const ProgressFn& progress);
  Result<Translation> (*estimate_translation)(const Image& from, const Image& to);
  Image (*clean_mask)(const Image& mask, double max_hole_fraction);
  Result<Image> (*subtract_background)(const Image& frame, const Image& background, int threshold,
                                       bool suppress_shadows);
  Image (*crop_silhouette)(const Image& mask, double cx, double cy, double crop_width,
                           double crop_height, int out_width, int out_height, double sigma);
};

using VideoModuleEntryFn = const VideoModuleApi* (*)();

}  // namespace keyanim::internal
