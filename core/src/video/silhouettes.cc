// ExtractSilhouettes, the driver of docs/method.md §2: chooses the
// segmentation method, runs the passes over the clip (scan_pass.h, then
// segment_pass.h) and crops every mask at one size for the whole clip. Plain
// C++: the image work sits behind the segmenters (segmentation/) and the
// building blocks they use (background/, mask/).
#include "keyanim/video/silhouettes.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <system_error>
#include <utility>

#include "base/lanes.h"
#include "crop_size.h"
#include "frame_mask_silhouettes.h"
#include "in_place_animal.h"
#include "mask_spread.h"
#include "video/mask/run_length_mask.h"
#include "keyanim/base/file_util.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/segmentation.h"
#include "video/frame_prefetch.h"
#include "video/scan_pass.h"
#include "video/segment_pass.h"
#include "video/segmentation/color_segmentation.h"
#include "video/segmentation/fixed_camera_segmentation.h"
#include "video/segmentation/pan_segmentation.h"
#include "video/serial_opencv.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;
using internal::FrameSegmenter;

std::string SiblingBackground(const std::string& input) {
  // A video's folder, or an image folder's parent (lexically_normal drops a
  // trailing '/' so "frames/" still has the clip folder as its parent).
  fs::path p = fs::path(input).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  const fs::path dir = p.parent_path();
  const fs::path bg = (dir.empty() ? fs::path(".") : dir) / "background.png";
  std::error_code ec;
  return fs::exists(bg, ec) ? bg.string() : std::string();
}

// The background image a fixed-camera job subtracts: the given one, or
// background.png beside the input; "" when there is none or the method
// does not use one.
std::string BackgroundFor(const std::string& input, const SilhouetteOptions& options) {
  if (options.method == SilhouetteMethod::kColor || options.method == SilhouetteMethod::kPan)
    return "";
  return options.background_path.empty() ? SiblingBackground(input) : options.background_path;
}

// Starts decoding the background image on another thread, so that it
// overlaps opening the video (each ~1.5-2.5 ms: a fifth of a 12-frame
// clip's extraction). Falls back to reading it later if no thread is given.
std::future<Result<Image>> ReadBackgroundAhead(const std::string& path) {
  if (path.empty()) return {};
  try {
    return std::async(std::launch::async, [path] { return ReadImage(path, 3); });
  } catch (const std::system_error&) {
    return {};
  }
}

// What the first pass prepares for the second.
struct Plan {
  std::unique_ptr<FrameSegmenter> segmenter;
  internal::FrameCache cache;
  int lanes = 1;  // threads segmenting frames
  // The fixed-camera background image to use (BackgroundFor; "" if none),
  // read while the video opens (ReadBackgroundAhead).
  std::string background_file;
  std::future<Result<Image>> background_read;
  // Method auto: why it picked the method; and, for an animal that stays in
  // place, the box the tracked GrabCut path starts from (in_place_animal.h).
  std::string reason;
  SilhouettePrompt in_place_box;
};

// Decides the method and runs the first pass where the method needs one.
Status Prepare(FrameSource& src, const SilhouetteOptions& options, Plan* plan,
               const ProgressFn& progress) {
  plan->cache.budget = options.frame_cache_bytes;
  SilhouetteMethod m = options.method;
  if (m == SilhouetteMethod::kColor) {
    plan->segmenter = internal::ColorSegmentation(options);
    return Status::Ok();
  }
  if (!plan->background_file.empty()) {
    if (m == SilhouetteMethod::kAuto)
      plan->reason = "a background image (" + BaseName(plan->background_file) +
                     ") for the fixed camera: subtraction";
    KEYANIM_ASSIGN_OR_RETURN(Image background, plan->background_read.valid()
                                                   ? plan->background_read.get()
                                                   : ReadImage(plan->background_file, 3));
    KEYANIM_ASSIGN_OR_RETURN(plan->segmenter, internal::FixedCameraWithImage(
                                                  src, std::move(background), plan->background_file,
                                                  options, plan->lanes, &plan->cache));
    return Status::Ok();
  }
  const bool track = m != SilhouetteMethod::kBackground;
  plan->cache.Expect(src.frame_count_hint(), int64_t{3} * src.width() * src.height());
  internal::FrameSampler sampler(options.background_samples);
  std::vector<internal::Offset> offsets;
  KEYANIM_RETURN_IF_ERROR(
      internal::ScanClip(src, track, &sampler, &plan->cache, &offsets, progress, 0.4));
  if (m == SilhouetteMethod::kAuto) {
    const double motion = internal::MotionRange(offsets);
    m = motion > options.pan_min_motion_px ? SilhouetteMethod::kPan : SilhouetteMethod::kBackground;
    // An animal that stays in place before a backdrop the border's colours
    // describe: the median holds it, and a pan over flat colours has nothing
    // to track (in_place_animal.h).
    const internal::InPlaceAnimal a = internal::FindInPlaceAnimal(
        sampler.Frames(), sampler.indices(), motion, options.min_area_fraction);
    plan->reason = internal::DescribeInPlace(a, motion, m == SilhouetteMethod::kPan);
    if (a.in_place) {
      plan->in_place_box = a.box;
      return Status::Ok();
    }
  }
  if (m == SilhouetteMethod::kBackground)
    plan->segmenter = internal::FixedCameraWithMedian(sampler.Frames(), options, plan->lanes);
  else
    plan->segmenter = internal::PanSegmentation(sampler.Frames(), sampler.indices(),
                                                std::move(offsets), options, plan->lanes);
  return Status::Ok();
}

