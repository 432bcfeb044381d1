// A mask folder's file names; kept apart from the mask reader (in the video
// module, video_module.h) because it needs no image library.
#include <cstdio>
#include <filesystem>

#include "keyanim/video/mask_import.h"

namespace keyanim {

std::string MaskFileName(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04d.png", index);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace keyanim
