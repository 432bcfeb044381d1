// Tracking one animal through a clip: a per-frame proposer gives a mask
// inside a region around where the animal was, and the tracker keeps the
// parts that belong to the animal it follows (the prompt on the first frame,
// then the overlap with the previous mask moved by the optical flow), fills
// drop-outs from the previous frame and rates every frame's agreement.
// Frames BGR (channels 3); masks channels 1, 0 / 255, frame-sized.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/video/image.h"
#include "keyanim/video/prompt.h"

namespace keyanim::internal {

// A rectangle of frame pixels, inside the frame.
struct Region {
  int x = 0, y = 0, width = 0, height = 0;
};

// What the tracker knows when it asks for one frame's mask. Null when not
// known; every pointer outlives the call.
struct ProposalContext {
  // Where the animal is expected: the neighbour's kept mask moved by the
  // optical flow. Null on the first frame tracked.
  const Image* prior = nullptr;
  // Set on the prompt's frame only.
  const SilhouettePrompt* prompt = nullptr;
  // The frame the prior was moved from, and the mask kept there.
  const Image* neighbour_frame = nullptr;
  const Image* neighbour_mask = nullptr;
  // The first frame tracked (the prompt's) and the mask kept there: the
  // animal's look as the user pointed it out, which later frames must not
  // drift from.
  const Image* anchor_frame = nullptr;
  const Image* anchor_mask = nullptr;
};

// One frame's segmentation for the tracker (not the streaming methods'
// FrameSegmenter of segmentation/frame_segmenter.h).
class MaskProposer {
 public:
  virtual ~MaskProposer() = default;
  // Proposes the foreground of `frame` (index `index`) inside `region`
  // (0 outside it), frame-sized, channels 1, 0 / 255.
  virtual Result<Image> Propose(const Image& frame, int index, const Region& region,
                                const ProposalContext& context) = 0;
};

struct TrackedMask {
  Image mask;
  double confidence = 1;
};

struct TrackParams {
  SilhouettePrompt prompt;  // kNone: the largest proposed region of frame 0
  double max_hole_fraction = 0.01;
  // A tracked frame's mask below this many pixels is a drop-out like a
  // sudden shrink (the previous mask, moved, stands in, confidence 0): the
  // silhouettes refuse a mask that small, and one lost frame should not
  // fail the clip. The first frame's mask is kept as it is.
  int64_t min_area = 1;
};

// Tracks forward from the prompt's frame (frame 0 without a prompt), then
// backward to frame 0. One mask per frame, in frame order.
Result<std::vector<TrackedMask>> TrackAnimal(const std::vector<Image>& frames,
                                             MaskProposer& proposer, const TrackParams& params,
                                             const ProgressFn& progress);

// The region a segmenter looks in around `mask`'s bounding box: the box grown
// by `grow` times its larger side on every side, clipped to the frame; the
// whole frame when the mask is empty.
Region RegionAround(const Image& mask, double grow);

}  // namespace keyanim::internal
