// The rasterizer's walk for a triangle known at set-up to need only 32-bit edge values in every
// part of its bounds (rasterize.h chooses per clip rectangle, with a bound computed per call).
// Invariant: for such a triangle rasterize_narrow(t, clip, fn) makes exactly the calls
// rasterize(t, clip, fn) makes, with the same lanes (the same Edges32 walk it would choose);
// narrow_walk(t) is the set-up's test, and rasterize() itself is its twin in the tests.
#pragma once

#include <cstdint>

#include <softgfx/raster/detail/rasterize.h>

namespace softgfx::detail {

// Whether rasterize() takes its 32-bit walk for every clip rectangle within t.bounds, for certain:
// where every edge spans at most 2^12 sub-pixels in x and y (a triangle up to 16 pixels across).
// Then the snapped box spans as much, so |e0_k| ≤ 2·2^12·2^12 + 1, |s_x|, |s_y| ≤ 2^20 and the
// bounds are at most W, H ≤ 17 pixels; a clip r ⊆ bounds starts at most W − 1 columns and H − 1
// rows from the corner and walks at most W₈ = 8·⌈W/8⌉ ≤ 24 columns and H rows, so rasterize()'s
// bound |E_k(start)| + cols·|s_x| + rows·|s_y| ≤ |e0_k| + (W + W₈)·|s_x| + 2H·|s_y| < 2^25 + 2 + 41·2^20
// + 34·2^20 < 2^31 − 1.  (Larger triangles are left to rasterize()'s own test.)
inline bool narrow_walk(const RasterEdges& t) {
  constexpr std::uint32_t kSpan = 1u << 12;
  bool narrow = true;
  for (int k = 0; k < 3; ++k)
    narrow &= static_cast<std::uint32_t>(t.dx[k]) + kSpan <= 2 * kSpan && static_cast<std::uint32_t>(t.dy[k]) + kSpan <= 2 * kSpan;
  return narrow;
}

// rasterize() for a triangle that narrow_walk() accepted: its 32-bit walk without the per-call
// bound (every partial sum below is bounded by narrow_walk's, so none overflows).
template <typename Fn>
void rasterize_narrow(const RasterEdges& t, const ScreenRect& clip, Fn&& fn) {
  const ScreenRect r = t.bounds.intersect(clip);
  if (r.empty()) return;
  using namespace simd;
  const std::int32_t du = r.x0 - t.bounds.x0, dv = r.y0 - t.bounds.y0;
  Edges32 e;
  for (int k = 0; k < 3; ++k) {
    const std::int32_t sx = -t.dy[k] * kSubpixels, sy = t.dx[k] * kSubpixels;
    const std::int32_t start = static_cast<std::int32_t>(t.e0[k]) + du * sx + dv * sy;
    e.e[k] = splat_i(start) + lane_index_i() * splat_i(sx);
    e.sx[k] = splat_i(8 * sx);
    e.sy[k] = splat_i(sy);
  }
  walk(e, t, r, fn);
}

}  // namespace softgfx::detail
