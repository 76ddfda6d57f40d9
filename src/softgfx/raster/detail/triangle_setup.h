// Triangle setup for the edge-function rasterizer (Pineda 1988; rasterizer.h states the rules),
// inline so that the tiled renderer's set-up loop computes a triangle's barycentric plane basis
// once for its depth and all its attribute planes.  Invariants: every result is the one the
// scalar definition gives, bit for bit (snapping is exact in floats as in doubles, the basis and
// the planes are the same products and sums in the same order); the AVX2 snap has a scalar twin,
// snap_vertices_scalar, and the snap with its bounds (snap_and_bound) the pair snap_vertices_scalar
// and snapped_bounds, that the tests compare them with.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <softgfx/raster/detail/simd.h>
#include <softgfx/raster/rasterizer.h>

namespace softgfx::detail {

// Continuous raster coordinates of three vertices → the sub-pixel grid (round to nearest, even on
// ties), X[k], Y[k]; false when one is NaN or beyond ±kMaxRasterCoordinate, so that the caller
// drops the triangle instead of producing inexact edge values.  In doubles: s = v·256 is exact.
inline bool snap_vertices_scalar(const Vec2f p[3], std::int64_t X[3], std::int64_t Y[3]) {
  for (int k = 0; k < 3; ++k) {
    const double sx = static_cast<double>(p[k].x) * kSubpixels, sy = static_cast<double>(p[k].y) * kSubpixels;
    if (!(std::fabs(sx) <= kMaxRasterCoordinate * kSubpixels) || !(std::fabs(sy) <= kMaxRasterCoordinate * kSubpixels)) return false;
    X[k] = static_cast<std::int64_t>(std::nearbyint(sx));
    Y[k] = static_cast<std::int64_t>(std::nearbyint(sy));
  }
  return true;
}

#if SOFTGFX_SIMD_AVX2
// The six snapped coordinates X0 Y0 X1 Y1 X2 Y2 (lanes 6, 7: 0) in one register, false where one
// is out of range: snap_vertices_scalar's values (see snap_vertices below).
inline bool snap_lanes(const Vec2f p[3], __m256i& q) {
  const __m256 v = _mm256_setr_ps(p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y, 0.0f, 0.0f);
  const __m256 s = _mm256_mul_ps(v, _mm256_set1_ps(static_cast<float>(kSubpixels)));
  const __m256 abs = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), s);
  const __m256 ok = _mm256_cmp_ps(abs, _mm256_set1_ps(static_cast<float>(kMaxRasterCoordinate * kSubpixels)), _CMP_LE_OQ);
  if ((_mm256_movemask_ps(ok) & 0x3f) != 0x3f) return false;
  q = _mm256_cvtps_epi32(_mm256_round_ps(s, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
  return true;
}
#endif

// The same six snaps in one AVX register.  v·256 is exact in float too (a power of two; an
// overflow gives ±inf, which fails the range test as the double does), |v·256| ≤ 2^24 is the same
// test, and rounding the same exact value to the nearest integer gives the same integer, which
// fits an int32.
inline bool snap_vertices(const Vec2f p[3], std::int64_t X[3], std::int64_t Y[3]) {
#if SOFTGFX_SIMD_AVX2
  __m256i snapped;
  if (!snap_lanes(p, snapped)) return false;
  alignas(32) std::int32_t q[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(q), snapped);
  for (int k = 0; k < 3; ++k) X[k] = q[2 * k], Y[k] = q[2 * k + 1];
  return true;
#else
  return snap_vertices_scalar(p, X, Y);
#endif
}

// ⌊a / 256⌋ and ⌈a / 256⌉: an arithmetic shift rounds toward −∞.
constexpr std::int64_t floor_subpixels(std::int64_t a) { return a >> kSubpixelBits; }
constexpr std::int64_t ceil_subpixels(std::int64_t a) { return -((-a) >> kSubpixelBits); }

// The pixels whose centres 256·i + 128 lie within the snapped bounding box, within `viewport`.
inline ScreenRect snapped_bounds(const std::int64_t X[3], const std::int64_t Y[3], const ScreenRect& viewport) {
  const std::int64_t half = kSubpixels / 2;
  const std::int64_t min_x = std::min(X[0], std::min(X[1], X[2])), max_x = std::max(X[0], std::max(X[1], X[2]));
  const std::int64_t min_y = std::min(Y[0], std::min(Y[1], Y[2])), max_y = std::max(Y[0], std::max(Y[1], Y[2]));
  const ScreenRect box{static_cast<int>(ceil_subpixels(min_x - half)), static_cast<int>(ceil_subpixels(min_y - half)),
                       static_cast<int>(floor_subpixels(max_x - half)) + 1, static_cast<int>(floor_subpixels(max_y - half)) + 1};
  return box.intersect(viewport);
}

// snap_vertices and snapped_bounds together, its twin: under AVX2 the bounds come from the snapped
// lanes (|X|, |Y| ≤ 2^24, so the int32 differences and shifts are those of the int64 ones).
inline bool snap_and_bound(const Vec2f p[3], const ScreenRect& viewport, std::int64_t X[3], std::int64_t Y[3], ScreenRect& bounds) {
#if SOFTGFX_SIMD_AVX2
  __m256i q;
  if (!snap_lanes(p, q)) return false;
  const __m128i a = _mm256_castsi256_si128(q);                      // X0 Y0 X1 Y1
  const __m128i b = _mm_shuffle_epi32(a, _MM_SHUFFLE(1, 0, 3, 2));  // X1 Y1 X0 Y0
  const __m128i c = _mm256_extracti128_si256(q, 1);                 // X2 Y2 0 0
  const __m128i lo = _mm_min_epi32(_mm_min_epi32(a, b), c);         // lanes 0, 1: the smallest X, Y
  const __m128i hi = _mm_max_epi32(_mm_max_epi32(a, b), c);
  const __m128i half = _mm_set1_epi32(kSubpixels / 2);
  // ⌈(lo − 128) / 256⌉ = −((128 − lo) >> 8) and ⌊(hi − 128) / 256⌋ + 1, as (x0, y0) and (x1, y1).
  const __m128i first = _mm_sub_epi32(_mm_setzero_si128(), _mm_srai_epi32(_mm_sub_epi32(half, lo), kSubpixelBits));
  const __m128i last = _mm_add_epi32(_mm_srai_epi32(_mm_sub_epi32(hi, half), kSubpixelBits), _mm_set1_epi32(1));
  const __m128i box = _mm_unpacklo_epi64(first, last);
  const __m128i view = _mm_setr_epi32(viewport.x0, viewport.y0, viewport.x1, viewport.y1);
  const __m128i clipped = _mm_blend_epi32(_mm_max_epi32(box, view), _mm_min_epi32(box, view), 0b1100);
  alignas(16) std::int32_t r[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(r), clipped);
  bounds = {r[0], r[1], r[2], r[3]};
  alignas(32) std::int32_t n[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(n), q);
  for (int k = 0; k < 3; ++k) X[k] = n[2 * k], Y[k] = n[2 * k + 1];
  return true;
#else
  if (!snap_vertices_scalar(p, X, Y)) return false;
  bounds = snapped_bounds(X, Y, viewport);
  return true;
#endif
}

// Snaps, orients and computes the edge functions, bounds and 1/area2 of a triangle (everything
// setup_triangle does but the depth plane).  False: it covers no pixel centre of the viewport.
inline bool setup_edges(const Vec2f p[3], const ScreenRect& viewport, RasterTriangle& tri) {
  std::int64_t X[3], Y[3];
  // (The bounds first, which the vertex order does not change: a triangle of a dense mesh that
  // lies between pixel centres is dropped before its area is computed.)
  if (!snap_and_bound(p, viewport, X, Y, tri.bounds)) return false;
  if (tri.bounds.empty()) return false;
  std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area2 == 0) return false;
  tri.swapped = area2 < 0;
  if (tri.swapped) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area2 = -area2;
  }
  const std::int64_t half = kSubpixels / 2;

  // Edge k runs from vertex a to vertex b, opposite vertex k.
  const std::int64_t px = std::int64_t{tri.bounds.x0} * kSubpixels + half;
  const std::int64_t py = std::int64_t{tri.bounds.y0} * kSubpixels + half;
  unsigned bias = 0;
  for (int k = 0; k < 3; ++k) {
    const int a = k == 2 ? 0 : k + 1, b = k == 0 ? 2 : k - 1;
    const std::int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    std::int64_t e = dx * (py - Y[a]) - dy * (px - X[a]);
    // A centre exactly on a right or bottom edge is outside: E ≥ 0 becomes E − 1 ≥ 0, i.e. E > 0.
    if (!is_top_left_edge(dx, dy)) {
      e -= 1;
      bias |= 1u << k;
    }
    tri.e0[k] = e;
    tri.dx[k] = static_cast<std::int32_t>(dx);
    tri.dy[k] = static_cast<std::int32_t>(dy);
  }
  tri.bias = bias;
  tri.inv_area2 = 1.0 / static_cast<double>(area2);
  return true;
}

