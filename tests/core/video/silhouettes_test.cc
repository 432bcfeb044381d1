// ExtractSilhouettes end to end on synthetic image folders whose answer is
// known, the folder format round trip, and the bad-input errors.
#include "keyanim/video/silhouettes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "keyanim/video/frame_source.h"
#include "keyanim/video/segmentation.h"
#include "test_data.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;

double Texture(double x, double y) {
  return 128 + 45 * std::sin(0.21 * x + 0.05 * y + 0.3) + 35 * std::sin(0.07 * x + 0.17 * y) +
         30 * std::sin(0.13 * x - 0.11 * y + 2) + 20 * std::sin(0.31 * x + 0.23 * y + 0.7);
}

// Background texture seen from camera offset (ox, oy), with a red "animal"
// (an ellipse with semi-axes 24 x 10 around (cx, cy)) if `animal`.
Image Scene(int w, int h, double ox, double oy, bool animal, double cx, double cy) {
  Image im = Image::Zeros(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = std::clamp(Texture(x + ox, y + oy), 0.0, 255.0);
      const double ex = (x + 0.5 - cx) / 24, ey = (y + 0.5 - cy) / 10;
      const bool in = animal && ex * ex + ey * ey <= 1;
      im.at(x, y, 0) = in ? 20 : static_cast<uint8_t>(v * 0.7);
      im.at(x, y, 1) = in ? 30 : static_cast<uint8_t>(v * 0.8);
      im.at(x, y, 2) = in ? 230 : static_cast<uint8_t>(v * 0.9);
    }
  return im;
}

std::string Frame(const std::string& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04d.png", i);
  return (fs::path(dir) / name).string();
}

TEST(ExtractSilhouettes, FixedCameraWithBackgroundFile) {
  const std::string clip = testing::TempDir("sil_fixed");
  const std::string frames = clip + "/frames";
  fs::create_directories(frames);
  ASSERT_TRUE(WriteImage(clip + "/background.png", Scene(160, 90, 0, 0, false, 0, 0)).ok());
  for (int i = 0; i < 6; ++i)
    ASSERT_TRUE(WriteImage(Frame(frames, i), Scene(160, 90, 0, 0, true, 50 + 8 * i, 45)).ok());
  SilhouetteOptions o;
  std::vector<double> iou;
  o.on_mask = [&](int i, const Image& m) {
    const Image truth = Scene(160, 90, 0, 0, true, 50 + 8 * i, 45);
    Image t = Image::Zeros(160, 90, 1);
    for (int y = 0; y < 90; ++y)
      for (int x = 0; x < 160; ++x) t.at(x, y) = truth.at(x, y, 2) == 230 ? 255 : 0;
    iou.push_back(*MaskIoU(m, t));
    return Status::Ok();
  };
  Result<Silhouettes> s = ExtractSilhouettes(frames, o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->method, SilhouetteMethod::kBackground);
  EXPECT_EQ(fs::path(s->background).filename(), "background.png");
  ASSERT_EQ(s->size(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(iou[i], 0.97) << "frame " << i;
    EXPECT_NEAR(s->frames[i].centroid_x, 50 + 8 * i, 0.3);
    EXPECT_NEAR(s->frames[i].centroid_y, 45, 0.3);
    EXPECT_EQ(s->images[i].width, 96);
  }
  // The ellipse is 48 x 20: half extents 24 and 10, grown by 10 %, then
  // widened to 2:1 -> 52.8 x 26.4 source pixels.
  EXPECT_NEAR(s->crop_width, 52.8, 0.6);
  EXPECT_NEAR(s->crop_height, 26.4, 0.3);
}

TEST(ExtractSilhouettes, PanningCameraRecoversOffsetsAndMasks) {
  const std::string clip = testing::TempDir("sil_pan");
  const std::string frames = clip + "/frames";
  fs::create_directories(frames);
  const int n = 16;
  auto cam = [](int i) { return std::array<double, 2>{10.0 * i, 0.5 * std::sin(i)}; };
  for (int i = 0; i < n; ++i)  // the camera tracks the animal: it stays mid-frame
    ASSERT_TRUE(
        WriteImage(Frame(frames, i), Scene(320, 180, cam(i)[0], cam(i)[1], true, 160, 90)).ok());
  SilhouetteOptions o;
  Result<Silhouettes> s = ExtractSilhouettes(frames, o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->method, SilhouetteMethod::kPan);
  for (int i = 0; i < n; ++i) {
    // Frame-to-frame steps within 0.05 px (measured: 0.003 across, 0.008
    // down), and the chained offsets within 0.1 px after 15 frames (0.014).
    if (i > 0) {
      EXPECT_NEAR(s->frames[i].camera_x - s->frames[i - 1].camera_x, cam(i)[0] - cam(i - 1)[0],
                  0.05)
          << "frame " << i;
      EXPECT_NEAR(s->frames[i].camera_y - s->frames[i - 1].camera_y, cam(i)[1] - cam(i - 1)[1],
                  0.05)
          << "frame " << i;
    }
    EXPECT_NEAR(s->frames[i].camera_x, cam(i)[0], 0.1) << "frame " << i;
    EXPECT_NEAR(s->frames[i].camera_y, cam(i)[1], 0.1) << "frame " << i;
    EXPECT_NEAR(s->frames[i].centroid_x, 160, 0.5);
    EXPECT_NEAR(s->frames[i].area, M_PI * 24 * 10, 0.06 * M_PI * 240);
  }
}

TEST(ExtractSilhouettes, ColourClusteringFindsTheAnimal) {
  const std::string frames = testing::TempDir("sil_color") + "/frames";
  fs::create_directories(frames);
  // Three background colour bands and one animal colour.
  for (int i = 0; i < 3; ++i) {
    Image im = Image::Zeros(120, 80, 3);
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 120; ++x) {
        const int band = y < 30 ? 0 : y < 55 ? 1 : 2;
        const uint8_t bgr[3][3] = {{200, 150, 60}, {60, 160, 60}, {90, 170, 200}};
        const bool in = std::abs(x - 40 - 10 * i) < 15 && std::abs(y - 40) < 8;
        for (int c = 0; c < 3; ++c) im.at(x, y, c) = in ? (c == 2 ? 200 : 20) : bgr[band][c];
      }
    ASSERT_TRUE(WriteImage(Frame(frames, i), im).ok());
  }
  SilhouetteOptions o;
  o.method = SilhouetteMethod::kColor;
  Result<Silhouettes> s = ExtractSilhouettes(frames, o);
  ASSERT_TRUE(s.ok()) << s.status().message();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s->frames[i].area, 29 * 15) << "frame " << i;
    EXPECT_NEAR(s->frames[i].centroid_x, 40.5 + 10 * i, 0.01);
  }
}

