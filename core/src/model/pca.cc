#include "keyanim/model/pca.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

namespace keyanim {

Status PcaOptions::Validate() const {
  if (!(energy_fraction > 0.0 && energy_fraction <= 1.0))
    return InvalidArgument("PCA energy fraction must be in (0, 1], got " +
                           std::to_string(energy_fraction));
  if (min_components < 0)
    return InvalidArgument("PCA min_components must be >= 0, got " +
                           std::to_string(min_components));
  if (!(rank_tolerance >= 0.0 && rank_tolerance < 1.0))
    return InvalidArgument("PCA rank_tolerance must be in [0, 1)");
  return Status::Ok();
}

Result<PcaResult> ComputePca(const Eigen::MatrixXd& frames, const PcaOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const Eigen::Index n = frames.rows();
  if (n < 2) return InvalidArgument("PCA needs at least 2 frames, got " + std::to_string(n));
  if (frames.cols() < 1) return InvalidArgument("PCA: frames have no pixels");
  if (!frames.allFinite()) return InvalidArgument("PCA: frames contain NaN or infinite values");

  PcaResult result;
  result.mean = frames.colwise().mean().transpose();
  const Eigen::MatrixXd centred = frames.rowwise() - result.mean.transpose();
  // Snapshot method: X Xᵀ = U Λ Uᵀ gives XᵀX's eigenvectors E = Xᵀ U Λ^(-1/2)
  // with the same non-zero eigenvalues, for an n x n instead of a p x p problem.
  const Eigen::MatrixXd gram = centred * centred.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  if (solver.info() != Eigen::Success) return Internal("PCA: eigen-decomposition failed");
  const Eigen::VectorXd ascending = solver.eigenvalues();
  const double largest = ascending(n - 1);
  if (!(largest > 0.0)) return FailedPrecondition("PCA: all frames are identical (no variance)");
  int rank = 0;
  while (rank < n && ascending(n - 1 - rank) > options.rank_tolerance * largest) ++rank;

  result.eigenvalues.resize(rank);
  for (int k = 0; k < rank; ++k) result.eigenvalues(k) = ascending(n - 1 - k);
  const double total = result.eigenvalues.sum();
  result.energy_curve.resize(rank);
  double running = 0.0;
  for (int k = 0; k < rank; ++k) {
    running += result.eigenvalues(k);
    result.energy_curve(k) = running / total;
  }
  int nv = 1;
  // The tiny slack keeps energy_fraction = 1 from failing on rounding.
  while (nv < rank && result.energy_curve(nv - 1) < options.energy_fraction - 1e-12) ++nv;
  nv = std::max(nv, std::min(options.min_components, rank));

  result.components.resize(frames.cols(), nv);
  for (int k = 0; k < nv; ++k) {
    const Eigen::VectorXd u = solver.eigenvectors().col(n - 1 - k);
    Eigen::VectorXd e = centred.transpose() * u / std::sqrt(result.eigenvalues(k));
    // A deterministic sign: the first pixel of (nearly, 0.1 %) largest magnitude is
    // positive; the slack makes the rule immune to rounding between equal pixels.
    const double top = e.cwiseAbs().maxCoeff();
    Eigen::Index arg = 0;
    while (std::abs(e(arg)) < 0.999 * top) ++arg;
    if (e(arg) < 0) e = -e;
    result.components.col(k) = e.normalized();
  }
  result.trajectories = centred * result.components;
  result.energy_kept = result.energy_curve(nv - 1);
  return result;
}

}  // namespace keyanim
