// SceneAccel::triangle_surfaces8: the surface points of up to eight triangle hits side by side,
// each lane the very floats of SceneAccel::surface (the same operations in the same order:
// b0 = (1 − u) − v, p = v0·b0 + v1·u + v2·v, n_g = normalize((v1 − v0) × (v2 − v0)), the shading
// normal the normalised interpolated vertex normal where the triangle has normals and it is not
// zero).  The AVX2 path gathers the eight triangles' corners and vertex normals; the scalar twin
// goes lane by lane.  Invariant: both fill exactly the lanes they return, with surface()'s bits.
#include <softgfx/trace/scene_accel.h>

#include <bit>
#include <cmath>
#include <cstddef>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace softgfx::trace {

bool SceneAccel::plain_triangles() const {
  // (vertex_radiance_ holds an entry per shading vertex as soon as one triangle has radiance)
  return geo_.analytic_.empty() && geo_.quads_.empty() && geo_.vertex_radiance_.empty();
}

template <bool kSimd>
unsigned SceneAccel::surfaces8(const Hit* hits, unsigned mask, bool with_position, TriangleSurfaces8& out) const {
  mask &= 0xffu;
  if (!plain_triangles()) {
    // Only triangles without baked radiance (the others' surfaces are not their normals alone)
    for (unsigned m = mask; m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      const std::uint32_t s = hits[k].slot;
      if (geo_.kinds_[s] != PrimKind::Triangle || geo_.shading_[geo_.index_[s]].has_radiance) mask &= ~(1u << k);
    }
  }
  if (mask == 0) return 0;
#if defined(__AVX2__)
  if constexpr (kSimd) {
    // The gathers' 32-bit offsets (in floats) must not overflow: else the scalar lanes below.
    if (geo_.triangles_.size() < (std::size_t(1) << 31) / 9 && geo_.vertex_normals_.size() < (std::size_t(1) << 31) / 3) {
      static_assert(sizeof(Hit) == 7 * sizeof(float) && offsetof(Hit, slot) == 4 && offsetof(Hit, u) == 8 &&
                    offsetof(Hit, v) == 12);
      static_assert(sizeof(SceneGeometry::Triangle) == 9 * sizeof(float));
      using Ref = SceneGeometry::ShadingRef;
      static_assert(sizeof(Ref) == 16 && offsetof(Ref, has_normals) == 12 && offsetof(Ref, has_radiance) == 14);
      const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
      const __m256i active = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(mask)), bit), bit);
      const __m256 active_ps = _mm256_castsi256_ps(active);
      const __m256i zero = _mm256_setzero_si256();
      const __m256 zf = _mm256_setzero_ps();
      const __m256i hit_lane = _mm256_setr_epi32(0, 7, 14, 21, 28, 35, 42, 49);
      const int* hi = reinterpret_cast<const int*>(hits);
      const float* hf = reinterpret_cast<const float*>(hits);
      const __m256i slot = _mm256_mask_i32gather_epi32(zero, hi + 1, hit_lane, active, 4);
      const __m256 u = _mm256_mask_i32gather_ps(zf, hf + 2, hit_lane, active_ps, 4);
      const __m256 v = _mm256_mask_i32gather_ps(zf, hf + 3, hit_lane, active_ps, 4);
      const __m256i idx =
          _mm256_mask_i32gather_epi32(zero, reinterpret_cast<const int*>(geo_.index_.data()), slot, active, 4);
      const float* tri = &geo_.triangles_.data()->v0.x;
      const __m256i t9 = _mm256_add_epi32(_mm256_slli_epi32(idx, 3), idx);
      __m256 c[9];
      for (int q = 0; q < 9; ++q)
        c[q] = _mm256_mask_i32gather_ps(zf, tri + q, t9, active_ps, 4);
      const __m256 b0 = _mm256_sub_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), u), v);
      if (with_position) {
        for (int a = 0; a < 3; ++a) {
          const __m256 p = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(c[a], b0), _mm256_mul_ps(c[3 + a], u)),
                                         _mm256_mul_ps(c[6 + a], v));
          _mm256_store_ps(out.position[a], p);
        }
      }
      // n_g = normalize((v1 − v0) × (v2 − v0)): v / |v| where |v| > 0, else v itself
      const __m256 e1x = _mm256_sub_ps(c[3], c[0]), e1y = _mm256_sub_ps(c[4], c[1]), e1z = _mm256_sub_ps(c[5], c[2]);
      const __m256 e2x = _mm256_sub_ps(c[6], c[0]), e2y = _mm256_sub_ps(c[7], c[1]), e2z = _mm256_sub_ps(c[8], c[2]);
      const __m256 nx = _mm256_sub_ps(_mm256_mul_ps(e1y, e2z), _mm256_mul_ps(e1z, e2y));
      const __m256 ny = _mm256_sub_ps(_mm256_mul_ps(e1z, e2x), _mm256_mul_ps(e1x, e2z));
      const __m256 nz = _mm256_sub_ps(_mm256_mul_ps(e1x, e2y), _mm256_mul_ps(e1y, e2x));
      auto dot3 = [](__m256 ax, __m256 ay, __m256 az, __m256 bx, __m256 by, __m256 bz) {
        return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ax, bx), _mm256_mul_ps(ay, by)), _mm256_mul_ps(az, bz));
      };
      const __m256 len = _mm256_sqrt_ps(dot3(nx, ny, nz, nx, ny, nz));
      const __m256 pos = _mm256_cmp_ps(len, zf, _CMP_GT_OQ);
      const __m256 gx = _mm256_blendv_ps(nx, _mm256_div_ps(nx, len), pos);
      const __m256 gy = _mm256_blendv_ps(ny, _mm256_div_ps(ny, len), pos);
      const __m256 gz = _mm256_blendv_ps(nz, _mm256_div_ps(nz, len), pos);
      _mm256_store_ps(out.geometric_normal[0], gx);
      _mm256_store_ps(out.geometric_normal[1], gy);
      _mm256_store_ps(out.geometric_normal[2], gz);
      __m256 sx = gx, sy = gy, sz = gz;
      if (!geo_.vertex_normals_.empty()) {
        const __m256i ref = _mm256_slli_epi32(idx, 2);  // ShadingRef: four ints
        const int* sh = reinterpret_cast<const int*>(geo_.shading_.data());
        const __m256i flags = _mm256_mask_i32gather_epi32(zero, sh + 3, ref, active, 4);
        const __m256i has = _mm256_andnot_si256(
            _mm256_cmpeq_epi32(_mm256_and_si256(flags, _mm256_set1_epi32(0xff)), zero), active);
        if (!_mm256_testz_si256(has, has)) {
          const __m256 has_ps = _mm256_castsi256_ps(has);
          const float* nv = &geo_.vertex_normals_.data()->x;
          __m256 w[3][3];  // w[corner][axis]
          for (int k = 0; k < 3; ++k) {
            const __m256i vi = _mm256_mask_i32gather_epi32(zero, sh + k, ref, has, 4);
            const __m256i v3 = _mm256_add_epi32(_mm256_slli_epi32(vi, 1), vi);
            for (int a = 0; a < 3; ++a)
              w[k][a] = _mm256_mask_i32gather_ps(zf, nv + a, v3, has_ps, 4);
          }
          __m256 n[3];
          for (int a = 0; a < 3; ++a)
            n[a] = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w[0][a], b0), _mm256_mul_ps(w[1][a], u)),
                                 _mm256_mul_ps(w[2][a], v));
          const __m256 l2 = dot3(n[0], n[1], n[2], n[0], n[1], n[2]);
          // length_squared(n) > 0: normalize(n) (its length then > 0 too), else the geometric normal
          const __m256 use = _mm256_and_ps(has_ps, _mm256_cmp_ps(l2, zf, _CMP_GT_OQ));
          const __m256 l = _mm256_sqrt_ps(l2);
          sx = _mm256_blendv_ps(gx, _mm256_div_ps(n[0], l), use);
          sy = _mm256_blendv_ps(gy, _mm256_div_ps(n[1], l), use);
          sz = _mm256_blendv_ps(gz, _mm256_div_ps(n[2], l), use);
        }
      }
      _mm256_store_ps(out.shading_normal[0], sx);
      _mm256_store_ps(out.shading_normal[1], sy);
      _mm256_store_ps(out.shading_normal[2], sz);
      return mask;
    }
  }
