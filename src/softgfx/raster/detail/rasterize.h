// The rasterizer's walk (rasterizer.h): rasterize(triangle, clip, fn) visits the covered pixels
// eight at a time (a row of eight pixel centres, incremental edge functions, exact integers) and
// calls fn(x, y, mask, depth) with bit i of `mask` set for pixel (x + i, y) and `depth` the
// triangle's depth key interpolated at those centres.  fn is a template parameter: no virtual call
// per pixel; it does its own depth test and writes whatever its target holds (colour, depth only,
// patch ids).  Internal: the lanes are simd.h's, whose layout follows -march.
#pragma once

#include <algorithm>
#include <cstdint>

#include <softgfx/raster/detail/simd.h>
#include <softgfx/raster/rasterizer.h>

namespace softgfx {

// Bit i set for lanes 0 .. n−1 (n clamped to [0, 8]).
inline unsigned lanes_below(int n) { return (1u << std::clamp(n, 0, 8)) - 1u; }

namespace detail {

// The row-by-row walk shared by both precisions: Edges holds the three edge values of eight
// lanes and knows how to step them and to tell which lanes are inside.
template <typename Edges, typename Fn>
inline void walk(Edges e, const RasterEdges& t, const ScreenRect& r, Fn& fn) {
  using namespace simd;
  // The depth key, incrementally as the notes do it: z(x + Δx) = z(x) − (A/C)·Δx along a row,
  // z(y + Δy) = z(y) − (B/C)·Δy from row to row (here dx = −A/C, dy = −B/C of the plane).
  const F8 z_step_x = splat(8 * t.depth.dx), z_step_y = splat(t.depth.dy);
  F8 z_row = fma(lane_index(), splat(t.depth.dx), splat(t.depth.at(r.x0 - t.bounds.x0, r.y0 - t.bounds.y0)));
  for (int y = r.y0; y < r.y1; ++y) {
    Edges row = e;
    F8 z = z_row;
    for (int x = r.x0; x < r.x1; x += 8) {
      const unsigned mask = row.inside() & lanes_below(r.x1 - x);
      if (mask) fn(x, y, mask, z);
      row.step_x();
      z = z + z_step_x;
    }
    e.step_y();
    z_row = z_row + z_step_y;
  }
}

// Edge values below 2^31 everywhere on the walk: one 32-bit integer register per edge.
struct Edges32 {
  simd::I8 e[3], sx[3], sy[3];
  unsigned inside() const { return ~simd::sign_mask(e[0] | e[1] | e[2]) & 0xffu; }
  void step_x() {
    for (int k = 0; k < 3; ++k) e[k] = e[k] + sx[k];
  }
  void step_y() {
    for (int k = 0; k < 3; ++k) e[k] = e[k] + sy[k];
  }
};

// Any size: exact integers below 2^53 in doubles, two registers per edge.
struct Edges64 {
  simd::D8 e[3], sx[3], sy[3];
  unsigned inside() const { return ~simd::any_negative_mask(e[0], e[1], e[2]) & 0xffu; }
  void step_x() {
    for (int k = 0; k < 3; ++k) e[k] = e[k] + sx[k];
  }
  void step_y() {
    for (int k = 0; k < 3; ++k) e[k] = e[k] + sy[k];
  }
};

}  // namespace detail

// Calls fn(x, y, mask, depth) for every row segment of eight pixels (x .. x+7, y) within `clip`
// and the triangle's bounds that has at least one covered pixel centre.  Rows go top to bottom,
// segments left to right, so a client sees the pixels in a fixed order.
template <typename Fn>
void rasterize(const RasterEdges& t, const ScreenRect& clip, Fn&& fn) {
  const ScreenRect r = t.bounds.intersect(clip);
  if (r.empty()) return;
  using namespace simd;
  const std::int64_t du = r.x0 - t.bounds.x0, dv = r.y0 - t.bounds.y0;
  std::int64_t start[3];
  bool small = true;
  // The walk covers columns r.x0 … r.x0 + 8·⌈w/8⌉ − 1 and rows r.y0 … r.y1 − 1: the largest |E| on
  // it is at most |E(start)| + that many steps.
  const std::int64_t cols = (r.width() + 7) & ~7, rows = r.height();
  for (int k = 0; k < 3; ++k) {
    start[k] = t.e0[k] + du * t.step_x(k) + dv * t.step_y(k);
    const std::int64_t sx = t.step_x(k), sy = t.step_y(k);
    const std::int64_t bound = (start[k] < 0 ? -start[k] : start[k]) + cols * (sx < 0 ? -sx : sx) + rows * (sy < 0 ? -sy : sy);
    small &= bound < (std::int64_t{1} << 31) - 1;
  }
  if (small) {
    // The common case (triangles up to about a tile wide): 32-bit lanes.
    detail::Edges32 e;
    for (int k = 0; k < 3; ++k) {
      const auto sx = static_cast<std::int32_t>(t.step_x(k));
      e.e[k] = splat_i(static_cast<std::int32_t>(start[k])) + lane_index_i() * splat_i(sx);
      e.sx[k] = splat_i(8 * sx);
      e.sy[k] = splat_i(static_cast<std::int32_t>(t.step_y(k)));
    }
    detail::walk(e, t, r, fn);
  } else {
    detail::Edges64 e;
    for (int k = 0; k < 3; ++k) {
      const double sx = static_cast<double>(t.step_x(k));
      e.e[k] = ramp_d(static_cast<double>(start[k]), sx);
      e.sx[k] = splat_d(8 * sx);
      e.sy[k] = splat_d(static_cast<double>(t.step_y(k)));
    }
    detail::walk(e, t, r, fn);
  }
}

}  // namespace softgfx
