// Watertight ray–triangle intersection: Woop, Benthin & Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013.  The vertices are moved into a frame where the ray runs along
// +z from the origin (a permutation and a shear, no rotation), so the test becomes three 2D edge
// functions U, V, W of the same sign.  Two triangles that share an edge evaluate that edge's
// function on the same two transformed vertices with the same arithmetic, so a ray through the
// edge hits at least one of them: rays never slip through a closed mesh.
#pragma once

#include <cmath>

#include <softgfx/trace/ray.h>

namespace softgfx::trace {

// The per-ray part of the test, computed once per ray: kz is the dimension where |dir| is
// largest, kx and ky the other two (swapped when dir[kz] < 0 to keep the winding), and the shear
// constants S that map dir onto (0, 0, 1).
struct TriangleRay {
  int kx = 0, ky = 1, kz = 2;
  float sx = 0, sy = 0, sz = 1;

  explicit TriangleRay(Vec3f dir) {
    const float ax = std::fabs(dir.x), ay = std::fabs(dir.y), az = std::fabs(dir.z);
    kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    kx = kz == 2 ? 0 : kz + 1;
    ky = kx == 2 ? 0 : kx + 1;
    if (dir[static_cast<std::size_t>(kz)] < 0.0f) {
      const int t = kx;
      kx = ky;
      ky = t;
    }
    const float dz = dir[static_cast<std::size_t>(kz)];
    sx = dir[static_cast<std::size_t>(kx)] / dz;
    sy = dir[static_cast<std::size_t>(ky)] / dz;
    sz = 1.0f / dz;
  }
};

// A hit on a triangle: the ray parameter and the barycentric weights of the three vertices
// (b0 + b1 + b2 = 1; the point is b0·v0 + b1·v1 + b2·v2).  `front` is true when the ray meets the
// side that the normal (v1 − v0) × (v2 − v0) points to.
struct TriangleHit {
  float t;
  float b0, b1, b2;
  bool front;
};

// The multiply-adds of the test, fused exactly where g++ fuses them in the optimised x86-64-v3
// build (-ffp-contract=fast), written out so that every build with FMA — at any optimisation
// level — and the 4-wide test (trace/triangle4.h) compute the same floats; without FMA they are
// the plain expressions.
inline float triangle_fnmadd(float a, float b, float c) {  // c − a·b, rounded once with FMA
#if defined(__FMA__)
  return std::fma(-a, b, c);
#else
  return c - a * b;
#endif
}
inline float triangle_fmadd(float a, float b, float c) {  // a·b + c, rounded once with FMA
#if defined(__FMA__)
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}

// The test up to its division: the scaled barycentrics u, v, w (edge functions), their sum det
// and the scaled distance t·det.  Returns false when the ray misses the triangle's interior
// (edge functions of mixed signs) or the triangle is degenerate (det = 0); the interval is not
// tested yet.
struct TriangleEdges {
  float u, v, w, det, t_scaled;
};
inline bool triangle_edges(const Ray& ray, const TriangleRay& pre, Vec3f v0, Vec3f v1, Vec3f v2, TriangleEdges& e) {
  const auto kx = static_cast<std::size_t>(pre.kx), ky = static_cast<std::size_t>(pre.ky),
             kz = static_cast<std::size_t>(pre.kz);
  // Vertices relative to the ray origin
  const Vec3f a = v0 - ray.org, b = v1 - ray.org, c = v2 - ray.org;
  // Shear and scale the vertices into the ray's frame
  const float ax = triangle_fnmadd(pre.sx, a[kz], a[kx]), ay = triangle_fnmadd(pre.sy, a[kz], a[ky]);
  const float bx = triangle_fnmadd(pre.sx, b[kz], b[kx]), by = triangle_fnmadd(pre.sy, b[kz], b[ky]);
  const float cx = triangle_fnmadd(pre.sx, c[kz], c[kx]), cy = triangle_fnmadd(pre.sy, c[kz], c[ky]);
  // Scaled barycentric coordinates: the edge functions of the three edges opposite v0, v1, v2.
  // Products of two floats are exact in double, so each function is the exact value rounded
  // once, whether or not the compiler fuses a multiply into the subtraction (FMA): the edge two
  // triangles share then gets exactly opposite values in the two, and its sign decides exactly.
  // (In float, a fused a·b − c·d is not antisymmetric, and rays slip through shared edges.)
  const double ud = double(cx) * double(by) - double(cy) * double(bx);
  const double vd = double(ax) * double(cy) - double(ay) * double(cx);
  const double wd = double(bx) * double(ay) - double(by) * double(ax);
  if ((ud < 0 || vd < 0 || wd < 0) && (ud > 0 || vd > 0 || wd > 0)) return false;
  const double det_d = ud + vd + wd;
  if (det_d == 0) return false;
  e.u = static_cast<float>(ud);
  e.v = static_cast<float>(vd);
  e.w = static_cast<float>(wd);
  e.det = static_cast<float>(det_d);
  // Scaled hit distance; compared with the interval before the one division
  const float az = pre.sz * a[kz], bz = pre.sz * b[kz], cz = pre.sz * c[kz];
  e.t_scaled = triangle_fmadd(e.w, cz, triangle_fmadd(e.u, az, e.v * bz));
  return true;
}

// Whether the scaled distance lies in [tmin, tmax] (scaled by det, whose sign flips the test).
inline bool triangle_in_interval(float t_scaled, float det, float tmin, float tmax) {
  return !(det < 0.0f ? (t_scaled > tmin * det || t_scaled < tmax * det)
                      : (t_scaled < tmin * det || t_scaled > tmax * det));
}

// The hit from the test's values: the one division.
inline void triangle_hit(const TriangleEdges& e, TriangleHit& hit) {
  const float inv_det = 1.0f / e.det;
  hit.t = e.t_scaled * inv_det;
  hit.b0 = e.u * inv_det;
  hit.b1 = e.v * inv_det;
  hit.b2 = e.w * inv_det;
  // The shear has a positive determinant, so the sign of the sheared normal's z (= −det) is the
  // sign of n·dir: det > 0 means the ray runs against the normal, into the front side.
  hit.front = e.det > 0.0f;
}

// Tests the triangle (v0, v1, v2) against `ray` over [tmin, tmax]; returns false on a miss,
// including for degenerate (zero-area) triangles and rays parallel to the plane.
inline bool intersect_triangle(const Ray& ray, const TriangleRay& pre, Vec3f v0, Vec3f v1, Vec3f v2,
                               TriangleHit& hit) {
  TriangleEdges e;
  if (!triangle_edges(ray, pre, v0, v1, v2, e) || !triangle_in_interval(e.t_scaled, e.det, ray.tmin, ray.tmax))
    return false;
  triangle_hit(e, hit);
  return true;
}

}  // namespace softgfx::trace
