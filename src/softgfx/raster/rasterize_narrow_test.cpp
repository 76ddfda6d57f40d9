// The set-up's 32-bit walk (raster/detail/rasterize_narrow.h) against its twin rasterize(): the
// same calls with the same masks and depth bits for every tile of a triangle's bounds, and the
// set-up's test checked against the edge values themselves at the corners of each walk.
#include <softgfx/raster/detail/rasterize_narrow.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

struct NarrowWalkCall {
  int x, y;
  unsigned mask;
  std::array<std::uint32_t, 8> depth_bits;
  bool operator==(const NarrowWalkCall&) const = default;
};

template <typename Walk>
std::vector<NarrowWalkCall> narrow_walk_calls(Walk&& walk) {
  std::vector<NarrowWalkCall> calls;
  walk([&](int x, int y, unsigned mask, simd::F8 z) {
    alignas(32) float lanes[8];
    simd::store(lanes, z);
    NarrowWalkCall c{x, y, mask, {}};
    std::memcpy(c.depth_bits.data(), lanes, sizeof lanes);
    calls.push_back(c);
  });
  return calls;
}

// |E_k| at the corners of the pixel-centre box a walk over `r` reaches (its columns rounded up to
// eights), from the edge definition in 64-bit integers: E is linear, so its extremes lie there.
std::int64_t largest_edge_value(const RasterEdges& t, const ScreenRect& r) {
  const std::int64_t cols = (r.width() + 7) / 8 * 8;
  std::int64_t largest = 0;
  for (int k = 0; k < 3; ++k)
    for (const std::int64_t u : {std::int64_t{r.x0 - t.bounds.x0}, std::int64_t{r.x0 - t.bounds.x0} + cols - 1})
      for (const std::int64_t v : {std::int64_t{r.y0 - t.bounds.y0}, std::int64_t{r.y1 - 1 - t.bounds.y0}}) {
        const std::int64_t e = t.e0[k] + u * t.step_x(k) + v * t.step_y(k);
        largest = std::max(largest, e < 0 ? -e : e);
      }
  return largest;
}

// Triangles from a pixel to far past the 32-bit range, each walked over every 64-pixel tile of
// its bounds (and a few odd clips) both ways.
TEST(RasterizeNarrow, MatchesRasterizeTileByTile) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const ScreenRect viewport{0, 0, 1024, 768};
  int narrow = 0, wide = 0, walks = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const float sizes[] = {2.0f, 12.0f, 70.0f, 400.0f, 20000.0f};
    const float size = sizes[trial % 5];
    const Vec2f centre{unit(rng) * 1024, unit(rng) * 768};
    Vec2f p[3];
    for (Vec2f& v : p) v = {centre.x + (unit(rng) - 0.5f) * size, centre.y + (unit(rng) - 0.5f) * size};
    const float depth[3] = {unit(rng), unit(rng), unit(rng)};
    RasterTriangle t;
    if (!setup_triangle(p, depth, viewport, t)) continue;
    if (!detail::narrow_walk(t)) {
      ++wide;
      continue;
    }
    ++narrow;
    std::vector<ScreenRect> clips;
    for (int y = t.bounds.y0 / 64 * 64; y < t.bounds.y1; y += 64)
      for (int x = t.bounds.x0 / 64 * 64; x < t.bounds.x1; x += 64) clips.push_back({x, y, x + 64, y + 64});
    clips.push_back(t.bounds);
    clips.push_back({t.bounds.x0 + 1, t.bounds.y0 + 2, t.bounds.x1 - 3, t.bounds.y1});
    for (const ScreenRect& clip : clips) {
      const ScreenRect r = t.bounds.intersect(clip);
      if (!r.empty()) {
        ASSERT_LT(largest_edge_value(t, r), std::int64_t{1} << 31) << trial;
      }
      const auto expect = narrow_walk_calls([&](auto fn) { rasterize(t, clip, fn); });
      const auto got = narrow_walk_calls([&](auto fn) { detail::rasterize_narrow(t, clip, fn); });
      ASSERT_EQ(got, expect) << trial;
      ++walks;
    }
  }
  EXPECT_GT(narrow, 2000);
  EXPECT_GT(wide, 500);  // the largest triangles are left to rasterize()
  EXPECT_GT(walks, 5000);
}

}  // namespace
}  // namespace softgfx
