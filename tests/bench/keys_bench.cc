// The exhaustive condition search over all 4-key combinations of a 136-frame
// clip (C(136, 4) = 13.6 M), the speed target: < 1 s on 2 cores.
// Synthetic trajectories with a fixed seed shaped like the study's cheetah
// (136 frames, ~4.5 gait cycles, harmonics of decreasing energy plus noise).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "keyanim/keys/condition.h"

namespace {

Eigen::MatrixXd CheetahLikeTrajectories(int n, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double period = 30.0;
  Eigen::MatrixXd p(n, cols);
  for (int c = 0; c < cols; ++c) {
    const double harmonic = 1 + c / 2, phase = 0.7 * c, scale = 20.0 / (1 + c);
    for (int i = 0; i < n; ++i)
      p(i, c) = scale * (std::sin(2 * M_PI * harmonic * i / period + phase) + 0.15 * noise(rng));
  }
  return p;
}

void BM_ConditionSearch4of136(benchmark::State& state) {
  const Eigen::MatrixXd p = CheetahLikeTrajectories(136, 8, 2004);
  keyanim::ConditionSearchOptions opt;
  opt.model.variant =
      state.range(0) ? keyanim::KeyModelVariant::kAffine : keyanim::KeyModelVariant::kLinear;
  opt.num_threads = static_cast<int>(state.range(1));
  keyanim::ConditionSearchResult last;
  for (auto _ : state) {
    auto r = keyanim::SelectKeysByCondition(p, 4, opt);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    last = *r;
    benchmark::DoNotOptimize(last.condition);
  }
  state.counters["combinations"] = static_cast<double>(last.combinations);
  state.counters["exact_evals"] = static_cast<double>(last.exact_evaluations);
  state.counters["condition"] = last.condition;
  state.SetLabel(
      std::string(opt.model.variant == keyanim::KeyModelVariant::kAffine ? "affine" : "linear") +
      " keys " + std::to_string(last.keys[0]) + "," + std::to_string(last.keys[1]) + "," +
      std::to_string(last.keys[2]) + "," + std::to_string(last.keys[3]));
}
BENCHMARK(BM_ConditionSearch4of136)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"affine", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
