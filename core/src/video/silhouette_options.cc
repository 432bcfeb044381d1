// The method names and the validation of SilhouetteOptions and Silhouettes
// (silhouettes.h).
#include <string>

#include "keyanim/video/silhouettes.h"

namespace keyanim {

std::string MethodName(SilhouetteMethod method) {
  switch (method) {
    case SilhouetteMethod::kAuto:
      return "auto";
    case SilhouetteMethod::kColor:
      return "color";
    case SilhouetteMethod::kBackground:
      return "background";
    case SilhouetteMethod::kPan:
      return "pan";
    case SilhouetteMethod::kLearned:
      return "learned";
    case SilhouetteMethod::kGrabCut:
      return "grabcut";
    case SilhouetteMethod::kMasks:
      return "masks";
  }
  return "auto";
}

Result<SilhouetteMethod> ParseMethod(const std::string& name) {
  for (SilhouetteMethod m :
       {SilhouetteMethod::kAuto, SilhouetteMethod::kColor, SilhouetteMethod::kBackground,
        SilhouetteMethod::kPan, SilhouetteMethod::kLearned, SilhouetteMethod::kGrabCut,
        SilhouetteMethod::kMasks})
    if (name == MethodName(m)) return m;
  return InvalidArgument("unknown silhouette method '" + name +
                         "' (expected auto, color, background, pan, learned, grabcut or masks)");
}

Status SilhouetteOptions::Validate() const {
  auto bad = [](const std::string& what) { return InvalidArgument("silhouette options: " + what); };
  if (width < 4 || height < 4 || width > 4096 || height > 4096)
    return bad("size " + std::to_string(width) + "x" + std::to_string(height) +
               " out of range (4..4096)");
  if (!(blur_sigma >= 0) || blur_sigma > 100) return bad("blur sigma must be in [0, 100]");
  if (!(margin >= 0) || margin > 5) return bad("margin must be in [0, 5]");
  if (color_clusters < 2 || color_clusters > 16) return bad("color clusters must be in 2..16");
  if (diff_threshold < 1 || diff_threshold > 254) return bad("threshold must be in 1..254");
  if (quiet_threshold < 0 || quiet_threshold > 254) return bad("quiet threshold must be in 0..254");
  if (!(min_area_fraction >= 0) || min_area_fraction >= 1) return bad("min area fraction");
  if (!(max_hole_fraction >= 0)) return bad("max hole fraction must be >= 0");
  // The sampler holds up to 2n - 1 frames; the mosaic counts them in bytes.
  if (background_samples < 3 || background_samples > 127)
    return bad("background samples must be in 3..127");
  if (num_threads < 0 || num_threads > 64) return bad("threads must be in 0..64");
  for (int c : hint_color)
    if (c > 255) return bad("hint colour components must be in 0..255");
  if (method == SilhouetteMethod::kMasks && masks_dir.empty())
    return bad("method masks needs a folder of masks");
  if (learned_size < 0 || learned_size % 64 || learned_size > 1024)
    return bad("learned size must be a multiple of 64 in 64..1024");
  if (method == SilhouetteMethod::kPan && !background_path.empty())
    return bad("a background image cannot be used with the pan method");
  // The subtraction and colour methods keep the largest moving region of
  // each frame on its own: a prompt would be silently ignored there.
  if (!prompt.empty() && (method == SilhouetteMethod::kBackground ||
                          method == SilhouetteMethod::kPan || method == SilhouetteMethod::kColor))
    return bad("a prompt (box or point) is for the methods auto, grabcut and learned; method " +
               MethodName(method) + " does not use one");
  return Status::Ok();
}

Status Silhouettes::Validate() const {
  if (images.size() != frames.size())
    return FailedPrecondition(std::to_string(images.size()) + " silhouettes but " +
                              std::to_string(frames.size()) + " frame records");
  if (width <= 0 || height <= 0) return FailedPrecondition("silhouette size is not positive");
  for (size_t i = 0; i < images.size(); ++i)
    if (images[i].width != width || images[i].height != height || images[i].channels != 1 ||
        images[i].data.size() != static_cast<size_t>(width) * height)
      return FailedPrecondition("silhouette " + std::to_string(i) + " is not " +
                                std::to_string(width) + "x" + std::to_string(height) + " grey");
  if (method == SilhouetteMethod::kAuto)
    return FailedPrecondition("method must be the one that ran, not auto");
  return Status::Ok();
}

}  // namespace keyanim
