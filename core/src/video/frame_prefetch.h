// Private to core/src/video: decode-ahead over a FrameSource. A producer
// thread decodes the next frames into a bounded queue while the caller works
// on the current one, so on two cores a pass over the clip costs about
// max(decode, processing) instead of their sum. Memory is bounded by the
// queue's capacity (plus as many recycled buffers), whatever the clip's length.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "keyanim/video/frame_source.h"

namespace keyanim::internal {

// A FrameSource that reads `inner` ahead on its own thread. It returns the
// same frames, in the same order, and the same end-of-clip and errors (the
// inner source's Status, unchanged) as `inner` would, at the same frame.
// After an error or the end, Next keeps returning it. `inner` must outlive
// this object and must not be used directly while it exists. The thread
// starts at Start() or the first Next(); Rewind() and the destructor stop it
// (waiting for at most the frame being decoded). Not for use by two callers
// at once.
class PrefetchSource : public FrameSource {
 public:
  explicit PrefetchSource(FrameSource& inner, int capacity = 4);
  ~PrefetchSource() override;
  PrefetchSource(const PrefetchSource&) = delete;
  PrefetchSource& operator=(const PrefetchSource&) = delete;

  // Starts decoding ahead now, so that the first frames are ready while the
  // caller prepares (reads a background, say). A no-op once started.
  void Start();
  // `*frame`'s old buffer is recycled for a later decode.
  Result<bool> Next(Image* frame) override;
  Status Rewind() override;

  int width() const override { return inner_.width(); }
  int height() const override { return inner_.height(); }
  int frame_count_hint() const override { return inner_.frame_count_hint(); }
  int position() const override { return position_; }
  const std::string& path() const override { return inner_.path(); }
  std::string FrameName(int index) const override { return inner_.FrameName(index); }

 private:
  struct Slot {
    Status status;     // not ok: the inner source's error (terminal)
    bool got = false;  // false with an ok status: the end of the clip (terminal)
    Image image;
  };
  void Run();
  void Stop();
  void StartLocked();  // mu_ held

  FrameSource& inner_;
  const size_t capacity_;
  std::mutex mu_;
  std::condition_variable filled_, drained_;  // queue gained / lost an entry (or stop)
  std::deque<Slot> queue_;    // guarded by mu_; ends with a terminal slot once finished
  std::vector<Image> spare_;  // guarded by mu_; buffers handed back by Next
  bool stop_ = false;         // guarded by mu_
  bool finished_ = false;     // guarded by mu_: a terminal slot was queued
  std::thread thread_;
  int position_ = 0;
};

}  // namespace keyanim::internal
