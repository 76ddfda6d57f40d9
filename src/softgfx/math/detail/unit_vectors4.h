// Four double 3-vectors made unit at once (v / |v|, |v| = sqrt(x·x + y·y + z·z) summed in
// dot()'s order): AVX when the build targets it, plain lanes otherwise.  Each lane does the same
// correctly rounded IEEE operations (products, sums, square root, quotients; no fused
// multiply-add) as the scalar normalize in math/vec.h, so the bits are the same either way.
// Internal to the library (detail/): the loops that batch their normalizations by four use it.
#pragma once

#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace softgfx::detail {

// Lanes 0..3 of three coordinates (structure of arrays), with each lane's length.
struct Vec3Lanes4 {
  alignas(32) double x[4];
  alignas(32) double y[4];
  alignas(32) double z[4];
  alignas(32) double length[4];
};

// What a lane of length not > 0 (zero, or NaN) becomes.
enum class NotUnit {
  Kept,  // itself, as normalize(v) returns it
  Zero,  // (0, 0, 0), as `length_squared(v) > 0 ? v / length(v) : Vec3{}`
};

// In place: each lane v → v / |v| where |v| > 0, else as `other` says; `length` gets |v|.
template <NotUnit kOther> inline void make_unit4(Vec3Lanes4& v) {
#if defined(__AVX__)
  const __m256d x = _mm256_load_pd(v.x), y = _mm256_load_pd(v.y), z = _mm256_load_pd(v.z);
  const __m256d l2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)), _mm256_mul_pd(z, z));
  const __m256d l = _mm256_sqrt_pd(l2);
  const __m256d unit = _mm256_cmp_pd(l, _mm256_setzero_pd(), _CMP_GT_OQ);  // the lanes divided
  _mm256_store_pd(v.length, l);
  // (The lanes not divided may hold x/0 or NaN: blended away, and no exception traps.)
  const __m256d ox = kOther == NotUnit::Kept ? x : _mm256_setzero_pd();
  const __m256d oy = kOther == NotUnit::Kept ? y : _mm256_setzero_pd();
  const __m256d oz = kOther == NotUnit::Kept ? z : _mm256_setzero_pd();
  _mm256_store_pd(v.x, _mm256_blendv_pd(ox, _mm256_div_pd(x, l), unit));
  _mm256_store_pd(v.y, _mm256_blendv_pd(oy, _mm256_div_pd(y, l), unit));
  _mm256_store_pd(v.z, _mm256_blendv_pd(oz, _mm256_div_pd(z, l), unit));
#else
  for (int i = 0; i < 4; ++i) {
    const double l = std::sqrt(v.x[i] * v.x[i] + v.y[i] * v.y[i] + v.z[i] * v.z[i]);
    v.length[i] = l;
    if (l > 0) {
      v.x[i] /= l, v.y[i] /= l, v.z[i] /= l;
    } else if (kOther == NotUnit::Zero) {
      v.x[i] = v.y[i] = v.z[i] = 0;
    }
  }
#endif
}

}  // namespace softgfx::detail
