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
  cv::Mat samples;
  for (int y = 0; y < lab.rows; ++y)
    for (int x = 0; x < lab.cols; ++x) {
      if (y >= band && y < lab.rows - band && x >= band && x < lab.cols - band) continue;
      const cv::Vec3b p = lab.at<cv::Vec3b>(y, x);
      samples.push_back(cv::Mat(cv::Matx13f(p[0], p[1], p[2])));
    }
  return samples;
}

}  // namespace

Image BorderContrastMask(const Image& frame, const BorderContrastParams& params) {
  cv::Mat lab;
  cv::cvtColor(View(frame), lab, cv::COLOR_BGR2Lab);
  const int band =
      std::max(2, static_cast<int>(params.band_fraction * std::min(lab.rows, lab.cols)));
  const cv::Mat samples = BorderSamples(lab, band);
  Image mask = Image::Zeros(frame.width, frame.height, 1);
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
