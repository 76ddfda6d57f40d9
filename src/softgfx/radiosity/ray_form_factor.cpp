// Ray-cast form factors by Malley's method (see ray_form_factor.h).
#include <softgfx/radiosity/ray_form_factor.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <softgfx/math/portable_trig.h>
#include <softgfx/trace/sampling.h>

namespace softgfx::radiosity {

bool ray_hits_front(Vec3 x, Vec3 d, std::span<const Vec3> poly) {
  if (poly.size() < 3) return false;
  const Vec3 nj = polygon_normal(poly);
  const double dn = dot(d, nj);
  if (!(dn < 0)) return false;  // parallel, or arriving at the back
  const double t = dot(poly[0] - x, nj) / dn;
  if (!(t > 0)) return false;
  const Vec3 h = x + d * t;
  // Inside a convex counterclockwise polygon: left of every edge.
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec3 a = poly[k], b = poly[(k + 1) % poly.size()];
    if (dot(cross(b - a, h - a), nj) < 0) return false;
  }
  return true;
}

double ray_point_form_factor(Vec3 x, Vec3 n, std::span<const Vec3> poly, int rays, unsigned seed) {
  if (rays < 1 || poly.size() < 3) return 0;
  // An orthonormal frame (t, b, n) about the normal.
  const Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 t = normalize(cross(helper, n)), b = cross(n, t);
  const auto count = static_cast<std::uint32_t>(rays) * static_cast<std::uint32_t>(rays);
  const std::uint32_t pattern = trace::hash32(seed ^ 0x6a09e667u);
  std::uint32_t hits = 0;
  for (std::uint32_t s = 0; s < count; ++s) {
    // Malley: a uniform point on the unit disk (r = √ξ₁, φ = 2πξ₂) lifted to the hemisphere.
    const Vec2 xi = trace::cmj_sample(s, count, pattern);
    const double r = std::sqrt(xi.x), phi = 2 * std::numbers::pi * xi.y;
    const double z = std::sqrt(std::max(0.0, 1 - xi.x));
    const Vec3 d = t * (r * portable_cos(phi)) + b * (r * portable_sin(phi)) + n * z;
    hits += ray_hits_front(x, d, poly) ? 1u : 0u;
  }
  return static_cast<double>(hits) / count;
}

double ray_form_factor(const Quad& from, const Quad& to, int rays, int samples, bool point) {
  const Vec3 n = polygon_normal(from);
  if (point) return ray_point_form_factor(polygon_centroid(from), n, to, rays, 0);
  const auto cells = static_cast<std::uint32_t>(samples) * static_cast<std::uint32_t>(samples);
  std::vector<Vec2> jitter(cells);
  for (std::uint32_t k = 0; k < cells; ++k) {
    // One jittered point per cell of the source's grid.
    jitter[k] = {trace::cmj_randfloat(k, 0x85ebca6bu), trace::cmj_randfloat(k, 0xc2b2ae35u)};
  }
  double sum = 0, weights = 0;
  std::uint32_t k = 0;
  for (const SamplePoint& s : quad_sample_points(from, samples, jitter)) {
    sum += s.weight * ray_point_form_factor(s.position, n, to, rays, k + 1);
    weights += s.weight;
    ++k;
  }
  return weights > 0 ? sum / weights : 0.0;
}

}  // namespace softgfx::radiosity