TEST(Silhouettes, WriteReadRoundTrip) {
  Silhouettes s;
  s.source = "x.mp4", s.method = SilhouetteMethod::kPan, s.width = 8, s.height = 4;
  s.frame_width = 32, s.frame_height = 16, s.crop_width = 16, s.crop_height = 8;
  s.blur_sigma = 1.5;
  for (int i = 0; i < 3; ++i) {
    Image im = Image::Zeros(8, 4, 1);
    im.at(i, 1) = 200;
    s.images.push_back(im);
    s.frames.push_back({10.5 + i, 7.25, 3, 4, 10, 5, 40 + i, -2.5 * i, 0.125});
  }
  const std::string dir = testing::TempDir("sil_roundtrip") + "/out";
  ASSERT_TRUE(WriteSilhouettes(s, dir).ok());
  Result<Silhouettes> r = ReadSilhouettes(dir);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->size(), 3);
  EXPECT_EQ(r->method, SilhouetteMethod::kPan);
  EXPECT_EQ(r->images[2].data, s.images[2].data);
  EXPECT_DOUBLE_EQ(r->frames[2].centroid_x, 12.5);
  EXPECT_DOUBLE_EQ(r->frames[2].camera_x, -5.0);
  EXPECT_EQ(r->frames[1].area, 41);
  // No staging folder left behind.
  for (const auto& e : fs::directory_iterator(fs::path(dir).parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// A box corner written as a huge float (a damaged or hostile file) is refused
// with the file and the field named; converting it to int would be undefined.
TEST(Silhouettes, ReadRefusesAFloatWhereAnIntegerBelongs) {
  Silhouettes s;
  s.source = "x.mp4", s.method = SilhouetteMethod::kPan, s.width = 8, s.height = 4;
  s.frame_width = 32, s.frame_height = 16, s.crop_width = 16, s.crop_height = 8;
  Image im = Image::Zeros(8, 4, 1);
  im.at(1, 1) = 200;
  s.images.push_back(im);
  s.frames.push_back({1, 1, 3, 4, 10, 5, 40, 0, 0});
  const std::string dir = testing::TempDir("sil_float_box") + "/out";
  ASSERT_TRUE(WriteSilhouettes(s, dir).ok());
  const std::string json_path = dir + "/silhouettes.json";
  std::ifstream in(json_path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const size_t box = text.find("\"box\"");
  ASSERT_NE(box, std::string::npos);
  const size_t first = text.find('3', box);  // the box's x, 3
  text.replace(first, 1, "2.9e113");
  std::ofstream(json_path) << text;
  Result<Silhouettes> r = ReadSilhouettes(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(),
            json_path + ": field 'box' is 2.9e+113, not an integer");
}

TEST(Silhouettes, ValidateCatchesMismatchedSizes) {
  Silhouettes s;
  s.width = 8, s.height = 4;
  s.images.push_back(Image::Zeros(8, 5, 1));
  s.frames.resize(1);
  EXPECT_FALSE(s.Validate().ok());
}

TEST(SilhouetteOptions, RejectsBadValues) {
  SilhouetteOptions o;
  o.width = 0;
  EXPECT_EQ(o.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(ParseMethod("median").ok());
  EXPECT_EQ(*ParseMethod("pan"), SilhouetteMethod::kPan);
}

TEST(BadInput, MissingFileIsNamed) {
  Result<Silhouettes> s = ExtractSilhouettes("/nonexistent/clip.mp4", {});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kNotFound);
  EXPECT_NE(s.status().message().find("clip.mp4"), std::string::npos);
}

TEST(BadInput, CorruptVideoIsAnErrorNamingTheFile) {
  const std::string dir = testing::TempDir("sil_corrupt");
  const std::string real = testing::AssetsDir() + "/clips/horse_breed_gallop_plate/clip.mp4";
  std::ifstream in(real, std::ios::binary);
  std::string head(1000, '\0');
  in.read(&head[0], 1000);
  ASSERT_EQ(in.gcount(), 1000);
  std::ofstream(dir + "/broken.mp4", std::ios::binary) << head;
  Result<Silhouettes> s = ExtractSilhouettes(dir + "/broken.mp4", {});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("broken.mp4"), std::string::npos) << s.status().message();
}

TEST(BadInput, EmptyFolderHasNoFrames) {
  Result<Silhouettes> s = ExtractSilhouettes(testing::TempDir("sil_empty"), {});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("no frames"), std::string::npos) << s.status().message();
}

TEST(BadInput, BackgroundOnlyClipHasNoAnimal) {
  const std::string clip = testing::TempDir("sil_noanimal");
  fs::create_directories(clip + "/frames");
  const Image bg = Scene(160, 90, 0, 0, false, 0, 0);
  ASSERT_TRUE(WriteImage(clip + "/background.png", bg).ok());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(WriteImage(Frame(clip + "/frames", i), bg).ok());
  Result<Silhouettes> s = ExtractSilhouettes(clip + "/frames", {});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(s.status().message().find("0000.png"), std::string::npos) << s.status().message();
  EXPECT_NE(s.status().message().find("no animal"), std::string::npos);
}

TEST(BadInput, FramesOfDifferentSizes) {
  const std::string dir = testing::TempDir("sil_sizes");
  ASSERT_TRUE(WriteImage(Frame(dir, 0), Image::Zeros(20, 10, 3)).ok());
  ASSERT_TRUE(WriteImage(Frame(dir, 1), Image::Zeros(22, 10, 3)).ok());
  Result<std::unique_ptr<FrameSource>> src = FrameSource::Open(dir);
  ASSERT_TRUE(src.ok());
  Image f;
  ASSERT_TRUE((*src)->Next(&f).ok());
  Result<bool> second = (*src)->Next(&f);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.status().message().find("0001.png"), std::string::npos);
}

