#include "keyanim/model/pca.h"

#include <Spectra/SymEigsSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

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

namespace {

// A deterministic sign: the first pixel of (nearly, 0.1 %) largest magnitude is
// positive; the slack makes the rule immune to rounding between equal pixels.
void FixSign(Eigen::VectorXd* e) {
  const double top = e->cwiseAbs().maxCoeff();
  Eigen::Index arg = 0;
  while (std::abs((*e)(arg)) < 0.999 * top) ++arg;
  if ((*e)(arg) < 0) *e = -*e;
}

// Eigenvalues (decreasing, above the rank tolerance) -> energy curve and nv.
void FillEnergy(const Eigen::VectorXd& eigenvalues, double total, const PcaOptions& options,
                PcaResult* result, int* nv_out) {
  const int rank = static_cast<int>(eigenvalues.size());
  result->eigenvalues = eigenvalues;
  result->energy_curve.resize(rank);
  double running = 0.0;
  for (int k = 0; k < rank; ++k) {
    running += eigenvalues(k);
    result->energy_curve(k) = running / total;
  }
  int nv = 1;
  // The tiny slack keeps energy_fraction = 1 from failing on rounding.
  while (nv < rank && result->energy_curve(nv - 1) < options.energy_fraction - 1e-12) ++nv;
  *nv_out = std::max(nv, std::min(options.min_components, rank));
}

// Every eigenpair, from the n x n Gram matrix (snapshot method): X Xᵀ = U Λ Uᵀ
// gives XᵀX's eigenvectors E = Xᵀ U Λ^(-1/2) with the same non-zero eigenvalues.
Status DensePca(const Eigen::MatrixXd& centred, const PcaOptions& options, PcaResult* result) {
  const Eigen::Index n = centred.rows();
  const Eigen::MatrixXd gram = centred * centred.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  if (solver.info() != Eigen::Success) return Internal("PCA: eigen-decomposition failed");
  const Eigen::VectorXd ascending = solver.eigenvalues();
  const double largest = ascending(n - 1);
  if (!(largest > 0.0)) return FailedPrecondition("PCA: all frames are identical (no variance)");
  int rank = 0;
  while (rank < n && ascending(n - 1 - rank) > options.rank_tolerance * largest) ++rank;
  const Eigen::VectorXd eigenvalues = ascending.tail(rank).reverse();
  int nv = 0;
  FillEnergy(eigenvalues, eigenvalues.sum(), options, result, &nv);
  result->components.resize(centred.cols(), nv);
  for (int k = 0; k < nv; ++k) {
    const Eigen::VectorXd u = solver.eigenvectors().col(n - 1 - k);
    Eigen::VectorXd e = centred.transpose() * u / std::sqrt(result->eigenvalues(k));
    FixSign(&e);
    result->components.col(k) = e.normalized();
  }
  result->trajectories = centred * result->components;
  return Status::Ok();
}

// The double matrix as a row source of one block (the whole matrix).
class MatrixRows {
 public:
  explicit MatrixRows(const Eigen::MatrixXd& x) : x_(x) {}
  Eigen::Index rows() const { return x_.rows(); }
  Eigen::Index cols() const { return x_.cols(); }
  template <class F>
  void ForEachBlock(F&& f) const {
    f(Eigen::Index{0}, x_);
  }

