#include "keyanim/model/frame_rows.h"

#include <array>
#include <utility>

namespace keyanim {

namespace {

// byte / 255.0 for every byte: the same doubles as a division (SilhouetteMatrix),
// at the cost of a load (a division per pixel was half the partial PCA's time).
const std::array<double, 256>& ByteScale() {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int b = 0; b < 256; ++b) t[static_cast<size_t>(b)] = b / 255.0;
    return t;
  }();
  return table;
}

}  // namespace

FrameRows::FrameRows(std::vector<const uint8_t*> rows, Eigen::Index pixels)
    : rows_(std::move(rows)), pixels_(pixels) {}

FrameRows::FrameRows(const uint8_t* data, Eigen::Index frames, Eigen::Index pixels)
    : pixels_(pixels) {
  rows_.reserve(static_cast<size_t>(frames));
  for (Eigen::Index i = 0; i < frames; ++i) rows_.push_back(data + i * pixels);
}

void FrameRows::ToBlock(Eigen::Index begin, Eigen::Index count, Block* block) const {
  const std::array<double, 256>& scale = ByteScale();
  block->resize(count, pixels_);
  for (Eigen::Index r = 0; r < count; ++r) {
    const uint8_t* in = row(begin + r);
    double* out = block->data() + r * pixels_;
    for (Eigen::Index k = 0; k < pixels_; ++k) out[k] = scale[in[k]];
  }
}

Eigen::MatrixXd FrameRows::ToMatrix() const {
  const std::array<double, 256>& scale = ByteScale();
  Eigen::MatrixXd x(rows(), pixels_);
  for (Eigen::Index i = 0; i < rows(); ++i) {
    const uint8_t* in = row(i);
    for (Eigen::Index k = 0; k < pixels_; ++k) x(i, k) = scale[in[k]];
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
