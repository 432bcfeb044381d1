// The second pass over a clip (segment_pass.h).
#include "video/segment_pass.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "base/lanes.h"
#include "video/mask/mask_cleaning.h"

namespace keyanim::internal {
namespace {

// One segmenting thread's scratch, reused from frame to frame.
struct Lane {
  Workspace workspace;
  Image raw;      // the current frame's raw mask
  PixelBox near;  // where this lane's last frame had the animal
};

// The next batch: up to kCachedBatch frames from the cache, else up to
// kBatch from the source, swapped into `owned` (the decoder's buffers, no
// copy). Returns the batch's size, 0 at the end of the clip.
Result<int> NextBatch(FrameSource& src, const FrameCache& cache, int first, bool from_cache,
                      std::vector<Image>* owned, std::vector<const Image*>* batch) {
  const int cached = from_cache ? static_cast<int>(cache.frames.size()) : 0;
  const int size = first < cached ? std::min(kCachedBatch, cached - first) : kBatch;
  if (static_cast<int>(batch->size()) < size) batch->resize(size);
  int m = 0;
  for (; m < size; ++m) {
    if (first + m < cached) {
      (*batch)[m] = cache.frames[first + m].get();
      continue;
    }
    if (from_cache && cache.whole_clip) break;
    if (static_cast<int>(owned->size()) <= m) owned->resize(m + 1);
    KEYANIM_ASSIGN_OR_RETURN(bool got, src.Next(&(*owned)[m]));
    if (!got) break;
    (*batch)[m] = &(*owned)[m];
  }
  return m;
}

// Segments and cleans batch[0 .. m) (frames first .. first + m) on the
// lanes. The hints only speed the cleaning up: its result is exact whatever
// they say, so a lane may take its own last frame's place as the hint.
void SegmentBatch(const std::vector<const Image*>& batch, int m, int first,
                  const SilhouetteOptions& options, const FrameSegmenter& segmenter,
                  std::vector<Lane>* lanes, std::vector<Result<CleanedMask>>* results) {
  const int n = static_cast<int>(lanes->size());
  RunLanes(std::min(n, m), [&](int l) {
    Lane& lane = (*lanes)[l];
    for (int k = l; k < m; k += n) {
      const Status st = segmenter.Segment(*batch[k], first + k, &lane.raw, &lane.workspace);
      if (!st.ok()) {
        (*results)[k] = st;
        continue;
      }
      PixelBox hint = lane.near;
      segmenter.Hint(first + k, &hint);
      CleanedMask c = CleanMaskNear(lane.raw, options.max_hole_fraction, hint, &lane.workspace);
      lane.near = NearBox(c.moments, batch[k]->width, batch[k]->height);
      (*results)[k] = std::move(c);
    }
  });
}

// Records frame i's cleaned mask, in frame order (on_mask sees the frames in order).
Status Record(FrameSource& src, int i, const SilhouetteOptions& options,
              const FrameSegmenter& segmenter, CleanedMask clean, Silhouettes* out,
              std::vector<BoxMask>* boxes) {
  const int64_t min_area = std::max<int64_t>(
      1, static_cast<int64_t>(std::ceil(options.min_area_fraction * src.width() * src.height())));
  const MaskMoments& m = clean.moments;
  if (m.area < min_area)
    return FailedPrecondition(src.FrameName(i) + ": no animal found (mask of " +
                              std::to_string(m.area) + " px, need " + std::to_string(min_area) +
                              ")");
  if (options.on_mask)
    KEYANIM_RETURN_IF_ERROR(options.on_mask(i, FullMask(clean, src.width(), src.height())));
  const std::array<double, 2> camera = segmenter.Camera(i);
  out->frames.push_back(SilhouetteFrame{m.centroid_x, m.centroid_y, m.box_x, m.box_y, m.box_width,
                                        m.box_height, m.area, camera[0], camera[1]});
  boxes->push_back(BoxMask{m.box_x, m.box_y, RunLengthMask::Encode(clean.box)});
  return Status::Ok();
}

}  // namespace

Status SegmentFrames(FrameSource& src, const SilhouetteOptions& options, FrameSegmenter* segmenter,
                     const FrameCache& cache, int lanes, double start, Silhouettes* out,
                     std::vector<BoxMask>* boxes, const ProgressFn& progress) {
  const bool from_cache = cache.complete && !cache.frames.empty();
  if (!from_cache && src.position() != 0) KEYANIM_RETURN_IF_ERROR(src.Rewind());
  const int prepared = segmenter->prepared_frames();
  std::vector<Lane> lane_scratch(lanes);
  std::vector<Image> owned(kBatch);
  std::vector<const Image*> batch(kBatch);
  std::vector<Result<CleanedMask>> results;
  for (int first = 0;;) {
    KEYANIM_ASSIGN_OR_RETURN(int m, NextBatch(src, cache, first, from_cache, &owned, &batch));
    if (m == 0) break;
    results.assign(m, CleanedMask());
    if (prepared >= 0 && first + m > prepared)
      return DataLoss(src.FrameName(prepared) + ": more frames on the second read than the first");
    if (first == 0) KEYANIM_RETURN_IF_ERROR(segmenter->Start(*batch[0]));
    SegmentBatch(batch, m, first, options, *segmenter, &lane_scratch, &results);
    for (int k = 0; k < m; ++k) {
      KEYANIM_RETURN_IF_ERROR(results[k].status());
      KEYANIM_RETURN_IF_ERROR(
          Record(src, first + k, options, *segmenter, std::move(*results[k]), out, boxes));
    }
    first += m;
    ReportProgress(progress, start + (1 - start) * 0.95 * Fraction(src, first), "silhouettes");
  }
  if (out->frames.empty()) return FailedPrecondition(src.path() + ": no frames");
  return Status::Ok();
}

}  // namespace keyanim::internal