// Whether a pixel centre of the bounds lies inside the triangle (E_k ≥ 0 for the three edges,
// the top-left bias included): the rasterizer's own inside test, pixel by pixel.  The twin of
// covers_a_centre, and its fallback.
inline bool covers_a_centre_scalar(const RasterEdges& t) {
  for (int j = 0; j < t.bounds.height(); ++j)
    for (int i = 0; i < t.bounds.width(); ++i) {
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside &= t.e0[k] + i * t.step_x(k) + j * t.step_y(k) >= 0;
      if (inside) return true;
    }
  return false;
}

// Bounds up to kCoverageSide × kCoverageSide pixels are tested before the planes are set up: a
// triangle of a dense mesh far smaller than a pixel often has non-empty bounds and no centre
// inside, and then costs neither planes nor bin entries.  Larger bounds are taken as covered
// (the tiles' walk finds out).  (3: callgrind counted fewer instructions a frame of the bunny and
// the ogre than with 4 or 8, whose tests cost more than the triangles they drop save.)
inline constexpr int kCoverageSide = 3;

// covers_a_centre_scalar for bounds up to kCoverageSide² (true for larger ones), a row of the
// bounds at a time in eight 32-bit lanes.  Where every edge spans at most 2^12 sub-pixels in x and
// y, so does the snapped box, which holds the bounds' pixel centres: there |E_k| ≤ 2·2^12·2^12 + 1
// fits an int32 (and the lanes past the bounds, masked off, may wrap).  Otherwise the scalar twin.
inline bool covers_a_centre(const RasterEdges& t) {
  const int w = t.bounds.width(), h = t.bounds.height();
  if (w > kCoverageSide || h > kCoverageSide) return true;
  constexpr std::uint32_t kSpan = 1u << 12;
  bool narrow = true;
  for (int k = 0; k < 3; ++k)
    narrow &= static_cast<std::uint32_t>(t.dx[k]) + kSpan <= 2 * kSpan && static_cast<std::uint32_t>(t.dy[k]) + kSpan <= 2 * kSpan;
  if (!narrow) return covers_a_centre_scalar(t);
  simd::I8 e[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = simd::splat_i(static_cast<std::int32_t>(t.e0[k])) + simd::lane_index_i() * simd::splat_i(-t.dy[k] * kSubpixels);
    sy[k] = simd::splat_i(t.dx[k] * kSubpixels);
  }
  const unsigned lanes = (1u << w) - 1u;
  for (int j = 0; j < h; ++j) {
    if (~simd::sign_mask(e[0] | e[1] | e[2]) & lanes) return true;
    for (int k = 0; k < 3; ++k) e[k] = e[k] + sy[k];
  }
  return false;
}

