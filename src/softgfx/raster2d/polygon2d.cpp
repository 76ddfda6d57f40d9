#include <softgfx/raster2d/polygon2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/math/portable_atan2.h>
#include <softgfx/raster2d/orient2d.h>
#include <softgfx/util/error.h>

namespace softgfx {

double signed_area(std::span<const Vec2> poly) {
  const std::size_t n = poly.size();
  if (n < 3) return 0;
  // Relative to the first vertex, so large offsets do not cancel catastrophically.
  const Vec2 o = poly[0];
  double s = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 a = poly[i] - o, b = poly[i + 1] - o;
    s += a.x * b.y - b.x * a.y;
  }
  return 0.5 * s;
}

Polygon2 without_repeats(std::span<const Vec2> poly) {
  Polygon2 out;
  out.reserve(poly.size());
  for (const Vec2& p : poly)
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

namespace {

// Turning test: every exact orientation of consecutive vertex triples has the same sign (zeros,
// i.e. collinear vertices, allowed), and the exterior angles sum to one full turn.
bool convex_clean(const Polygon2& p) {
  const std::size_t n = p.size();
  if (n < 3) return false;
  int sign = 0;
  double turning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n], c = p[(i + 2) % n];
    const int s = orient2d_sign(a, b, c);
    if (s != 0) {
      if (sign != 0 && s != sign) return false;
      sign = s;
    }
    const Vec2 u = b - a, v = c - b;
    const double cr = u.x * v.y - u.y * v.x, dt = u.x * v.x + u.y * v.y;
    // A collinear reversal (the boundary doubling back on itself) turns by π: not convex.
    if (s == 0 && dt < 0) return false;
    turning += portable_atan2(cr, dt);
  }
  if (sign == 0) return false;  // all vertices collinear
  return std::fabs(std::fabs(turning) - 2 * std::numbers::pi) < 1e-6;
}

}  // namespace

bool is_convex(std::span<const Vec2> poly) { return convex_clean(without_repeats(poly)); }

Polygon2 convex_ccw(std::span<const Vec2> poly, std::string_view what) {
  Polygon2 p = without_repeats(poly);
  if (p.size() < 3)
    fail_field(std::string(what), "a convex polygon needs at least 3 distinct vertices, got " +
         std::to_string(p.size()));
  if (!convex_clean(p)) {
    const double a = signed_area(p);
    bool collinear = true;
    for (std::size_t i = 2; i < p.size() && collinear; ++i) collinear = orient2d_sign(p[0], p[1], p[i]) == 0;
    if (collinear || a == 0) fail_field(std::string(what), "the polygon is degenerate (all vertices collinear)");
    fail_field(std::string(what), "the polygon is not convex");
  }
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

bool point_in_polygon(std::span<const Vec2> poly, Vec2 p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[j], b = poly[i];
    // Half-open in y so a vertex on the ray is counted once.
    if ((a.y > p.y) != (b.y > p.y)) {
      const Vec2 lo = a.y < b.y ? a : b, hi = a.y < b.y ? b : a;
      if (orient2d_sign(lo, hi, p) > 0) inside = !inside;  // the edge lies right of p
    }
  }
  return inside;
}

double distance_to_boundary(std::span<const Vec2> poly, Vec2 p) {
  double best = INFINITY;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    const Vec2 ab = b - a, ap = p - a;
    const double len2 = dot(ab, ab);
    double t = len2 > 0 ? dot(ap, ab) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 d = p - (a + ab * t);
    best = std::min(best, std::sqrt(dot(d, d)));
  }
  return best;
}

}  // namespace softgfx
