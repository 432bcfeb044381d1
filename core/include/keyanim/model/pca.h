// PCA of n silhouettes (docs/method.md §3): X is n x p (one frame per row,
// p = pixels), centred on the mean image. The principal components are the
// eigenvectors of XᵀX.
//  - n ≤ kDensePcaMaxFrames: every eigenpair, from the n x n Gram matrix X Xᵀ
//    (snapshot method); memory O(n p + n²) doubles (a FrameRows input is first
//    made the n x p matrix).
//  - longer clips: only the leading eigenpairs (at least kPartialComponents, as
//    many more as the energy fraction and min_components need), by implicitly
//    restarted Lanczos on XᵀX or X Xᵀ (the smaller), centring on the fly and
//    reading X a block of rows at a time. Memory beyond the input:
//    O(min(n, p) · components + n · components) doubles and, for a FrameRows
//    input, one block of kFrameBlockRows x p doubles and the bytes of the
//    pixels that vary, packed (n x q bytes, q ≤ p): no n x p matrix of
//    doubles. The energy curve stays exact (the total is the trace ‖X‖²) but
//    covers the computed eigenvalues only.
#pragma once

#include <Eigen/Core>

#include "keyanim/base/status.h"
#include "keyanim/model/frame_rows.h"

namespace keyanim {

// Clips up to this many frames get the dense solver; longer ones the partial one.
constexpr int kDensePcaMaxFrames = 2000;
// The partial solver reports the fewest of kPartialComponents · 2^k leading
// eigenpairs (at most the rank) that meet the options; it solves for
// 2 · kPartialComponents at once: one Lanczos run, where solving for 24 and
// then for more when they do not suffice takes two.
constexpr int kPartialComponents = 24;

// Which eigensolver: kAuto picks dense up to kDensePcaMaxFrames frames.
enum class PcaSolver { kAuto, kDense, kPartial };

struct PcaOptions {
  // Keep the fewest leading components whose eigenvalues sum to at least this
  // fraction of the total (0, 1]. 1 keeps every non-degenerate component.
  double energy_fraction = 0.95;
  // Keep at least this many components (clamped to the rank); 0 = no minimum.
  int min_components = 0;
  // Eigenvalues below rank_tolerance * largest eigenvalue are treated as zero
  // (the centred data of n frames has rank <= n - 1).
  double rank_tolerance = 1e-10;
  PcaSolver solver = PcaSolver::kAuto;
  Status Validate() const;
};

struct PcaResult {
  Eigen::VectorXd mean;        // p: the mean image
  Eigen::MatrixXd components;  // p x nv: orthonormal columns E, decreasing eigenvalue
  // r: the non-degenerate eigenvalues of XᵀX, decreasing: all of them (r = rank) on the
  // dense path, the leading ones computed (r ≥ nv) on the partial path.
  Eigen::VectorXd eigenvalues;
  Eigen::VectorXd
      energy_curve;  // r: cumulative fraction of the total energy kept by the first k+1 components
  Eigen::MatrixXd trajectories;  // n x nv: (x_i - mean) E, one row per frame
  double energy_kept = 0.0;      // energy_curve(nv - 1)
  int num_components() const { return static_cast<int>(components.cols()); }
};

// `frames` is n x p (row i = frame i's pixels, any consistent scale).
// Errors: InvalidArgument for bad options, fewer than 2 frames, non-finite
// values; FailedPrecondition when all frames are identical (no variance).
Result<PcaResult> ComputePca(const Eigen::MatrixXd& frames, const PcaOptions& options = {});
// The same PCA of 8-bit frames (n x p bytes, read as byte / 255): on the
// dense path bit-identical to ComputePca(frames.ToMatrix()); on the partial
// path equal to it to rounding (the blocks sum in another order; pixels equal
// in every frame, exactly 0 once centred, are left out of the Lanczos
// solve), with no n x p matrix of doubles. `frames` is only read, during the call.
Result<PcaResult> ComputePca(const FrameRows& frames, const PcaOptions& options = {});

}  // namespace keyanim
