// `keyanim run` reports the frames to check and the next key (app/next_key.h):
// the same as `keyanim keys --suggest` gives for the run's model and keys, for
// the weights the run predicts with. On the bundled 12-frame sample.
#include <gtest/gtest.h>

#include <algorithm>

#include "keyanim/app/key_selection.h"
#include "keyanim/app/run.h"
#include "test_data.h"

namespace keyanim::app {
namespace {

TEST(RunFramesToCheck, AgreeWithKeysSuggest) {
  for (WeightSource source : {WeightSource::kKeyModel, WeightSource::kPhase}) {
    const std::string a = testing::AssetsDir();
    RunOptions o;
    o.video = a + "/clips/horse_breed_gallop_plate/clip.mp4";
    o.rig = a + "/rigs/horse_breed/horse_breed.glb";
    o.out_dir = testing::TempDir(source == WeightSource::kPhase ? "phase" : "key_model") + "/run";
    o.fit.estimator = source;
    Result<RunResult> r = RunRun(o);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_EQ(r->frames_to_check.size(), 5u);
    for (int f : r->frames_to_check)
      EXPECT_EQ(std::count(r->keys.begin(), r->keys.end(), f), 0) << "a key to check: " << f;

    KeysOptions k;
    k.model = o.out_dir + "/model.json";
    k.suggest = true;
    k.current = r->keys;
    k.estimator = source;
    Result<KeysResult> s = RunKeys(k);
    ASSERT_TRUE(s.ok()) << s.status().message();
    EXPECT_EQ(r->suggested_key, s->suggested);
    ASSERT_EQ(s->frame_residual.size(), 12);
    for (size_t i = 1; i < r->frames_to_check.size(); ++i)
      EXPECT_GE(s->frame_residual[r->frames_to_check[i - 1]],
                s->frame_residual[r->frames_to_check[i]]);
    const double fifth = s->frame_residual[r->frames_to_check.back()];
    for (int f = 0; f < 12; ++f) {
      if (std::count(r->frames_to_check.begin(), r->frames_to_check.end(), f) == 0) {
        EXPECT_LE(s->frame_residual[f], fifth) << f;
      }
    }
    const std::string text = r->messages.Text(false);
    EXPECT_NE(text.find(std::string("frames to check (") +
                        (source == WeightSource::kPhase ? "phase" : "affine key model") +
                        " weights, largest silhouette residual): {"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("one more key would help most at frame " + std::to_string(s->suggested) +
                        " (keyanim keys --suggest)"),
              std::string::npos)
        << text;
  }
}

}  // namespace
}  // namespace keyanim::app
