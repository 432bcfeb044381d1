// OpenCV adapter for the segmentation building blocks (segmentation.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "background_model.h"
#include "base/lanes.h"
#include "keyanim/video/segmentation.h"
#include "opencv_image.h"
#include "opencv_rank_select.h"

namespace keyanim {
namespace {

using internal::FromMat;
using internal::View;

}  // namespace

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

namespace internal {

SerialOpenCV::SerialOpenCV() : previous_(cv::getNumThreads()) { cv::setNumThreads(1); }
SerialOpenCV::~SerialOpenCV() { cv::setNumThreads(previous_); }

// A connected component's area and bounding box (inclusive corners).
struct ComponentStats {
  int area = 0, x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

struct Workspace::Buffers {
  cv::Mat above, below, d3, diff, local;  // subtraction, frame-sized
  cv::Mat bin, closed, joined;            // cleaning, frame-sized
  cv::Mat labels, keep, holes_in;         // cleaning, region-sized
  std::vector<ComponentStats> stats;      // per label of `labels`
};
Workspace::Workspace() : buffers_(std::make_unique<Buffers>()) {}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

}  // namespace internal

namespace {

// cv::connectedComponentsWithStats without its statistics pass, which
// costs ~10x the labelling itself (per-pixel calls, double centroids):
// the same labelling algorithm (so the same label numbers), then area and
// box from one loop over the labels. Returns the label count (background 0).
int Label(const cv::Mat& bin, int connectivity, internal::Workspace::Buffers& b) {
  const int n = cv::connectedComponents(bin, b.labels, connectivity, CV_32S);
  b.stats.assign(n, internal::ComponentStats{0, bin.cols, bin.rows, -1, -1});
  internal::ComponentStats* st = b.stats.data();
  // By runs of one label, skipping background four pixels at a time: most
  // of a region is background, and a per-pixel branch on it was most of
  // the labelling's cost.
  const int w = b.labels.cols;
  for (int y = 0; y < b.labels.rows; ++y) {
    const int* l = b.labels.ptr<int>(y);
    for (int x = 0; x < w;) {
      while (x + 4 <= w && (l[x] | l[x + 1] | l[x + 2] | l[x + 3]) == 0) x += 4;
      while (x < w && !l[x]) ++x;
      if (x >= w) break;
      const int v = l[x], start = x;
      while (x < w && l[x] == v) ++x;
      internal::ComponentStats& c = st[v];
      c.area += x - start;
      c.x0 = std::min(c.x0, start), c.x1 = std::max(c.x1, x - 1);
      c.y0 = std::min(c.y0, y), c.y1 = std::max(c.y1, y);
    }
  }
  return n;
}

}  // namespace

namespace {

using internal::CleanedMask;

// The holes of the kept component and the measurements, inside `h`: its box
// grown by one pixel (clipped to the frame), so that every background pixel
// on h's edge joins the frame border outside the box and is no hole.
// `ring`: h was not clipped, so its edge is a closed ring of background.
void FillHolesAndMeasure(const cv::Mat& keep_in, const cv::Rect& h, bool ring,
                         double max_hole_fraction, internal::Workspace::Buffers& b,
                         CleanedMask* out) {
  cv::Mat keep = keep_in;
  const int area = cv::countNonZero(keep);
  // Holes: background components (4-connected, the dual of 8-connected
  // foreground) that do not touch h's edge.
  bool any = true;
  if (ring) {
    // The ring joins every edge-touching background component into one,
    // which one flood fill from a corner removes: what is left are the
    // holes, and most frames have none (no labelling at all then).
    keep.copyTo(b.holes_in);
    cv::floodFill(b.holes_in, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(), cv::Scalar(),
                  4);
    cv::compare(b.holes_in, 0, b.holes_in, cv::CMP_EQ);
    any = cv::countNonZero(b.holes_in) > 0;
  } else {
    cv::bitwise_not(keep, b.holes_in);
  }
  const int nh = any ? Label(b.holes_in, 4, b) : 0;
  const double max_hole = max_hole_fraction * area;
  std::vector<uint8_t> fill(std::max(nh, 1), 0);
  for (int i = 1; i < nh; ++i) {
    const internal::ComponentStats& c = b.stats[i];
    const bool edge = c.x0 == 0 || c.y0 == 0 || c.x1 + 1 == h.width || c.y1 + 1 == h.height;
    fill[i] = !edge && c.area <= max_hole;
  }
  MaskMoments& m = out->moments;
  int x0 = h.width, y0 = h.height, x1 = -1, y1 = -1;
  double sx = 0, sy = 0;
  for (int y = 0; y < keep.rows; ++y) {
    const int* l = any ? b.labels.ptr<int>(y) : nullptr;
    uint8_t* k = keep.ptr<uint8_t>(y);
    for (int x = 0; x < keep.cols; ++x) {
      if (l && fill[l[x]]) k[x] = 255;
      if (!k[x]) continue;
      ++m.area, sx += x, sy += y;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (m.area == 0) return;
  m.centroid_x = h.x + sx / m.area + 0.5, m.centroid_y = h.y + sy / m.area + 0.5;
  m.box_x = h.x + x0, m.box_y = h.y + y0, m.box_width = x1 - x0 + 1, m.box_height = y1 - y0 + 1;
  out->box = FromMat(keep(cv::Rect(x0, y0, m.box_width, m.box_height)));
}

// The cleaning with the components labelled inside `r` only; `bin` is the
// closed mask, `joined` its dilation. False when r
// cannot prove that its largest component is the frame's: that component
// touches one of r's inner edges (it may go on outside), ties another, or
// something outside r, or reaching out of it, could be as large.
bool CleanInRegion(const cv::Mat& bin, const cv::Mat& joined, int64_t total, const cv::Rect& r,
                   double max_hole_fraction, internal::Workspace::Buffers& b, CleanedMask* out) {
  const int n = Label(joined(r), 8, b);
  const bool full = r.width == bin.cols && r.height == bin.rows;
  if (n <= 1) return full || total == 0;
  auto stat = [&](int i, int what) {
    const internal::ComponentStats& c = b.stats[i];
    switch (what) {
      case cv::CC_STAT_LEFT:
        return c.x0;
      case cv::CC_STAT_TOP:
        return c.y0;
      case cv::CC_STAT_WIDTH:
        return c.width();
      case cv::CC_STAT_HEIGHT:
        return c.height();
      default:
        return c.area;
    }
  };
  int best = 1;
  bool tie = false;
  int64_t inside = 0;
  for (int i = 1; i < n; ++i) {
    inside += stat(i, cv::CC_STAT_AREA);
    if (stat(i, cv::CC_STAT_AREA) > stat(best, cv::CC_STAT_AREA)) {
      best = i, tie = false;
    } else if (i != best && stat(i, cv::CC_STAT_AREA) == stat(best, cv::CC_STAT_AREA)) {
      tie = true;
    }
  }
  if (!full) {
    auto reaches_out = [&](int i) {
      const int x = stat(i, cv::CC_STAT_LEFT), y = stat(i, cv::CC_STAT_TOP);
      const int w = stat(i, cv::CC_STAT_WIDTH), h = stat(i, cv::CC_STAT_HEIGHT);
      return (r.x > 0 && x == 0) || (r.y > 0 && y == 0) ||
             (r.x + r.width < bin.cols && x + w == r.width) ||
             (r.y + r.height < bin.rows && y + h == r.height);
    };
    const int64_t outside = total - inside, a = stat(best, cv::CC_STAT_AREA);
    if (tie || reaches_out(best) || outside >= a) return false;
    for (int i = 1; i < n; ++i)
      if (i != best && reaches_out(i) && stat(i, cv::CC_STAT_AREA) + outside >= a) return false;
  }
  const cv::Rect bb(r.x + stat(best, cv::CC_STAT_LEFT) - 1, r.y + stat(best, cv::CC_STAT_TOP) - 1,
                    stat(best, cv::CC_STAT_WIDTH) + 2, stat(best, cv::CC_STAT_HEIGHT) + 2);
  const cv::Rect h =
      bb & cv::Rect(0, 0, bin.cols, bin.rows);  // inside r: best is off r's inner edges
  cv::compare(b.labels(h - r.tl()), best, b.keep, cv::CMP_EQ);
  cv::bitwise_and(b.keep, bin(h), b.keep);
  FillHolesAndMeasure(b.keep, h, h == bb, max_hole_fraction, b, out);
  return true;
}

}  // namespace

namespace internal {

CleanedMask CleanMaskNear(const Image& mask, double max_hole_fraction, const PixelBox& near,
                          Workspace* ws) {
  Workspace::Buffers& b = ws->buffers();
  cv::compare(View(mask), 128, b.bin, cv::CMP_GE);
  // Components are found on the mask dilated by one pixel, so a part cut
  // off by a one- or two-pixel gap (a neck whose colour matches the
  // backdrop) still belongs to the animal; only the mask's own pixels are kept.
  // A closing first mends one-pixel cracks (where the animal crosses a sharp
  // background edge, the edge-tolerant difference loses a line).
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::morphologyEx(b.bin, b.closed, cv::MORPH_CLOSE, k3);
  cv::dilate(b.closed, b.joined, k3);
  const int64_t total = cv::countNonZero(b.joined);
  CleanedMask out;
  const cv::Rect frame(0, 0, mask.width, mask.height);
  const cv::Rect r = cv::Rect(near.x, near.y, near.width, near.height) & frame;
  // Labelling a whole frame is most of the cleaning's cost: the animal's
  // neighbourhood usually settles it (see CleanInRegion for when it cannot).
  if (r.area() > 0 && r != frame &&
      CleanInRegion(b.closed, b.joined, total, r, max_hole_fraction, b, &out))
    return out;
  out = CleanedMask();
  CleanInRegion(b.closed, b.joined, total, frame, max_hole_fraction, b, &out);
  return out;
}

PixelBox NearBox(const MaskMoments& m, int frame_width, int frame_height) {
  if (m.area == 0) return {};
  // A quarter of the size plus 6 px: the clips' animals move less than that
  // between the frames a lane sees (two apart with two lanes); a larger
  // region only costs labelling time, a smaller one falls back to the frame.
  const int gx = m.box_width / 4 + 6, gy = m.box_height / 4 + 6;
  const int x0 = std::max(0, m.box_x - gx), y0 = std::max(0, m.box_y - gy);
  const int x1 = std::min(frame_width, m.box_x + m.box_width + gx);
  const int y1 = std::min(frame_height, m.box_y + m.box_height + gy);
  return {x0, y0, x1 - x0, y1 - y0};
}

Image FullMask(const CleanedMask& c, int frame_width, int frame_height) {
  Image full = Image::Zeros(frame_width, frame_height, 1);
  const MaskMoments& m = c.moments;
  for (int y = 0; y < m.box_height; ++y)
    std::memcpy(&full.data[static_cast<size_t>(m.box_y + y) * frame_width + m.box_x],
                &c.box.data[static_cast<size_t>(y) * m.box_width], m.box_width);
  return full;
}

}  // namespace internal

Image CleanMask(const Image& mask, double max_hole_fraction) {
  internal::Workspace ws;
  return internal::FullMask(internal::CleanMaskNear(mask, max_hole_fraction, {}, &ws), mask.width,
                            mask.height);
}

namespace {

// Where frame pixel (x, y) meets the subtractor: at its pixel (x + x, y + y).
struct Origin {
  int x = 0, y = 0;
};

// Offset of frame row y's first pixel in a subtractor image of `channels`.
size_t At(const Image& im, Origin o, int y, int channels) {
  return (static_cast<size_t>(y + o.y) * im.width + o.x) * channels;
}

// Largest per-channel distance of `frame` to the background's 3x3 range.
// The range, not the pixel itself: the video's compression (4:2:0 chroma,
// blocking) moves sharp background edges by a pixel, which would otherwise
// light up every edge of the plate.
void Difference(const Image& frame, const internal::Subtractor& s, Origin o, cv::Mat* diff) {
  diff->create(frame.height, frame.width, CV_8U);
  const int n = frame.width;
  for (int y = 0; y < frame.height; ++y) {
    const uint8_t* f = &frame.data[static_cast<size_t>(y) * n * 3];
    const uint8_t* lo = &s.lo.data[At(s.lo, o, y, 3)];
    const uint8_t* hi = &s.hi.data[At(s.hi, o, y, 3)];
    uint8_t* d = diff->ptr<uint8_t>(y);
    // One pass, no 3-channel temporaries: 0 inside the range. Saturating
    // differences: max(f - hi, lo - f, 0) per channel is exactly the scalar rule.
    int i = 0;
#if CV_SIMD
    constexpr int kLanes = cv::v_uint8::nlanes;
    // The per-byte distance needs no channel order, so it is taken on the
    // interleaved bytes and only the result is deinterleaved (one shuffle
    // instead of one each for the frame, lo and hi).
    alignas(64) uint8_t m[3 * kLanes];
    for (; i + kLanes <= n; i += kLanes, f += 3 * kLanes, lo += 3 * kLanes, hi += 3 * kLanes) {
      for (int j = 0; j < 3; ++j) {
        const cv::v_uint8 fv = cv::v_load(f + j * kLanes);
        cv::v_store(m + j * kLanes,
                    cv::v_max(fv - cv::v_load(hi + j * kLanes), cv::v_load(lo + j * kLanes) - fv));
      }
      cv::v_uint8 m0, m1, m2;
      cv::v_load_deinterleave(m, m0, m1, m2);
      cv::v_store(d + i, cv::v_max(m0, cv::v_max(m1, m2)));
    }
#endif
    for (; i < n; ++i, f += 3, lo += 3, hi += 3) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max({m, f[c] - hi[c], lo[c] - f[c]});
      d[i] = static_cast<uint8_t>(m);
    }
  }
}

// Pixels that are a darker copy of the background (a cast shadow) get 0.
void SuppressShadows(const Image& frame, const internal::Subtractor& s, Origin o, cv::Mat* diff) {
  for (int y = 0; y < frame.height; ++y) {
    const uint8_t* t = &s.threshold.data[At(s.threshold, o, y, 1)];
    const uint8_t* bg = &s.background.data[At(s.background, o, y, 3)];
    const uint8_t* fr = &frame.data[static_cast<size_t>(y) * frame.width * 3];
    uint8_t* d = diff->ptr<uint8_t>(y);
    for (int i = 0; i < frame.width; ++i) {
      if (d[i] <= t[i]) continue;
      const uint8_t* f = fr + 3 * i;
      const uint8_t* b = bg + 3 * i;
      const int bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
      const int fb = f[0] * b[0] + f[1] * b[1] + f[2] * b[2];
      const double r = bb > 0 ? static_cast<double>(fb) / bb : 0;
      if (r <= 0.35 || r >= 0.95) continue;
      double e = 0;  // distance from the darkened background colour
      for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(f[c] - r * b[c]));
      if (e < 0.25 * t[i] * r + 3) d[i] = 0;
    }
  }
}

// A pixel on the animal's outline mixes animal and background: it belongs
// to the animal when more than half of it is animal, i.e. when its
// difference exceeds half of its neighbours' strongest (the pure animal
// next to it). A fixed threshold alone grows the outline by a pixel.
void Threshold(const cv::Mat& diff, const Image& threshold, Origin o, cv::Mat* local, Image* mask) {
  cv::dilate(diff, *local, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  if (mask->width != diff.cols || mask->height != diff.rows || mask->channels != 1)
    *mask = Image::Zeros(diff.cols, diff.rows, 1);
  const int n = diff.cols;
  for (int y = 0; y < diff.rows; ++y) {
    const uint8_t* d = diff.ptr<uint8_t>(y);
    const uint8_t* m = local->ptr<uint8_t>(y);
    const uint8_t* t = &threshold.data[At(threshold, o, y, 1)];
    uint8_t* out = &mask->data[static_cast<size_t>(y) * n];
    int i = 0;
#if CV_SIMD
    // 2 * d saturated at 255 is >= m exactly when 2 * d is (m <= 255).
    constexpr int kLanes = cv::v_uint8::nlanes;
    for (; i + kLanes <= n; i += kLanes) {
      const cv::v_uint8 dv = cv::v_load(d + i);
      cv::v_store(out + i, (dv > cv::v_load(t + i)) & ((dv + dv) >= cv::v_load(m + i)));
    }
#endif
    for (; i < n; ++i) out[i] = d[i] > t[i] && 2 * d[i] >= m[i] ? 255 : 0;
  }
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

void Subtract(const Image& frame, const Subtractor& s, bool suppress_shadows, Image* mask,
              Workspace* ws) {
  SubtractAt(frame, s, 0, 0, suppress_shadows, mask, ws);
}

void SubtractAt(const Image& frame, const Subtractor& s, int x, int y, bool suppress_shadows,
                Image* mask, Workspace* ws) {
  Workspace::Buffers& b = ws->buffers();
  // Clamped, so a caller's rounding can never read outside the subtractor.
  const Origin o{std::clamp(x, 0, std::max(0, s.lo.width - frame.width)),
                 std::clamp(y, 0, std::max(0, s.lo.height - frame.height))};
  Difference(frame, s, o, &b.diff);
  if (suppress_shadows) SuppressShadows(frame, s, o, &b.diff);
  Threshold(b.diff, s.threshold, o, &b.local, mask);
}

Image Subtract(const Image& frame, const Subtractor& s, bool suppress_shadows) {
  Workspace ws;
  Image mask;
  Subtract(frame, s, suppress_shadows, &mask, &ws);
  return mask;
}

namespace {

// Where the animal was in one first look: `near` (255) over `roi`, the
// cleaned mask grown by 3 pixels; empty when no animal was found.
struct NearAnimal {
  cv::Rect roi;
  cv::Mat near;
};

// The first look at one frame for NoiseFloorLearner: its difference to the
// background, set to 255 where the animal is near (so that it sorts after
// every pixel that counts), and where that is.
void DifferenceAwayFromAnimal(const Image& frame, const Subtractor& first, double max_hole_fraction,
                              Workspace* ws, PixelBox* around, Image* raw, cv::Mat* diff,
                              NearAnimal* animal) {
  static const cv::Mat grow = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7));
  Workspace::Buffers& b = ws->buffers();
  Difference(frame, first, Origin{}, diff);
  Threshold(*diff, first.threshold, Origin{}, &b.local, raw);
  const CleanedMask c = CleanMaskNear(*raw, max_hole_fraction, *around, ws);
  *around = NearBox(c.moments, raw->width, raw->height);
  *animal = NearAnimal();
  if (c.moments.area == 0) return;
  // The dilation is zero beyond 3 pixels of the mask's box: dilate only
  // there (outside the patch is background, which dilation's default
  // border treats the same way).
  const MaskMoments& m = c.moments;
  animal->roi = cv::Rect(m.box_x - 3, m.box_y - 3, m.box_width + 6, m.box_height + 6) &
                cv::Rect(0, 0, raw->width, raw->height);
  cv::Mat patch = cv::Mat::zeros(animal->roi.size(), CV_8U);
  View(c.box).copyTo(
      patch(cv::Rect(m.box_x - animal->roi.x, m.box_y - animal->roi.y, m.box_width, m.box_height)));
  cv::dilate(patch, animal->near, grow);
  (*diff)(animal->roi).setTo(255, animal->near);
}

Subtractor FirstLook(const Subtractor& s, int first_threshold) {
  Subtractor first = s;
  std::fill(first.threshold.data.begin(), first.threshold.data.end(),
            static_cast<uint8_t>(std::clamp(first_threshold, 0, 255)));
  return first;
}

// NoiseFloorLearner::Apply: per pixel, the kPercentile rank among the
// frames where the animal is away (their 255s sort after it). Most background
// pixels sit inside their 3x3 range in most frames: the value is then 0.
void RaiseThresholds(const std::vector<cv::Mat>& diffs, const std::vector<NearAnimal>& animals,
                     int lanes, Subtractor* s) {
  constexpr double kPercentile = 0.75;  // robust to frames where a leg was missed
  constexpr int kMargin = 3, kMaxThreshold = 60, kMinSamples = 3;
  const int px = static_cast<int>(s->threshold.data.size());
  const int n = std::min<int>(static_cast<int>(diffs.size()), 255);  // counted in bytes
  lanes = std::max(1, lanes);
  std::vector<uint8_t> count(px, static_cast<uint8_t>(n)), rank(px, 0), value(px);
  const int width = s->threshold.width;
  for (int k = 0; k < n; ++k) {
    const NearAnimal& a = animals[k];
    for (int y = 0; y < a.roi.height; ++y) {
      const uint8_t* m = a.near.ptr<uint8_t>(y);
      uint8_t* c = &count[static_cast<size_t>(a.roi.y + y) * width + a.roi.x];
      for (int x = 0; x < a.roi.width; ++x) c[x] -= m[x] != 0;
    }
  }
  for (int i = 0; i < px; ++i)
    if (count[i] >= kMinSamples) rank[i] = static_cast<uint8_t>(kPercentile * (count[i] - 1));
  RunLanes(lanes, [&](int l) {
    const int i0 = static_cast<int>(static_cast<int64_t>(px) * l / lanes);
    const int i1 = static_cast<int>(static_cast<int64_t>(px) * (l + 1) / lanes);
    std::vector<const uint8_t*> values(n);
    for (int k = 0; k < n; ++k) values[k] = diffs[k].ptr<uint8_t>(0) + i0;
    std::vector<uint8_t> scratch;
    SelectRank(values, std::vector<int>(n, 0), std::vector<int>(n, i1 - i0), &rank[i0], i1 - i0,
               &value[i0], &scratch);
  });
  for (int i = 0; i < px; ++i) {
    if (count[i] < kMinSamples) continue;
    const int t = std::min(kMaxThreshold, value[i] + kMargin);
    s->threshold.data[i] = static_cast<uint8_t>(std::max<int>(s->threshold.data[i], t));
  }
}

}  // namespace

struct NoiseFloorLearner::State {
  Subtractor first;
  double max_hole_fraction = 0;
  Workspace ws;
  PixelBox around;
  Image raw;
  std::vector<cv::Mat> diffs;
  std::vector<NearAnimal> animals;
  std::vector<PixelBox> hints;
};

NoiseFloorLearner::NoiseFloorLearner(const Subtractor& s, int first_threshold,
                                     double max_hole_fraction)
    : state_(std::make_unique<State>()) {
  state_->first = FirstLook(s, first_threshold);
  state_->max_hole_fraction = max_hole_fraction;
}
NoiseFloorLearner::~NoiseFloorLearner() = default;

void NoiseFloorLearner::Look(const Image& frame) {
  State& st = *state_;
  if (st.diffs.size() >= 255) return;  // counted in bytes
  st.diffs.emplace_back(), st.animals.emplace_back();
  DifferenceAwayFromAnimal(frame, st.first, st.max_hole_fraction, &st.ws, &st.around, &st.raw,
                           &st.diffs.back(), &st.animals.back());
  st.hints.push_back(st.around);
}

const std::vector<PixelBox>& NoiseFloorLearner::hints() const { return state_->hints; }

void NoiseFloorLearner::Apply(Subtractor* s, int lanes) const {
  RaiseThresholds(state_->diffs, state_->animals, lanes, s);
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
