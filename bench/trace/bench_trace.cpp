// Google Benchmark micro-benchmarks of the ray tracer's acceleration structure: binned SAH
// build (1 and 2 threads, and the builder alone) and nearest-hit / any-hit queries on a
// benchmark scene's primary rays; the renderer's camera rays made per tile row.
//   bench_trace [--benchmark_*]          (scene: $SOFTGFX_BENCH_SCENE, default the bunny)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>

#include "bench_scene.h"

#include <softgfx/trace/primary_rays.h>
#include <softgfx/trace/scene_accel.h>
#include <softgfx/util/parallel.h>

namespace {

using namespace softgfx;

const bench::BenchScene& scene() {
  static const bench::BenchScene s = [] {
    const char* env = std::getenv("SOFTGFX_BENCH_SCENE");
    return bench::load_bench_scene(env ? env : "../shared/scenes/stanford-bunny.json");
  }();
  return s;
}

trace::SceneGeometry geometry() {
  trace::SceneGeometry geo;
  const auto& s = scene();
  for (std::size_t k = 0; k < s.triangles(); ++k)
    geo.add_triangle(s.vertices[3 * k], s.vertices[3 * k + 1], s.vertices[3 * k + 2], {});
  return geo;
}

void BM_BuildBvh(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    trace::SceneGeometry geo = geometry();
    state.ResumeTiming();
    trace::SceneAccel accel(std::move(geo));
    benchmark::DoNotOptimize(accel.stats().nodes);
  }
}
BENCHMARK(BM_BuildBvh)->Unit(benchmark::kMillisecond);

// The same build on a pool of state.range(0) threads (the same tree; wall time is what drops).
void BM_BuildBvhThreads(benchmark::State& state) {
  ThreadPool pool(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    trace::SceneGeometry geo = geometry();
    state.ResumeTiming();
    trace::SceneAccel accel(std::move(geo), {}, pool);
    benchmark::DoNotOptimize(accel.stats().nodes);
  }
}
BENCHMARK(BM_BuildBvhThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The binned SAH builder alone, from boxes and centroids (no SceneAccel reordering).
void BM_BuildBvhAlone(benchmark::State& state) {
  const auto& s = scene();
  std::vector<trace::Aabb> boxes;
  std::vector<Vec3f> centers;
  for (std::size_t k = 0; k < s.triangles(); ++k) {
    trace::Aabb b = trace::Aabb::of_point(s.vertices[3 * k]);
    b.extend(s.vertices[3 * k + 1]);
    b.extend(s.vertices[3 * k + 2]);
    boxes.push_back(b);
    centers.push_back(b.center());
  }
  for (auto _ : state) {
    const trace::Bvh bvh = trace::build_bvh(boxes, centers);
    benchmark::DoNotOptimize(bvh.nodes.data());
  }
}
BENCHMARK(BM_BuildBvhAlone)->Unit(benchmark::kMillisecond);

// Arg 0: the binary BVH's traversal (intersect_binary / occluded_binary), 1: the 4-wide one.
void BM_PrimaryRays(benchmark::State& state) {
  const trace::SceneAccel accel(geometry());
  const std::vector<trace::Ray> rays = bench::primary_rays(scene());
  const bool wide = state.range(0) != 0;
  for (auto _ : state) {
    std::size_t hits = 0;
    for (const trace::Ray& r : rays) {
      trace::Ray ray = r;
      trace::Hit hit;
      hits += wide ? accel.intersect(ray, hit) : accel.intersect_binary(ray, hit);
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays.size()));
}
BENCHMARK(BM_PrimaryRays)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_OcclusionRays(benchmark::State& state) {
  const trace::SceneAccel accel(geometry());
  const std::vector<trace::Ray> rays = bench::primary_rays(scene());
  const bool wide = state.range(0) != 0;
  for (auto _ : state) {
    std::size_t hits = 0;
    for (const trace::Ray& r : rays) hits += wide ? accel.occluded(r) : accel.occluded_binary(r);
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays.size()));
}
BENCHMARK(BM_OcclusionRays)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

// The camera's rays of a whole frame as RayTracer makes them: PrimaryRays::row per row of each
// 16 × 16 tile (the exact incremental rays, ray_through's bit for bit).
void BM_CameraRays(benchmark::State& state) {
  const auto& s = scene();
  const trace::PrimaryRays primary(s.camera, s.width, s.height);
  constexpr int kTileSide = 16;
  trace::Ray row[kTileSide];
  for (auto _ : state) {
    for (int y0 = 0; y0 < s.height; y0 += kTileSide)
      for (int x0 = 0; x0 < s.width; x0 += kTileSide)
        for (int j = y0; j < std::min(s.height, y0 + kTileSide); ++j) {
          primary.row(j, x0, std::min(kTileSide, s.width - x0), row);
          benchmark::DoNotOptimize(row);
          benchmark::ClobberMemory();
        }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * s.width * s.height);
}
BENCHMARK(BM_CameraRays)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
