// A clip's frames as the PCA's input without an n x p matrix of doubles
// (docs/method.md §3): n rows of p 8-bit pixels, read as byte / 255.0 in
// [0, 1], the same doubles SilhouetteMatrix gives. A long clip's partial PCA
// reads them a block of rows at a time, so its memory beyond the bytes
// (p bytes per frame) is one block (kFrameBlockRows x p doubles), not 8 n p.
//
// A view: it holds one pointer per frame and owns no pixel; the bytes it was
// made from must outlive it and stay unchanged while it is in use.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace keyanim {

// Rows per converted block: 256 x 4,608 pixels of doubles are 9.4 MB, few
// enough for a cache, many enough that the block products run as BLAS-2/3.
constexpr Eigen::Index kFrameBlockRows = 256;

class FrameRows {
 public:
  // A block of rows as doubles: count x p, row-major (a row is a frame, as in the bytes).
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  FrameRows() = default;
  // rows[i] points at frame i's `pixels` bytes (row-major image pixels).
  FrameRows(std::vector<const uint8_t*> rows, Eigen::Index pixels);
  // One contiguous row-major block: frame i's pixels at data + i * pixels.
  FrameRows(const uint8_t* data, Eigen::Index frames, Eigen::Index pixels);

  Eigen::Index rows() const { return static_cast<Eigen::Index>(rows_.size()); }  // n
  // p: the pixels read (all of a frame's, or those Pixels chose).
  Eigen::Index cols() const {
    return pixels_.empty() ? width_ : static_cast<Eigen::Index>(pixels_.size());
  }

  // The same frames restricted to `pixels` (indices into this view's pixels,
  // increasing): a view of the same bytes.
  FrameRows Pixels(const std::vector<Eigen::Index>& pixels) const;
  // The pixels whose byte differs between two frames, increasing.
  std::vector<Eigen::Index> VaryingPixels() const;

  // Rows [begin, begin + count) scaled to [0, 1] into *block (resized to count x p).
  void ToBlock(Eigen::Index begin, Eigen::Index count, Block* block) const;
  // The same rows as their byte values, 0 to 255 (exact doubles, not scaled):
  // no division or table look-up, so the conversion vectorises. X = B / 255,
  // and a caller can scale once per product instead of once per pixel.
  void ToByteBlock(Eigen::Index begin, Eigen::Index count, Block* block) const;
  // Every row: n x p, the dense solver's input (8 n p bytes; for bounded clips).
  Eigen::MatrixXd ToMatrix() const;
  // The mean frame, p values in [0, 1], from exact integer sums of the bytes.
  Eigen::VectorXd Mean() const;

  // Calls f(begin, block) for consecutive blocks of at most kFrameBlockRows
  // rows, in order; `block` (Block) is reused between calls.
  template <class F>
  void ForEachBlock(F&& f) const {
    ForEachBlockOf(kFrameBlockRows, /*bytes=*/false, f);
  }
  // The same with ToByteBlock's byte values, in blocks of at most rows_per_block
  // (>= 1) rows: a block small enough for the cache can be used twice while it
  // is there (the Lanczos product X_cᵀ (X_c v) reads each block twice).
  template <class F>
  void ForEachByteBlock(Eigen::Index rows_per_block, F&& f) const {
    ForEachBlockOf(rows_per_block, /*bytes=*/true, f);
  }

 private:
  template <class F>
  void ForEachBlockOf(Eigen::Index rows_per_block, bool bytes, F& f) const {
    Block block;
    for (Eigen::Index begin = 0; begin < rows(); begin += rows_per_block) {
      const Eigen::Index count = std::min(rows_per_block, rows() - begin);
      if (bytes)
        ToByteBlock(begin, count, &block);
      else
        ToBlock(begin, count, &block);
      f(begin, static_cast<const Block&>(block));
    }
  }
  // Rows [begin, begin + count) of the view into *block (count x cols()),
  // each byte through `value`.
  template <class V>
  void FillBlock(Eigen::Index begin, Eigen::Index count, Block* block, V&& value) const {
    const Eigen::Index p = cols();
    block->resize(count, p);
    for (Eigen::Index r = 0; r < count; ++r) {
      const uint8_t* in = rows_[static_cast<size_t>(begin + r)];
      double* out = block->data() + r * p;
      ForEachRun([&](Eigen::Index o, Eigen::Index i, Eigen::Index length) {
        for (Eigen::Index k = 0; k < length; ++k) out[o + k] = value(in[i + k]);
      });
    }
  }

  // Byte k of row i's view: rows_[i][k] or rows_[i][pixels_[k]].
  uint8_t At(Eigen::Index i, Eigen::Index k) const {
    const uint8_t* r = rows_[static_cast<size_t>(i)];
    return pixels_.empty() ? r[k] : r[pixels_[static_cast<size_t>(k)]];
  }

  // Calls f(out_offset, in_offset, length) for the view's runs of consecutive
  // pixels: a view's pixels are a silhouette's varying region, long runs along
  // image rows, so a row is read as contiguous spans instead of one index a pixel.
  template <class F>
  void ForEachRun(F&& f) const {
    if (pixels_.empty()) {
      f(Eigen::Index{0}, Eigen::Index{0}, width_);
      return;
    }
    for (const Run& run : runs_) f(run.out, run.in, run.length);
  }

  struct Run {
    Eigen::Index out, in, length;
  };
  std::vector<const uint8_t*> rows_;
  Eigen::Index width_ = 0;            // bytes a frame
  std::vector<Eigen::Index> pixels_;  // the view's pixels; empty: all width_ of them
  std::vector<Run> runs_;             // pixels_ as runs of consecutive pixels
};

}  // namespace keyanim
