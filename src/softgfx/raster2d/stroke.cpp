#include <softgfx/raster2d/stroke.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_hypot.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/raster2d/polygon2d.h>

namespace softgfx {
namespace {

Vec2 unit(Vec2 v) {
  const double l = portable_hypot(v.x, v.y);
  return l > 0 ? v / l : Vec2{1, 0};
}
Vec2 left_normal(Vec2 d) { return {-d.y, d.x}; }

// acos x = atan2(√((1 − x)(1 + x)), x) for x in [−1, 1]: the C library's acos rounds differently
// in glibc and in the playground's musl, the portable atan2 and the correctly rounded sqrt do not.
// (1 − x) and (1 + x) are exact near ±1, where 1 − x² would cancel.
double stroke_acos(double x) { return portable_atan2(std::sqrt((1 - x) * (1 + x)), x); }

}  // namespace

void ContourSet::add_ccw(std::span<const Vec2> c) {
  const double a = signed_area(c);
  if (!(a != 0) || !std::isfinite(a)) return;
  if (a > 0) points.insert(points.end(), c.begin(), c.end());
  else points.insert(points.end(), c.rbegin(), c.rend());
  ends.push_back(points.size());
}

void circle_polygon(Vec2 c, double r, double tol, std::vector<Vec2>& out) {
  out.clear();
  if (!(r > 0)) return;
  // A chord of angle 2π/n deviates r·(1 − cos(π/n)) from the circle.
  // Counted in floating point and clamped before the conversion: a tolerance far below the
  // radius makes acos(1 − tol/r) zero and the quotient infinite.
  double count = 8;
  if (tol < r) count = tol > 0 ? std::ceil(std::numbers::pi / stroke_acos(1 - tol / r)) : 1024;
  const int n = count >= 8 ? static_cast<int>(std::min(count, 1024.0)) : 8;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    out.push_back({c.x + r * portable_cos(t), c.y + r * portable_sin(t)});
  }
}

void stroke_outline(const Polyline& line, const StrokeStyle& st, double tol, ContourSet& out) {
  const double hw = 0.5 * st.width;
  if (!(hw > 0)) return;
  std::vector<Vec2> p;
  p.reserve(line.points.size());
  for (const Vec2& q : line.points)
    if (p.empty() || !(p.back() == q)) p.push_back(q);
  if (line.closed && p.size() > 1 && p.back() == p.front()) p.pop_back();
  std::vector<Vec2> piece;

  // A zero-length subpath still gets round or square caps (SVG: aligned with the x axis).
  if (p.size() == 1) {
    if (st.cap == LineCap::Round) {
      circle_polygon(p[0], hw, tol, piece);
      out.add_ccw(piece);
    } else if (st.cap == LineCap::Square) {
      const Vec2 c = p[0];
      const Vec2 sq[4] = {{c.x - hw, c.y - hw}, {c.x + hw, c.y - hw}, {c.x + hw, c.y + hw}, {c.x - hw, c.y + hw}};
      out.add_ccw(sq);
    }
    return;
  }
  const std::size_t n = p.size();
  const bool closed = line.closed && n > 2;
  const std::size_t segs = closed ? n : n - 1;

  // One rectangle per segment.
  for (std::size_t i = 0; i < segs; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n];
    const Vec2 nn = left_normal(unit(b - a)) * hw;
    const Vec2 q[4] = {a - nn, b - nn, b + nn, a + nn};
    out.add_ccw(q);
  }

  // Joins at the interior vertices (all vertices of a closed polyline).
  auto join = [&](Vec2 prev, Vec2 v, Vec2 next) {
    const Vec2 d1 = unit(v - prev), d2 = unit(next - v);
    const double cr = d1.x * d2.y - d1.y * d2.x, dt = dot(d1, d2);
    if (std::fabs(cr) < 1e-12 && dt > 0) return;  // straight on: the rectangles meet exactly
    if (st.join == LineJoin::Round) {
      circle_polygon(v, hw, tol, piece);
      out.add_ccw(piece);
      return;
    }
    // The outer side of the turn: right of the path for a left (counterclockwise) turn.
    const double side = cr > 0 ? -1.0 : 1.0;
    const Vec2 n1 = left_normal(d1) * side, n2 = left_normal(d2) * side;
    const Vec2 a = v + n1 * hw, b = v + n2 * hw;
    const Vec2 u = n1 + n2;
    const double uu = dot(u, u);
    // miter length / width = 1/sin(θ/2) = 2/|n1 + n2| for the interior angle θ.
    if (st.join == LineJoin::Miter && uu > 0 && 2 / std::sqrt(uu) <= st.miter_limit) {
      const Vec2 tip = v + u * (2 * hw / uu);
      const Vec2 q[4] = {v, a, tip, b};
      out.add_ccw(q);
    } else {
      const Vec2 q[3] = {v, a, b};
      out.add_ccw(q);
    }
  };
  if (closed) {
    for (std::size_t i = 0; i < n; ++i) join(p[(i + n - 1) % n], p[i], p[(i + 1) % n]);
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) join(p[i - 1], p[i], p[i + 1]);

  // Caps at both ends of an open polyline.
  auto cap = [&](Vec2 end, Vec2 dir_out) {
    if (st.cap == LineCap::Round) {
      circle_polygon(end, hw, tol, piece);
      out.add_ccw(piece);
    } else if (st.cap == LineCap::Square) {
      const Vec2 d = dir_out * hw, nn = left_normal(dir_out) * hw;
      const Vec2 q[4] = {end - nn, end + d - nn, end + d + nn, end + nn};
      out.add_ccw(q);
    }
  };
  cap(p[0], unit(p[0] - p[1]));
  cap(p[n - 1], unit(p[n - 1] - p[n - 2]));
}

}  // namespace softgfx
