// The video module's one exported symbol: its table of the video functions
// (video_module_api.h). Built only into libkeyanim_video.so, where the names
// below are the real definitions (core/src/video), not keyanim_core's
// forwarders.
#include "keyanim/video/mask_import.h"
#include "keyanim/video/video_writer.h"
#include "video_module_api.h"

namespace {

const keyanim::internal::VideoModuleApi kApi = {
    keyanim::internal::kVideoModuleApiVersion,
    sizeof(keyanim::internal::VideoModuleApi),
    &keyanim::FrameSource::Open,
    &keyanim::ReadImage,
    &keyanim::WriteImage,
    &keyanim::ReadMask,
    &keyanim::WriteVideo,
    &keyanim::ExtractSilhouettes,
    &keyanim::EstimateTranslation,
    &keyanim::CleanMask,
    &keyanim::SubtractBackground,
    &keyanim::CropSilhouette,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const keyanim::internal::VideoModuleApi*
keyanim_video_module_api() {
  return &kApi;
}