// Frames are decoded ahead on a second thread: an error several frames in
// still ends the job with the decoder's own message naming that frame.
TEST(BadInput, MidClipFrameOfAnotherSizeIsNamed) {
  const std::string clip = testing::TempDir("sil_midsize");
  fs::create_directories(clip + "/frames");
  ASSERT_TRUE(WriteImage(clip + "/background.png", Scene(160, 90, 0, 0, false, 0, 0)).ok());
  for (int i = 0; i < 24; ++i)
    ASSERT_TRUE(
        WriteImage(Frame(clip + "/frames", i),
                   i == 20 ? Image::Zeros(150, 90, 3) : Scene(160, 90, 0, 0, true, 40 + 3 * i, 45))
            .ok());
  Result<Silhouettes> s = ExtractSilhouettes(clip + "/frames", {});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(s.status().message().find("0020.png"), std::string::npos) << s.status().message();
}

// A clip too long for the frame cache is decoded a second time (the source
// rewinds under the decode-ahead): the same silhouettes as from the cache.
TEST(ExtractSilhouettes, SecondDecodeMatchesTheFrameCache) {
  const std::string frames = testing::TempDir("sil_redecode") + "/frames";
  fs::create_directories(frames);
  for (int i = 0; i < 20; ++i)
    ASSERT_TRUE(WriteImage(Frame(frames, i), Scene(160, 90, 0, 0, true, 30 + 5 * i, 45)).ok());
  SilhouetteOptions cached, again;
  again.frame_cache_bytes = 0;
  int masks = 0;
  again.on_mask = [&](int i, const Image&) {
    return i == masks++ ? Status::Ok() : Internal("order");
  };
  Result<Silhouettes> a = ExtractSilhouettes(frames, cached), b = ExtractSilhouettes(frames, again);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(masks, 20);
  ASSERT_EQ(a->size(), 20);
  ASSERT_EQ(b->size(), 20);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(a->images[i].data, b->images[i].data) << "frame " << i;
    EXPECT_EQ(a->frames[i].area, b->frames[i].area) << "frame " << i;
  }
}

