#include "keyanim/keys/cluster.h"

#include <algorithm>
#include <limits>
#include <string>

namespace keyanim {

Status ClusterKeyOptions::Validate() const {
  if (num_control_points < 0)
    return InvalidArgument("cluster keys: num_control_points must be >= 0");
  KEYANIM_RETURN_IF_ERROR(spline.Validate());
  return kmeans.Validate();
}

Result<ClusterKeyResult> SelectKeysByCluster(const Eigen::MatrixXd& trajectories, int num_keys,
                                             const ClusterKeyOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(trajectories.rows());
  if (trajectories.cols() < 2)
    return InvalidArgument("cluster keys need at least 2 components (PC1, PC2)");
  if (num_keys < 1 || num_keys > n)
    return InvalidArgument("cluster keys: " + std::to_string(num_keys) + " keys for " +
                           std::to_string(n) + " frames");
  int controls =
      options.num_control_points > 0 ? options.num_control_points : std::max(2 * num_keys, n / 6);
  controls = std::clamp(controls, num_keys, n);
  KEYANIM_ASSIGN_OR_RETURN(SplineKeyResult spline,
                           SelectKeysBySpline(trajectories, controls, options.spline));
  ClusterKeyResult out;
  out.control_points = spline.keys;
  Eigen::MatrixXd plane(controls, 2);
  for (int i = 0; i < controls; ++i) plane.row(i) = trajectories.row(out.control_points[i]).head(2);
  KEYANIM_ASSIGN_OR_RETURN(KMeansResult km, KMeans(plane, num_keys, options.kmeans));
  out.labels = km.labels;
  for (int c = 0; c < num_keys; ++c) {
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (int i = 0; i < controls; ++i) {
      if (km.labels[i] != c) continue;
      const double d = (plane.row(i) - km.centroids.row(c)).squaredNorm();
      if (d < bd) bd = d, best = out.control_points[i];
    }
    if (best < 0) return Internal("cluster keys: class " + std::to_string(c) + " is empty");
    out.keys.push_back(best);
  }
  std::sort(out.keys.begin(), out.keys.end());
  return out;
}

}  // namespace keyanim
