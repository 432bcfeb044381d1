// A small deterministic k-means (Lloyd's iterations, k-means++ seeding from a
// fixed-seed std::mt19937, several restarts, least inertia kept). Hand-written
// rather than OpenCV's cv::kmeans because core must not include OpenCV outside
// its video adapters, and a fixed, documented seeding keeps key choices
// reproducible across OpenCV versions.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "keyanim/base/status.h"

namespace keyanim {

struct KMeansOptions {
  int restarts = 10;
  int max_iterations = 100;
  unsigned seed = 2004;
  Status Validate() const;
};

struct KMeansResult {
  Eigen::MatrixXd centroids;  // k x d
  std::vector<int> labels;    // N, in [0, k)
  double inertia = 0.0;       // Σ squared distance to the assigned centroid
};

// `points` is N x d. InvalidArgument when k < 1, k > N or the points hold
// fewer than k distinct rows.
Result<KMeansResult> KMeans(const Eigen::MatrixXd& points, int k,
                            const KMeansOptions& options = {});

}  // namespace keyanim
