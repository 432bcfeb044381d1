// The first pass over a clip (scan_pass.h).
#include "video/scan_pass.h"

#include <utility>

#include "video/background/translation_tracker.h"

namespace keyanim::internal {

void FrameSampler::Add(int index, const SharedFrame& frame) {
  if (index % stride_ != 0) return;
  frames_.push_back(frame), indices_.push_back(index);
  if (static_cast<int>(frames_.size()) < 2 * n_) return;
  size_t keep = 0;
  for (size_t i = 0; i < frames_.size(); i += 2, ++keep) {
    if (keep != i) frames_[keep] = std::move(frames_[i]);  // no self-move
    indices_[keep] = indices_[i];
  }
  frames_.resize(keep), indices_.resize(keep);
  stride_ *= 2;
}

std::vector<const Image*> FrameSampler::Frames() const {
  std::vector<const Image*> out;
  for (const SharedFrame& f : frames_) out.push_back(f.get());
  return out;
}

void FrameCache::Add(const SharedFrame& f) {
  if (!complete) return;
  bytes += static_cast<int64_t>(f->data.size());
  if (bytes > budget) {
    complete = false;
    frames.clear();
    frames.shrink_to_fit();
    return;
  }
  frames.push_back(f);
}

void FrameCache::Expect(int64_t frames, int64_t frame_bytes) {
  if (frames > 0 && frame_bytes > 0 && frames > (budget - bytes) / frame_bytes) {
    complete = false;
    this->frames.clear();
    this->frames.shrink_to_fit();
  }
}

Status ScanClip(FrameSource& src, bool track, FrameSampler* sampler, FrameCache* cache,
                std::vector<Offset>* offsets, const ProgressFn& progress, double share) {
  Image frame;
  Offset camera{0, 0};
  TranslationTracker tracker;
  for (int i = 0;; ++i) {
    KEYANIM_ASSIGN_OR_RETURN(bool got, src.Next(&frame));
    if (!got) break;
    // Moved, not copied: the decoder fills a fresh buffer next time.
    const SharedFrame shared = std::make_shared<const Image>(std::move(frame));
    if (track) {
      KEYANIM_ASSIGN_OR_RETURN(Translation t, tracker.Next(*shared));
      // Background content moved by t: the frame origin moved by -t.
      camera = {camera[0] - t.dx, camera[1] - t.dy};
      offsets->push_back(camera);
    }
    sampler->Add(i, shared);
    cache->Add(shared);
    ReportProgress(progress, share * Fraction(src, i + 1), "silhouettes: scanning");
  }
  return Status::Ok();
}

double MotionRange(const std::vector<Offset>& offsets) {
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  for (const Offset& o : offsets)
    for (int c = 0; c < 2; ++c) lo[c] = std::min(lo[c], o[c]), hi[c] = std::max(hi[c], o[c]);
  return std::max(hi[0] - lo[0], hi[1] - lo[1]);
}

}  // namespace keyanim::internal
