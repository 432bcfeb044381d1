// keyanim_core's definitions of the video functions: each loads the video
// module (module_loader.h) and calls its definition. The module itself is
// built from core/src/video without this file, so the names never meet.
#include <stdexcept>

#include "keyanim/video/frame_source.h"
#include "keyanim/video/image.h"
#include "keyanim/video/mask_import.h"
#include "keyanim/video/segmentation.h"
#include "keyanim/video/silhouettes.h"
#include "keyanim/video/video_writer.h"
#include "module_loader.h"

namespace keyanim {
namespace {

// The module's table, or its error prefixed with the file the call was for
// (if any).
Result<const internal::VideoModuleApi*> ModuleFor(const std::string& file) {
  Result<const internal::VideoModuleApi*> api = internal::VideoModule();
  if (!api.ok()) return file.empty() ? api.status() : api.status().WithContext(file);
  return api;
}

// For the functions without an error channel (video_module.h).
const internal::VideoModuleApi& ModuleOrThrow() {
  Result<const internal::VideoModuleApi*> api = internal::VideoModule();
  if (!api.ok()) throw std::runtime_error(api.status().message());
  return **api;
}

}  // namespace

Result<std::unique_ptr<FrameSource>> FrameSource::Open(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(path));
  return api->open_frame_source(path);
}

Result<Image> ReadImage(const std::string& path, int channels) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(path));
  return api->read_image(path, channels);
}

Status WriteImage(const std::string& path, const Image& image) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(path));
  return api->write_image(path, image);
}

Result<Image> ReadMask(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(path));
  return api->read_mask(path);
}

Status WriteVideo(const std::string& path, const std::vector<Image>& frames, double fps) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(path));
  return api->write_video(path, frames, fps);
}

Result<Silhouettes> ExtractSilhouettes(const std::string& input, const SilhouetteOptions& options,
                                       const ProgressFn& progress) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(input));
  return api->extract_silhouettes(input, options, progress);
}

Result<Translation> EstimateTranslation(const Image& from, const Image& to) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(""));
  return api->estimate_translation(from, to);
}

Image CleanMask(const Image& mask, double max_hole_fraction) {
  return ModuleOrThrow().clean_mask(mask, max_hole_fraction);
}

Result<Image> SubtractBackground(const Image& frame, const Image& background, int threshold,
                                 bool suppress_shadows) {
  KEYANIM_ASSIGN_OR_RETURN(const internal::VideoModuleApi* api, ModuleFor(""));
  return api->subtract_background(frame, background, threshold, suppress_shadows);
}

Image CropSilhouette(const Image& mask, double cx, double cy, double crop_width, double crop_height,
                     int out_width, int out_height, double sigma) {
  return ModuleOrThrow().crop_silhouette(mask, cx, cy, crop_width, crop_height, out_width,
                                         out_height, sigma);
}

}  // namespace keyanim
