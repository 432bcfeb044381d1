// OpenCV adapter for the background models: median image, panning mosaic,
// k-means colour model (background_model.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "background_model.h"
#include "base/lanes.h"
#include "opencv_rank_select.h"

namespace keyanim::internal {
namespace {

cv::Mat View(const Image& im) {
  return cv::Mat(im.height, im.width, CV_MAKETYPE(CV_8U, im.channels),
                 const_cast<uint8_t*>(im.data.data()));
}

uint8_t MedianOf(uint8_t* v, int n) {
  std::nth_element(v, v + n / 2, v + n);
  return v[n / 2];
}

}  // namespace

Image MedianImage(const std::vector<const Image*>& frames) {
  const Image& first = *frames.front();
  Image out = Image::Zeros(first.width, first.height, first.channels);
  std::vector<uint8_t> v(frames.size());
  const int n = static_cast<int>(frames.size());
  for (size_t i = 0; i < out.data.size(); ++i) {
    for (int k = 0; k < n; ++k) v[k] = frames[k]->data[i];
    out.data[i] = MedianOf(v.data(), n);
  }
  return out;
}

namespace {

// One frame's share of a mosaic row: its pixels shifted (bilinear, weights
// constant over the frame since the motion is a translation) into `dst`,
// mosaic columns [*begin, *end); an empty range when it does not cover the row.
void ShiftedRow(const Image& frame, double fx, double fy, int my, int mw, uint8_t* dst, int* begin,
                int* end) {
  const int w = frame.width, h = frame.height;
  *begin = *end = 0;
  const double qy = my - fy;  // frame row (continuous index)
  if (qy < 0 || qy > h - 1) return;
  const int y0 = std::min(static_cast<int>(qy), h - 1), y1 = std::min(y0 + 1, h - 1);
  const float wy = static_cast<float>(qy - y0);
  const int xb = static_cast<int>(std::ceil(fx));
  const int xe = static_cast<int>(std::floor(fx + w - 1)) + 1;
  const double qx0 = xb - fx;  // frame column of mosaic column xb
  const int ix = static_cast<int>(qx0);
  const float wx = static_cast<float>(qx0 - ix);
  const uint8_t* r0 = &frame.data[static_cast<size_t>(y0) * w * 3];
  const uint8_t* r1 = &frame.data[static_cast<size_t>(y1) * w * 3];
  const int mb = std::max(0, xb), me = std::min(mw, xe);
  if (me <= mb) return;
  // Byte j of the mosaic row reads frame byte j + shift and its right
  // neighbour j + shift + 3; the frame's last column has none and takes its
  // own value.
  const int shift = (ix - xb) * 3;
  int last = me * 3;
  if (ix + (me - 1 - xb) + 1 > w - 1) last = (me - 1) * 3;
  auto lerp = [&](int j, int right) {
    const float top = r0[j + shift] + (r0[right] - r0[j + shift]) * wx;
    const float bot = r1[j + shift] + (r1[right] - r1[j + shift]) * wx;
    return static_cast<uint8_t>(top + (bot - top) * wy + 0.5f);
  };
  for (int j = mb * 3; j < last; ++j) dst[j] = lerp(j, j + shift + 3);
  for (int j = last; j < me * 3; ++j) dst[j] = lerp(j, j + shift);
  *begin = mb, *end = me;
}

// Per byte j of a mosaic row, the median (element count / 2 of the sorted
// values, as nth_element gives) of rows[k][j] over the k whose range covers
// j; 0 where none does.
void MedianRow(const std::vector<uint8_t>& rows, int n, int mw, const std::vector<int>& begin,
               const std::vector<int>& end, uint8_t* out, std::vector<uint8_t>* scratch) {
  const int bytes = mw * 3;
  std::vector<int> count(bytes, 0), b(n), e(n);
  std::vector<const uint8_t*> values(n);
  for (int k = 0; k < n; ++k) {
    values[k] = &rows[static_cast<size_t>(k) * bytes], b[k] = begin[k] * 3, e[k] = end[k] * 3;
    for (int j = b[k]; j < e[k]; ++j) ++count[j];
  }
  std::vector<uint8_t> rank(bytes);
  for (int j = 0; j < bytes; ++j) rank[j] = static_cast<uint8_t>(count[j] / 2);
  SelectRank(values, b, e, rank.data(), bytes, out, scratch);
  for (int j = 0; j < bytes; ++j)
    if (!count[j]) out[j] = 0;
}

}  // namespace

Mosaic BuildMosaic(const std::vector<const Image*>& frames,
                   const std::vector<std::array<double, 2>>& offsets, int lanes) {
  const int w = frames.front()->width, h = frames.front()->height;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  for (const auto& o : offsets) {
    min_x = std::min(min_x, o[0]), max_x = std::max(max_x, o[0]);
    min_y = std::min(min_y, o[1]), max_y = std::max(max_y, o[1]);
  }
  Mosaic m;
  m.origin_x = -std::floor(min_x), m.origin_y = -std::floor(min_y);
  const int mw = w + static_cast<int>(std::ceil(max_x) - std::floor(min_x)) + 1;
  const int mh = h + static_cast<int>(std::ceil(max_y) - std::floor(min_y)) + 1;
  m.image = Image::Zeros(mw, mh, 3);
  // Medians are counted in bytes: SilhouetteOptions::Validate keeps the
  // samples under 255; a caller passing more gets the first 255.
  const int n = std::min<int>(static_cast<int>(frames.size()), 255);
  // Row by row: each lane's buffer is n rows of the mosaic, not n mosaic images.
  RunLanes(std::max(1, lanes), [&](int lane) {
    std::vector<uint8_t> rows(static_cast<size_t>(n) * mw * 3), scratch;
    std::vector<int> begin(n), end(n);
    for (int my = lane; my < mh; my += std::max(1, lanes)) {
      for (int k = 0; k < n; ++k)
        ShiftedRow(*frames[k], offsets[k][0] + m.origin_x, offsets[k][1] + m.origin_y, my, mw,
                   &rows[static_cast<size_t>(k) * mw * 3], &begin[k], &end[k]);
      MedianRow(rows, n, mw, begin, end, &m.image.data[static_cast<size_t>(my) * mw * 3], &scratch);
    }
  });
  return m;
}

Result<ColorModel> FitColorModel(const Image& frame, int k, const int hint_bgr[3], int hint_x,
                                 int hint_y) {
  cv::Mat lab;
  cv::cvtColor(View(frame), lab, cv::COLOR_BGR2Lab);
  // Every second pixel in each direction is plenty for k centres, and 4x faster.
  cv::Mat samples;
  for (int y = 0; y < lab.rows; y += 2)
    for (int x = 0; x < lab.cols; x += 2) {
      const cv::Vec3b p = lab.at<cv::Vec3b>(y, x);
      samples.push_back(cv::Mat(cv::Matx13f(p[0], p[1], p[2])));
    }
  if (samples.rows < k) return InvalidArgument("frame too small for k-means");
  cv::Mat labels, centres;
  cv::theRNG().state = 0x6b657961;  // fixed seed: deterministic clusters
  try {
    cv::kmeans(samples, k, labels,
               cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 0.5), 3,
               cv::KMEANS_PP_CENTERS, centres);
  } catch (const cv::Exception& e) {
    return Internal(std::string("k-means failed: ") + e.what());
  }
  ColorModel model;
  for (int i = 0; i < k; ++i)
    model.centres.push_back(
        {centres.at<float>(i, 0), centres.at<float>(i, 1), centres.at<float>(i, 2)});
  auto nearest = [&](const cv::Vec3b& p) {
    int best = 0;
    float best_d = std::numeric_limits<float>::max();
    for (int i = 0; i < k; ++i) {
      float d = 0;
      for (int c = 0; c < 3; ++c) d += (p[c] - model.centres[i][c]) * (p[c] - model.centres[i][c]);
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  };
  if (hint_bgr && hint_bgr[0] >= 0) {
    cv::Mat one(1, 1, CV_8UC3, cv::Scalar(hint_bgr[0], hint_bgr[1], hint_bgr[2])), one_lab;
    cv::cvtColor(one, one_lab, cv::COLOR_BGR2Lab);
    model.animal = nearest(one_lab.at<cv::Vec3b>(0, 0));
    return model;
  }
  if (hint_x >= 0) {
    if (hint_x >= frame.width || hint_y < 0 || hint_y >= frame.height)
      return InvalidArgument("hint pixel (" + std::to_string(hint_x) + ", " +
                             std::to_string(hint_y) + ") is outside the frame");
    model.animal = nearest(lab.at<cv::Vec3b>(hint_y, hint_x));
    return model;
  }
  std::vector<double> total(k, 0), border(k, 0);
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) {
      const int c = nearest(lab.at<cv::Vec3b>(y, x));
      total[c] += 1;
      if (x == 0 || y == 0 || x == lab.cols - 1 || y == lab.rows - 1) border[c] += 1;
    }
  double best = std::numeric_limits<double>::max();
  for (int i = 0; i < k; ++i) {
    if (total[i] == 0) continue;
    const double score = border[i] / total[i];
    if (score < best || (score == best && total[i] < total[model.animal]))
      best = score, model.animal = i;
  }
  return model;
}

Image ColorMask(const Image& frame, const ColorModel& model) {
  cv::Mat lab;
  cv::cvtColor(View(frame), lab, cv::COLOR_BGR2Lab);
  Image mask = Image::Zeros(frame.width, frame.height, 1);
  const int k = static_cast<int>(model.centres.size());
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < lab.cols; ++x) {
      int best = 0;
      float best_d = std::numeric_limits<float>::max();
      for (int i = 0; i < k; ++i) {
        float d = 0;
        for (int c = 0; c < 3; ++c)
          d += (row[x][c] - model.centres[i][c]) * (row[x][c] - model.centres[i][c]);
        if (d < best_d) best_d = d, best = i;
      }
      if (best == model.animal) mask.at(x, y) = 255;
    }
  }
  return mask;
}

}  // namespace keyanim::internal
