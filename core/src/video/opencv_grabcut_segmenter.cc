// The classic path, no model: GrabCut in the region around the animal,
// seeded by the prompt on its frame and by where the animal was afterwards.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "grabcut.h"
#include "opencv_image.h"
#include "segmenters.h"

namespace keyanim::internal {

namespace {

constexpr int kMaxSide = 400;   // GrabCut's cost grows with the pixels it sees
constexpr int kIterations = 4;  // the colour models settle in 3 to 5
// The seed's bands, as fractions of the prior's larger side: sure animal
// this far inside it, sure background this far outside it.
constexpr double kInside = 0.06, kOutside = 0.08;
// A point prompt stands for a box of this fraction of the frame's height.
constexpr double kPointBox = 0.4;
// Saliency in a box prompt: used when this share of the box is salient
// (above kSalient), and then the box's pixels below kNotSalient are seeded
// as probably background. Outside the share, the model has taken something
// else or the whole box, and the box alone is the better seed.
constexpr double kMinSalientShare = 0.15, kMaxSalientShare = 0.9;
constexpr int kSalient = 128, kNotSalient = 25;
// OpenCV's GMMs have 5 components; k-means needs at least that many samples
// a side, and a handful more to be meaningful.
constexpr int kMinSamples = 20;
constexpr int kVotes = 5;  // GrabCut runs on the prompt's frame

cv::Mat Disc(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}); }

double ScaleFor(const cv::Rect& r) {
  return std::min(1.0, static_cast<double>(kMaxSide) / std::max(r.width, r.height));
}

// m(r) scaled by s, at least 1 x 1 (a 2 px wide mask scaled by 0.18 would
// round to nothing, which cv::resize refuses).
cv::Mat Scaled(const cv::Mat& m, const cv::Rect& r, double s, int interpolation) {
  const cv::Size size(std::max(1, static_cast<int>(std::lround(r.width * s))),
                      std::max(1, static_cast<int>(std::lround(r.height * s))));
  cv::Mat out;
  cv::resize(m(r), out, size, 0, 0, interpolation);
  return out;
}

