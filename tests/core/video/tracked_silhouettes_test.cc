// The tracked methods on a real clip (DAVIS 2016, ../shared/data/real): a
// box prompt on frame 0 taken from the truth mask's bounding box, then the
// track alone. Run on the clip's first 12 frames to keep the test short.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "keyanim/video/mask_import.h"
#include "video/saliency_model.h"
#include "keyanim/video/segmentation.h"
#include "keyanim/video/silhouettes.h"
#include "test_data.h"

namespace keyanim {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 12;

// The first kFrames frames of a real clip as an image folder; "" when absent.
std::string FirstFrames(const std::string& clip) {
  const std::string src = testing::DataPath("real/" + clip + "/frames");
  const std::string dst = testing::TempDir(clip) + "/frames";
  fs::create_directories(dst);
  char name[32];
  for (int i = 0; i < kFrames; ++i) {
    std::snprintf(name, sizeof(name), "/%04d.jpg", i);
    fs::copy_file(src + name, dst + name);
  }
  return dst;
}

SilhouettePrompt BoxOfTruth(const std::string& clip) {
  const Image truth = *ReadMask(MaskFileName(testing::DataPath("real/" + clip + "/masks"), 0));
  const MaskMoments m = ComputeMaskMoments(truth);
  return {SilhouettePrompt::Kind::kBox, m.box_x, m.box_y, m.box_width, m.box_height, 0};
}

// Mean IoU against the truth, and the smallest frame's.
struct Score {
  double mean = 0, worst = 1;
  int frames = 0;
};

Result<Score> ScoreRun(const std::string& clip, SilhouetteOptions o, std::vector<Image>* masks) {
  Score s;
  const std::string truth = testing::DataPath("real/" + clip + "/masks");
  o.on_mask = [&](int i, const Image& mask) -> Status {
    KEYANIM_ASSIGN_OR_RETURN(Image t, ReadMask(MaskFileName(truth, i)));
    KEYANIM_ASSIGN_OR_RETURN(double v, MaskIoU(mask, t));
    s.mean += v / kFrames, s.worst = std::min(s.worst, v), ++s.frames;
    if (masks) masks->push_back(mask);
    return Status::Ok();
  };
  KEYANIM_ASSIGN_OR_RETURN(Silhouettes sil, ExtractSilhouettes(FirstFrames(clip), o));
  (void)sil;
  return s;
}

bool HaveModel() { return static_cast<bool>(std::ifstream(DefaultSaliencyModelPath())); }

TEST(TrackedSilhouettes, GrabCutFollowsTheBoxOnARealClip) {
  KEYANIM_REQUIRE_DATA("real/davis_dog/frames/0000.jpg");
  SilhouetteOptions o;
  o.method = SilhouetteMethod::kGrabCut;
  o.prompt = BoxOfTruth("davis_dog");
  Result<Score> s = ScoreRun("davis_dog", o, nullptr);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->frames, kFrames);
  // Published classic (non-learned) methods on DAVIS 2016: 0.42-0.60 over
  // its 50 clips; a brown dog on dry grass, well apart from its background
  // in colour, is an easy one for GrabCut: the track must hold it there.
  // (Measured on these 12 frames: mean 0.80, worst 0.74.)
  EXPECT_GE(s->mean, 0.72);
  EXPECT_GE(s->worst, 0.6);
}

TEST(TrackedSilhouettes, LearnedSeedKeepsTheTreesOutOfTheHorse) {
  KEYANIM_REQUIRE_DATA("real/davis_horsejump-high/frames/0000.jpg");
  if (!HaveModel()) GTEST_SKIP() << DefaultSaliencyModelPath() << " absent: run scripts/setup_learned.sh";
  SilhouetteOptions o;
  o.prompt = BoxOfTruth("davis_horsejump-high");
  o.saliency_cache = false;
  o.method = SilhouetteMethod::kGrabCut;
  Result<Score> alone = ScoreRun("davis_horsejump-high", o, nullptr);
  o.method = SilhouetteMethod::kLearned;
  Result<Score> learned = ScoreRun("davis_horsejump-high", o, nullptr);
  ASSERT_TRUE(alone.ok() && learned.ok());
  // The rider's box holds a dark tree line that GrabCut's colour models take
  // for the horse; the model's map marks it not salient. With it the horse
  // and rider are found about as well as GrabCut finds the easy dog.
  // (Measured on these 12 frames: 0.71 with the model, 0.39 without.)
  EXPECT_GE(learned->mean, 0.65);
  EXPECT_GE(learned->mean, alone->mean + 0.1);
}

TEST(TrackedSilhouettes, LearnedFollowsTheBoxAndCachesItsMaps) {
  KEYANIM_REQUIRE_DATA("real/davis_dog/frames/0000.jpg");
  if (!HaveModel()) GTEST_SKIP() << DefaultSaliencyModelPath() << " absent: run scripts/setup_learned.sh";
  SilhouetteOptions o;
  o.method = SilhouetteMethod::kLearned;
  o.prompt = BoxOfTruth("davis_dog");
  o.saliency_cache_dir = testing::TempDir("cache");
  std::vector<Image> first, second;
  Result<Score> s = ScoreRun("davis_dog", o, &first);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->frames, kFrames);
  // The model barely sees this dog (without a prompt it takes something
  // else: IoU 0.06), so its map must not undo the box: as GrabCut alone.
  EXPECT_GE(s->mean, 0.72);
  // The model runs on the prompt's frame only; the second run reads that map
  // from the cache and gives the same masks.
  int cached = 0;
  for (const auto& e : fs::recursive_directory_iterator(o.saliency_cache_dir))
    cached += e.is_regular_file();
  EXPECT_EQ(cached, 1);
  ASSERT_TRUE(ScoreRun("davis_dog", o, &second).ok());
  ASSERT_EQ(second.size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(second[i].data, first[i].data) << i;
}

TEST(TrackedSilhouettes, GrabCutNeedsAPrompt) {
  KEYANIM_REQUIRE_DATA("real/davis_dog/frames/0000.jpg");
  SilhouetteOptions o;
  o.method = SilhouetteMethod::kGrabCut;
  Result<Silhouettes> s = ExtractSilhouettes(FirstFrames("davis_dog"), o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), "method grabcut needs a prompt (--box X,Y,W,H or --point X,Y)");
}

TEST(TrackedSilhouettes, PromptOutsideTheFrameIsRejected) {
  KEYANIM_REQUIRE_DATA("real/davis_dog/frames/0000.jpg");
  SilhouetteOptions o;
  o.method = SilhouetteMethod::kGrabCut;
  o.prompt = {SilhouettePrompt::Kind::kBox, 800, 400, 100, 100, 0};
  const std::string clip = FirstFrames("davis_dog");
  Result<Silhouettes> s = ExtractSilhouettes(clip, o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(),
            clip + ": prompt box 800,400,100,100 is not inside the 854x480 frame");
  o.prompt = {SilhouettePrompt::Kind::kPoint, 10, 10, 0, 0, kFrames};
  s = ExtractSilhouettes(clip, o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), clip + ": prompt frame 12 is not in the clip (12 frames)");
  // The subtraction methods keep the largest moving region on their own: a
  // prompt there is refused, not ignored.
  o.method = SilhouetteMethod::kPan;
  s = ExtractSilhouettes(clip, o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(),
            "silhouette options: a prompt (box or point) is for the methods auto, grabcut and "
            "learned; method pan does not use one");
}

}  // namespace
}  // namespace keyanim
