// OpenCV adapter for the border-contrast mask (border_contrast.h): Lab
// conversion and k-means of the border band.
#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "keyanim/video/segmentation.h"
#include "video/opencv_image.h"
#include "video/segmentation/border_contrast.h"

namespace keyanim::internal {
namespace {

// The Lab colours of the band `band` pixels wide along the frame's edges.
cv::Mat BorderSamples(const cv::Mat& lab, int band) {
  const int inner_w = std::max(0, lab.cols - 2 * band), inner_h = std::max(0, lab.rows - 2 * band);
  cv::Mat samples(lab.rows * lab.cols - inner_w * inner_h, 3, CV_32F);
  int n = 0;
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) {
      if (y >= band && y < lab.rows - band && x >= band && x < lab.cols - band) continue;
      const cv::Vec3b p = lab.at<cv::Vec3b>(y, x);
      float* row = samples.ptr<float>(n++);
      row[0] = p[0], row[1] = p[1], row[2] = p[2];
    }
  return samples.rowRange(0, n);
}

}  // namespace

Image BorderContrastMask(const Image& frame, const BorderContrastParams& params) {
  cv::Mat small = View(frame), lab;
  if (params.downscale > 1)
    cv::resize(small, small,
               cv::Size((frame.width + params.downscale - 1) / params.downscale,
                        (frame.height + params.downscale - 1) / params.downscale),
               0, 0, cv::INTER_AREA);
  cv::cvtColor(small, lab, cv::COLOR_BGR2Lab);
  const int band =
      std::max(2, static_cast<int>(params.band_fraction * std::min(lab.rows, lab.cols)));
  const cv::Mat samples = BorderSamples(lab, band);
  Image mask = Image::Zeros(lab.cols, lab.rows, 1);
  const int k = std::min(params.clusters, samples.rows);
  if (k < 1) return mask;
  cv::Mat labels, centres;
  cv::theRNG().state = 0x626f7264;  // fixed seed: deterministic clusters
  cv::kmeans(samples, k, labels,
             cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 0.5), 2,
             cv::KMEANS_PP_CENTERS, centres);
  const float t2 = static_cast<float>(params.threshold * params.threshold);
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < lab.cols; ++x) {
      float best = std::numeric_limits<float>::max();
      for (int i = 0; i < k; ++i) {
        float d = 0;
        for (int c = 0; c < 3; ++c) {
          const float e = row[x][c] - centres.at<float>(i, c);
          d += e * e;
        }
        best = std::min(best, d);
      }
      if (best > t2) mask.at(x, y) = 255;
    }
  }
  return CleanMask(mask, params.max_hole_fraction);
}

}  // namespace keyanim::internal
