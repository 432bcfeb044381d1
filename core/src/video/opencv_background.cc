// OpenCV adapter for the background models: median image, panning mosaic,
// k-means colour model (background_model.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "background_model.h"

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

Mosaic BuildMosaic(const std::vector<const Image*>& frames,
                   const std::vector<std::array<double, 2>>& offsets) {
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
  const int n = static_cast<int>(frames.size());
  // Row by row: every frame covering mosaic row `my` is shifted (bilinear,
  // with weights constant over the frame since the motion is a translation)
  // into a row buffer, then each pixel takes the median of the frames that
  // cover it. The buffer is n rows of the mosaic, not n mosaic images.
  std::vector<uint8_t> rows(static_cast<size_t>(n) * mw * 3);
  std::vector<int> x_begin(n), x_end(n);
  std::vector<uint8_t> v(n);
  for (int my = 0; my < mh; ++my) {
    for (int k = 0; k < n; ++k) {
      const double fx = offsets[k][0] + m.origin_x, fy = offsets[k][1] + m.origin_y;
      const double qy = my - fy;  // frame row (continuous index)
      x_begin[k] = x_end[k] = 0;
      if (qy < 0 || qy > h - 1) continue;
      const int y0 = std::min(static_cast<int>(qy), h - 1), y1 = std::min(y0 + 1, h - 1);
      const double wy = qy - y0;
      const int xb = static_cast<int>(std::ceil(fx));
      const int xe = static_cast<int>(std::floor(fx + w - 1)) + 1;
      const double qx0 = xb - fx;  // frame column of mosaic column xb
      const int ix = static_cast<int>(qx0);
      const double wx = qx0 - ix;
      const uint8_t* r0 = &frames[k]->data[static_cast<size_t>(y0) * w * 3];
      const uint8_t* r1 = &frames[k]->data[static_cast<size_t>(y1) * w * 3];
      uint8_t* dst = &rows[(static_cast<size_t>(k) * mw) * 3];
      for (int mx = std::max(0, xb); mx < std::min(mw, xe); ++mx) {
        const int a = std::min(ix + (mx - xb), w - 1), b = std::min(a + 1, w - 1);
        for (int c = 0; c < 3; ++c) {
          const double top = r0[a * 3 + c] * (1 - wx) + r0[b * 3 + c] * wx;
          const double bot = r1[a * 3 + c] * (1 - wx) + r1[b * 3 + c] * wx;
          dst[mx * 3 + c] = static_cast<uint8_t>(top * (1 - wy) + bot * wy + 0.5);
        }
      }
      x_begin[k] = std::max(0, xb), x_end[k] = std::min(mw, xe);
    }
    uint8_t* out = &m.image.data[static_cast<size_t>(my) * mw * 3];
    for (int mx = 0; mx < mw; ++mx) {
      for (int c = 0; c < 3; ++c) {
        int count = 0;
        for (int k = 0; k < n; ++k)
          if (mx >= x_begin[k] && mx < x_end[k]) v[count++] = rows[(k * mw + mx) * 3 + c];
        out[mx * 3 + c] = count ? MedianOf(v.data(), count) : 0;
      }
    }
  }
  return m;
}

Image MosaicWindow(const Mosaic& mosaic, double x, double y, int width, int height) {
  cv::Mat window;
  // getRectSubPix takes the centre in index coordinates.
  const cv::Point2f centre(static_cast<float>(x + mosaic.origin_x + (width - 1) / 2.0),
                           static_cast<float>(y + mosaic.origin_y + (height - 1) / 2.0));
  cv::getRectSubPix(View(mosaic.image), cv::Size(width, height), centre, window);
  Image out = Image::Zeros(width, height, 3);
  for (int r = 0; r < height; ++r)
    std::memcpy(&out.data[static_cast<size_t>(r) * width * 3], window.ptr(r),
                static_cast<size_t>(width) * 3);
  return out;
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
