#include "frame_prefetch.h"

#include <exception>
#include <string>
#include <utility>

namespace keyanim::internal {

PrefetchSource::PrefetchSource(FrameSource& inner, int capacity)
    : inner_(inner),
      capacity_(static_cast<size_t>(capacity < 1 ? 1 : capacity)),
      position_(inner.position()) {}

PrefetchSource::~PrefetchSource() { Stop(); }

void PrefetchSource::Run() {
  for (;;) {
    Image image;
    {
      std::unique_lock<std::mutex> lock(mu_);
      drained_.wait(lock, [&] { return stop_ || queue_.size() < capacity_; });
      if (stop_) return;
      if (!spare_.empty()) image = std::move(spare_.back()), spare_.pop_back();
    }
    Slot slot;
    try {
      Result<bool> got = inner_.Next(&image);
      if (got.ok())
        slot.got = *got;
      else
        slot.status = got.status();
    } catch (const std::exception& e) {
      slot.status =
          Internal(inner_.FrameName(inner_.position()) + ": decoding failed: " + e.what());
    }
    const bool terminal = !slot.status.ok() || !slot.got;
    if (!terminal) slot.image = std::move(image);
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back(std::move(slot));
    filled_.notify_one();
    if (terminal) {
      finished_ = true;
      return;
    }
  }
}

void PrefetchSource::StartLocked() {
  if (thread_.joinable() || finished_) return;
  stop_ = false;
  thread_ = std::thread([this] { Run(); });
}

void PrefetchSource::Start() {
  std::lock_guard<std::mutex> lock(mu_);
  StartLocked();
}

Result<bool> PrefetchSource::Next(Image* frame) {
  std::unique_lock<std::mutex> lock(mu_);
  StartLocked();
  filled_.wait(lock, [&] { return !queue_.empty(); });
  Slot& front = queue_.front();
  if (!front.status.ok()) return front.status;  // left queued: returned again
  if (!front.got) return false;
  std::swap(*frame, front.image);
  if (spare_.size() < capacity_) spare_.push_back(std::move(front.image));
  queue_.pop_front();
  drained_.notify_one();
  ++position_;
  return true;
}

void PrefetchSource::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    drained_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mu_);
  queue_.clear();
  finished_ = false;
  stop_ = false;
}

Status PrefetchSource::Rewind() {
  Stop();
  KEYANIM_RETURN_IF_ERROR(inner_.Rewind());
  position_ = inner_.position();
  return Status::Ok();
}

}  // namespace keyanim::internal
