#include <softgfx/raster/rasterizer.h>

#include <cmath>

namespace softgfx {
namespace {

// ⌊a / b⌋ and ⌈a / b⌉ for b > 0 (C++ division truncates toward zero).
constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
constexpr std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Continuous raster coordinate → sub-pixel grid (round to nearest); NaN and far-away values are
// reported so that the caller can drop the triangle instead of producing inexact edge values.
bool snap(float v, std::int64_t& out) {
  const double s = static_cast<double>(v) * kSubpixels;
  if (!(std::fabs(s) <= kMaxRasterCoordinate * kSubpixels)) return false;
  out = static_cast<std::int64_t>(std::nearbyint(s));  // to nearest (even on ties), as lrint
  return true;
}

}  // namespace

void RasterTriangle::planes(const float* a, const float* b, const float* c, int n, ScreenPlane* out) const {
  // value = Σ λ_k v_k with λ_k = E_k / area2 (the unbiased edge functions).
  const double e[3] = {static_cast<double>(e0[0] + ((bias >> 0) & 1u)), static_cast<double>(e0[1] + ((bias >> 1) & 1u)),
                       static_cast<double>(e0[2] + ((bias >> 2) & 1u))};
  const double sx[3] = {static_cast<double>(step_x(0)) * inv_area2, static_cast<double>(step_x(1)) * inv_area2,
                        static_cast<double>(step_x(2)) * inv_area2};
  const double sy[3] = {static_cast<double>(step_y(0)) * inv_area2, static_cast<double>(step_y(1)) * inv_area2,
                        static_cast<double>(step_y(2)) * inv_area2};
  const double ec[3] = {e[0] * inv_area2, e[1] * inv_area2, e[2] * inv_area2};
  const float* v1 = swapped ? c : b;
  const float* v2 = swapped ? b : c;
  for (int i = 0; i < n; ++i) {
    const double w0 = a[i], w1 = v1[i], w2 = v2[i];
    out[i] = {static_cast<float>(ec[0] * w0 + ec[1] * w1 + ec[2] * w2), static_cast<float>(sx[0] * w0 + sx[1] * w1 + sx[2] * w2),
              static_cast<float>(sy[0] * w0 + sy[1] * w1 + sy[2] * w2)};
  }
}

bool setup_triangle(const Vec2f p[3], const float depth[3], const ScreenRect& viewport, RasterTriangle& tri) {
  std::int64_t X[3], Y[3];
  for (int k = 0; k < 3; ++k)
    if (!snap(p[k].x, X[k]) || !snap(p[k].y, Y[k])) return false;
  std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area2 == 0) return false;
  tri.swapped = area2 < 0;
  if (tri.swapped) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area2 = -area2;
  }

  // Pixels whose centres 256·i + 128 lie within the snapped bounding box.
  const std::int64_t half = kSubpixels / 2;
  const std::int64_t min_x = std::min({X[0], X[1], X[2]}), max_x = std::max({X[0], X[1], X[2]});
  const std::int64_t min_y = std::min({Y[0], Y[1], Y[2]}), max_y = std::max({Y[0], Y[1], Y[2]});
  const ScreenRect box{static_cast<int>(ceil_div(min_x - half, kSubpixels)),
                      static_cast<int>(ceil_div(min_y - half, kSubpixels)),
                      static_cast<int>(floor_div(max_x - half, kSubpixels)) + 1,
                      static_cast<int>(floor_div(max_y - half, kSubpixels)) + 1};
  tri.bounds = box.intersect(viewport);
  if (tri.bounds.empty()) return false;

  // Edge k runs from vertex a to vertex b, opposite vertex k.
  const std::int64_t px = std::int64_t{tri.bounds.x0} * kSubpixels + half;
  const std::int64_t py = std::int64_t{tri.bounds.y0} * kSubpixels + half;
  tri.bias = 0;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const std::int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    std::int64_t e = dx * (py - Y[a]) - dy * (px - X[a]);
    // A centre exactly on a right or bottom edge is outside: E ≥ 0 becomes E − 1 ≥ 0, i.e. E > 0.
    if (!is_top_left_edge(dx, dy)) {
      e -= 1;
      tri.bias |= 1u << k;
    }
    tri.e0[k] = e;
    tri.dx[k] = static_cast<std::int32_t>(dx);
    tri.dy[k] = static_cast<std::int32_t>(dy);
  }
  tri.inv_area2 = 1.0 / static_cast<double>(area2);
  tri.depth = tri.plane(depth[0], depth[1], depth[2]);
  return true;
}

}  // namespace softgfx