#endif
  for (unsigned m = mask; m != 0; m &= m - 1) {
    const int k = std::countr_zero(m);
    const Hit& h = hits[k];
    const std::uint32_t i = geo_.index_[h.slot];
    const SceneGeometry::Triangle& tri = geo_.triangles_[i];
    const float b0 = 1.0f - h.u - h.v;
    if (with_position) {
      const Vec3f p = tri.v0 * b0 + tri.v1 * h.u + tri.v2 * h.v;
      out.position[0][k] = p.x;
      out.position[1][k] = p.y;
      out.position[2][k] = p.z;
    }
    const Vec3f ng = normalize(cross(tri.v1 - tri.v0, tri.v2 - tri.v0));
    Vec3f ns = ng;
    const SceneGeometry::ShadingRef& sh = geo_.shading_[i];
    if (sh.has_normals) {
      const Vec3f* nv = geo_.vertex_normals_.data();
      const Vec3f n = nv[sh.vertex[0]] * b0 + nv[sh.vertex[1]] * h.u + nv[sh.vertex[2]] * h.v;
      if (length_squared(n) > 0) ns = normalize(n);
    }
    out.geometric_normal[0][k] = ng.x;
    out.geometric_normal[1][k] = ng.y;
    out.geometric_normal[2][k] = ng.z;
    out.shading_normal[0][k] = ns.x;
    out.shading_normal[1][k] = ns.y;
    out.shading_normal[2][k] = ns.z;
  }
  return mask;
}

unsigned SceneAccel::triangle_surfaces8(const Hit* hits, unsigned mask, bool with_position, TriangleSurfaces8& out) const {
  return surfaces8<true>(hits, mask, with_position, out);
}
unsigned SceneAccel::triangle_surfaces8_scalar(const Hit* hits, unsigned mask, bool with_position,
                                               TriangleSurfaces8& out) const {
  return surfaces8<false>(hits, mask, with_position, out);
}

}  // namespace softgfx::trace
