#include <softgfx/visibility/warnock.h>

#include <algorithm>
#include <bit>
#include <limits>

#include <softgfx/raster/detail/rasterize.h>

namespace softgfx {
namespace {

enum class Relation { Disjoint, Surrounding, Intersecting };

// The edge function E_k at the centre of pixel (x, y) (≥ 0: inside edge k).
std::int64_t edge_at(const RasterEdges& t, int k, int x, int y) {
  return t.e0[k] + std::int64_t{x - t.bounds.x0} * t.step_x(k) + std::int64_t{y - t.bounds.y0} * t.step_y(k);
}

// The triangle against the pixel centres of window w.  E_k is affine, so its extremes over the
// window are at the corner centres: negative at all four → the window is outside edge k
// (disjoint); non-negative at all four for every edge → surrounding (a triangle is convex).
Relation relate(const RasterEdges& t, const ScreenRect& w) {
  if (t.bounds.intersect(w).empty()) return Relation::Disjoint;
  const int xs[2] = {w.x0, w.x1 - 1}, ys[2] = {w.y0, w.y1 - 1};
  bool all_inside = true;
  for (int k = 0; k < 3; ++k) {
    int negative = 0;
    for (int cx : xs)
      for (int cy : ys) negative += edge_at(t, k, cx, cy) < 0 ? 1 : 0;
    if (negative == 4) return Relation::Disjoint;
    all_inside &= negative == 0;
  }
  return all_inside ? Relation::Surrounding : Relation::Intersecting;
}

// The smallest and largest depth key of the triangle's plane over the window's corner centres.
void depth_range(const RasterEdges& t, const ScreenRect& w, float& lo, float& hi) {
  const int xs[2] = {w.x0, w.x1 - 1}, ys[2] = {w.y0, w.y1 - 1};
  lo = std::numeric_limits<float>::infinity();
  hi = -lo;
  for (int cx : xs)
    for (int cy : ys) {
      const float z = depth_at(t, cx, cy);
      lo = std::min(lo, z), hi = std::max(hi, z);
    }
}

}  // namespace

void warnock_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats,
                        std::vector<WarnockWindow>* windows) {
  if (windows) windows->clear();
  auto record = [&](const ScreenRect& r, WarnockCase c) {
    if (windows) windows->push_back({r, c});
  };
  const std::size_t stride = static_cast<std::size_t>(in.width);
  ids.assign(stride * static_cast<std::size_t>(in.height), kNoPolygon);
  stats.polygons = in.polygon_count();
  struct Window {
    ScreenRect rect;
    std::vector<std::uint32_t> tris;  // the triangles not disjoint from the parent window
  };
  std::vector<Window> stack;
  {
    std::vector<std::uint32_t> all;
    all.reserve(in.triangles.size());
    for (std::size_t i = 0; i < in.triangles.size(); ++i) all.push_back(static_cast<std::uint32_t>(i));
    stack.push_back({{0, 0, in.width, in.height}, std::move(all)});
  }
  std::vector<std::uint32_t> surrounding;
  while (!stack.empty()) {
    Window win = std::move(stack.back());
    stack.pop_back();
    const ScreenRect& w = win.rect;
    ++stats.windows;
    // Classify: keep the polygons that reach the window.
    surrounding.clear();
    std::size_t kept = 0;
    for (std::uint32_t t : win.tris) {
      const Relation r = relate(in.triangles[t], w);
      if (r == Relation::Disjoint) continue;
      if (r == Relation::Surrounding) surrounding.push_back(t);
      win.tris[kept++] = t;
    }
    win.tris.resize(kept);
    // Case 1: nothing reaches the window.
    if (win.tris.empty()) {
      ++stats.empty;
      record(w, WarnockCase::Empty);
      continue;
    }
    // Case 2: one polygon only (its fan triangles do not overlap each other).
    const std::uint32_t first_owner = in.owner[win.tris[0]];
    if (std::all_of(win.tris.begin(), win.tris.end(), [&](std::uint32_t t) { return in.owner[t] == first_owner; })) {
      ++stats.single;
      record(w, WarnockCase::Single);
      for (std::uint32_t t : win.tris)
        rasterize(in.triangles[t], w, [&](int x, int y, unsigned mask, simd::F8) {
          std::uint32_t* row = ids.data() + static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(x);
          for (unsigned m = mask; m; m &= m - 1) row[std::countr_zero(m)] = first_owner;
        });
      continue;
    }
    // Case 4: a single pixel (which several polygons reach): the nearest at its centre.  (Tested
    // before case 3, which at one pixel would always apply.)
    if (w.width() == 1 && w.height() == 1) {
      ++stats.pixels;
      record(w, WarnockCase::Pixel);
      float best = -std::numeric_limits<float>::infinity();
      std::uint32_t id = kNoPolygon;
      for (std::uint32_t t : win.tris) {
        if (!covers(in.triangles[t], w.x0, w.y0)) continue;
        const float z = depth_at(in.triangles[t], w.x0, w.y0);
        if (z > best || (z == best && in.owner[t] < id)) best = z, id = in.owner[t];
      }
      ids[static_cast<std::size_t>(w.y0) * stride + static_cast<std::size_t>(w.x0)] = id;
      continue;
    }
    // Case 3: a surrounding polygon nearer than all others everywhere in the window.
    std::uint32_t front = kNoPolygon;
    float front_lo = -std::numeric_limits<float>::infinity();
    for (std::uint32_t t : surrounding) {
      float lo, hi;
      depth_range(in.triangles[t], w, lo, hi);
      if (front == kNoPolygon || lo > front_lo || (lo == front_lo && in.owner[t] < in.owner[front])) front_lo = lo, front = t;
    }
    if (front != kNoPolygon) {
      const std::uint32_t owner = in.owner[front];
      bool in_front = true;
      for (std::uint32_t t : win.tris) {
        if (in.owner[t] == owner) continue;
        float lo, hi;
        depth_range(in.triangles[t], in.triangles[t].bounds.intersect(w), lo, hi);
        // Strictly nearer, or equal and first in scene order (the z-buffer's tie rule).
        if (!(front_lo > hi || (front_lo == hi && owner < in.owner[t]))) {
          in_front = false;
          break;
        }
      }
      if (in_front) {
        ++stats.surrounded;
        record(w, WarnockCase::Surrounded);
        for (int y = w.y0; y < w.y1; ++y)
          std::fill_n(ids.data() + static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(w.x0), w.width(), owner);
        continue;
      }
    }
    record(w, WarnockCase::Subdivided);
    // Otherwise: subdivide into quarters (halves where the window is one pixel thin), pushed so
    // that they are examined top-left first.
    const int xm = w.width() > 1 ? w.x0 + w.width() / 2 : w.x1;
    const int ym = w.height() > 1 ? w.y0 + w.height() / 2 : w.y1;
    const ScreenRect quarters[4] = {{w.x0, w.y0, xm, ym}, {xm, w.y0, w.x1, ym}, {w.x0, ym, xm, w.y1}, {xm, ym, w.x1, w.y1}};
    for (int q = 3; q >= 0; --q)
      if (!quarters[q].empty()) stack.push_back({quarters[q], q == 0 ? std::move(win.tris) : win.tris});
  }
}

}  // namespace softgfx
