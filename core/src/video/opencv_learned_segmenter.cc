#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "grabcut.h"
#include "opencv_image.h"
#include "segmenters.h"

namespace keyanim::internal {

namespace {

constexpr int kSearchSize = 1024;
constexpr double kMinThreshold = 42, kMaxThreshold = 128;

// The model's input for a w x h region: the longer side `size`, the shorter
// in proportion, both rounded to multiples of 64 (the graph's coarsest
// level is 1/64 of its input).
cv::Size InputSize(int w, int h, int size) {
  auto round64 = [](double v) { return std::max(64, static_cast<int>(std::lround(v / 64)) * 64); };
  return w >= h ? cv::Size(size, round64(static_cast<double>(size) * h / w))
                : cv::Size(round64(static_cast<double>(size) * w / h), size);
}

// The model where nothing is known yet (the prompt's frame, or frame 0),
// GrabCut afterwards. The model finds the animal, or sharpens the user's
// box, once; following it is the kept colours' job: saliency frame by frame
// loses a weakly salient animal (the DAVIS dog: 0.3-0.5 of the range) in one
// frame and takes a brighter object in the next, and costs 1-6 s a frame.
class LearnedProposer : public MaskProposer {
 public:
  LearnedProposer(std::string model_path, int threads, SaliencyCache cache, int size)
      : model_path_(std::move(model_path)),
        threads_(threads),
        cache_(std::move(cache)),
        size_(size) {}

  Result<Image> Propose(const Image& frame, int index, const Region& region,
                        const ProposalContext& context) override {
    if (context.prior) return GrabCutFromPrior(frame, region, context, AnimalModel::kKeptColours);
    // A point says which animal but not its extent, which is what the map
    // would sharpen: GrabCut alone.
    const SilhouettePrompt* prompt = context.prompt;
    if (prompt && prompt->kind == SilhouettePrompt::Kind::kPoint)
      return GrabCutFromPrompt(frame, region, *prompt, nullptr);
    // With nothing to go on the model sees the whole frame, and only at its
    // training size does it find a small or camouflaged animal there (goat
    // frame 0: nothing above half range at 512, the goat at 1024).
    KEYANIM_ASSIGN_OR_RETURN(Image map, Saliency(frame, index, region, prompt ? size_ : kSearchSize));
    if (prompt) return GrabCutFromPrompt(frame, region, *prompt, &map);
    Image out = Image::Zeros(frame.width, frame.height, 1);
    // The map's two modes split by Otsu's threshold, kept between a sixth and
    // half the range: min-max normalisation puts a few confident pixels (an
    // eye, a paw) at the top and the body of a less salient animal below half.
    cv::Mat fg;
    const double t = std::clamp(cv::threshold(View(map), fg, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU),
                                kMinThreshold, kMaxThreshold);
    fg = View(map) >= t;
    fg.copyTo(View(out)(cv::Rect(region.x, region.y, region.width, region.height)));
    return out;
  }

 private:
  // The region's saliency, region-sized, from the cache or the model.
  Result<Image> Saliency(const Image& frame, int index, const Region& region, int size) {
    const cv::Size in = InputSize(region.width, region.height, size);
    const SaliencyKey key{index,         region.x, region.y, region.width,
                          region.height, in.width, in.height};
    const cv::Rect r(region.x, region.y, region.width, region.height);
    std::optional<Image> map = cache_.Find(key);
    if (!map) {
      const Image crop = FromMat(View(frame)(r));
      // Loaded on the first map the cache lacks: a cached run needs no model.
      if (!model_) {
        KEYANIM_ASSIGN_OR_RETURN(model_, SaliencyModel::Load(model_path_, threads_));
      }
      KEYANIM_ASSIGN_OR_RETURN(Image m, model_->Run(crop, in.width, in.height));
      cache_.Store(key, m);
      map = std::move(m);
    }
    cv::Mat up;
    cv::resize(View(*map), up, r.size(), 0, 0, cv::INTER_LINEAR);
    return FromMat(up);
  }

  std::string model_path_;
  int threads_;
  std::unique_ptr<SaliencyModel> model_;
  SaliencyCache cache_;
  int size_;
};

}  // namespace

std::unique_ptr<MaskProposer> MakeLearnedProposer(const std::string& model_path, int threads,
                                                     SaliencyCache cache, int size) {
  return std::make_unique<LearnedProposer>(model_path, threads, std::move(cache), size);
}

}  // namespace keyanim::internal
