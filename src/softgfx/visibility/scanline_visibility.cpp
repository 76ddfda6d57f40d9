#include <softgfx/visibility/scanline_visibility.h>

#include <algorithm>
#include <limits>

namespace softgfx {
namespace {

constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
constexpr std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// The pixels [x0, x1) of row y whose centres the triangle covers (empty: x0 ≥ x1): where all three
// edge functions E_k(u) = E_k(0, v) + step_x(k)·u are ≥ 0.
void span_of(const RasterEdges& t, int y, int& x0, int& x1) {
  const std::int64_t v = y - t.bounds.y0;
  std::int64_t lo = 0, hi = t.bounds.width() - 1;
  for (int k = 0; k < 3 && lo <= hi; ++k) {
    const std::int64_t a = t.e0[k] + v * t.step_y(k), s = t.step_x(k);
    if (s > 0)
      lo = std::max(lo, ceil_div(-a, s));
    else if (s < 0)
      hi = std::min(hi, floor_div(a, -s));
    else if (a < 0)
      hi = -1;
  }
  x0 = t.bounds.x0 + static_cast<int>(lo);
  x1 = t.bounds.x0 + static_cast<int>(std::max(hi + 1, lo));
}

}  // namespace

void scanline_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats) {
  const std::size_t w = static_cast<std::size_t>(in.width);
  ids.assign(w * static_cast<std::size_t>(in.height), kNoPolygon);
  stats.polygons = in.polygon_count();
  // The edge table: triangles bucketed by their first row.
  std::vector<std::uint32_t> bucket_first(static_cast<std::size_t>(in.height) + 1, 0), table(in.triangles.size());
  for (const RasterTriangle& t : in.triangles) ++bucket_first[static_cast<std::size_t>(t.bounds.y0) + 1];
  for (int y = 0; y < in.height; ++y) bucket_first[static_cast<std::size_t>(y) + 1] += bucket_first[static_cast<std::size_t>(y)];
  {
    std::vector<std::uint32_t> fill(bucket_first.begin(), bucket_first.end() - 1);
    for (std::uint32_t i = 0; i < in.triangles.size(); ++i)
      table[fill[static_cast<std::size_t>(in.triangles[i].bounds.y0)]++] = i;
  }

  struct Crossing {
    int x;
    std::uint32_t tri;
    bool operator<(const Crossing& o) const { return x < o.x || (x == o.x && tri < o.tri); }
  };
  std::vector<std::uint32_t> active;   // the active polygon list
  std::vector<Crossing> edges;         // the active edge list of the row
  std::vector<std::uint8_t> inside(in.triangles.size(), 0);  // the in/out flags
  std::vector<std::uint32_t> in_now;   // triangles whose flag is set
  for (int y = 0; y < in.height; ++y) {
    // Update the active polygon list: enter from the edge table, leave after the last row.
    for (std::uint32_t i = bucket_first[static_cast<std::size_t>(y)]; i < bucket_first[static_cast<std::size_t>(y) + 1]; ++i)
      active.push_back(table[i]);
    std::erase_if(active, [&](std::uint32_t t) { return in.triangles[t].bounds.y1 <= y; });
    // The row's crossings: where each active polygon's span begins and ends.
    edges.clear();
    for (std::uint32_t t : active) {
      int x0, x1;
      span_of(in.triangles[t], y, x0, x1);
      if (x0 >= x1) continue;
      edges.push_back({x0, t});
      edges.push_back({x1, t});
    }
    std::sort(edges.begin(), edges.end());
    std::uint32_t* row = ids.data() + static_cast<std::size_t>(y) * w;
    in_now.clear();
    for (std::size_t e = 0; e < edges.size();) {
      // Flip the flags of every crossing at this x.
      const int x = edges[e].x;
      for (; e < edges.size() && edges[e].x == x; ++e) {
        const std::uint32_t t = edges[e].tri;
        inside[t] ^= 1u;
        if (inside[t])
          in_now.push_back(t);
        else
          std::erase(in_now, t);
      }
      if (in_now.empty() || e == edges.size()) continue;
      const int x_end = edges[e].x;
      ++stats.spans;
      if (in_now.size() == 1) {
        std::fill(row + x, row + x_end, in.owner[in_now[0]]);
        continue;
      }
      // Several polygons overlap on the span: the nearest at each pixel (larger ζ), ties to the
      // first in scene order.
      ++stats.depth_spans;
      for (int px = x; px < x_end; ++px) {
        float best = -std::numeric_limits<float>::infinity();
        std::uint32_t id = kNoPolygon;
        for (std::uint32_t t : in_now) {
          const float z = depth_at(in.triangles[t], px, y);
          const std::uint32_t o = in.owner[t];
          if (z > best || (z == best && o < id)) best = z, id = o;
        }
        row[px] = id;
      }
    }
  }
}

}  // namespace softgfx