TEST(ExtractSilhouettes, SameResultOnAnyNumberOfThreads) {
  // The bundled plate (fixed camera, noise floor) and a synthetic pan with
  // 40 frames (more than two batches of 16), on 1, 2 and 3 lanes: every
  // silhouette, measurement and camera offset identical, masks in order.
  const std::string pan = testing::TempDir("sil_threads") + "/frames";
  fs::create_directories(pan);
  for (int i = 0; i < 40; ++i)
    ASSERT_TRUE(WriteImage(Frame(pan, i), Scene(160, 90, 3.0 * i, 0.5 * i, true, 80, 45)).ok());
  for (const std::string& input :
       {testing::AssetsDir() + "/clips/horse_breed_gallop_plate/clip.mp4", pan}) {
    std::vector<Silhouettes> runs;
    for (int threads : {1, 2, 3}) {
      SilhouetteOptions o;
      o.num_threads = threads;
      int next = 0;
      o.on_mask = [&](int i, const Image&) {
        return i == next++ ? Status::Ok() : Internal("mask " + std::to_string(i) + " out of order");
      };
      Result<Silhouettes> s = ExtractSilhouettes(input, o);
      ASSERT_TRUE(s.ok()) << input << ": " << s.status().message();
      EXPECT_EQ(next, s->size());
      runs.push_back(std::move(*s));
    }
    for (size_t r = 1; r < runs.size(); ++r) {
      ASSERT_EQ(runs[r].size(), runs[0].size());
      EXPECT_EQ(runs[r].method, runs[0].method);
      for (int i = 0; i < runs[0].size(); ++i) {
        EXPECT_EQ(runs[r].images[i].data, runs[0].images[i].data) << input << " frame " << i;
        EXPECT_EQ(runs[r].frames[i].area, runs[0].frames[i].area);
        EXPECT_EQ(runs[r].frames[i].camera_x, runs[0].frames[i].camera_x);
      }
    }
  }
}

TEST(FrameSource, StreamsTheBundledClipAndRewinds) {
  const std::string path = testing::AssetsDir() + "/clips/horse_breed_gallop_plate/clip.mp4";
  Result<std::unique_ptr<FrameSource>> src = FrameSource::Open(path);
  ASSERT_TRUE(src.ok()) << src.status().message();
  FrameSource& s = **src;
  EXPECT_EQ(s.width(), 320);
  EXPECT_EQ(s.height(), 180);
  Image f;
  int n = 0;
  while (*s.Next(&f)) ++n;
  EXPECT_EQ(n, 12);
  ASSERT_TRUE(s.Rewind().ok());
  ASSERT_TRUE(*s.Next(&f));
  EXPECT_EQ(s.position(), 1);
  EXPECT_EQ(f.channels, 3);
}

}  // namespace
}  // namespace keyanim