// Method auto on an animal that stays in place: why, and the box the tracked
// GrabCut path starts from (Prepare finds them).
struct InPlaceRoute {
  std::string reason;
  SilhouettePrompt box;
};

// The tracked GrabCut path from the route's box, reporting its progress
// from `start` (the share a scan already took) to 1.
Result<Silhouettes> ExtractInPlace(const std::string& input, const SilhouetteOptions& options,
                                   const InPlaceRoute& route, double start,
                                   const ProgressFn& progress) {
  SilhouetteOptions tracked = options;
  tracked.method = SilhouetteMethod::kGrabCut;
  tracked.prompt = route.box;
  ProgressFn rest;
  if (progress)
    rest = [&progress, start](double f, const std::string& label) {
      progress(start + (1 - start) * f, label);
    };
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes s, internal::ExtractFromFrameMasks(input, tracked, rest));
  s.method_reason = route.reason;
  return s;
}

// Masks that wait, run-length encoded, until auto knows which attempt it
// keeps: the mask folder and --truth see only that one.
class HeldMasks {
 public:
  MaskSink Sink() {
    return [this](int i, const Image& mask) {
      held_.emplace_back(i, internal::RunLengthMask::Encode(mask));
      return Status::Ok();
    };
  }
  Status Replay(const MaskSink& sink) const {
    for (const auto& [i, mask] : held_) KEYANIM_RETURN_IF_ERROR(sink(i, mask.Decode()));
    return Status::Ok();
  }

 private:
  std::vector<std::pair<int, internal::RunLengthMask>> held_;
};

// Method auto, when most of `s`'s masks spread over the frame
// (mask_spread.h): the learned model's silhouettes, which need no clean
// background, where it is installed; otherwise nothing, and s's reason says
// what to do.
Result<std::optional<Silhouettes>> SpreadFallback(const std::string& input,
                                                  const SilhouetteOptions& options, Silhouettes* s,
                                                  const ProgressFn& progress) {
  const double median = internal::MedianConfidence(*s);
  if (median >= internal::kLowSpreadConfidence) return std::optional<Silhouettes>();
  char spread[96];
  std::snprintf(spread, sizeof(spread), "; its masks spread over the frame (median confidence %.2f)",
                median);
  const std::string model = internal::LearnedModelPath(options);
  std::error_code ec;
  if (!fs::is_regular_file(model, ec)) {
    s->method_reason += std::string(spread) + ": give a --box, or install the learned model (" +
                        model + ": absent; scripts/setup_learned.sh)";
    return std::optional<Silhouettes>();
  }
  SilhouetteOptions learned = options;
  learned.method = SilhouetteMethod::kLearned;
  HeldMasks held;
  if (options.on_mask) learned.on_mask = held.Sink();
  Result<Silhouettes> tried = internal::ExtractFromFrameMasks(input, learned, progress);
  if (!tried.ok()) {  // the classic result stands, with what went wrong
    s->method_reason += std::string(spread) + "; the learned model failed: " +
                        tried.status().message();
    return std::optional<Silhouettes>();
  }
  if (options.on_mask) KEYANIM_RETURN_IF_ERROR(held.Replay(options.on_mask));
  Silhouettes l = std::move(*tried);
  internal::RateSpread(&l);
  l.method_reason = s->method_reason + spread + ": the learned model instead";
  return std::optional<Silhouettes>(std::move(l));
}

// Every frame's silhouette: its box mask cropped around its centroid at the
// clip's crop size, on `lanes` threads. Frees the box masks.
void CropAll(std::vector<internal::BoxMask>* boxes, int lanes, Silhouettes* s) {
  s->images.resize(boxes->size());
  internal::RunLanes(lanes, [&](int l) {
    for (size_t i = l; i < boxes->size(); i += lanes) {
      const SilhouetteFrame& f = s->frames[i];
      internal::BoxMask& b = (*boxes)[i];
      s->images[i] =
          CropSilhouette(b.mask.Decode(), f.centroid_x - b.x, f.centroid_y - b.y, s->crop_width,
                         s->crop_height, s->width, s->height, s->blur_sigma);
      b.mask = internal::RunLengthMask();
    }
  });
}

}  // namespace

