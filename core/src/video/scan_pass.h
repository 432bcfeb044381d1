// Private to core/src/video: the first pass over a clip, for the methods
// that learn their background from the clip itself (median, pan): the
// camera's offsets, frames sampled evenly over the clip, and the decoded
// frames kept for the second pass.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "keyanim/base/progress.h"
#include "keyanim/base/status.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/image.h"

namespace keyanim::internal {

using Offset = std::array<double, 2>;  // a camera offset, frame pixels (x, y)
// Frames are shared between the sampler and the cache, not copied: a pan
// clip that fits the cache is held once.
using SharedFrame = std::shared_ptr<const Image>;

// Keeps between n and 2n frames evenly spread over a clip of unknown length:
// every `stride`-th frame is kept, and when 2n are held every other one is
// dropped and the stride doubles. Memory is bounded by 2n frames.
class FrameSampler {
 public:
  explicit FrameSampler(int n) : n_(n) {}
  void Add(int index, const SharedFrame& frame);
  // The kept frames, in clip order, and their frame indices.
  std::vector<const Image*> Frames() const;
  const std::vector<int>& indices() const { return indices_; }

 private:
  int n_, stride_ = 1;
  std::vector<SharedFrame> frames_;
  std::vector<int> indices_;
};

// Decoded frames kept for the second pass while they fit the budget.
struct FrameCache {
  int64_t budget = 0, bytes = 0;
  bool complete = true;    // false once a frame did not fit: decode again
  bool whole_clip = true;  // false: only the clip's first frames, the source continues
  std::vector<SharedFrame> frames;
  // Keeps `f` while the budget allows; past it, drops every frame kept.
  void Add(const SharedFrame& f);
  // Gives up before the first frame when `frames` frames of `frame_bytes`
  // each (the container's count; <= 0: unknown) exceed the budget: filling
  // it only to drop it would make a long clip's peak memory the budget's.
  void Expect(int64_t frames, int64_t frame_bytes);
};

// Reads `src` to its end: each frame into `sampler` and `cache`, and with
// `track` the camera offset of each (frame 0 at (0, 0); a background point
// at frame pixel p is at p + offset in frame 0's coordinates) appended to
// *offsets. Reports progress from 0 to `share`.
Status ScanClip(FrameSource& src, bool track, FrameSampler* sampler, FrameCache* cache,
                std::vector<Offset>* offsets, const ProgressFn& progress, double share);

// The largest extent of the offsets along x or y, frame pixels (with the
// origin: a fixed camera's is 0).
double MotionRange(const std::vector<Offset>& offsets);

// Progress, clamped to [0, 1]; nothing when no callback is given.
inline void ReportProgress(const ProgressFn& progress, double fraction, const char* label) {
  if (progress) progress(std::clamp(fraction, 0.0, 1.0), label);
}

// The fraction of `src` read after `done` frames (0.5 when its length is unknown).
inline double Fraction(const FrameSource& src, int done) {
  const int n = src.frame_count_hint();
  return n > 0 ? std::min(1.0, static_cast<double>(done) / n) : 0.5;
}

}  // namespace keyanim::internal