 private:
  const Eigen::MatrixXd& x_;
};

// The blocks the Lanczos product reads, in units where X = B / unit. The
// double matrix: itself, one block, unit 1. 8-bit frames: their byte values
// (unit 255: the conversion is exact and vectorises, 1 / 255² is applied once
// a product) in blocks of a few rows, small enough to stay in the cache
// between the product's two uses of a block, so a product reads each byte
// from memory once. Blocks of hundreds of rows of doubles would outgrow the
// cache (256 rows of a 96 x 48 crop: 9.4 MB) and be read twice.
struct OpUnits {
  template <class F>
  static void ForEachBlock(const MatrixRows& x, F&& f) {
    x.ForEachBlock(f);
  }
  template <class F>
  static void ForEachBlock(const FrameRows& x, F&& f) {
    x.ForEachByteBlock(std::max<Eigen::Index>(1, kOpBlockBytes / (8 * x.cols())), f);
  }
  static double Unit(const MatrixRows&) { return 1.0; }
  static double Unit(const FrameRows&) { return 255.0; }
  static constexpr Eigen::Index kOpBlockBytes = 512 * 1024;
};

// y = A x for A = X_cᵀ X_c (p x p) or X_c X_cᵀ (n x n), whichever is smaller,
// X_c = X − 1 μᵀ applied on the fly (no centred copy of X). Source (MatrixRows
// or FrameRows) hands X over a block of rows at a time (OpUnits): y
// accumulates the blocks' products, so no n x p matrix is needed.
template <class Source>
class CentredGramOp {
 public:
  using Scalar = double;
  CentredGramOp(const Source& x, const Eigen::VectorXd& mean)
      : x_(x), unit_(OpUnits::Unit(x)), mean_(mean * unit_), pixel_side_(x.cols() <= x.rows()) {}
  Eigen::Index rows() const { return pixel_side_ ? x_.cols() : x_.rows(); }
  Eigen::Index cols() const { return rows(); }
  bool pixel_side() const { return pixel_side_; }
  void perform_op(const double* in, double* out) const {
    Eigen::Map<const Eigen::VectorXd> v(in, rows());
    Eigen::Map<Eigen::VectorXd> y(out, rows());
    if (pixel_side_) {
      const double mean_v = mean_.dot(v);
      double t_sum = 0.0;
      y.setZero();
      OpUnits::ForEachBlock(x_, [&](Eigen::Index, const auto& xb) {
        t_.noalias() = xb * v;  // the block's rows of X_c v
        t_.array() -= mean_v;
        y.noalias() += xb.transpose() * t_;
        t_sum += t_.sum();
      });
      y -= mean_ * t_sum;
    } else {
      s_.setZero(x_.cols());
      OpUnits::ForEachBlock(x_, [&](Eigen::Index begin, const auto& xb) {
        s_.noalias() += xb.transpose() * v.segment(begin, xb.rows());
      });
      s_ -= mean_ * v.sum();  // X_cᵀ v
      OpUnits::ForEachBlock(x_, [&](Eigen::Index begin, const auto& xb) {
        y.segment(begin, xb.rows()).noalias() = xb * s_;
      });
      y.array() -= mean_.dot(s_);
    }
    if (unit_ != 1.0) y /= unit_ * unit_;
  }

 private:
  const Source& x_;
  double unit_;
  Eigen::VectorXd mean_;  // μ in the blocks' units
  bool pixel_side_;
  mutable Eigen::VectorXd t_, s_;
};

// ‖X − 1 μᵀ‖², the total energy (trace of XᵀX centred).
template <class Source>
double CentredSquaredNorm(const Source& x, const Eigen::VectorXd& mean) {
  double total = 0.0;
  x.ForEachBlock([&](Eigen::Index, const auto& xb) {
    total += (xb.rowwise() - mean.transpose()).squaredNorm();
  });
  return total;
}

// The first nv eigenvectors of the operator as unit components (p x nv):
// on the frame side E = X_cᵀ U, one pass over the blocks for all of them.
template <class Source>
void FillComponents(const Source& x, const CentredGramOp<Source>& op, const Eigen::MatrixXd& u,
                    int nv, PcaResult* result) {
  if (op.pixel_side()) {
    result->components = u.leftCols(nv);
  } else {
    result->components.setZero(x.cols(), nv);
    x.ForEachBlock([&](Eigen::Index begin, const auto& xb) {
      result->components.noalias() += xb.transpose() * u.block(begin, 0, xb.rows(), nv);
    });
    result->components -= result->mean * u.leftCols(nv).colwise().sum();
  }
  for (int k = 0; k < nv; ++k) {
    Eigen::VectorXd e = result->components.col(k);
    FixSign(&e);
    result->components.col(k) = e.normalized();
  }
}

// (x_i − μ) E for every frame: n x nv.
template <class Source>
void FillTrajectories(const Source& x, PcaResult* result) {
  result->trajectories.resize(x.rows(), result->components.cols());
  x.ForEachBlock([&](Eigen::Index begin, const auto& xb) {
    result->trajectories.middleRows(begin, xb.rows()).noalias() = xb * result->components;
  });
  result->trajectories.rowwise() -= (result->mean.transpose() * result->components);
}

// Spectra stops when every Ritz pair's residual ‖A u − θ u‖ is below
// tol · |θ|; A being symmetric, an eigenvalue lies within the residual of θ,
// so the eigenvalues are right to 1e-10 relative at worst (in practice to
// ~residual² / gap: 1e-14 on 10k-frame clips against 1e-12) and the
// components to ~1e-10 · λ / gap. Tighter costs restarts: 1e-12 takes 123
// products for a pan clip's 48 pairs, against 98.
constexpr double kLanczosTolerance = 1e-10;

// The leading nev eigenpairs of op (implicitly restarted Lanczos, Spectra):
// values decreasing, vectors dim x nev. Lanczos needs nev < ncv ≤ dim.
template <class Op>
Status SolveLeading(Op& op, Eigen::Index nev, Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  const Eigen::Index ncv = std::min<Eigen::Index>(op.rows(), 2 * nev + 1);
  Spectra::SymEigsSolver<Op> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, kLanczosTolerance);
  if (eigs.info() != Spectra::CompInfo::Successful)
    return Internal("PCA: the partial eigen-decomposition did not converge");
  *values = eigs.eigenvalues();
  *vectors = eigs.eigenvectors();
  return Status::Ok();
}

