// Speed of render-and-compare (weights/render_compare.h, docs/weights.md):
// the CPU silhouette generator's crops per second for the horse's rigid
// pieces and its ellipsoids (compare render_bench's GL rates), and the whole
// weight refinement of a 120-frame clip with 4 keys. Target (issue 12):
// within 10 s per 120-frame clip on the machine's 2 cores (the _median row's
// real time). The observed crops are the rig's own clip frames rendered with a
// side view; the start weights interpolate the keys linearly in frame order.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "keyanim/weights/render_compare.h"
#include "bench_rig.h"
#include "test_data.h"

namespace keyanim {
namespace {

constexpr int kFrames = 120, kKeys = 4;

struct Fixture {
  Rig rig;
  RigPieces pieces;
  std::vector<std::vector<Transform>> poses;  // kFrames, the rig's clip frames cycled
  KeyPoses keys;
  Eigen::MatrixXd observed, start;
  RenderCompareOptions options;
  OrthoView view;
  std::string error;
};

// Start weights: key k at frame keys[k], linear between neighbouring keys.
Eigen::MatrixXd LinearStart(const std::vector<int>& keys, int n) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, keys.size());
  for (int f = 0; f < n; ++f) {
    size_t k = 0;
    while (k + 1 < keys.size() && keys[k + 1] <= f) ++k;
    if (f <= keys[0] || k + 1 == keys.size()) {
      w(f, f <= keys[0] ? 0 : k) = 1;
      continue;
    }
    const double t = double(f - keys[k]) / (keys[k + 1] - keys[k]);
    w(f, k) = 1 - t, w(f, k + 1) = t;
  }
  return w;
}

Fixture& Get() {
  static Fixture f = [] {
    Fixture f;
    std::string path;
    f.error = bench::LoadBenchRig(&f.rig, &f.pieces, &path);
    if (!f.error.empty()) return f;
    std::vector<std::vector<Transform>> all;
    for (const Clip& c : f.rig.clips) all.insert(all.end(), c.frames.begin(), c.frames.end());
    if (all.empty()) return f.error = "rig has no clip", std::move(f);
    for (int i = 0; i < kFrames; ++i) f.poses.push_back(all[i % all.size()]);
    f.keys.key_frames = {0, 30, 60, 90};
    for (int k : f.keys.key_frames) f.keys.poses.push_back(f.poses[k]);
    f.options.rig_size = f.rig.Size();
    // The linear start blends 2 keys a frame, phase starts all 4: search all pairs.
    f.options.all_key_pairs = true;
    f.view = OrthoView{0, 5, 60.0 / f.rig.Size()};
    const Skeleton& s = f.rig.skeleton;
    f.observed.resize(kFrames, f.options.grid.width * f.options.grid.height);
    for (int i = 0; i < kFrames; ++i) {
      auto p =
          ProjectProxies(f.pieces, ProxyGeometry::kPieces, s.ModelMatrices(f.poses[i]), f.view);
      if (!p.ok()) return f.error = p.status().message(), std::move(f);
      f.observed.row(i) = RasterizeCrop(*p, f.options.grid).cast<double>().transpose();
    }
    f.start = LinearStart(f.keys.key_frames, kFrames);
    std::fprintf(stderr, "rig %s: %zu pieces, %zu ellipsoids, %zu clip frames\n", path.c_str(),
                 f.pieces.pieces.size(), f.pieces.ellipsoids.size(), all.size());
    return f;
  }();
  return f;
}

void Crops(benchmark::State& state, ProxyGeometry g) {
  Fixture& f = Get();
  if (!f.error.empty()) return state.SkipWithError(f.error.c_str());
  size_t i = 0;
  for (auto _ : state) {
    const auto& pose = f.poses[i++ % f.poses.size()];
    auto p = ProjectProxies(f.pieces, g, f.rig.skeleton.ModelMatrices(pose), f.view);
    if (!p.ok()) return state.SkipWithError(p.status().message().c_str());
    benchmark::DoNotOptimize(RasterizeCrop(*p, f.options.grid).data());
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_CpuPiecesCrop(benchmark::State& state) { Crops(state, ProxyGeometry::kPieces); }
void BM_CpuEllipsoidsCrop(benchmark::State& state) { Crops(state, ProxyGeometry::kEllipsoids); }

void BM_RefineClip120(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) return state.SkipWithError(f.error.c_str());
  long silhouettes = 0;
  for (auto _ : state) {
    auto r = RefineWeightsByRendering(f.rig.skeleton, f.rig.PelvisJoint(), f.pieces, f.keys,
                                      f.observed, f.start, f.options);
    if (!r.ok()) return state.SkipWithError(r.status().message().c_str());
    silhouettes += r->evaluations;
  }
  state.counters["silhouettes"] =
      benchmark::Counter(silhouettes, benchmark::Counter::kAvgIterations);
}

BENCHMARK(BM_CpuPiecesCrop)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_CpuEllipsoidsCrop)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_RefineClip120)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace keyanim

BENCHMARK_MAIN();
