// Eight-lane float and int32 vectors for the rasterizer's inner loops (a row of eight pixels at
// a time): AVX2 intrinsics when the build targets x86-64-v3 (the default), plain arrays otherwise.
// Only the handful of operations the rasterizer and fragment programs need; lane i is pixel x + i.
// Internal to the library (detail/): the layout follows -march, so no installed header shows it.
#pragma once

#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define SOFTGFX_SIMD_AVX2 1
#else
#include <cmath>
#endif

namespace softgfx::simd {

#if SOFTGFX_SIMD_AVX2

struct F8 {
  __m256 v;
};
struct I8 {
  __m256i v;
};

inline F8 splat(float a) { return {_mm256_set1_ps(a)}; }
inline I8 splat_i(std::int32_t a) { return {_mm256_set1_epi32(a)}; }
inline F8 lane_index() { return {_mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7)}; }
inline I8 lane_index_i() { return {_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)}; }
inline F8 load(const float* p) { return {_mm256_loadu_ps(p)}; }
inline void store(float* p, F8 a) { _mm256_storeu_ps(p, a.v); }
inline F8 operator+(F8 a, F8 b) { return {_mm256_add_ps(a.v, b.v)}; }
inline F8 operator-(F8 a, F8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
inline F8 operator*(F8 a, F8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
inline F8 operator/(F8 a, F8 b) { return {_mm256_div_ps(a.v, b.v)}; }
inline F8 fma(F8 a, F8 b, F8 c) { return {_mm256_fmadd_ps(a.v, b.v, c.v)}; }  // a·b + c
// 1/a correctly rounded, as the plain lanes compute it (the hardware estimate _mm256_rcp_ps, even
// refined by a Newton step, is not: its bits differ between processors, and from WebAssembly's).
inline F8 rcp(F8 a) { return {_mm256_div_ps(_mm256_set1_ps(1.0f), a.v)}; }
inline F8 min(F8 a, F8 b) { return {_mm256_min_ps(a.v, b.v)}; }
inline F8 max(F8 a, F8 b) { return {_mm256_max_ps(a.v, b.v)}; }
inline I8 operator+(I8 a, I8 b) { return {_mm256_add_epi32(a.v, b.v)}; }
inline I8 operator*(I8 a, I8 b) { return {_mm256_mullo_epi32(a.v, b.v)}; }
inline I8 operator|(I8 a, I8 b) { return {_mm256_or_si256(a.v, b.v)}; }
inline I8 operator&(I8 a, I8 b) { return {_mm256_and_si256(a.v, b.v)}; }
inline F8 to_float(I8 a) { return {_mm256_cvtepi32_ps(a.v)}; }

// Lane masks as 8-bit integers (bit i = lane i), the form the rasterizer passes around.
inline unsigned sign_mask(I8 a) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(a.v))); }
inline unsigned gt_mask(F8 a, F8 b) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ))); }
inline unsigned ge_mask(F8 a, F8 b) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ))); }
inline unsigned lt_mask(F8 a, F8 b) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ))); }
inline unsigned le_mask(F8 a, F8 b) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ))); }
inline unsigned eq_mask(F8 a, F8 b) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ))); }
inline unsigned ne_mask(F8 a, F8 b) { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ))); }

// The lanes of `mask` as an all-ones/all-zeros vector, for blends and masked stores.
inline __m256i expand_mask(unsigned mask) {
  const __m256i bits = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i m = _mm256_set1_epi32(static_cast<int>(mask));
  return _mm256_cmpeq_epi32(_mm256_and_si256(m, bits), bits);
}
// p[i] = a[i] where bit i of mask is set; the other lanes of p are neither read nor written.
inline void store_masked(float* p, F8 a, unsigned mask) { _mm256_maskstore_ps(p, expand_mask(mask), a.v); }
inline F8 select(unsigned mask, F8 a, F8 b) {  // a where set, else b
  return {_mm256_blendv_ps(b.v, a.v, _mm256_castsi256_ps(expand_mask(mask)))};
}

