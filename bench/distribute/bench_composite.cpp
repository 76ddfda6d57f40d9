// Binary-swap depth compositing of K frames of W × H pixels, the ranks as threads of one process
// (distribute/thread_world.h): the cost of the merge and of copying the pieces, without a network.
// Counters: pixels and bytes each rank sends (rank 0's, and the textbook A·(1 − 1/p)).
#include <benchmark/benchmark.h>

#include <random>

#include <softgfx/distribute/depth_composite.h>
#include <softgfx/distribute/thread_world.h>

namespace {

using namespace softgfx;
using namespace softgfx::distribute;

DepthLayer layer(int rank, int w, int h) {
  std::mt19937 rng(static_cast<unsigned>(rank) + 1);
  std::uniform_real_distribution<float> key(0, 1);
  DepthLayer l;
  l.width = w;
  l.height = h;
  l.keys.resize(l.pixels());
  for (float& k : l.keys) k = key(rng);
  l.shares.assign(l.pixels(), static_cast<std::uint32_t>(rank));
  l.color.assign(l.pixels(), Rgba{0.5f, 0.5f, 0.5f, 1});
  l.view_z.assign(l.pixels(), 1.0f);
  return l;
}

void BM_BinarySwap(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0)), side = static_cast<int>(state.range(1));
  std::vector<DepthLayer> frames;
  for (int r = 0; r < k; ++r) frames.push_back(layer(r, side, side));
  CompositeStats rank0;
  for (auto _ : state) {
    run_ranks(k, [&](Communicator& c) {
      CompositeStats s;
      DepthLayer out = binary_swap_composite(c, frames[static_cast<std::size_t>(c.rank())], &s);
      if (c.rank() == 0) {
        rank0 = s;
        benchmark::DoNotOptimize(out.color.data());
      }
    });
  }
  int p = 1;
  while (p * 2 <= k) p *= 2;
  const double a = static_cast<double>(side) * side;
  state.counters["rank0_pixels_sent"] = static_cast<double>(rank0.pixels_sent);
  state.counters["textbook_pixels"] = a * (1 - 1.0 / p);
  state.counters["rank0_bytes_sent"] = static_cast<double>(rank0.bytes_sent);
}
BENCHMARK(BM_BinarySwap)->ArgsProduct({{1, 2, 3, 4, 5, 8}, {512, 1024}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