// The barycentric weights λ_k = E_k / area2 (the unbiased edge functions) at the centre of the
// bounds' corner pixel and their steps to the right and down, for the vertices in the triangle's
// own (oriented) order.
struct PlaneBasis {
  double ec[3], sx[3], sy[3];
  bool swapped;
};

inline PlaneBasis plane_basis(const RasterTriangle& t) {
  PlaneBasis b;
  for (int k = 0; k < 3; ++k) {
    const double e = static_cast<double>(t.e0[k] + ((t.bias >> k) & 1u));
    b.sx[k] = static_cast<double>(t.step_x(k)) * t.inv_area2;
    b.sy[k] = static_cast<double>(t.step_y(k)) * t.inv_area2;
    b.ec[k] = e * t.inv_area2;
  }
  b.swapped = t.swapped;
  return b;
}

// n planes through a[i], b[i], c[i] at vertices 0, 1, 2 in the caller's order: value = Σ λ_k v_k.
inline void basis_planes(const PlaneBasis& q, const float* a, const float* b, const float* c, int n, ScreenPlane* out) {
  const float* v1 = q.swapped ? c : b;
  const float* v2 = q.swapped ? b : c;
  for (int i = 0; i < n; ++i) {
    const double w0 = a[i], w1 = v1[i], w2 = v2[i];
    out[i] = {static_cast<float>(q.ec[0] * w0 + q.ec[1] * w1 + q.ec[2] * w2),
              static_cast<float>(q.sx[0] * w0 + q.sx[1] * w1 + q.sx[2] * w2),
              static_cast<float>(q.sy[0] * w0 + q.sy[1] * w1 + q.sy[2] * w2)};
  }
}

// basis_planes of exactly four planes (the depth and three colour channels of a Gouraud
// triangle), one per double lane under AVX2: the same products and sums in the same order,
// each rounded to float once, so the same bits as basis_planes, its twin.
inline void basis_planes4(const PlaneBasis& q, const float* a, const float* b, const float* c, ScreenPlane* out) {
#if SOFTGFX_SIMD_AVX2
  const __m256d w0 = _mm256_cvtps_pd(_mm_loadu_ps(a));
  const __m256d w1 = _mm256_cvtps_pd(_mm_loadu_ps(q.swapped ? c : b));
  const __m256d w2 = _mm256_cvtps_pd(_mm_loadu_ps(q.swapped ? b : c));
  // (k₀·w₀ + k₁·w₁) + k₂·w₂, as the scalar expression is evaluated (no contraction).
  const auto combine = [&](const double* k) {
    const __m256d s = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(k[0]), w0), _mm256_mul_pd(_mm256_set1_pd(k[1]), w1));
    return _mm256_cvtpd_ps(_mm256_add_pd(s, _mm256_mul_pd(_mm256_set1_pd(k[2]), w2)));
  };
  alignas(16) float value[4], step_x[4], step_y[4];
  _mm_store_ps(value, combine(q.ec));
  _mm_store_ps(step_x, combine(q.sx));
  _mm_store_ps(step_y, combine(q.sy));
  for (int i = 0; i < 4; ++i) out[i] = {value[i], step_x[i], step_y[i]};
#else
  basis_planes(q, a, b, c, 4, out);
#endif
}

}  // namespace softgfx::detail
