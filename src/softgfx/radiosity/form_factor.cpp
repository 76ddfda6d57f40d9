// Form factors between convex polygons (see form_factor.h): Lambert's contour formula after
// clipping to the tangent half-space, tanh-sinh quadrature over the source for area to area.
#include <softgfx/radiosity/form_factor.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_exp.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx::radiosity {

Vec3 polygon_normal(std::span<const Vec3> poly) {
  // Newell's method: robust for any planar polygon, and the area vector's direction.
  Vec3 n{};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    n += cross(a, b);
  }
  return normalize(n);
}

double polygon_area(std::span<const Vec3> poly) {
  Vec3 n{};
  for (std::size_t i = 0; i + 2 < poly.size(); ++i) n += cross(poly[i + 1] - poly[0], poly[i + 2] - poly[0]);
  return 0.5 * length(n);
}

Vec3 polygon_centroid(std::span<const Vec3> poly) {
  // The area-weighted mean of the fan triangles' centroids.
  Vec3 sum{};
  double total = 0;
  for (std::size_t i = 0; i + 2 < poly.size(); ++i) {
    const double a = 0.5 * length(cross(poly[i + 1] - poly[0], poly[i + 2] - poly[0]));
    sum += (poly[0] + poly[i + 1] + poly[i + 2]) * (a / 3.0);
    total += a;
  }
  if (total > 0) return sum / total;
  Vec3 mean{};
  for (const Vec3& p : poly) mean += p;
  return poly.empty() ? mean : mean / static_cast<double>(poly.size());
}

void check_quad(const Quad& q, std::string_view what) {
  const std::string w(what);
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t c = 0; c < 3; ++c)
      if (!(std::fabs(q[k][c]) <= 1e6))
        fail(w + ": point " + std::to_string(k + 1) + ": coordinate " + format_number(q[k][c]) +
             " is beyond the limit of 10^6");
  double size = 0;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) {
      const double d = length(q[i] - q[j]);
      if (d == 0) fail(w + ": points " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " are equal");
      size = std::max(size, d);
    }
  const Vec3 n = polygon_normal(q);
  const double area = polygon_area(q);
  if (!(area > 1e-12 * size * size) || length(n) == 0)
    fail(w + ": the quad has no area (its points are collinear, or listed in a crossing order)");
  // Planarity: the distance of each vertex from the plane through the centroid with Newell's normal.
  const Vec3 c = polygon_centroid(q);
  for (std::size_t k = 0; k < 4; ++k) {
    const double d = std::fabs(dot(q[k] - c, n));
    if (d > 1e-6 * size)
      fail(w + ": the quad is not planar (point " + std::to_string(k + 1) + " lies " + format_number(d) +
           " off the plane of the others)");
  }
  // Strict convexity: every corner turns counterclockwise about n.
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec3 a = q[(k + 3) % 4], b = q[k], d = q[(k + 1) % 4];
    const double turn = dot(cross(b - a, d - b), n);
    if (!(turn > 1e-12 * size * size))
      fail(w + ": the quad is not convex at point " + std::to_string(k + 1) +
           " (give the four points in order around the patch)");
  }
}

std::vector<Vec3> clip_to_half_space(std::span<const Vec3> poly, Vec3 origin, Vec3 normal) {
  std::vector<Vec3> out;
  out.reserve(poly.size() + 1);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double da = dot(a - origin, normal), db = dot(b - origin, normal);
    if (da >= 0) out.push_back(a);
    // A new vertex where the edge crosses the plane, computed from the inside end.
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.push_back(da >= 0 ? a + (b - a) * t : b + (a - b) * (db / (db - da)));
    }
  }
  return out;
}

namespace {

// Lambert's sum over a polygon already wholly in the half-space in front of (x, n).  The sum is
// negative for a polygon turned toward x (counterclockwise seen from x, its normal toward x).
double contour_sum(Vec3 x, Vec3 n, std::span<const Vec3> poly) {
  double s = 0;
  const std::size_t m = poly.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 r0 = poly[k] - x, r1 = poly[(k + 1) % m] - x;
    const Vec3 g = cross(r0, r1);
    const double gl = length(g);
    if (gl == 0) continue;  // x on the edge's line: the edge subtends no solid angle
    // (portable_atan2: the same bits natively and in the playground, whose C library's atan2
    // rounds differently; every hemicube cell's delta factor comes through here.)
    const double beta = portable_atan2(gl, dot(r0, r1));
    s += beta * dot(n, g) / gl;
  }
  return s;
}

// F_{dA→A} for a polygon already clipped to the front of (x, n), whose own plane has x in front.
double clipped_point_factor(Vec3 x, Vec3 n, std::span<const Vec3> clipped) {
  if (clipped.size() < 3) return 0;
  return std::max(0.0, -contour_sum(x, n, clipped) / (2 * std::numbers::pi));
}

// The nodes and weights of tanh-sinh quadrature on [0, 1] with step h: x(t) = (1 + tanh(π/2·sinh t))/2.
struct Rule {
  std::vector<double> x, w;
};
Rule tanh_sinh(double h) {
  Rule r;
  const double half_pi = std::numbers::pi / 2;
  for (int k = -static_cast<int>(std::ceil(3.2 / h)); k * h <= 3.2; ++k) {
    // (portable_*: the same nodes natively and in the playground, whose C library rounds cosh
    // differently on [ln2/2, ln2).)
    const double t = k * h, s = half_pi * portable_sinh(t);
    // 1 − x = 1/(1 + e^{2s}) keeps precision at the upper end; both ends avoided by construction.
    const double x = 1.0 / (1.0 + portable_exp(-2 * s));
    const double c = portable_cosh(s);
    const double w = h * half_pi * portable_cosh(t) / (2 * c * c);
    if (!(w > 1e-300) || x <= 0 || x >= 1) continue;
    r.x.push_back(x);
    r.w.push_back(w);
  }
  return r;
}

