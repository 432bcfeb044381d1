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
    : rows_(std::move(rows)), width_(pixels) {}

FrameRows::FrameRows(const uint8_t* data, Eigen::Index frames, Eigen::Index pixels)
    : width_(pixels) {
  rows_.reserve(static_cast<size_t>(frames));
  for (Eigen::Index i = 0; i < frames; ++i) rows_.push_back(data + i * pixels);
}

FrameRows FrameRows::Pixels(const std::vector<Eigen::Index>& pixels) const {
  FrameRows view = *this;
  view.pixels_.clear();
  view.runs_.clear();
  for (Eigen::Index k : pixels) {
    const Eigen::Index in = pixels_.empty() ? k : pixels_[static_cast<size_t>(k)];
    const Eigen::Index out = static_cast<Eigen::Index>(view.pixels_.size());
    if (!view.runs_.empty() && view.runs_.back().in + view.runs_.back().length == in)
      ++view.runs_.back().length;
    else
      view.runs_.push_back({out, in, 1});
    view.pixels_.push_back(in);
  }
  return view;
}

std::vector<Eigen::Index> FrameRows::VaryingPixels() const {
  // Row by row against the first frame, so the bytes are read in order (a
  // pixel's column, one byte a frame, is one cache line a frame).
  const Eigen::Index p = cols();
  std::vector<uint8_t> differs(static_cast<size_t>(p), 0), first(static_cast<size_t>(p));
  for (Eigen::Index k = 0; k < p; ++k) first[static_cast<size_t>(k)] = At(0, k);
  for (Eigen::Index i = 1; i < rows(); ++i) {
    const uint8_t* in = rows_[static_cast<size_t>(i)];
    ForEachRun([&](Eigen::Index o, Eigen::Index from, Eigen::Index length) {
      for (Eigen::Index k = 0; k < length; ++k)
        differs[static_cast<size_t>(o + k)] |= in[from + k] != first[static_cast<size_t>(o + k)];
    });
  }
  std::vector<Eigen::Index> varying;
  for (Eigen::Index k = 0; k < p; ++k)
    if (differs[static_cast<size_t>(k)]) varying.push_back(k);
  return varying;
}

void FrameRows::ToBlock(Eigen::Index begin, Eigen::Index count, Block* block) const {
  const std::array<double, 256>& scale = ByteScale();
  FillBlock(begin, count, block, [&scale](uint8_t v) { return scale[v]; });
}

void FrameRows::ToByteBlock(Eigen::Index begin, Eigen::Index count, Block* block) const {
  FillBlock(begin, count, block, [](uint8_t v) { return static_cast<double>(v); });
}

Eigen::MatrixXd FrameRows::ToMatrix() const {
  const std::array<double, 256>& scale = ByteScale();
  Eigen::MatrixXd x(rows(), cols());
  for (Eigen::Index i = 0; i < rows(); ++i)
    for (Eigen::Index k = 0; k < cols(); ++k) x(i, k) = scale[At(i, k)];
  return x;
}

Eigen::VectorXd FrameRows::Mean() const {
  // 64-bit sums of bytes are exact for any clip that fits in memory.
  const Eigen::Index p = cols();
  std::vector<int64_t> sums(static_cast<size_t>(p), 0);
  for (Eigen::Index i = 0; i < rows(); ++i)
    for (Eigen::Index k = 0; k < p; ++k) sums[static_cast<size_t>(k)] += At(i, k);
  Eigen::VectorXd mean(p);
  const double scale = 255.0 * static_cast<double>(rows());
  for (Eigen::Index k = 0; k < p; ++k)
    mean(k) = static_cast<double>(sums[static_cast<size_t>(k)]) / scale;
  return mean;
}

}  // namespace keyanim
