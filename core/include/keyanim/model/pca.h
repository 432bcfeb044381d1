// PCA of n silhouettes (method.md section 2): X is n x p (one frame per row,
// p = pixels), centred on the mean image. The principal components are the
// eigenvectors of XᵀX, computed through the n x n Gram matrix X Xᵀ (snapshot
// method): a p x p matrix is never formed, so memory is O(n p + n²).
#pragma once

#include <Eigen/Core>

#include "keyanim/base/status.h"

namespace keyanim {

struct PcaOptions {
  // Keep the fewest leading components whose eigenvalues sum to at least this
  // fraction of the total (0, 1]. 1 keeps every non-degenerate component.
  double energy_fraction = 0.95;
  // Keep at least this many components (clamped to the rank); 0 = no minimum.
  int min_components = 0;
  // Eigenvalues below rank_tolerance * largest eigenvalue are treated as zero
  // (the centred data of n frames has rank <= n - 1).
  double rank_tolerance = 1e-10;
  Status Validate() const;
};

struct PcaResult {
  Eigen::VectorXd mean;         // p: the mean image
  Eigen::MatrixXd components;   // p x nv: orthonormal columns E, decreasing eigenvalue
  Eigen::VectorXd eigenvalues;  // r: every non-degenerate eigenvalue of XᵀX, decreasing (r = rank)
  Eigen::VectorXd
      energy_curve;  // r: cumulative fraction of energy kept by the first k+1 components
  Eigen::MatrixXd trajectories;  // n x nv: (x_i - mean) E, one row per frame
  double energy_kept = 0.0;      // energy_curve(nv - 1)
  int num_components() const { return static_cast<int>(components.cols()); }
};

// `frames` is n x p (row i = frame i's pixels, any consistent scale).
// Errors: InvalidArgument for bad options, fewer than 2 frames, non-finite
// values; FailedPrecondition when all frames are identical (no variance).
Result<PcaResult> ComputePca(const Eigen::MatrixXd& frames, const PcaOptions& options = {});

}  // namespace keyanim
