// The decode-ahead source behind every extraction pass (frame_prefetch.h):
// the same frames, end and errors as its inner source, in order, however the
// caller and the producer thread interleave.
#include "video/frame_prefetch.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

namespace keyanim::internal {
namespace {

// n frames whose first byte is their index; frame `bad` (if >= 0) is an
// error; `delay_us` of "decoding" per frame.
class FakeSource : public FrameSource {
 public:
  FakeSource(int n, int bad, int delay_us) : n_(n), bad_(bad), delay_us_(delay_us) {}
  Result<bool> Next(Image* frame) override {
    if (delay_us_) std::this_thread::sleep_for(std::chrono::microseconds(delay_us_));
    if (pos_ == bad_) return DataLoss(FrameName(pos_) + ": corrupt");
    if (pos_ >= n_) return false;
    *frame = Image::Zeros(4, 2, 3);
    frame->data[0] = static_cast<uint8_t>(pos_++);
    return true;
  }
  Status Rewind() override {
    pos_ = 0;
    ++rewinds;
    return Status::Ok();
  }
  int width() const override { return 4; }
  int height() const override { return 2; }
  int frame_count_hint() const override { return n_; }
  int position() const override { return pos_; }
  const std::string& path() const override { return path_; }
  std::string FrameName(int index) const override {
    return "fake.mp4 frame " + std::to_string(index);
  }
  int rewinds = 0;

 private:
  int n_, bad_, delay_us_, pos_ = 0;
  std::string path_ = "fake.mp4";
};

// Reads every frame; returns their first bytes, and the final status.
std::vector<int> ReadAll(FrameSource& src, Status* end, int consumer_delay_us = 0) {
  std::vector<int> got;
  Image f;
  for (;;) {
    Result<bool> r = src.Next(&f);
    if (!r.ok()) return *end = r.status(), got;
    if (!*r) return *end = Status::Ok(), got;
    got.push_back(f.data[0]);
    if (consumer_delay_us)
      std::this_thread::sleep_for(std::chrono::microseconds(consumer_delay_us));
  }
}

std::vector<int> Range(int n) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

TEST(PrefetchSource, SameFramesInOrderWhicheverSideIsSlower) {
  for (auto [producer_us, consumer_us] : {std::pair{0, 0}, {300, 0}, {0, 300}}) {
    FakeSource inner(40, -1, producer_us);
    PrefetchSource p(inner, 4);
    Status end;
    EXPECT_EQ(ReadAll(p, &end, consumer_us), Range(40));
    EXPECT_TRUE(end.ok());
    EXPECT_EQ(p.position(), 40);
    Image f;
    EXPECT_FALSE(*p.Next(&f)) << "the end stays the end";
  }
}

TEST(PrefetchSource, AnErrorArrivesAtItsFrameAndStays) {
  FakeSource inner(40, 7, 0);
  PrefetchSource p(inner, 4);
  Status end;
  EXPECT_EQ(ReadAll(p, &end), Range(7));
  EXPECT_EQ(end.message(), "fake.mp4 frame 7: corrupt");
  Image f;
  EXPECT_EQ(p.Next(&f).status().message(), "fake.mp4 frame 7: corrupt");
}

TEST(PrefetchSource, RewindMidClipStartsOverAndStartIsHarmless) {
  FakeSource inner(30, -1, 50);
  PrefetchSource p(inner, 4);
  p.Start();
  p.Start();
  Image f;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(*p.Next(&f));
  ASSERT_TRUE(p.Rewind().ok());
  EXPECT_EQ(inner.rewinds, 1);
  Status end;
  EXPECT_EQ(ReadAll(p, &end), Range(30));
}

TEST(PrefetchSource, DestroyedMidClipWithoutReading) {
  FakeSource inner(1000, -1, 10);
  {
    PrefetchSource p(inner, 4);
    p.Start();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }  // joins the producer, which stops after at most the frame it decodes
  EXPECT_LE(inner.position(), 6);
}

}  // namespace
}  // namespace keyanim::internal
