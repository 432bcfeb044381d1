#include "frame_mask_silhouettes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "animal_tracker.h"
#include "crop_size.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/mask_import.h"
#include "keyanim/video/segmentation.h"
#include "saliency_cache.h"
#include "segmenters.h"
#include "video/mask/run_length_mask.h"
#include "video/saliency_model.h"

namespace keyanim::internal {

namespace {

constexpr int64_t kMaxClipBytes = int64_t{2} << 30;

// The smallest mask, in pixels, a frame's silhouette is made from.
int64_t MinMaskArea(const SilhouetteOptions& o, const FrameSource& src) {
  return std::max<int64_t>(
      1, static_cast<int64_t>(std::ceil(o.min_area_fraction * src.width() * src.height())));
}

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
  const std::string model_path = LearnedModelPath(o);
  std::error_code ec;
  if (learned && !std::filesystem::is_regular_file(model_path, ec))
    return NotFound(model_path + ": no learned model; run scripts/setup_learned.sh");
  KEYANIM_RETURN_IF_ERROR(o.prompt.Check(src.width(), src.height(), -1).WithContext(input));
  KEYANIM_ASSIGN_OR_RETURN(std::vector<Image> frames, DecodeAll(src));
  KEYANIM_RETURN_IF_ERROR(o.prompt.Check(src.width(), src.height(), static_cast<int>(frames.size()))
                              .WithContext(input));
  TrackParams params;
  params.prompt = o.prompt;
  params.max_hole_fraction = o.max_hole_fraction;
  params.min_area = MinMaskArea(o, src);
  std::unique_ptr<MaskProposer> seg;
  if (learned) {
    const std::string cache_dir = !o.saliency_cache              ? ""
                                  : o.saliency_cache_dir.empty() ? KeyanimCacheDir()
                                                                 : o.saliency_cache_dir;
    KEYANIM_ASSIGN_OR_RETURN(SaliencyCache cache,
                             SaliencyCache::Open(cache_dir, input, model_path));
    const int size = o.learned_size > 0 ? o.learned_size : kDefaultLearnedSize;
    seg = MakeLearnedProposer(model_path, o.num_threads, std::move(cache), size);
  } else {
    seg = MakeGrabCutProposer();
  }
  return TrackAnimal(frames, *seg, params, progress);
}

// Each frame's mask, in frame order, as it is made: measured and kept run-length
// encoded until the crop size is known, so an imported clip never holds its
// full-frame masks (57.6 KB a frame at 320 x 180) all at once.
class MaskKeeper {
 public:
  MaskKeeper(const FrameSource& src, const SilhouetteOptions& o, Silhouettes* s)
      : src_(src), o_(o), s_(s) {
    min_area_ = MinMaskArea(o, src);
  }

  Status Add(const Image& mask, double confidence) {
    const int i = static_cast<int>(kept_.size());
    const MaskMoments m = ComputeMaskMoments(mask);
    if (m.area < min_area_)
      return FailedPrecondition(src_.FrameName(i) + ": no animal found (mask of " +
                                std::to_string(m.area) + " px, need " + std::to_string(min_area_) +
                                ")");
    if (o_.on_mask) KEYANIM_RETURN_IF_ERROR(o_.on_mask(i, mask));
    s_->frames.push_back(SilhouetteFrame{m.centroid_x, m.centroid_y, m.box_x, m.box_y, m.box_width,
                                         m.box_height, m.area, 0, 0, confidence});
    kept_.push_back(RunLengthMask::Encode(mask));
    return Status::Ok();
  }

  int size() const { return static_cast<int>(kept_.size()); }

  // Every frame's silhouette at the clip's crop size; frees the kept masks.
  void CropAll() {
    ChooseCrop(o_, s_);
    for (size_t i = 0; i < kept_.size(); ++i) {
      const SilhouetteFrame& f = s_->frames[i];
      s_->images.push_back(CropSilhouette(kept_[i].Decode(), f.centroid_x, f.centroid_y,
                                          s_->crop_width, s_->crop_height, s_->width, s_->height,
                                          s_->blur_sigma));
      kept_[i] = RunLengthMask();
    }
  }

 private:
  const FrameSource& src_;
  const SilhouetteOptions& o_;
  Silhouettes* s_;
  int64_t min_area_ = 1;
  std::vector<RunLengthMask> kept_;
};

Status Import(const SilhouetteOptions& o, FrameSource& src, MaskKeeper* keeper) {
  const int hint = src.frame_count_hint();
  for (int i = 0;; ++i) {
    const std::string file = MaskFileName(o.masks_dir, i);
    if (hint >= 0 ? i >= hint : !std::filesystem::exists(file)) break;
    KEYANIM_ASSIGN_OR_RETURN(Image m, ReadMask(file));
    if (m.width != src.width() || m.height != src.height())
      return InvalidArgument(file + ": mask is " + std::to_string(m.width) + "x" +
                             std::to_string(m.height) + ", frames are " +
                             std::to_string(src.width()) + "x" + std::to_string(src.height()));
    KEYANIM_RETURN_IF_ERROR(keeper->Add(m, 1.0));
  }
  if (keeper->size() == 0) return NotFound(MaskFileName(o.masks_dir, 0) + ": no such mask file");
  return Status::Ok();
}

}  // namespace

std::string LearnedModelPath(const SilhouetteOptions& o) {
  return o.model_path.empty() ? DefaultSaliencyModelPath() : o.model_path;
}

bool UsesFrameMasks(const SilhouetteOptions& o) {
  return !o.masks_dir.empty() || o.method == SilhouetteMethod::kLearned ||
         o.method == SilhouetteMethod::kGrabCut;
}

Result<Silhouettes> ExtractFromFrameMasks(const std::string& input,
                                          const SilhouetteOptions& options,
                                          const ProgressFn& progress) {
  KEYANIM_ASSIGN_OR_RETURN(std::unique_ptr<FrameSource> src, FrameSource::Open(input));
  Silhouettes s;
  s.source = input;
  s.method = options.masks_dir.empty() ? options.method : SilhouetteMethod::kMasks;
  s.width = options.width, s.height = options.height, s.blur_sigma = options.blur_sigma;
  s.frame_width = src->width(), s.frame_height = src->height();
  MaskKeeper keeper(*src, options, &s);
  if (!options.masks_dir.empty()) {
    KEYANIM_RETURN_IF_ERROR(Import(options, *src, &keeper));
  } else {
    // The tracker holds the whole clip anyway; its masks go as they are kept.
    KEYANIM_ASSIGN_OR_RETURN(std::vector<TrackedMask> masks, Track(input, options, *src, progress));
    for (TrackedMask& m : masks) {
      KEYANIM_RETURN_IF_ERROR(keeper.Add(m.mask, m.confidence));
      m.mask = Image();
    }
  }
  keeper.CropAll();
  if (progress) progress(1.0, "silhouettes");
  KEYANIM_RETURN_IF_ERROR(s.Validate());
  return s;
}

}  // namespace keyanim::internal
