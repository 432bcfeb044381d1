// The silhouettes' messages and mask folder shared by `silhouettes` and
// `run` (app/silhouettes.h).
#include <filesystem>

#include "keyanim/app/silhouettes.h"
#include "keyanim/video/mask_import.h"

namespace keyanim::app {

void AddSilhouetteMessages(const Silhouettes& s, const std::string& out, Messages* messages) {
  messages->Info(Sprintf("silhouettes: %d frames, method %s, %dx%d (crop %.1fx%.1f px) -> %s",
                         s.size(), MethodName(s.method).c_str(), s.width, s.height, s.crop_width,
                         s.crop_height, out.c_str()));
  if (!s.method_reason.empty())
    messages->Info("silhouettes: auto picked " + MethodName(s.method) + ": " + s.method_reason);
  int low = 0, first_low = -1;
  for (int i = 0; i < s.size(); ++i)
    if (s.frames[i].confidence < kLowSilhouetteConfidence)
      first_low = first_low < 0 ? i : first_low, ++low;
  if (low > 0)
    messages->Info(
        Sprintf("silhouettes: warning: low confidence on %d frames (first %d): check the masks",
                low, first_low));
}

Result<MaskSink> MaskFolderWriter(const std::string& dir) {
  const std::string masks = (std::filesystem::path(dir) / "masks").string();
  std::error_code ec;
  std::filesystem::create_directories(masks, ec);
  if (ec) return IoError(masks + ": cannot create folder: " + ec.message());
  return MaskSink(
      [masks](int i, const Image& mask) { return WriteImage(MaskFileName(masks, i), mask); });
}

}  // namespace keyanim::app
