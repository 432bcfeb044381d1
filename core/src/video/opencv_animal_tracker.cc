// TrackAnimal: the choice of the animal among the proposed regions, the
// motion of the previous mask (DIS optical flow), drop-out filling and the
// per-frame confidence.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "animal_tracker.h"
#include "opencv_image.h"

namespace keyanim::internal {

namespace {

// A proposal smaller than this fraction of the previous mask, or overlapping
// it less than this, is a drop-out: the previous mask (moved) stands in.
constexpr double kDropArea = 0.35, kDropOverlap = 0.25;
// A proposed region is kept when this fraction of it lies on the prior.
constexpr double kKeepOnPrior = 0.3;
// The segmenter looks around the expected box, grown by this much of its
// larger side on every side: context for the model, room for the motion.
constexpr double kGrow = 0.5;

int64_t Area(const cv::Mat& m) { return cv::countNonZero(m); }

double IoU(const cv::Mat& a, const cv::Mat& b) {
  const int64_t inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni ? static_cast<double>(inter) / uni : 1.0;
}

// Fills the holes smaller than `max_fraction` of the mask's area.
void FillSmallHoles(cv::Mat* mask, double max_fraction) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> tree;
  cv::findContours(mask->clone(), contours, tree, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  const double limit = max_fraction * Area(*mask);
  for (size_t i = 0; i < contours.size(); ++i)
    if (tree[i][3] >= 0 && cv::contourArea(contours[i]) < limit)
      cv::drawContours(*mask, contours, static_cast<int>(i), 255, cv::FILLED);
}

// Keeps the proposed components that belong to the animal: on the prior
// (the previous mask, moved), else inside the prompt's box, on the prompt's
// point, else the largest.
cv::Mat Select(const cv::Mat& proposal, const cv::Mat* prior, const SilhouettePrompt* prompt) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(proposal, labels, stats, centroids, 8, CV_32S);
  std::vector<double> score(n, 0.0);
  std::vector<bool> keep(n, false);
  cv::Mat on;  // per label, pixels on the prior / in the box
  if (prior || (prompt && prompt->kind == SilhouettePrompt::Kind::kBox)) {
    cv::Mat region = prior ? *prior : cv::Mat::zeros(proposal.size(), CV_8U);
    if (!prior)
      region(cv::Rect(prompt->x, prompt->y, prompt->width, prompt->height) &
             cv::Rect(0, 0, proposal.cols, proposal.rows)) = 255;
    std::vector<int64_t> count(n, 0);
    for (int y = 0; y < labels.rows; ++y) {
      const int* l = labels.ptr<int>(y);
      const uint8_t* r = region.ptr<uint8_t>(y);
      for (int x = 0; x < labels.cols; ++x)
        if (l[x] && r[x]) ++count[l[x]];
    }
    for (int i = 1; i < n; ++i) {
      score[i] = static_cast<double>(count[i]);
      keep[i] = count[i] >= kKeepOnPrior * stats.at<int>(i, cv::CC_STAT_AREA);
    }
  } else if (prompt && prompt->kind == SilhouettePrompt::Kind::kPoint) {
    for (int i = 1; i < n; ++i) {
      const double dx = centroids.at<double>(i, 0) - prompt->x,
                   dy = centroids.at<double>(i, 1) - prompt->y;
      score[i] = -std::hypot(dx, dy);
    }
    const int at = labels.at<int>(prompt->y, prompt->x);
    if (at > 0) score[at] = 1;
  } else {
    for (int i = 1; i < n; ++i) score[i] = stats.at<int>(i, cv::CC_STAT_AREA);
  }
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || score[i] > score[best]) best = i;
  if (best > 0) keep[best] = true;
  cv::Mat out = cv::Mat::zeros(proposal.size(), CV_8U);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) o[x] = l[x] && keep[l[x]] ? 255 : 0;
  }
  return out;
}