// ∫ over triangle (a, b, c) of f, by the Duffy map P = a + u(b − a) + u·v(c − b), dA = 2·area·u du dv,
// which sends the triangle's edges and corners to the unit square's boundary.
template <typename F>
double triangle_integral(Vec3 a, Vec3 b, Vec3 c, const Rule& r, F&& f) {
  const double area2 = length(cross(b - a, c - a));
  double sum = 0;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    const double u = r.x[i];
    double row = 0;
    for (std::size_t j = 0; j < r.x.size(); ++j) row += r.w[j] * f(a + (b - a) * u + (c - b) * (u * r.x[j]));
    sum += r.w[i] * u * row;
  }
  return sum * area2;
}

}  // namespace

double point_polygon_form_factor(Vec3 x, Vec3 n, std::span<const Vec3> poly) {
  if (poly.size() < 3) return 0;
  const Vec3 nj = polygon_normal(poly);
  if (!(dot(x - poly[0], nj) > 0)) return 0;  // x sees the polygon's back (or its edge)
  const std::vector<Vec3> clipped = clip_to_half_space(poly, x, n);
  return clipped_point_factor(x, n, clipped);
}

double point_form_factor(std::span<const Vec3> from, std::span<const Vec3> to) {
  return point_polygon_form_factor(polygon_centroid(from), polygon_normal(from), to);
}

double analytic_form_factor(std::span<const Vec3> from, std::span<const Vec3> to) {
  if (from.size() < 3 || to.size() < 3) return 0;
  const Vec3 ni = polygon_normal(from), nj = polygon_normal(to);
  const double area_i = polygon_area(from);
  if (!(area_i > 0)) return 0;
  // The receiver's part in front of the source's plane is the same for every source point (a
  // planar source has one tangent plane), and only the source's part in front of the receiver's
  // plane sees its front: clip each by the other's plane once.
  const std::vector<Vec3> to_front = clip_to_half_space(to, from[0], ni);
  const std::vector<Vec3> from_front = clip_to_half_space(from, to[0], nj);
  // A part lying in the other's plane (coplanar neighbours, a receiver touching the source's plane
  // only along an edge) is seen edge-on: no solid angle.
  auto flat_in_plane = [](const std::vector<Vec3>& poly, Vec3 origin, Vec3 normal) {
    double size = 0, off = 0;
    for (const Vec3& p : poly) {
      size = std::max(size, length(p - poly[0]));
      off = std::max(off, std::fabs(dot(p - origin, normal)));
    }
    return off <= 1e-12 * size;
  };
  if (to_front.size() < 3 || from_front.size() < 3 || flat_in_plane(to_front, from[0], ni) ||
      flat_in_plane(from_front, to[0], nj))
    return 0;
  auto integrand = [&](Vec3 x) { return clipped_point_factor(x, ni, to_front); };
  auto integrate = [&](const Rule& r) {
    double sum = 0;
    for (std::size_t k = 1; k + 1 < from_front.size(); ++k)
      sum += triangle_integral(from_front[0], from_front[k], from_front[k + 1], r, integrand);
    return sum;
  };
  // Halve the step until two levels agree (tanh-sinh converges doubly exponentially for an
  // integrand analytic inside the domain, whatever its end-point singularities).
  double h = 0.5;
  double previous = integrate(tanh_sinh(h));
  double current = previous;
  for (int level = 0; level < 6; ++level) {
    h /= 2;
    current = integrate(tanh_sinh(h));
    if (std::fabs(current - previous) <= 1e-13 * std::max(std::fabs(current), 1e-300)) break;
    previous = current;
  }
  return std::clamp(current / area_i, 0.0, 1.0);
}

std::vector<SamplePoint> quad_sample_points(const Quad& q, int s, std::span<const Vec2> jitter) {
  std::vector<SamplePoint> out;
  if (s < 1) return out;
  out.reserve(static_cast<std::size_t>(s) * static_cast<std::size_t>(s));
  // P(u, v) = (1−u)(1−v)q0 + u(1−v)q1 + uv q2 + (1−u)v q3.  For a planar quad |P_u × P_v| is affine
  // in (u, v), so its value at a cell's centre times the cell's (u, v) area is the cell's exact area.
  auto at = [&](double u, double v) {
    return q[0] * ((1 - u) * (1 - v)) + q[1] * (u * (1 - v)) + q[2] * (u * v) + q[3] * ((1 - u) * v);
  };
  auto jacobian = [&](double u, double v) {
    const Vec3 pu = (q[1] - q[0]) * (1 - v) + (q[2] - q[3]) * v;
    const Vec3 pv = (q[3] - q[0]) * (1 - u) + (q[2] - q[1]) * u;
    return length(cross(pu, pv));
  };
  const double du = 1.0 / s;
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(s) + static_cast<std::size_t>(i);
      const Vec2 off = k < jitter.size() ? jitter[k] : Vec2{0.5, 0.5};
      SamplePoint p;
      p.position = at((i + off.x) * du, (j + off.y) * du);
      p.weight = jacobian((i + 0.5) * du, (j + 0.5) * du) * du * du;
      out.push_back(p);
    }
  return out;
}

}  // namespace softgfx::radiosity