// Leading values above the rank tolerance.
int Rank(const Eigen::VectorXd& values, const PcaOptions& options) {
  int rank = 0;
  while (rank < values.size() && values(rank) > options.rank_tolerance * values(0)) ++rank;
  return rank;
}

// Whether the c leading values (of max_rank at most) answer the options: all
// the non-degenerate ones, or enough for the energy fraction and min_components.
bool Enough(const Eigen::VectorXd& values, Eigen::Index c, Eigen::Index max_rank, double total,
            const PcaOptions& options) {
  const int rank = Rank(values.head(c), options);
  if (rank < c || c == max_rank) return true;
  PcaResult r;
  int nv = 0;
  FillEnergy(values.head(rank), total, options, &r, &nv);
  return r.energy_curve(nv - 1) >= options.energy_fraction - 1e-12 &&
         options.min_components <= rank;
}

// The leading eigenpairs only, enough of them for the energy fraction: the
// total energy is the trace ‖X_c‖², so the curve is exact for the pairs
// computed. result->mean must be set. The pairs reported are the fewest of
// kPartialComponents · 2^k (at most the rank) that are enough. The first
// solve asks for twice kPartialComponents: ~100 products, where asking for 24
// then 48 when 24 fall short (a pan clip: 36 components) took 63 + 98, and
// the 24 are reported when they suffice (a fixed-camera clip: 63 before).
template <class Source>
Status PartialPca(const Source& frames, const PcaOptions& options, PcaResult* result) {
  const Eigen::Index n = frames.rows();
  const double total = CentredSquaredNorm(frames, result->mean);
  if (!(total > 0.0)) return FailedPrecondition("PCA: all frames are identical (no variance)");
  CentredGramOp<Source> op(frames, result->mean);
  const Eigen::Index dim = op.rows(), max_rank = std::min<Eigen::Index>(dim - 1, n - 1);
  if (max_rank < 1) return FailedPrecondition("PCA: too few pixels for the partial solver");
  const Eigen::Index first = std::min<Eigen::Index>(kPartialComponents, max_rank);
  for (Eigen::Index nev = std::min(2 * first, max_rank);; nev = std::min(2 * nev, max_rank)) {
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
    KEYANIM_RETURN_IF_ERROR(SolveLeading(op, nev, &values, &vectors));
    Eigen::Index c = first;
    while (c < nev && !Enough(values, c, max_rank, total, options)) c = std::min(2 * c, max_rank);
    if (!Enough(values, c, max_rank, total, options)) continue;
    int nv = 0;
    FillEnergy(values.head(Rank(values.head(c), options)), total, options, result, &nv);
    FillComponents(frames, op, vectors, nv, result);
    FillTrajectories(frames, result);
    return Status::Ok();
  }
}

Status CheckSize(Eigen::Index n, Eigen::Index p) {
  if (n < 2) return InvalidArgument("PCA needs at least 2 frames, got " + std::to_string(n));
  if (p < 1) return InvalidArgument("PCA: frames have no pixels");
  return Status::Ok();
}

bool UseDense(const PcaOptions& options, Eigen::Index n) {
  return options.solver == PcaSolver::kDense ||
         (options.solver == PcaSolver::kAuto && n <= kDensePcaMaxFrames);
}

}  // namespace