namespace internal {

// One crop size for the clip: the largest extent of any mask around its
// centroid, grown by the margin, widened to the output's aspect ratio.
void ChooseCrop(const SilhouetteOptions& options, Silhouettes* s) {
  double half_w = 1, half_h = 1;
  for (const SilhouetteFrame& f : s->frames) {
    half_w = std::max({half_w, f.centroid_x - f.box_x, f.box_x + f.box_width - f.centroid_x});
    half_h = std::max({half_h, f.centroid_y - f.box_y, f.box_y + f.box_height - f.centroid_y});
  }
  double w = 2 * half_w * (1 + options.margin), h = 2 * half_h * (1 + options.margin);
  const double aspect = static_cast<double>(options.width) / options.height;
  if (w / h < aspect)
    w = h * aspect;
  else
    h = w / aspect;
  s->crop_width = w, s->crop_height = h;
}

}  // namespace internal

namespace {

// The scan and segment passes of the background, pan and colour methods.
// Method auto may instead find an animal that stays in place: then *route
// is set and *out left empty, and every resource of the scan (the decoded
// frames it kept, the open video) is released on return.
Status ExtractClassic(const std::string& input, const SilhouetteOptions& options,
                      const ProgressFn& progress, Silhouettes* out, InPlaceRoute* route) {
  Plan plan;
  plan.background_file = BackgroundFor(input, options);
  plan.background_read = ReadBackgroundAhead(plan.background_file);
  KEYANIM_ASSIGN_OR_RETURN(std::unique_ptr<FrameSource> opened, FrameSource::Open(input));
  // Every pass decodes ahead on a thread of its own while the lanes segment:
  // two batches in flight keep it decoding while a batch is segmented, and
  // memory does not grow with the clip.
  internal::PrefetchSource prefetch(*opened, 2 * internal::kBatch);
  const internal::SerialOpenCV serial;
  prefetch.Start();  // the first frames decode while Prepare reads the background
  FrameSource* src = &prefetch;
  plan.lanes = internal::LaneCount(options.num_threads);
  KEYANIM_RETURN_IF_ERROR(Prepare(*src, options, &plan, progress));
  if (!plan.in_place_box.empty()) {
    *route = {std::move(plan.reason), plan.in_place_box};
    return Status::Ok();
  }
  Silhouettes& s = *out;
  s.source = input, s.method = plan.segmenter->method();
  s.background = plan.segmenter->background_path();
  s.method_reason = std::move(plan.reason);
  s.width = options.width, s.height = options.height, s.blur_sigma = options.blur_sigma;
  s.frame_width = src->width(), s.frame_height = src->height();
  std::vector<internal::BoxMask> boxes;
  const double start = s.method == SilhouetteMethod::kColor ? 0.0 : 0.4;  // after the scan
  KEYANIM_RETURN_IF_ERROR(internal::SegmentFrames(*src, options, plan.segmenter.get(), plan.cache,
                                                  plan.lanes, start, &s, &boxes, progress));
  const int lanes = plan.lanes;
  plan = Plan();  // the cache and the mosaic are no longer needed
  internal::ChooseCrop(options, &s);
  CropAll(&boxes, lanes, &s);
  return Status::Ok();
}

}  // namespace

Result<Silhouettes> ExtractSilhouettes(const std::string& input, const SilhouetteOptions& options,
                                       const ProgressFn& progress) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  // Tracked methods and given masks: frame_mask_silhouettes.h.
  if (internal::UsesFrameMasks(options))
    return internal::ExtractFromFrameMasks(input, options, progress);
  // Method auto with the user's prompt: the prompt says where the animal is,
  // which is what the tracked path needs and the others cannot use.
  if (!options.prompt.empty()) {
    const SilhouettePrompt& p = options.prompt;
    const std::string where = p.kind == SilhouettePrompt::Kind::kBox
                                  ? "box " + std::to_string(p.x) + "," + std::to_string(p.y) + "," +
                                        std::to_string(p.width) + "," + std::to_string(p.height)
                                  : "point " + std::to_string(p.x) + "," + std::to_string(p.y);
    return ExtractInPlace(input, options,
                          {"a prompt was given (" + where + " on frame " + std::to_string(p.frame) +
                               "): grabcut from it",
                           p},
                          0.0, progress);
  }
  // Method auto may drop this attempt for the learned model's
  // (SpreadFallback): its masks wait, run-length encoded, for the decision.
  const bool automatic = options.method == SilhouetteMethod::kAuto;
  SilhouetteOptions attempt = options;
  HeldMasks held;
  if (automatic && options.on_mask) attempt.on_mask = held.Sink();
  Silhouettes s;
  InPlaceRoute route;
  KEYANIM_RETURN_IF_ERROR(ExtractClassic(input, attempt, progress, &s, &route));
  if (!route.box.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(s, ExtractInPlace(input, attempt, route, 0.4, progress));
  } else {
    internal::ReportProgress(progress, 1.0, "silhouettes");
    KEYANIM_RETURN_IF_ERROR(s.Validate());
  }
  internal::RateSpread(&s);
  if (!automatic) return s;
  KEYANIM_ASSIGN_OR_RETURN(std::optional<Silhouettes> learned,
                           SpreadFallback(input, options, &s, progress));
  if (learned) return std::move(*learned);
  if (options.on_mask) KEYANIM_RETURN_IF_ERROR(held.Replay(options.on_mask));
  return s;
}

}  // namespace keyanim