// The previous mask moved by the median optical flow (DIS, at half size) of
// its pixels from `from` to `to`.
class MaskMover {
 public:
  MaskMover() : dis_(cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_FAST)) {}
  cv::Mat Move(const Image& from, const Image& to, const cv::Mat& mask) {
    cv::Mat a, b, ga, gb, flow;
    cv::cvtColor(View(from), ga, cv::COLOR_BGR2GRAY);
    cv::cvtColor(View(to), gb, cv::COLOR_BGR2GRAY);
    cv::resize(ga, a, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    cv::resize(gb, b, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    dis_->calc(a, b, flow);
    cv::Mat small;
    cv::resize(mask, small, a.size(), 0, 0, cv::INTER_NEAREST);
    std::vector<float> fx, fy;
    for (int y = 0; y < small.rows; ++y)
      for (int x = 0; x < small.cols; ++x)
        if (small.at<uint8_t>(y, x)) {
          const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
          fx.push_back(f[0]), fy.push_back(f[1]);
        }
    if (fx.empty()) return mask.clone();
    auto median = [](std::vector<float>& v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return 2.0 * v[v.size() / 2];  // back to full-size pixels
    };
    const double dx = median(fx), dy = median(fy);
    cv::Mat moved;
    const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::warpAffine(mask, moved, t, mask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    return moved;
  }

 private:
  cv::Ptr<cv::DISOpticalFlow> dis_;
};

// "learned 12/90 eta 65s"
std::string EtaLabel(int done, int total, double elapsed) {
  std::string s = "track " + std::to_string(done) + "/" + std::to_string(total);
  if (done > 0 && done < total)
    s += " eta " + std::to_string(static_cast<int>(std::lround(elapsed / done * (total - done)))) +
         "s";
  return s;
}

// Around the expected mask, else around the prompt's box, else the frame.
Region SearchRegion(const Image& frame, const ProposalContext& context) {
  if (context.prior) return RegionAround(*context.prior, kGrow);
  const SilhouettePrompt* prompt = context.prompt;
  if (!prompt || prompt->kind != SilhouettePrompt::Kind::kBox)
    return Region{0, 0, frame.width, frame.height};
  Image box = Image::Zeros(frame.width, frame.height, 1);
  View(box)(cv::Rect(prompt->x, prompt->y, prompt->width, prompt->height) &
            cv::Rect(0, 0, box.width, box.height)) = 255;
  return RegionAround(box, kGrow);
}

}  // namespace

Region RegionAround(const Image& mask, double grow) {
  const cv::Mat m = View(mask);
  const cv::Rect box = cv::boundingRect(m);
  if (box.area() == 0) return Region{0, 0, mask.width, mask.height};
  const int g = static_cast<int>(std::lround(grow * std::max(box.width, box.height)));
  const cv::Rect r = cv::Rect(box.x - g, box.y - g, box.width + 2 * g, box.height + 2 * g) &
                     cv::Rect(0, 0, mask.width, mask.height);
  return Region{r.x, r.y, r.width, r.height};
}

Result<std::vector<TrackedMask>> TrackAnimal(const std::vector<Image>& frames,
                                             MaskProposer& proposer, const TrackParams& params,
                                             const ProgressFn& progress) {
  const int n = static_cast<int>(frames.size());
  if (n == 0) return FailedPrecondition("no frames to track");
  const int start = params.prompt.empty() ? 0 : params.prompt.frame;
  std::vector<int> order;
  for (int i = start; i < n; ++i) order.push_back(i);
  for (int i = start - 1; i >= 0; --i) order.push_back(i);
  std::vector<TrackedMask> out(n);
  MaskMover mover;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    const int from = k == 0 ? -1 : (i > start ? i - 1 : i + 1);
    cv::Mat prior;
    if (from >= 0) prior = mover.Move(frames[from], frames[i], View(out[from].mask));
    const Image prior_image = prior.empty() ? Image() : FromMat(prior);
    ProposalContext context;
    context.prior = prior.empty() ? nullptr : &prior_image;
    context.prompt = k == 0 && !params.prompt.empty() ? &params.prompt : nullptr;
    if (from >= 0) {
      context.neighbour_frame = &frames[from], context.neighbour_mask = &out[from].mask;
      context.anchor_frame = &frames[start], context.anchor_mask = &out[start].mask;
    }
    const SilhouettePrompt* prompt = context.prompt;
    KEYANIM_ASSIGN_OR_RETURN(Image proposal,
                             proposer.Propose(frames[i], i, SearchRegion(frames[i], context), context));
    cv::Mat mask = Select(View(proposal), prior.empty() ? nullptr : &prior, prompt);
    FillSmallHoles(&mask, params.max_hole_fraction);
    double confidence = 1;
    if (!prior.empty()) {
      confidence = IoU(mask, prior);
      const int64_t area = Area(mask), before = Area(prior);
      if (area < kDropArea * before || confidence < kDropOverlap || area < params.min_area) {
        mask = prior;  // a drop-out: the animal did not vanish in one frame
        confidence = 0;
      }
    }
    out[i] = TrackedMask{FromMat(mask), confidence};
    if (progress) {
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress(static_cast<double>(k + 1) / n, EtaLabel(k + 1, n, secs));
    }
  }
  return out;
}

}  // namespace keyanim::internal