Result<PcaResult> ComputePca(const Eigen::MatrixXd& frames, const PcaOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  KEYANIM_RETURN_IF_ERROR(CheckSize(frames.rows(), frames.cols()));
  if (!frames.allFinite()) return InvalidArgument("PCA: frames contain NaN or infinite values");

  PcaResult result;
  result.mean = frames.colwise().mean().transpose();
  if (UseDense(options, frames.rows())) {
    const Eigen::MatrixXd centred = frames.rowwise() - result.mean.transpose();
    KEYANIM_RETURN_IF_ERROR(DensePca(centred, options, &result));
  } else {
    KEYANIM_RETURN_IF_ERROR(PartialPca(MatrixRows(frames), options, &result));
  }
  result.energy_kept = result.energy_curve(result.num_components() - 1);
  return result;
}

namespace {

// A view's bytes packed, n x q row-major: read ~100 times by Lanczos, where
// the view's short runs (a fixed-camera silhouette's varying pixels, 45 % of
// the crop) would bring in every cache line of every frame each time.
std::vector<uint8_t> PackedBytes(const FrameRows& view) {
  const Eigen::Index q = view.cols();
  std::vector<uint8_t> packed(static_cast<size_t>(view.rows() * q));
  view.ForEachByteBlock(kFrameBlockRows, [&](Eigen::Index begin, const FrameRows::Block& b) {
    for (Eigen::Index i = 0; i < b.size(); ++i)
      packed[static_cast<size_t>(begin * q + i)] = static_cast<uint8_t>(b.data()[i]);
  });
  return packed;
}

// The partial PCA of the pixels that vary only: a pixel equal in every frame
// is 0 in X_c (its byte's mean is exactly its value), so it adds nothing to
// X_cᵀ X_c and is 0 in every component. A silhouette crop's border is most of
// the frame (55 % of a fixed-camera 96 x 48 crop), and each Lanczos step reads
// only the rest. False when the solve reached all q - 1 pairs Lanczos can give
// (the rank may be q): the caller then solves on every pixel.
Result<bool> PartialPcaOfVarying(const FrameRows& frames, const std::vector<Eigen::Index>& varying,
                                 const PcaOptions& options, PcaResult* result) {
  const std::vector<uint8_t> packed = PackedBytes(frames.Pixels(varying));
  const FrameRows sub(packed.data(), frames.rows(), static_cast<Eigen::Index>(varying.size()));
  PcaResult r;
  r.mean = sub.Mean();
  KEYANIM_RETURN_IF_ERROR(PartialPca(sub, options, &r));
  if (r.eigenvalues.size() >= static_cast<Eigen::Index>(varying.size()) - 1) return false;
  result->components.setZero(frames.cols(), r.components.cols());
  for (size_t j = 0; j < varying.size(); ++j)
    result->components.row(varying[j]) = r.components.row(static_cast<Eigen::Index>(j));
  result->eigenvalues = std::move(r.eigenvalues);
  result->energy_curve = std::move(r.energy_curve);
  result->trajectories = std::move(r.trajectories);
  return true;
}

}  // namespace

Result<PcaResult> ComputePca(const FrameRows& frames, const PcaOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  KEYANIM_RETURN_IF_ERROR(CheckSize(frames.rows(), frames.cols()));
  // The dense solver needs the n x p matrix anyway (and n x n more): the same
  // doubles as SilhouetteMatrix, so the same result as ComputePca of those.
  if (UseDense(options, frames.rows())) return ComputePca(frames.ToMatrix(), options);
  PcaResult result;
  result.mean = frames.Mean();
  const std::vector<Eigen::Index> varying = frames.VaryingPixels();
  if (varying.empty()) return FailedPrecondition("PCA: all frames are identical (no variance)");
  bool solved = false;
  // The reduced solve needs two varying pixels (Lanczos: nev < ncv <= dim);
  // with fewer, the every-pixel solve below answers.
  if (varying.size() >= 2 && static_cast<Eigen::Index>(varying.size()) < frames.cols()) {
    KEYANIM_ASSIGN_OR_RETURN(solved, PartialPcaOfVarying(frames, varying, options, &result));
  }
  if (!solved) KEYANIM_RETURN_IF_ERROR(PartialPca(frames, options, &result));
  result.energy_kept = result.energy_curve(result.num_components() - 1);
  return result;
}

}  // namespace keyanim
