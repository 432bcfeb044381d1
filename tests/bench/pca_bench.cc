// PCA of long clips: synthetic 96 x 48 silhouettes (a galloping body: an
// ellipse with a bobbing head and four swinging legs, soft edges like the
// blurred silhouettes, a 30-frame cycle with per-frame jitter so no two cycles
// repeat) at 1k and 10k frames, by the dense (n x n Gram) and the partial
// (Lanczos) solvers, from the n x p matrix of doubles and from the 8-bit frames
// (FrameRows, what analyze and run use). Target: ≤ 3 s at 10k frames. Reports
// the process's peak RSS (run one size per process, --benchmark_filter, for a
// per-size figure).
//
// With KEYANIM_PCA_SILHOUETTES=DIR (a silhouettes folder of PNGs, e.g. from
// scripts/long_clip_memory.sh) BM_PcaFolder times the same two inputs on a
// real clip, with analyze's options past 2,000 frames (--min-components 24).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "keyanim/model/pca.h"

namespace {

constexpr int kWidth = 96, kHeight = 48;

// Soft inside test: 1 inside, 0 outside, a ~1.5 px ramp across the edge.
double Soft(double signed_distance) { return 1.0 / (1.0 + std::exp(signed_distance / 0.6)); }

double SegmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double vx = bx - ax, vy = by - ay;
  const double t = std::clamp(((px - ax) * vx + (py - ay) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
  return std::hypot(px - ax - t * vx, py - ay - t * vy);
}

Eigen::MatrixXd SyntheticSilhouettes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0.0, 0.05);
  Eigen::MatrixXd x(n, kWidth * kHeight);
  for (int f = 0; f < n; ++f) {
    const double phase = 2 * M_PI * f / 30.0 + jitter(rng);
    const double bob = 1.5 * std::sin(2 * phase) + jitter(rng), cx = 46 + jitter(rng) * 10;
    const double legs[4][2] = {
        {cx - 16, 0.0}, {cx - 11, M_PI}, {cx + 11, 0.5}, {cx + 16, M_PI + 0.5}};
    for (int yy = 0; yy < kHeight; ++yy) {
      for (int xx = 0; xx < kWidth; ++xx) {
        const double ex = (xx - cx) / 24.0, ey = (yy - 18 - bob) / 8.0;
        double d = (std::sqrt(ex * ex + ey * ey) - 1) * 8;             // body
        d = std::min(d, std::hypot(xx - cx - 28, yy - 10 - bob) - 5);  // head
        for (const auto& leg : legs) {
          const double swing = 0.5 * std::sin(phase + leg[1]);
          const double fx = leg[0] + 18 * std::sin(swing), fy = 24 + bob + 18 * std::cos(swing);
          d = std::min(d, SegmentDistance(xx, yy, leg[0], 22 + bob, fx, fy) - 2.2);
        }
        x(f, yy * kWidth + xx) = Soft(d);
      }
    }
  }
  return x;
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

void BM_Pca(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd frames = SyntheticSilhouettes(n, 11);
  keyanim::PcaOptions opt;
  opt.solver = state.range(1) ? keyanim::PcaSolver::kPartial : keyanim::PcaSolver::kDense;
  keyanim::PcaResult last;
  for (auto _ : state) {
    auto r = keyanim::ComputePca(frames, opt);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    last = std::move(*r);
    benchmark::DoNotOptimize(last.eigenvalues.data());
  }
  state.counters["components"] = last.num_components();
  state.counters["lambda1"] = last.eigenvalues(0);
  state.counters["energy_kept"] = last.energy_kept;
  state.counters["peak_rss_MB"] = PeakRssMb();
  state.SetLabel(state.range(1) ? "partial" : "dense");
}
// The same frames rounded to bytes, as FrameRows reads them.
struct Bytes {
  std::vector<uint8_t> data;
  Eigen::Index n = 0, p = 0;
};

Bytes ToBytes(const Eigen::MatrixXd& x) {
  Bytes b{std::vector<uint8_t>(static_cast<size_t>(x.size())), x.rows(), x.cols()};
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index k = 0; k < x.cols(); ++k)
      b.data[static_cast<size_t>(i * x.cols() + k)] =
          static_cast<uint8_t>(std::lround(255 * std::clamp(x(i, k), 0.0, 1.0)));
  return b;
}

// The PNGs of DIR (sorted), as bytes; empty when unreadable.
Bytes ReadFolder(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".png") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  Bytes b;
  for (const std::string& f : files) {
    const cv::Mat im = cv::imread(f, cv::IMREAD_GRAYSCALE);
    if (im.empty() || !im.isContinuous()) return {};
    if (b.p == 0) b.p = im.total();
    if (static_cast<Eigen::Index>(im.total()) != b.p) return {};
    b.data.insert(b.data.end(), im.data, im.data + b.p);
    ++b.n;
  }
  return b;
}

void RunPca(benchmark::State& state, const Bytes& bytes, bool rows, keyanim::PcaOptions opt) {
  const keyanim::FrameRows frame_rows(bytes.data.data(), bytes.n, bytes.p);
  const Eigen::MatrixXd frames = rows ? Eigen::MatrixXd() : frame_rows.ToMatrix();
  keyanim::PcaResult last;
  for (auto _ : state) {
    auto r = rows ? keyanim::ComputePca(frame_rows, opt) : keyanim::ComputePca(frames, opt);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    last = std::move(*r);
    benchmark::DoNotOptimize(last.eigenvalues.data());
  }
  state.counters["components"] = last.num_components();
  state.counters["computed"] = static_cast<double>(last.eigenvalues.size());
  state.counters["lambda1"] = last.eigenvalues(0);
  state.counters["energy_kept"] = last.energy_kept;
  state.counters["peak_rss_MB"] = PeakRssMb();
  state.SetLabel(rows ? "8-bit rows" : "double matrix");
}

// The partial solver on the rounded synthetic frames: doubles (range(1) 0) or bytes (1).
void BM_PcaBytes(benchmark::State& state) {
  keyanim::PcaOptions opt;
  opt.solver = keyanim::PcaSolver::kPartial;
  RunPca(state, ToBytes(SyntheticSilhouettes(static_cast<int>(state.range(0)), 11)),
         state.range(1) != 0, opt);
}

void BM_PcaFolder(benchmark::State& state) {
  const char* dir = std::getenv("KEYANIM_PCA_SILHOUETTES");
  if (!dir) {
    state.SkipWithError("KEYANIM_PCA_SILHOUETTES is not set");
    return;
  }
  static const Bytes bytes = ReadFolder(dir);
  if (bytes.n < 2) {
    state.SkipWithError("no silhouette PNGs of one size in KEYANIM_PCA_SILHOUETTES");
    return;
  }
  keyanim::PcaOptions opt;
  opt.min_components = keyanim::kPartialComponents;
  RunPca(state, bytes, state.range(0) != 0, opt);
}

// Dense at 10k frames is left out: an 800 MB Gram matrix and an O(n³) solve.
BENCHMARK(BM_Pca)
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->ArgNames({"frames", "partial"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();
BENCHMARK(BM_PcaBytes)
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->ArgNames({"frames", "bytes"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();
BENCHMARK(BM_PcaFolder)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("bytes")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
