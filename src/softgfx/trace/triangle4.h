// Four watertight ray–triangle tests at once (Woop, Benthin & Wald 2013, trace/triangle.h): the
// triangles of a BVH leaf stored axis by axis (SoA), so one AVX2 operation shears the same vertex
// of four triangles and one computes four edge functions in double.  Invariant: lane k's
// TriangleEdges (u, v, w, det, t·det) and its verdict against [tmin, tmax] are those of
// triangle_edges + triangle_in_interval on triangle k, bit for bit (the same operations, the same
// fused multiply-adds, in the same order); intersect4_scalar is that scalar twin, and the build
// without AVX2 uses it.
#pragma once

#include <cstdint>

#include <softgfx/trace/triangle.h>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

namespace softgfx::trace {

// Up to four triangles: vertex k's coordinate on axis a of lane l is v[k][a][l].  The lanes a
// leaf does not fill are masked off by the caller (`lanes`).
struct alignas(16) Triangle4 {
  float v[3][3][4] = {};
};

// What the test gives per lane (valid where the returned mask has the lane's bit).
struct Triangle4Hits {
  alignas(16) float u[4], v[4], w[4], det[4], t_scaled[4];
  TriangleEdges lane(int k) const { return {u[k], v[k], w[k], det[k], t_scaled[k]}; }
};

// The scalar twin: triangle_edges and triangle_in_interval lane by lane.  `lanes` selects the
// lanes in use; returns the lanes the ray hits within [tmin, tmax].
inline unsigned intersect4_scalar(const Ray& ray, const TriangleRay& pre, const Triangle4& q, unsigned lanes,
                                  Triangle4Hits& out) {
  unsigned mask = 0;
  for (int l = 0; l < 4; ++l) {
    if (!(lanes >> l & 1u)) continue;
    auto vertex = [&](int k) { return Vec3f{q.v[k][0][l], q.v[k][1][l], q.v[k][2][l]}; };
    TriangleEdges e;
    if (!triangle_edges(ray, pre, vertex(0), vertex(1), vertex(2), e)) continue;
    if (!triangle_in_interval(e.t_scaled, e.det, ray.tmin, ray.tmax)) continue;
    out.u[l] = e.u;
    out.v[l] = e.v;
    out.w[l] = e.w;
    out.det[l] = e.det;
    out.t_scaled[l] = e.t_scaled;
    mask |= 1u << l;
  }
  return mask;
}

#if defined(__AVX2__) && defined(__FMA__)
// AVX2: the shear in float (4 lanes), the edge functions in double (4 lanes of __m256d: each
// product of two floats is exact there, so mul + fmsub is the exact difference rounded once,
// as in the scalar test), the interval test in float.  Most leaves are missed by the edge test
// alone, which returns before the float part.
inline unsigned intersect4(const Ray& ray, const TriangleRay& pre, const Triangle4& q, unsigned lanes,
                           Triangle4Hits& out) {
  const auto kx = static_cast<std::size_t>(pre.kx), ky = static_cast<std::size_t>(pre.ky),
             kz = static_cast<std::size_t>(pre.kz);
  const __m128 ox = _mm_set1_ps(ray.org[kx]), oy = _mm_set1_ps(ray.org[ky]), oz = _mm_set1_ps(ray.org[kz]);
  const __m128 sx = _mm_set1_ps(pre.sx), sy = _mm_set1_ps(pre.sy), sz = _mm_set1_ps(pre.sz);
  // Vertex k relative to the origin (its kz coordinate) and sheared (kx, ky): c − s·a, one rounding.
  __m128 x[3], y[3], z[3];
  for (int k = 0; k < 3; ++k) {
    z[k] = _mm_sub_ps(_mm_load_ps(q.v[k][kz]), oz);
    x[k] = _mm_fnmadd_ps(sx, z[k], _mm_sub_ps(_mm_load_ps(q.v[k][kx]), ox));
    y[k] = _mm_fnmadd_ps(sy, z[k], _mm_sub_ps(_mm_load_ps(q.v[k][ky]), oy));
  }
  const __m256d ax = _mm256_cvtps_pd(x[0]), ay = _mm256_cvtps_pd(y[0]);
  const __m256d bx = _mm256_cvtps_pd(x[1]), by = _mm256_cvtps_pd(y[1]);
  const __m256d cx = _mm256_cvtps_pd(x[2]), cy = _mm256_cvtps_pd(y[2]);
  const __m256d ud = _mm256_fmsub_pd(cx, by, _mm256_mul_pd(cy, bx));
  const __m256d vd = _mm256_fmsub_pd(ax, cy, _mm256_mul_pd(ay, cx));
  const __m256d wd = _mm256_fmsub_pd(bx, ay, _mm256_mul_pd(by, ax));
  const __m256d zero = _mm256_setzero_pd();
  const __m256d neg = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(ud, zero, _CMP_LT_OQ), _mm256_cmp_pd(vd, zero, _CMP_LT_OQ)),
                                   _mm256_cmp_pd(wd, zero, _CMP_LT_OQ));
  const __m256d pos = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(ud, zero, _CMP_GT_OQ), _mm256_cmp_pd(vd, zero, _CMP_GT_OQ)),
                                   _mm256_cmp_pd(wd, zero, _CMP_GT_OQ));
  const __m256d det_d = _mm256_add_pd(_mm256_add_pd(ud, vd), wd);  // (u + v) + w, as the scalar sum
  const __m256d out_d = _mm256_or_pd(_mm256_and_pd(neg, pos), _mm256_cmp_pd(det_d, zero, _CMP_EQ_OQ));
  unsigned mask = lanes & ~static_cast<unsigned>(_mm256_movemask_pd(out_d));
  if (mask == 0) return 0;
  const __m128 u = _mm256_cvtpd_ps(ud), v = _mm256_cvtpd_ps(vd), w = _mm256_cvtpd_ps(wd);
  const __m128 det = _mm256_cvtpd_ps(det_d);
  const __m128 az = _mm_mul_ps(sz, z[0]), bz = _mm_mul_ps(sz, z[1]), cz = _mm_mul_ps(sz, z[2]);
  const __m128 t = _mm_fmadd_ps(w, cz, _mm_fmadd_ps(u, az, _mm_mul_ps(v, bz)));
  const __m128 lo = _mm_mul_ps(_mm_set1_ps(ray.tmin), det), hi = _mm_mul_ps(_mm_set1_ps(ray.tmax), det);
  const __m128 out_neg = _mm_or_ps(_mm_cmp_ps(t, lo, _CMP_GT_OQ), _mm_cmp_ps(t, hi, _CMP_LT_OQ));
  const __m128 out_pos = _mm_or_ps(_mm_cmp_ps(t, lo, _CMP_LT_OQ), _mm_cmp_ps(t, hi, _CMP_GT_OQ));
  const __m128 outside = _mm_blendv_ps(out_pos, out_neg, _mm_cmp_ps(det, _mm_setzero_ps(), _CMP_LT_OQ));
  mask &= ~static_cast<unsigned>(_mm_movemask_ps(outside));
  if (mask == 0) return 0;
  _mm_store_ps(out.u, u);
  _mm_store_ps(out.v, v);
  _mm_store_ps(out.w, w);
  _mm_store_ps(out.det, det);
  _mm_store_ps(out.t_scaled, t);
  return mask;
}
#else
inline unsigned intersect4(const Ray& ray, const TriangleRay& pre, const Triangle4& q, unsigned lanes,
                           Triangle4Hits& out) {
  return intersect4_scalar(ray, pre, q, lanes, out);
}
#endif

}  // namespace softgfx::trace