// GrabCut's seed in region coordinates (scaled), from the prior mask.
cv::Mat SeedFromPrior(const cv::Mat& prior) {
  const cv::Rect box = cv::boundingRect(prior);
  const int side = std::max(box.width, box.height);
  const int in = std::max(1, static_cast<int>(kInside * side)),
            out = std::max(2, static_cast<int>(kOutside * side));
  cv::Mat sure_fg, maybe;
  cv::erode(prior, sure_fg, Disc(in));
  cv::dilate(prior, maybe, Disc(out));
  cv::Mat seed(prior.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  seed.setTo(cv::GC_PR_BGD, maybe);
  seed.setTo(cv::GC_PR_FGD, prior);
  seed.setTo(cv::GC_FGD, sure_fg);
  return seed;
}

// cv::grabCut seeds its k-means from the thread's cv::theRNG(): a fixed
// seed for every call (the caller's state restored after) makes a frame's
// mask independent of what ran before it in the process (a second run in the
// viewer, the saliency cache's replay).
void GrabCut(const cv::Mat& img, cv::Mat& seed, cv::Mat& bgd, cv::Mat& fgd, int iterations,
             int mode, uint64_t rng_seed = 1) {
  struct Restore {
    cv::RNG& rng;
    uint64_t state;
    ~Restore() { rng.state = state; }
  } restore{cv::theRNG(), cv::theRNG().state};
  restore.rng.state = rng_seed;
  cv::grabCut(img, seed, cv::Rect(), bgd, fgd, iterations, mode);
}

bool Seedable(const cv::Mat& seed) {
  const int fg = cv::countNonZero((seed == cv::GC_FGD) | (seed == cv::GC_PR_FGD));
  return fg >= kMinSamples && static_cast<int>(seed.total()) - fg >= kMinSamples;
}

// 255 where GrabCut's labels say animal.
cv::Mat AnimalOf(const cv::Mat& seed) { return (seed == cv::GC_FGD) | (seed == cv::GC_PR_FGD); }

// A scaled region's mask (0 / 255), back at region size, into a frame-sized
// mask.
Image ToFrame(const cv::Mat& fg, const Image& frame, const cv::Rect& r) {
  cv::Mat up;
  cv::resize(fg, up, r.size(), 0, 0, cv::INTER_LINEAR);
  cv::threshold(up, up, 127, 255, cv::THRESH_BINARY);
  Image out = Image::Zeros(frame.width, frame.height, 1);
  up.copyTo(View(out)(r));
  return out;
}

// The animal's colour model (OpenCV's 1 x 65 GMM) from the pixels of the
// kept masks, each at the scale GrabCut sees it: the crops side by side,
// padded, form one image whose mask marks the animal. Empty when the masks
// hold too few pixels.
cv::Mat AnimalColours(const ProposalContext& c) {
  std::vector<cv::Mat> images, masks;
  int rows = 0;
  for (auto [frame, mask] : {std::pair{c.anchor_frame, c.anchor_mask},
                             std::pair{c.neighbour_frame, c.neighbour_mask}}) {
    if (!frame || !mask) continue;
    const cv::Rect box = cv::boundingRect(View(*mask));
    if (box.area() == 0) continue;
    const double s = ScaleFor(box);
    images.push_back(Scaled(View(*frame), box, s, cv::INTER_AREA));
    masks.push_back(Scaled(View(*mask), box, s, cv::INTER_NEAREST));
    rows = std::max(rows, images.back().rows);
  }
  if (images.empty()) return cv::Mat();
  for (size_t i = 0; i < images.size(); ++i) {
    const int pad = rows - images[i].rows;
    cv::copyMakeBorder(images[i], images[i], 0, pad, 0, 0, cv::BORDER_CONSTANT);
    cv::copyMakeBorder(masks[i], masks[i], 0, pad, 0, 0, cv::BORDER_CONSTANT);
  }
  cv::Mat image, mask;
  cv::hconcat(images, image);
  cv::hconcat(masks, mask);
  cv::Mat seed(mask.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  seed.setTo(cv::GC_FGD, mask);
  if (!Seedable(seed)) return cv::Mat();
  cv::Mat bgd, fgd;
  GrabCut(image, seed, bgd, fgd, 0, cv::GC_INIT_WITH_MASK);  // 0: learn only
  return fgd;
}

class GrabCutProposer : public MaskProposer {
 public:
  Result<Image> Propose(const Image& frame, int, const Region& region,
                        const ProposalContext& context) override {
    if (context.prompt) return GrabCutFromPrompt(frame, region, *context.prompt, nullptr);
    if (!context.prior)
      return FailedPrecondition("grabcut: needs a prompt (--box or --point) to start");
    return GrabCutFromPrior(frame, region, context, AnimalModel::kRelearnt);
  }
};

}  // namespace

Image GrabCutFromPrompt(const Image& frame, const Region& region, const SilhouettePrompt& prompt,
                        const Image* saliency) {
  const cv::Rect r(region.x, region.y, region.width, region.height);
  const double s = ScaleFor(r);
  const cv::Mat img = Scaled(View(frame), r, s, cv::INTER_AREA);
  const cv::Rect inside(0, 0, img.cols, img.rows);
  auto to_local = [&](int x, int y) {
    return cv::Point(static_cast<int>((x - r.x) * s), static_cast<int>((y - r.y) * s));
  };
  cv::Mat seed(img.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  if (prompt.kind == SilhouettePrompt::Kind::kBox) {
    const cv::Rect b = cv::Rect(to_local(prompt.x, prompt.y),
                                to_local(prompt.x + prompt.width, prompt.y + prompt.height)) &
                       inside;
    seed(b) = cv::GC_PR_FGD;
    if (saliency && b.area() > 0) {
      cv::Mat sal;
      cv::resize(View(*saliency), sal, img.size(), 0, 0, cv::INTER_AREA);
      const double share = static_cast<double>(cv::countNonZero(sal(b) >= kSalient)) / b.area();
      if (share > kMinSalientShare && share < kMaxSalientShare)
        seed(b).setTo(cv::GC_PR_BGD, sal(b) < kNotSalient);
    }
  } else {
    const int half = static_cast<int>(kPointBox * frame.height * s / 2);
    const cv::Point p = to_local(prompt.x, prompt.y);
    seed(cv::Rect(p.x - half, p.y - half, 2 * half, 2 * half) & inside) = cv::GC_PR_FGD;
    cv::circle(seed, p, std::max(2, half / 6), cv::GC_FGD, cv::FILLED);
  }
  if (!Seedable(seed)) return ToFrame(AnimalOf(seed), frame, r);
  // From a box alone the colour models' k-means start decides much (frame 0
  // of DAVIS goat: 0.61-0.73 IoU over seeds): the pixels most of kVotes
  // seeded runs call animal.
  cv::Mat votes = cv::Mat::zeros(seed.size(), CV_8U);
  for (int k = 1; k <= kVotes; ++k) {
    cv::Mat run = seed.clone(), bgd, fgd;
    GrabCut(img, run, bgd, fgd, kIterations, cv::GC_INIT_WITH_MASK, k);
    votes += AnimalOf(run) / 255;
  }
  return ToFrame(votes > kVotes / 2, frame, r);
}

Image GrabCutFromPrior(const Image& frame, const Region& region, const ProposalContext& context,
                       AnimalModel model) {
  const cv::Rect r(region.x, region.y, region.width, region.height);
  const double s = ScaleFor(r);
  const cv::Mat img = Scaled(View(frame), r, s, cv::INTER_AREA);
  cv::Mat seed = SeedFromPrior(Scaled(View(*context.prior), r, s, cv::INTER_NEAREST));
  if (!Seedable(seed)) return ToFrame(AnimalOf(seed), frame, r);
  cv::Mat bgd, fgd;
  const cv::Mat animal =
      model == AnimalModel::kKeptColours ? AnimalColours(context) : cv::Mat();
  if (animal.empty()) {
    GrabCut(img, seed, bgd, fgd, kIterations, cv::GC_INIT_WITH_MASK);
  } else {
    GrabCut(img, seed, bgd, fgd, 0, cv::GC_INIT_WITH_MASK);  // the background's
    fgd = animal.clone();
    GrabCut(img, seed, bgd, fgd, 1, cv::GC_EVAL_FREEZE_MODEL);
  }
  return ToFrame(AnimalOf(seed), frame, r);
}

std::unique_ptr<MaskProposer> MakeGrabCutProposer() {
  return std::make_unique<GrabCutProposer>();
}

}  // namespace keyanim::internal
