// OpenCV adapter for the background models: median image, panning mosaic,
// k-means colour model (background_model.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "background_model.h"
#include "base/lanes.h"
#include "opencv_image.h"
#include "opencv_rank_select.h"

namespace keyanim::internal {

Image MedianImage(const std::vector<const Image*>& frames) {
  const Image& first = *frames.front();
  Image out = Image::Zeros(first.width, first.height, first.channels);
  const int n = std::min<int>(static_cast<int>(frames.size()), 255);  // counted in bytes
  const int len = static_cast<int>(out.data.size());
  std::vector<const uint8_t*> values;
  for (int k = 0; k < n; ++k) values.push_back(frames[k]->data.data());
  const std::vector<uint8_t> rank(len, static_cast<uint8_t>(n / 2));
  std::vector<uint8_t> scratch;
  SelectRank(values, std::vector<int>(n, 0), std::vector<int>(n, len), rank.data(), len,
             out.data.data(), &scratch);
  return out;
}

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
  // Each frame at its offset rounded to a whole pixel, as the frames are
  // later subtracted (SubtractAt): a frame then meets its own pixels in the
  // mosaic, and the median reads the frames' rows in place. Measured on the
  // pan clips against bilinear placement: mean IoU +0.005 to +0.010 on
  // three of four, -0.006 on the fourth.
  std::vector<int> px(n), py(n);
  for (int k = 0; k < n; ++k) {
    px[k] = static_cast<int>(std::lround(offsets[k][0] + m.origin_x));
    py[k] = static_cast<int>(std::lround(offsets[k][1] + m.origin_y));
  }
  const int row_bytes = mw * 3;
  RunLanes(std::max(1, lanes), [&](int lane) {
    std::vector<const uint8_t*> values;
    std::vector<int> begin, end, count(row_bytes + 1);
    std::vector<uint8_t> rank(row_bytes), scratch;
    for (int my = lane; my < mh; my += std::max(1, lanes)) {
      values.clear(), begin.clear(), end.clear();
      std::fill(count.begin(), count.end(), 0);
      for (int k = 0; k < n; ++k) {
        const int fy = my - py[k];
        if (fy < 0 || fy >= h) continue;
        values.push_back(&frames[k]->data[static_cast<size_t>(fy) * w * 3]);
        begin.push_back(px[k] * 3), end.push_back((px[k] + w) * 3);
        ++count[begin.back()], --count[end.back()];  // span edges; summed below
      }
      for (int j = 1; j < row_bytes; ++j) count[j] += count[j - 1];
      // The median: element count / 2 of the sorted values, as nth_element gives.
      for (int j = 0; j < row_bytes; ++j) rank[j] = static_cast<uint8_t>(count[j] / 2);
      uint8_t* out = &m.image.data[static_cast<size_t>(my) * row_bytes];
      SelectRank(values, begin, end, rank.data(), row_bytes, out, &scratch);
      for (int j = 0; j < row_bytes; ++j)
        if (!count[j]) out[j] = 0;  // no frame covers it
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
