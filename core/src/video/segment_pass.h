// Private to core/src/video: the second pass over a clip, the one every
// method makes: each frame segmented by the prepared method, cleaned and
// measured, on parallel lanes, a batch of frames at a time.
#pragma once

#include <vector>

#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/image.h"
#include "keyanim/video/silhouettes.h"
#include "video/mask/run_length_mask.h"
#include "video/scan_pass.h"
#include "video/segmentation/frame_segmenter.h"

namespace keyanim::internal {

// Frames segmented together, one lane per thread: enough to keep the lanes
// busy, few enough that memory does not grow with the clip. Frames already
// in the cache go in larger batches (fewer lane start-ups; they cost no
// memory), still small enough for the progress bar to move.
constexpr int kBatch = 16, kCachedBatch = 128;

// A cleaned mask inside its bounding box, whose top-left frame pixel is (x,
// y): what the crop needs. Every frame's waits for the clip's crop size, so
// it is kept run-length encoded: a few bytes per row of the box instead of
// the box's pixels, far less than the silhouette it becomes (the one part
// of the result that has to grow with the clip).
struct BoxMask {
  int x = 0, y = 0;
  RunLengthMask mask;
};

// Segments every frame of the clip with `segmenter` on `lanes` threads:
// frames from `cache` when it holds them (whole_clip false: its frames,
// then the rest from `src`), else from `src` (rewound first if it was read).
// Appends one record to out->frames and one BoxMask to *boxes per frame, in
// frame order, and passes each full mask to options.on_mask. Progress runs
// from `start` to 95 % of the rest. FailedPrecondition naming the frame when
// a mask is under options.min_area_fraction of the frame ("no animal
// found") or the clip has no frames; DataLoss when the source yields more
// frames than the segmenter was prepared for.
Status SegmentFrames(FrameSource& src, const SilhouetteOptions& options, FrameSegmenter* segmenter,
                     const FrameCache& cache, int lanes, double start, Silhouettes* out,
                     std::vector<BoxMask>* boxes, const ProgressFn& progress);

}  // namespace keyanim::internal
