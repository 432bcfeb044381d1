#include "keyanim/model/frame_rows.h"

#include <utility>

namespace keyanim {

FrameRows::FrameRows(std::vector<const uint8_t*> rows, Eigen::Index pixels)
    : rows_(std::move(rows)), pixels_(pixels) {}

FrameRows::FrameRows(const uint8_t* data, Eigen::Index frames, Eigen::Index pixels)
    : pixels_(pixels) {
  rows_.reserve(static_cast<size_t>(frames));
  for (Eigen::Index i = 0; i < frames; ++i) rows_.push_back(data + i * pixels);
}

void FrameRows::ToBlock(Eigen::Index begin, Eigen::Index count, Block* block) const {
  block->resize(count, pixels_);
  for (Eigen::Index r = 0; r < count; ++r) {
    const uint8_t* in = row(begin + r);
    double* out = block->data() + r * pixels_;
    // Division, not a multiplication by 1/255: the same doubles as SilhouetteMatrix.
    for (Eigen::Index k = 0; k < pixels_; ++k) out[k] = in[k] / 255.0;
  }
}

Eigen::MatrixXd FrameRows::ToMatrix() const {
  Eigen::MatrixXd x(rows(), pixels_);
  for (Eigen::Index i = 0; i < rows(); ++i) {
    const uint8_t* in = row(i);
    for (Eigen::Index k = 0; k < pixels_; ++k) x(i, k) = in[k] / 255.0;
  }
  return x;
}

Eigen::VectorXd FrameRows::Mean() const {
  // 64-bit sums of bytes are exact for any clip that fits in memory.
  std::vector<int64_t> sums(static_cast<size_t>(pixels_), 0);
  for (Eigen::Index i = 0; i < rows(); ++i) {
    const uint8_t* in = row(i);
    for (Eigen::Index k = 0; k < pixels_; ++k) sums[static_cast<size_t>(k)] += in[k];
  }
  Eigen::VectorXd mean(pixels_);
  const double scale = 255.0 * static_cast<double>(rows());
  for (Eigen::Index k = 0; k < pixels_; ++k)
    mean(k) = static_cast<double>(sums[static_cast<size_t>(k)]) / scale;
  return mean;
}

}  // namespace keyanim