// A lane mask expanded once for several writes.
struct LaneMask {
  __m256 v;
};
inline LaneMask lane_mask(unsigned mask) { return {_mm256_castsi256_ps(expand_mask(mask))}; }
// p[i] = a[i] where the mask is set, by a read, a blend and a full eight-lane write: much faster
// than a masked store, but it rewrites the unmasked lanes with their own values, so p[0..7] must
// belong to the calling thread (tile-local buffers).
inline void blend_store(float* p, F8 a, LaneMask m) { _mm256_storeu_ps(p, _mm256_blendv_ps(_mm256_loadu_ps(p), a.v, m.v)); }

// Eight doubles (two AVX registers): the exact edge functions.  Edge values are integers below
// 2^53, so adding steps to them in double arithmetic is exact.
struct D8 {
  __m256d lo, hi;
};
inline D8 splat_d(double a) { return {_mm256_set1_pd(a), _mm256_set1_pd(a)}; }
// {a + 0·s, a + 1·s, …, a + 7·s}
inline D8 ramp_d(double a, double s) {
  const __m256d sv = _mm256_set1_pd(s), av = _mm256_set1_pd(a);
  return {_mm256_fmadd_pd(_mm256_setr_pd(0, 1, 2, 3), sv, av), _mm256_fmadd_pd(_mm256_setr_pd(4, 5, 6, 7), sv, av)};
}
inline D8 operator+(D8 a, D8 b) { return {_mm256_add_pd(a.lo, b.lo), _mm256_add_pd(a.hi, b.hi)}; }
// Bit i set where lane i of any of a, b, c is negative (< 0).
inline unsigned any_negative_mask(D8 a, D8 b, D8 c) {
  const __m256d z = _mm256_setzero_pd();
  const __m256d lo = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(a.lo, z, _CMP_LT_OQ), _mm256_cmp_pd(b.lo, z, _CMP_LT_OQ)),
                                  _mm256_cmp_pd(c.lo, z, _CMP_LT_OQ));
  const __m256d hi = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(a.hi, z, _CMP_LT_OQ), _mm256_cmp_pd(b.hi, z, _CMP_LT_OQ)),
                                  _mm256_cmp_pd(c.hi, z, _CMP_LT_OQ));
  return static_cast<unsigned>(_mm256_movemask_pd(lo)) | (static_cast<unsigned>(_mm256_movemask_pd(hi)) << 4);
}

#else  // portable fallback: the same operations lane by lane

struct F8 {
  float v[8];
};
struct I8 {
  std::int32_t v[8];
};

#define SOFTGFX_LANES(expr) \
  for (int i = 0; i < 8; ++i) r.v[i] = (expr)

