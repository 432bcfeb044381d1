// A long clip made by looping a short one's frames gives, frame for frame,
// the short clip's silhouettes and measurements: what is kept per frame until
// the crop (run-length masks) and the streaming passes lose nothing, and a
// clip's length changes no frame's result. Fixed camera with a given
// background, the method whose per-frame answer does not depend on which
// frames the clip holds.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "keyanim/video/frame_source.h"
#include "keyanim/video/silhouettes.h"
#include "synthetic_images.h"
#include "test_data.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;

std::string FramePath(const std::string& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04d.png", i);
  return (fs::path(dir) / name).string();
}

// Writes `frames` looped to `count` frames as DIR/frames/%04d.png, and
// `background` as DIR/background.png; returns DIR/frames.
std::string WriteLoopedClip(const std::string& dir, const std::vector<Image>& frames, int count,
                            const Image& background) {
  const std::string folder = dir + "/frames";
  fs::create_directories(folder);
  EXPECT_TRUE(WriteImage(dir + "/background.png", background).ok());
  for (int i = 0; i < count; ++i)
    EXPECT_TRUE(WriteImage(FramePath(folder, i), frames[i % frames.size()]).ok());
  return folder;
}

// long's frame i is short's frame i mod short.size(), exactly.
void ExpectLoopOf(const Silhouettes& shrt, const Silhouettes& lng) {
  ASSERT_GT(shrt.size(), 0);
  EXPECT_EQ(lng.method, shrt.method);
  EXPECT_EQ(lng.crop_width, shrt.crop_width);
  EXPECT_EQ(lng.crop_height, shrt.crop_height);
  for (int i = 0; i < lng.size(); ++i) {
    const int k = i % shrt.size();
    ASSERT_EQ(lng.images[i].data, shrt.images[k].data) << "frame " << i;
    const SilhouetteFrame &a = lng.frames[i], &b = shrt.frames[k];
    EXPECT_EQ(a.area, b.area) << "frame " << i;
    EXPECT_EQ(a.centroid_x, b.centroid_x) << "frame " << i;
    EXPECT_EQ(a.centroid_y, b.centroid_y) << "frame " << i;
    EXPECT_EQ(a.box_x, b.box_x) << "frame " << i;
    EXPECT_EQ(a.box_width, b.box_width) << "frame " << i;
    EXPECT_EQ(a.box_height, b.box_height) << "frame " << i;
  }
}

// An animal (a dark ellipse) moving over a texture, 8 frames.
std::vector<Image> SyntheticFrames(int w, int h) {
  std::vector<Image> frames;
  for (int i = 0; i < 8; ++i) {
    Image f = testing::TextureImage(w, h, 0, 0);
    const double cx = 40 + 9 * i, cy = 45 + 3 * (i % 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5 - cx) / (20 + i), v = (y + 0.5 - cy) / 9;
        if (u * u + v * v <= 1) f.at(x, y, 0) = 10, f.at(x, y, 1) = 20, f.at(x, y, 2) = 220;
      }
    frames.push_back(f);
  }
  return frames;
}

TEST(LongClip, LoopedSyntheticClipRepeatsTheShortClip) {
  const std::vector<Image> frames = SyntheticFrames(160, 90);
  const Image background = testing::TextureImage(160, 90, 0, 0);
  const std::string root = testing::TempDir("loop");
  const std::string shrt = WriteLoopedClip(root + "/short", frames, 8, background);
  const std::string lng = WriteLoopedClip(root + "/long", frames, 5 * 8 + 3, background);
  const Result<Silhouettes> a = ExtractSilhouettes(shrt, {});
  const Result<Silhouettes> b = ExtractSilhouettes(lng, {});
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(a->method, SilhouetteMethod::kBackground);
  EXPECT_EQ(b->size(), 43);
  ExpectLoopOf(*a, *b);
}

// A clip longer than the frame cache (here made so by a tiny budget) is
// decoded twice instead of cached: the same result, frame for frame.
TEST(LongClip, ClipBeyondTheFrameCacheGivesTheCachedResult) {
  const std::vector<Image> frames = SyntheticFrames(160, 90);
  const std::string root = testing::TempDir("uncached");
  const std::string dir = root + "/frames";
  fs::create_directories(dir);
  for (int i = 0; i < 24; ++i) ASSERT_TRUE(WriteImage(FramePath(dir, i), frames[i % 8]).ok());
  // The median path, which is the one that caches: auto would take the slow
  // ellipse (it covers its middle pixels in over half the frames) for an
  // animal that stays in place.
  SilhouetteOptions cached, uncached;
  cached.method = uncached.method = SilhouetteMethod::kBackground;
  uncached.frame_cache_bytes = 23 * 160 * 90 * 3;  // one frame short
  const Result<Silhouettes> a = ExtractSilhouettes(dir, cached);
  const Result<Silhouettes> b = ExtractSilhouettes(dir, uncached);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(a->method, SilhouetteMethod::kBackground);  // the median of the clip
  EXPECT_EQ(a->background, "");
  ASSERT_EQ(b->size(), 24);
  ExpectLoopOf(*a, *b);  // same length: frame i against frame i
}

TEST(LongClip, LoopedSharedClipRepeatsTheShortClip) {
  KEYANIM_REQUIRE_DATA("clips/horse_breed_gallop_static/clip.mp4");
  const std::string clip = testing::DataPath("clips/horse_breed_gallop_static");
  Result<std::unique_ptr<FrameSource>> src = FrameSource::Open(clip + "/clip.mp4");
  ASSERT_TRUE(src.ok()) << src.status().message();
  std::vector<Image> frames;
  for (Image f; *(*src)->Next(&f);) frames.push_back(f);
  ASSERT_EQ(frames.size(), 90u);
  const Result<Image> background = ReadImage(clip + "/background.png", 3);
  ASSERT_TRUE(background.ok()) << background.status().message();
  const std::string root = testing::TempDir("loop");
  const std::string shrt = WriteLoopedClip(root + "/short", frames, 90, *background);
  // Three loops and a part: more frames than one batch of the second pass
  // holds, and a loop that ends mid-batch.
  const std::string lng = WriteLoopedClip(root + "/long", frames, 3 * 90 + 41, *background);
  SilhouetteOptions o;
  o.num_threads = 2;
  const Result<Silhouettes> a = ExtractSilhouettes(shrt, o);
  const Result<Silhouettes> b = ExtractSilhouettes(lng, o);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(b->size(), 311);
  ExpectLoopOf(*a, *b);
}

}  // namespace
}  // namespace keyanim
