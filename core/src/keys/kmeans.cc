#include "keyanim/keys/kmeans.h"

#include <limits>
#include <random>
#include <string>

namespace keyanim {

Status KMeansOptions::Validate() const {
  if (restarts < 1 || max_iterations < 1)
    return InvalidArgument("k-means: restarts and max_iterations must be >= 1");
  return Status::Ok();
}

namespace {

int Nearest(const Eigen::MatrixXd& c, const Eigen::RowVectorXd& p, double* dist2) {
  int best = 0;
  double bd = std::numeric_limits<double>::infinity();
  for (int j = 0; j < c.rows(); ++j) {
    const double d = (c.row(j) - p).squaredNorm();
    if (d < bd) bd = d, best = j;
  }
  *dist2 = bd;
  return best;
}

Eigen::MatrixXd SeedPlusPlus(const Eigen::MatrixXd& pts, int k, std::mt19937& rng) {
  const int n = static_cast<int>(pts.rows());
  Eigen::MatrixXd c(k, pts.cols());
  c.row(0) = pts.row(std::uniform_int_distribution<int>(0, n - 1)(rng));
  std::vector<double> d2(n);
  for (int j = 1; j < k; ++j) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      Nearest(c.topRows(j), pts.row(i), &d2[i]);
      total += d2[i];
    }
    double r = std::uniform_real_distribution<double>(0.0, total)(rng);
    int pick = n - 1;
    for (int i = 0; i < n; ++i) {
      if (d2[i] > 0 && (r -= d2[i]) <= 0) {
        pick = i;
        break;
      }
    }
    c.row(j) = pts.row(pick);
  }
  return c;
}

KMeansResult Lloyd(const Eigen::MatrixXd& pts, Eigen::MatrixXd c, int max_iterations) {
  const int n = static_cast<int>(pts.rows()), k = static_cast<int>(c.rows());
  KMeansResult r;
  r.labels.assign(n, -1);
  for (int it = 0; it < max_iterations; ++it) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      double d;
      const int l = Nearest(c, pts.row(i), &d);
      if (l != r.labels[i]) r.labels[i] = l, changed = true;
    }
    if (!changed) break;
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, pts.cols());
    std::vector<int> count(k, 0);
    for (int i = 0; i < n; ++i) sum.row(r.labels[i]) += pts.row(i), ++count[r.labels[i]];
    // An emptied cluster keeps its old centroid (rare with k-means++ seeding).
    for (int j = 0; j < k; ++j)
      if (count[j] > 0) c.row(j) = sum.row(j) / count[j];
  }
  r.inertia = 0.0;
  for (int i = 0; i < n; ++i) r.inertia += (pts.row(i) - c.row(r.labels[i])).squaredNorm();
  r.centroids = c;
  return r;
}

}  // namespace

Result<KMeansResult> KMeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(points.rows());
  if (k < 1 || k > n)
    return InvalidArgument("k-means: " + std::to_string(k) + " clusters for " + std::to_string(n) +
                           " points");
  int distinct = 0;
  for (int i = 0; i < n && distinct < k; ++i) {
    bool dup = false;
    for (int j = 0; j < i && !dup; ++j) dup = points.row(i) == points.row(j);
    distinct += !dup;
  }
  if (distinct < k)
    return InvalidArgument("k-means: fewer than " + std::to_string(k) + " distinct points");
  std::mt19937 rng(options.seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int r = 0; r < options.restarts; ++r) {
    KMeansResult res = Lloyd(points, SeedPlusPlus(points, k, rng), options.max_iterations);
    if (res.inertia < best.inertia) best = std::move(res);
  }
  return best;
}

}  // namespace keyanim