inline F8 splat(float a) { F8 r; SOFTGFX_LANES(a); return r; }
inline I8 splat_i(std::int32_t a) { I8 r; SOFTGFX_LANES(a); return r; }
inline F8 lane_index() { F8 r; SOFTGFX_LANES(static_cast<float>(i)); return r; }
inline I8 lane_index_i() { I8 r; SOFTGFX_LANES(i); return r; }
inline F8 load(const float* p) { F8 r; SOFTGFX_LANES(p[i]); return r; }
inline void store(float* p, F8 a) { for (int i = 0; i < 8; ++i) p[i] = a.v[i]; }
inline F8 operator+(F8 a, F8 b) { F8 r; SOFTGFX_LANES(a.v[i] + b.v[i]); return r; }
inline F8 operator-(F8 a, F8 b) { F8 r; SOFTGFX_LANES(a.v[i] - b.v[i]); return r; }
inline F8 operator*(F8 a, F8 b) { F8 r; SOFTGFX_LANES(a.v[i] * b.v[i]); return r; }
inline F8 operator/(F8 a, F8 b) { F8 r; SOFTGFX_LANES(a.v[i] / b.v[i]); return r; }
inline F8 fma(F8 a, F8 b, F8 c) { F8 r; SOFTGFX_LANES(std::fma(a.v[i], b.v[i], c.v[i])); return r; }
inline F8 rcp(F8 a) { F8 r; SOFTGFX_LANES(1.0f / a.v[i]); return r; }
inline F8 min(F8 a, F8 b) { F8 r; SOFTGFX_LANES(b.v[i] < a.v[i] ? b.v[i] : a.v[i]); return r; }
inline F8 max(F8 a, F8 b) { F8 r; SOFTGFX_LANES(b.v[i] > a.v[i] ? b.v[i] : a.v[i]); return r; }
inline I8 operator+(I8 a, I8 b) {
  I8 r;
  SOFTGFX_LANES(static_cast<std::int32_t>(static_cast<std::uint32_t>(a.v[i]) + static_cast<std::uint32_t>(b.v[i])));
  return r;
}
inline I8 operator*(I8 a, I8 b) {
  I8 r;
  SOFTGFX_LANES(static_cast<std::int32_t>(static_cast<std::uint32_t>(a.v[i]) * static_cast<std::uint32_t>(b.v[i])));
  return r;
}
inline I8 operator|(I8 a, I8 b) { I8 r; SOFTGFX_LANES(a.v[i] | b.v[i]); return r; }
inline I8 operator&(I8 a, I8 b) { I8 r; SOFTGFX_LANES(a.v[i] & b.v[i]); return r; }
inline F8 to_float(I8 a) { F8 r; SOFTGFX_LANES(static_cast<float>(a.v[i])); return r; }
#undef SOFTGFX_LANES

#define SOFTGFX_MASK(cond)                          \
  unsigned m = 0;                                   \
  for (int i = 0; i < 8; ++i) m |= (cond) ? 1u << i : 0u; \
  return m
inline unsigned sign_mask(I8 a) { SOFTGFX_MASK(a.v[i] < 0); }
inline unsigned gt_mask(F8 a, F8 b) { SOFTGFX_MASK(a.v[i] > b.v[i]); }
inline unsigned ge_mask(F8 a, F8 b) { SOFTGFX_MASK(a.v[i] >= b.v[i]); }
inline unsigned lt_mask(F8 a, F8 b) { SOFTGFX_MASK(a.v[i] < b.v[i]); }
inline unsigned le_mask(F8 a, F8 b) { SOFTGFX_MASK(a.v[i] <= b.v[i]); }
inline unsigned eq_mask(F8 a, F8 b) { SOFTGFX_MASK(a.v[i] == b.v[i]); }
inline unsigned ne_mask(F8 a, F8 b) { SOFTGFX_MASK(!(a.v[i] == b.v[i])); }
#undef SOFTGFX_MASK

inline void store_masked(float* p, F8 a, unsigned mask) {
  for (int i = 0; i < 8; ++i)
    if (mask & (1u << i)) p[i] = a.v[i];
}
inline F8 select(unsigned mask, F8 a, F8 b) {
  F8 r;
  for (int i = 0; i < 8; ++i) r.v[i] = (mask & (1u << i)) ? a.v[i] : b.v[i];
  return r;
}
struct LaneMask {
  unsigned v;
};
inline LaneMask lane_mask(unsigned mask) { return {mask}; }
inline void blend_store(float* p, F8 a, LaneMask m) { store_masked(p, a, m.v); }

struct D8 {
  double v[8];
};
inline D8 splat_d(double a) { D8 r; for (int i = 0; i < 8; ++i) r.v[i] = a; return r; }
inline D8 ramp_d(double a, double s) { D8 r; for (int i = 0; i < 8; ++i) r.v[i] = std::fma(i, s, a); return r; }
inline D8 operator+(D8 a, D8 b) { D8 r; for (int i = 0; i < 8; ++i) r.v[i] = a.v[i] + b.v[i]; return r; }
inline unsigned any_negative_mask(D8 a, D8 b, D8 c) {
  unsigned m = 0;
  for (int i = 0; i < 8; ++i) m |= (a.v[i] < 0 || b.v[i] < 0 || c.v[i] < 0) ? 1u << i : 0u;
  return m;
}

#endif

}  // namespace softgfx::simd
