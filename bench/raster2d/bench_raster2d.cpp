// Google Benchmark of the 2D raster algorithms on ../shared/bench/prims2d.txt.gz (a 1024×1024
// canvas): 100k lines with Bresenham (analytic clipping and per-pixel scissoring, and queued in
// a LineBatch drawn band by band), 10k polygons with the scan-line fill (even-odd), 10k circles
// outlined and filled with the midpoint algorithm.  The counter Mpix/s is lattice pixels written
// per second.
//   build-bench/bench/raster2d/bench_raster2d [--prims FILE] [benchmark options]
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>

#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/line_batch.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/polygon_fill.h>

#include "prims2d.h"

namespace softgfx::bench {
namespace {

std::string g_path = "../shared/bench/prims2d.txt.gz";

const Prims2d& prims() {
  static const Prims2d p = load_prims2d(g_path);
  return p;
}

void report(benchmark::State& state, const Canvas& canvas, std::size_t pixels) {
  benchmark::DoNotOptimize(canvas.data());
  state.counters["Mpix/s"] = benchmark::Counter(static_cast<double>(pixels) * 1e-6,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Lines(benchmark::State& state) {
  const Prims2d& p = prims();
  const ClipMode mode = state.range(0) == 0 ? ClipMode::Analytic : ClipMode::Scissor;
  Canvas canvas(p.width, p.height);
  const std::size_t pixels = count_pixels(kLines, p);
  for (auto _ : state)
    for (const LinePrim& l : p.lines) draw_bresenham_line(canvas, {l.x0, l.y0}, {l.x1, l.y1}, l.color, mode);
  report(state, canvas, pixels);
}
BENCHMARK(BM_Lines)->Arg(0)->Arg(1)->ArgName("scissor")->Unit(benchmark::kMillisecond);

void BM_LineBatch(benchmark::State& state) {
  // The same lines queued in a LineBatch and drawn band by band (what render2d does).
  const Prims2d& p = prims();
  Canvas canvas(p.width, p.height);
  LineBatch batch;
  const std::size_t pixels = count_pixels(kLines, p);
  for (auto _ : state) {
    for (const LinePrim& l : p.lines) batch.add({l.x0, l.y0}, {l.x1, l.y1}, l.color);
    batch.flush(canvas);
  }
  report(state, canvas, pixels);
}
BENCHMARK(BM_LineBatch)->Unit(benchmark::kMillisecond);

void BM_Polygons(benchmark::State& state) {
  const Prims2d& p = prims();
  Canvas canvas(p.width, p.height);
  PolygonFiller filler;
  const std::size_t pixels = count_pixels(kPolygons, p);
  for (auto _ : state)
    for (const PolyPrim& q : p.polys) {
      filler.clear();
      filler.add_contour(q.vertices);
      filler.fill(canvas, q.color, FillRule::EvenOdd);
    }
  report(state, canvas, pixels);
}
BENCHMARK(BM_Polygons)->Unit(benchmark::kMillisecond);

void BM_CircleOutlines(benchmark::State& state) {
  const Prims2d& p = prims();
  Canvas canvas(p.width, p.height);
  const std::size_t pixels = count_pixels(kOutlines, p);
  for (auto _ : state)
    for (const CirclePrim& c : p.circles) draw_midpoint_circle(canvas, {c.xc, c.yc}, c.r, c.color);
  report(state, canvas, pixels);
}
BENCHMARK(BM_CircleOutlines)->Unit(benchmark::kMillisecond);

void BM_FilledCircles(benchmark::State& state) {
  const Prims2d& p = prims();
  Canvas canvas(p.width, p.height);
  const std::size_t pixels = count_pixels(kDiscs, p);
  for (auto _ : state)
    for (const CirclePrim& c : p.circles) fill_midpoint_circle(canvas, {c.xc, c.yc}, c.r, c.color);
  report(state, canvas, pixels);
}
BENCHMARK(BM_FilledCircles)->Unit(benchmark::kMillisecond);

void BM_EllipseOutlines(benchmark::State& state) {
  // The circles drawn as ellipses with semi-axes (R, R/2): the two-region algorithm's cost.
  const Prims2d& p = prims();
  Canvas canvas(p.width, p.height);
  std::size_t pixels = 0;
  for (const CirclePrim& c : p.circles) pixels += midpoint_ellipse({c.xc, c.yc}, c.r, c.r / 2).size();
  for (auto _ : state)
    for (const CirclePrim& c : p.circles) draw_midpoint_ellipse(canvas, {c.xc, c.yc}, c.r, c.r / 2, c.color);
  report(state, canvas, pixels);
}
BENCHMARK(BM_EllipseOutlines)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace softgfx::bench

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--prims") == 0 && i + 1 < argc) {
      softgfx::bench::g_path = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      break;
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    softgfx::bench::prims();
  } catch (const std::exception& e) {
    std::cerr << "bench_raster2d: " << e.what() << "\n";
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
