#include "frame_mask_silhouettes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "animal_tracker.h"
#include "crop_size.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/mask_import.h"
#include "video/saliency_model.h"
#include "keyanim/video/segmentation.h"
#include "saliency_cache.h"
#include "segmenters.h"

namespace keyanim::internal {

namespace {

constexpr int64_t kMaxClipBytes = int64_t{2} << 30;

Result<std::vector<Image>> DecodeAll(FrameSource& src) {
  std::vector<Image> frames;
  int64_t bytes = 0;
  for (;;) {
    Image f;
    KEYANIM_ASSIGN_OR_RETURN(bool got, src.Next(&f));
    if (!got) break;
    bytes += static_cast<int64_t>(f.data.size());
    if (bytes > kMaxClipBytes)
      return FailedPrecondition(src.path() +
                                ": over 2 GiB of frames; the tracked methods hold "
                                "the whole clip (cut it, or bring masks with --masks)");
    frames.push_back(std::move(f));
  }
  if (frames.empty()) return FailedPrecondition(src.path() + ": no frames");
  return frames;
}

Result<std::vector<TrackedMask>> Track(const std::string& input, const SilhouetteOptions& o,
                                       FrameSource& src, const ProgressFn& progress) {
  // What the method needs is checked before the clip is decoded.
  const bool learned = o.method == SilhouetteMethod::kLearned;
  if (!learned && o.prompt.empty())
    return InvalidArgument("method grabcut needs a prompt (--box X,Y,W,H or --point X,Y)");
  const std::string model_path = o.model_path.empty() ? DefaultSaliencyModelPath() : o.model_path;
  std::error_code ec;
  if (learned && !std::filesystem::is_regular_file(model_path, ec))
    return NotFound(model_path + ": no learned model; run scripts/setup_learned.sh");
  KEYANIM_RETURN_IF_ERROR(o.prompt.Check(src.width(), src.height(), -1));
  KEYANIM_ASSIGN_OR_RETURN(std::vector<Image> frames, DecodeAll(src));
  KEYANIM_RETURN_IF_ERROR(
      o.prompt.Check(src.width(), src.height(), static_cast<int>(frames.size())));
  TrackParams params;
  params.prompt = o.prompt;
  params.max_hole_fraction = o.max_hole_fraction;
  std::unique_ptr<FrameSegmenter> seg;
  if (learned) {
    const std::string cache_dir = !o.saliency_cache              ? ""
                                  : o.saliency_cache_dir.empty() ? KeyanimCacheDir()
                                                                 : o.saliency_cache_dir;
    KEYANIM_ASSIGN_OR_RETURN(SaliencyCache cache,
                             SaliencyCache::Open(cache_dir, input, model_path));
    const int size = o.learned_size > 0 ? o.learned_size : kDefaultLearnedSize;
    seg = MakeLearnedSegmenter(model_path, o.num_threads, std::move(cache), size);
  } else {
    seg = MakeGrabCutSegmenter();
  }
  return TrackAnimal(frames, *seg, params, progress);
}

Result<std::vector<TrackedMask>> Import(const SilhouetteOptions& o, FrameSource& src) {
  std::vector<TrackedMask> out;
  const int hint = src.frame_count_hint();
  for (int i = 0;; ++i) {
    const std::string file = MaskFileName(o.masks_dir, i);
    if (hint >= 0 ? i >= hint : !std::filesystem::exists(file)) break;
    KEYANIM_ASSIGN_OR_RETURN(Image m, ReadMask(file));
    if (m.width != src.width() || m.height != src.height())
      return InvalidArgument(file + ": mask is " + std::to_string(m.width) + "x" +
                             std::to_string(m.height) + ", frames are " +
                             std::to_string(src.width()) + "x" + std::to_string(src.height()));
    out.push_back(TrackedMask{std::move(m), 1.0});
  }
  if (out.empty()) return NotFound(MaskFileName(o.masks_dir, 0) + ": no such mask file");
  return out;
}


}  // namespace

bool UsesFrameMasks(const SilhouetteOptions& o) {
  return !o.masks_dir.empty() || o.method == SilhouetteMethod::kLearned ||
         o.method == SilhouetteMethod::kGrabCut;
}

Result<Silhouettes> ExtractFromFrameMasks(const std::string& input,
                                          const SilhouetteOptions& options,
                                          const ProgressFn& progress) {
  KEYANIM_ASSIGN_OR_RETURN(std::unique_ptr<FrameSource> src, FrameSource::Open(input));
  std::vector<TrackedMask> masks;
  if (!options.masks_dir.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(masks, Import(options, *src));
  } else {
    KEYANIM_ASSIGN_OR_RETURN(masks, Track(input, options, *src, progress));
  }
  Silhouettes s;
  s.source = input;
  s.method = options.masks_dir.empty() ? options.method : SilhouetteMethod::kMasks;
  s.width = options.width, s.height = options.height, s.blur_sigma = options.blur_sigma;
  s.frame_width = src->width(), s.frame_height = src->height();
  const int64_t min_area = std::max<int64_t>(
      1,
      static_cast<int64_t>(std::ceil(options.min_area_fraction * s.frame_width * s.frame_height)));
  for (size_t i = 0; i < masks.size(); ++i) {
    const MaskMoments m = ComputeMaskMoments(masks[i].mask);
    if (m.area < min_area)
      return FailedPrecondition(src->FrameName(static_cast<int>(i)) +
                                ": no animal found (mask of " + std::to_string(m.area) +
                                " px, need " + std::to_string(min_area) + ")");
    if (options.on_mask)
      KEYANIM_RETURN_IF_ERROR(options.on_mask(static_cast<int>(i), masks[i].mask));
    SilhouetteFrame f{m.centroid_x, m.centroid_y, m.box_x, m.box_y, m.box_width,
                      m.box_height, m.area,       0,       0,       masks[i].confidence};
    s.frames.push_back(f);
  }
  ChooseCrop(options, &s);
  for (size_t i = 0; i < masks.size(); ++i) {
    const SilhouetteFrame& f = s.frames[i];
    s.images.push_back(CropSilhouette(masks[i].mask, f.centroid_x, f.centroid_y, s.crop_width,
                                      s.crop_height, s.width, s.height, s.blur_sigma));
    masks[i].mask = Image();
  }
  if (progress) progress(1.0, "silhouettes");
  KEYANIM_RETURN_IF_ERROR(s.Validate());
  return s;
}

}  // namespace keyanim::internal
