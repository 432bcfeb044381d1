// OpenCV adapter for the segmentation building blocks (segmentation.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "background_model.h"
#include "keyanim/video/segmentation.h"

namespace keyanim {
namespace {

// Views a core Image as a cv::Mat without copying.
cv::Mat View(const Image& im) {
  const int type = CV_MAKETYPE(CV_8U, im.channels);
  return cv::Mat(im.height, im.width, type, const_cast<uint8_t*>(im.data.data()));
}

Image FromMat(const cv::Mat& m) {
  Image im = Image::Zeros(m.cols, m.rows, m.channels());
  const size_t row = static_cast<size_t>(m.cols) * m.channels();
  for (int y = 0; y < m.rows; ++y) std::memcpy(&im.data[row * y], m.ptr(y), row);
  return im;
}

cv::Mat GreyFloat(const Image& im) {
  cv::Mat grey, f;
  if (im.channels == 1) {
    grey = View(im);
  } else {
    cv::cvtColor(View(im), grey, im.channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  }
  grey.convertTo(f, CV_32F);
  return f;
}

double WeightedMedian(std::vector<std::pair<double, double>> v) {
  std::sort(v.begin(), v.end());
  double total = 0, acc = 0;
  for (const auto& p : v) total += p.second;
  for (const auto& p : v)
    if ((acc += p.second) >= total / 2) return p.first;
  return v.empty() ? 0 : v.back().first;
}

// Per-tile phase correlation of the derivative images; see EstimateTranslation.
Result<Translation> TiledShift(const cv::Mat dx[2], const cv::Mat dy[2]) {
  const int w = dx[0].cols, h = dx[0].rows;
  const int nx = w >= 4 * 48 ? 4 : w >= 2 * 48 ? 2 : 1;
  const int ny = h >= 3 * 48 ? 3 : h >= 2 * 48 ? 2 : 1;
  const cv::Size tile(w / nx, h / ny);
  cv::Mat window;
  // The Hann window removes the tile edges, which would pull peaks to zero.
  cv::createHanningWindow(window, tile, CV_32F);
  std::vector<std::pair<double, double>> xs, ys;
  double response = 0;
  try {
    for (int ty = 0; ty < ny; ++ty)
      for (int tx = 0; tx < nx; ++tx) {
        const cv::Rect r(tx * tile.width, ty * tile.height, tile.width, tile.height);
        double rx = 0, ry = 0;
        const cv::Point2d sx = cv::phaseCorrelate(dx[0](r), dx[1](r), window, &rx);
        const cv::Point2d sy = cv::phaseCorrelate(dy[0](r), dy[1](r), window, &ry);
        xs.push_back({sx.x, rx * rx}), ys.push_back({sy.y, ry * ry});
        response += (rx + ry) / (2.0 * nx * ny);
      }
  } catch (const cv::Exception& e) {
    return Internal(std::string("phase correlation failed: ") + e.what());
  }
  return Translation{WeightedMedian(xs), WeightedMedian(ys), response};
}

}  // namespace

Result<Translation> EstimateTranslation(const Image& from, const Image& to) {
  if (from.width != to.width || from.height != to.height || from.empty())
    return InvalidArgument("EstimateTranslation: images of different sizes (" +
                           std::to_string(from.width) + "x" + std::to_string(from.height) + " vs " +
                           std::to_string(to.width) + "x" + std::to_string(to.height) + ")");
  // Why not one phase correlation of the whole frames: a tracked animal
  // stays put while the background slides, and a striped ground carries no
  // horizontal information, so the whole-frame peak is often the wrong one.
  // Instead: tiles (the animal spoils only a few), x from the correlation of
  // the x-derivatives and y from the y-derivatives (a tile without texture
  // along an axis has a weak peak on it), and the response-weighted median.
  cv::Mat g[2], dx[2], dy[2];
  const Image* im[2] = {&from, &to};
  for (int i = 0; i < 2; ++i) {
    cv::GaussianBlur(GreyFloat(*im[i]), g[i], cv::Size(0, 0), 0.7);
    cv::Sobel(g[i], dx[i], CV_32F, 1, 0);
    cv::Sobel(g[i], dy[i], CV_32F, 0, 1);
  }
  // Two rounds: phaseCorrelate's sub-pixel centroid is biased towards whole
  // pixels (3.5 px reads as ~3.3), so the second round measures the small
  // residual after undoing the first estimate, where the bias is negligible.
  KEYANIM_ASSIGN_OR_RETURN(Translation t, TiledShift(dx, dy));
  const cv::Matx23d undo(1, 0, t.dx, 0, 1, t.dy);
  cv::Mat back[2] = {dx[0], dy[0]}, moved[2] = {cv::Mat(), cv::Mat()};
  cv::warpAffine(dx[1], moved[0], undo, dx[1].size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  cv::warpAffine(dy[1], moved[1], undo, dy[1].size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  const cv::Mat rdx[2] = {back[0], moved[0]}, rdy[2] = {back[1], moved[1]};
  KEYANIM_ASSIGN_OR_RETURN(Translation r, TiledShift(rdx, rdy));
  return Translation{t.dx + r.dx, t.dy + r.dy, t.response};
}

MaskMoments ComputeMaskMoments(const Image& mask) {
  MaskMoments m;
  int x0 = mask.width, y0 = mask.height, x1 = -1, y1 = -1;
  double sx = 0, sy = 0;
  for (int y = 0; y < mask.height; ++y) {
    const uint8_t* row = &mask.data[static_cast<size_t>(y) * mask.width * mask.channels];
    for (int x = 0; x < mask.width; ++x) {
      if (row[x * mask.channels] < 128) continue;
      ++m.area, sx += x, sy += y;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (m.area == 0) return m;
  m.centroid_x = sx / m.area + 0.5, m.centroid_y = sy / m.area + 0.5;
  m.box_x = x0, m.box_y = y0, m.box_width = x1 - x0 + 1, m.box_height = y1 - y0 + 1;
  return m;
}

Image CleanMask(const Image& mask, double max_hole_fraction) {
  cv::Mat bin, joined;
  cv::compare(View(mask), 128, bin, cv::CMP_GE);
  // Components are found on the mask dilated by one pixel, so a part cut
  // off by a one- or two-pixel gap (a neck whose colour matches the
  // backdrop) still belongs to the animal; only the mask's own pixels are kept.
  // A closing first mends one-pixel cracks (where the animal crosses a sharp
  // background edge, the edge-tolerant difference loses a line).
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::morphologyEx(bin, bin, cv::MORPH_CLOSE, k3);
  cv::dilate(bin, joined, k3);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(joined, labels, stats, centroids, 8, CV_32S);
  if (n <= 1) return Image::Zeros(mask.width, mask.height, 1);
  int best = 1;
  for (int i = 2; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  cv::Mat keep = (labels == best) & bin;
  const int area = cv::countNonZero(keep);
  // Holes: background components (4-connected, the dual of 8-connected
  // foreground) that do not touch the frame border.
  cv::Mat holes_in;
  cv::bitwise_not(keep, holes_in);
  const int nh = cv::connectedComponentsWithStats(holes_in, labels, stats, centroids, 4, CV_32S);
  const double max_hole = max_hole_fraction * area;
  std::vector<uint8_t> fill(nh, 0);
  for (int i = 1; i < nh; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const bool border = x == 0 || y == 0 || x + w == mask.width || y + h == mask.height;
    fill[i] = !border && stats.at<int>(i, cv::CC_STAT_AREA) <= max_hole;
  }
  for (int y = 0; y < keep.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uint8_t* k = keep.ptr<uint8_t>(y);
    for (int x = 0; x < keep.cols; ++x)
      if (fill[l[x]]) k[x] = 255;
  }
  return FromMat(keep);
}

namespace {

// Largest per-channel distance of `frame` to the background's 3x3 range.
// The range, not the pixel itself: the video's compression (4:2:0 chroma,
// blocking) moves sharp background edges by a pixel, which would otherwise
// light up every edge of the plate.
cv::Mat Difference(const Image& frame, const internal::Subtractor& s) {
  cv::Mat above, below, d3;
  cv::subtract(View(frame), View(s.hi), above);  // saturating: 0 inside the range
  cv::subtract(View(s.lo), View(frame), below);
  cv::max(above, below, d3);
  cv::Mat diff(frame.height, frame.width, CV_8U);
  const uint8_t* p = d3.ptr<uint8_t>(0);
  uint8_t* d = diff.ptr<uint8_t>(0);
  const size_t n = static_cast<size_t>(frame.width) * frame.height;
  for (size_t i = 0; i < n; ++i, p += 3) d[i] = std::max({p[0], p[1], p[2]});
  return diff;
}

// Pixels that are a darker copy of the background (a cast shadow) get 0.
void SuppressShadows(const Image& frame, const internal::Subtractor& s, cv::Mat* diff) {
  const uint8_t* t = s.threshold.data.data();
  uint8_t* d = diff->ptr<uint8_t>(0);
  const size_t n = static_cast<size_t>(frame.width) * frame.height;
  for (size_t i = 0; i < n; ++i) {
    if (d[i] <= t[i]) continue;
    const uint8_t* f = &frame.data[3 * i];
    const uint8_t* b = &s.background.data[3 * i];
    const int bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    const int fb = f[0] * b[0] + f[1] * b[1] + f[2] * b[2];
    const double r = bb > 0 ? static_cast<double>(fb) / bb : 0;
    if (r <= 0.35 || r >= 0.95) continue;
    double e = 0;  // distance from the darkened background colour
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(f[c] - r * b[c]));
    if (e < 0.25 * t[i] * r + 3) d[i] = 0;
  }
}

// A pixel on the animal's outline mixes animal and background: it belongs
// to the animal when more than half of it is animal, i.e. when its
// difference exceeds half of its neighbours' strongest (the pure animal
// next to it). A fixed threshold alone grows the outline by a pixel.
Image Threshold(const cv::Mat& diff, const Image& threshold) {
  cv::Mat local;
  cv::dilate(diff, local, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  Image mask = Image::Zeros(diff.cols, diff.rows, 1);
  const uint8_t* d = diff.ptr<uint8_t>(0);
  const uint8_t* m = local.ptr<uint8_t>(0);
  const uint8_t* t = threshold.data.data();
  for (size_t i = 0; i < mask.data.size(); ++i)
    mask.data[i] = d[i] > t[i] && 2 * d[i] >= m[i] ? 255 : 0;
  return mask;
}

}  // namespace

namespace internal {

Subtractor MakeSubtractor(const Image& background, int threshold) {
  Subtractor s;
  s.background = background;
  cv::Mat lo, hi;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::erode(View(background), lo, kernel);
  cv::dilate(View(background), hi, kernel);
  s.lo = FromMat(lo), s.hi = FromMat(hi);
  s.threshold = Image::Zeros(background.width, background.height, 1);
  std::fill(s.threshold.data.begin(), s.threshold.data.end(),
            static_cast<uint8_t>(std::clamp(threshold, 0, 255)));
  return s;
}

Image Subtract(const Image& frame, const Subtractor& s, bool suppress_shadows) {
  cv::Mat diff = Difference(frame, s);
  if (suppress_shadows) SuppressShadows(frame, s, &diff);
  return Threshold(diff, s.threshold);
}

void LearnNoiseFloor(const std::vector<const Image*>& frames, int first_threshold,
                     double max_hole_fraction, Subtractor* s) {
  constexpr double kPercentile = 0.75;  // robust to frames where a leg was missed
  constexpr int kMargin = 3, kMaxThreshold = 60, kMinSamples = 3;
  const size_t px = s->threshold.data.size();
  Subtractor first = *s;
  std::fill(first.threshold.data.begin(), first.threshold.data.end(),
            static_cast<uint8_t>(std::clamp(first_threshold, 0, 255)));
  // Away from the animal: outside its first-pass mask grown by 3 pixels (the
  // outline pixels the first pass missed must not count as background).
  const cv::Mat grow = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7));
  std::vector<cv::Mat> diffs, near;
  for (const Image* f : frames) {
    diffs.push_back(Difference(*f, first));
    const Image m = CleanMask(Threshold(diffs.back(), first.threshold), max_hole_fraction);
    near.emplace_back();
    cv::dilate(View(m), near.back(), grow);
  }
  std::vector<uint8_t> v(frames.size());
  for (size_t i = 0; i < px; ++i) {
    size_t count = 0;
    for (size_t k = 0; k < frames.size(); ++k)
      if (!near[k].data[i]) v[count++] = diffs[k].data[i];
    if (count < kMinSamples) continue;
    const size_t at = static_cast<size_t>(kPercentile * (count - 1));
    std::nth_element(v.begin(), v.begin() + at, v.begin() + count);
    const int t = std::min(kMaxThreshold, v[at] + kMargin);
    s->threshold.data[i] = static_cast<uint8_t>(std::max<int>(s->threshold.data[i], t));
  }
}

}  // namespace internal

Result<Image> SubtractBackground(const Image& frame, const Image& background, int threshold,
                                 bool suppress_shadows) {
  if (frame.width != background.width || frame.height != background.height || frame.channels != 3 ||
      background.channels != 3)
    return InvalidArgument("background is " + std::to_string(background.width) + "x" +
                           std::to_string(background.height) + ", frames are " +
                           std::to_string(frame.width) + "x" + std::to_string(frame.height));
  return internal::Subtract(frame, internal::MakeSubtractor(background, threshold),
                            suppress_shadows);
}

Image CropSilhouette(const Image& mask, double cx, double cy, double crop_width, double crop_height,
                     int out_width, int out_height, double sigma) {
  cv::Mat src;
  View(mask).convertTo(src, CV_32F, 1.0 / 255.0);
  const double sx = crop_width / out_width, sy = crop_height / out_height;
  if (sx > 1.5 || sy > 1.5) {
    // Shrinking a lot: low-pass first so thin legs are averaged, not skipped.
    cv::GaussianBlur(src, src, cv::Size(0, 0), std::max(0.3, 0.5 * sx), std::max(0.3, 0.5 * sy));
  }
  // Output pixel centre u + 0.5 maps to source cx + (u + 0.5 - W/2) * sx;
  // source index = continuous coordinate - 0.5.
  cv::Matx23d m(sx, 0, cx + (0.5 - out_width / 2.0) * sx - 0.5, 0, sy,
                cy + (0.5 - out_height / 2.0) * sy - 0.5);
  cv::Mat crop;
  cv::warpAffine(src, crop, m, cv::Size(out_width, out_height),
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
  cv::Mat bin;
  cv::threshold(crop, bin, 0.5, 1.0, cv::THRESH_BINARY);
  if (sigma > 0) cv::GaussianBlur(bin, bin, cv::Size(0, 0), sigma, sigma, cv::BORDER_CONSTANT);
  cv::Mat out;
  bin.convertTo(out, CV_8U, 255.0);
  return FromMat(out);
}

}  // namespace keyanim
