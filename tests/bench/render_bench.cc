// Speed of the image generator (docs/method.md §11): silhouettes of the horse's
// rigid pieces at keyanim's silhouette size 96x48 on this machine's OpenGL
// (llvmpipe on CI), read back to memory. Target: >= 2,000 silhouettes per
// second (see the _median row's items_per_second). Single renders pay one
// read-back each; batches share one read-back per atlas.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "keyanim/gl/gl_silhouette_renderer.h"
#include "keyanim/render/silhouette_renderer.h"
#include "bench_rig.h"
#include "test_data.h"

namespace keyanim {
namespace {

struct Fixture {
  Rig rig;
  RigPieces pieces;
  std::unique_ptr<SilhouetteRenderer> renderer;
  std::vector<SilhouettePose> poses;
  PinholeCamera camera;
  std::string error;
};

Fixture& Get() {
  static Fixture f = [] {
    Fixture f;
    std::string path;
    f.error = bench::LoadBenchRig(&f.rig, &f.pieces, &path);
    if (!f.error.empty()) return f;
    auto r = CreateOffscreenSilhouetteRenderer();
    if (!r.ok()) return f.error = r.status().message(), std::move(f);
    f.renderer = std::move(*r);
    if (Status s = f.renderer->SetRig(f.rig, &f.pieces); !s.ok()) f.error = s.message();
    for (const Clip& c : f.rig.clips)
      for (const auto& frame : c.frames) f.poses.push_back({frame, Eigen::Isometry3d::Identity()});
    f.camera = SideCamera(f.rig, 96, 48);
    std::fprintf(stderr, "rig %s: %zu pieces, %zu poses; %s\n", path.c_str(),
                 f.pieces.pieces.size(), f.poses.size(),
                 f.renderer ? f.renderer->Description().c_str() : "");
    return f;
  }();
  return f;
}

void BM_PiecesSingle(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) return state.SkipWithError(f.error.c_str());
  size_t i = 0, pixels = 0;
  for (auto _ : state) {
    auto im =
        f.renderer->Render(f.poses[i++ % f.poses.size()], f.camera, SilhouetteGeometry::kPieces);
    if (!im.ok()) return state.SkipWithError(im.status().message().c_str());
    pixels += im->data[im->data.size() / 2];
    benchmark::DoNotOptimize(pixels);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PiecesBatch(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) return state.SkipWithError(f.error.c_str());
  const size_t batch = static_cast<size_t>(state.range(0));
  std::vector<SilhouettePose> poses;
  for (size_t k = 0; k < batch; ++k) poses.push_back(f.poses[k % f.poses.size()]);
  for (auto _ : state) {
    auto ims = f.renderer->RenderBatch(poses, f.camera, SilhouetteGeometry::kPieces);
    if (!ims.ok()) return state.SkipWithError(ims.status().message().c_str());
    benchmark::DoNotOptimize(ims->back().data.data());
  }
  state.SetItemsProcessed(state.iterations() * batch);
}

void BM_SkinnedSingle(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) return state.SkipWithError(f.error.c_str());
  size_t i = 0;
  for (auto _ : state) {
    auto im = f.renderer->Render(f.poses[i++ % f.poses.size()], f.camera,
                                 SilhouetteGeometry::kSkinnedMesh);
    if (!im.ok()) return state.SkipWithError(im.status().message().c_str());
    benchmark::DoNotOptimize(im->data.data());
  }
  state.SetItemsProcessed(state.iterations());
}

// Wall-clock rates (what a caller waits for; other jobs on the machine slow
// them down) and process-CPU rates (llvmpipe's rasteriser threads included:
// the work per silhouette, whatever else runs).
BENCHMARK(BM_PiecesSingle)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_PiecesSingle)->Repetitions(5)->ReportAggregatesOnly(true)->MeasureProcessCPUTime();
BENCHMARK(BM_PiecesBatch)->Arg(64)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_PiecesBatch)
    ->Arg(64)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_SkinnedSingle)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_SkinnedSingle)->Repetitions(5)->ReportAggregatesOnly(true)->MeasureProcessCPUTime();

}  // namespace
}  // namespace keyanim

BENCHMARK_MAIN();
