#include "keyanim/model/fourier.h"

#include <algorithm>
#include <complex>
#include <numeric>
#include <string>
#include <unsupported/Eigen/FFT>

namespace keyanim {

Status FourierOptions::Validate() const {
  if (num_peaks < 1)
    return InvalidArgument("Fourier filter: num_peaks must be >= 1, got " +
                           std::to_string(num_peaks));
  return Status::Ok();
}

namespace {

struct ColumnFilter {
  Eigen::VectorXd signal;
  std::vector<int> bins;
  double ac_in = 0.0, ac_out = 0.0;
};

ColumnFilter FilterColumn(Eigen::FFT<double>& fft, const std::vector<double>& x, int num_peaks) {
  const int n = static_cast<int>(x.size());
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, x);
  // Positive-frequency bins 1..n/2 with their one-sided energy (a pair counts twice).
  std::vector<int> candidates(n / 2);
  std::iota(candidates.begin(), candidates.end(), 1);
  auto energy = [&](int k) {
    const double e = std::norm(spectrum[k]);
    return (2 * k == n) ? e : 2.0 * e;
  };
  ColumnFilter out;
  for (int k : candidates) out.ac_in += energy(k);
  // stable_sort keeps the lower frequency first on ties, for determinism.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return energy(a) > energy(b); });
  const int keep = std::min<int>(num_peaks, static_cast<int>(candidates.size()));
  std::vector<std::complex<double>> kept(n, {0.0, 0.0});
  kept[0] = spectrum[0];
  for (int i = 0; i < keep; ++i) {
    const int k = candidates[i];
    out.bins.push_back(k);
    out.ac_out += energy(k);
    kept[k] = spectrum[k];
    kept[n - k] = spectrum[n - k];
  }
  std::vector<double> y;
  fft.inv(y, kept);
  out.signal = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
  return out;
}

}  // namespace

Result<FourierFilterResult> FourierFilter(const Eigen::MatrixXd& trajectories,
                                          const FourierOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  const Eigen::Index n = trajectories.rows();
  if (n < 2)
    return InvalidArgument("Fourier filter needs at least 2 frames, got " + std::to_string(n));
  if (!trajectories.allFinite()) return InvalidArgument("Fourier filter: trajectories contain NaN");
  FourierFilterResult result;
  result.filtered.resize(n, trajectories.cols());
  result.energy_kept.resize(trajectories.cols());
  // Eigen's FFT (kissfft backend) handles any n, not only powers of two.
  Eigen::FFT<double> fft;
  double total_in = 0.0, total_out = 0.0;
  for (Eigen::Index c = 0; c < trajectories.cols(); ++c) {
    std::vector<double> x(trajectories.col(c).data(), trajectories.col(c).data() + n);
    ColumnFilter f = FilterColumn(fft, x, options.num_peaks);
    result.filtered.col(c) = f.signal;
    result.energy_kept(c) = f.ac_in > 0.0 ? f.ac_out / f.ac_in : 1.0;
    result.peak_bins.push_back(f.bins);
    total_in += f.ac_in;
    total_out += f.ac_out;
  }
  result.total_energy_kept = total_in > 0.0 ? total_out / total_in : 1.0;
  return result;
}

}  // namespace keyanim
