// asin, acos and atan computed the same way on every platform: fdlibm's e_asin.c, e_acos.c and
// s_atan.c (Sun Microsystems, 1993; also musl's), in plain IEEE double operations, so a build that
// does not contract them into FMAs gets the same bits natively and in WebAssembly, where the std::
// functions come from two C libraries (glibc and musl round about one argument in ten
// differently).  Errors below 1 ulp, like fdlibm's; the special cases (|x| > 1 and NaN: NaN) are C's.
//
// Derived from fdlibm's e_asin.c and e_acos.c, whose notice asks to be kept:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
#pragma once

#include <softgfx/math/portable_atan2.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace softgfx {

namespace portable_inverse_trig_detail {

inline std::uint64_t inverse_trig_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
// x with its low 32 bits cleared (exact: the high half of the significand).
inline double inverse_trig_high_half(double x) {
  const std::uint64_t b = inverse_trig_bits(x) & 0xffffffff00000000ull;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

constexpr double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17;

// R(z) = P(z)/Q(z), fdlibm's rational minimax approximation of (asin x − x)/x in z = x² on
// [0, 1/4] (asin x = x + x·R(x²), error below 2^-58.75).
inline double asin_rational(double z) {
  constexpr double pS0 = 1.66666666666666657415e-01, pS1 = -3.25565818622400915405e-01,
                   pS2 = 2.01212532134862925881e-01, pS3 = -4.00555345006794114027e-02,
                   pS4 = 7.91534994289814532176e-04, pS5 = 3.47933107596021167570e-05,
                   qS1 = -2.40339491173441421878e+00, qS2 = 2.02094576023350569471e+00,
                   qS3 = -6.88283971605453293030e-01, qS4 = 7.70381505559019352791e-02;
  const double p = z * (pS0 + z * (pS1 + z * (pS2 + z * (pS3 + z * (pS4 + z * pS5)))));
  const double q = 1.0 + z * (qS1 + z * (qS2 + z * (qS3 + z * qS4)));
  return p / q;
}

}  // namespace portable_inverse_trig_detail

// asin x in [−π/2, π/2], as std::asin.  |x| < 1/2: x + x·R(x²); otherwise
// asin x = π/2 − 2·asin √((1 − |x|)/2), with √ split into a high half and its rest where the
// subtraction from π/2 would lose bits (|x| ≤ 0.975).
inline double portable_asin(double x) {
  using namespace portable_inverse_trig_detail;
  const std::uint64_t bits = inverse_trig_bits(x);
  const std::uint32_t hx = static_cast<std::uint32_t>(bits >> 32), ix = hx & 0x7fffffffu;
  if (ix >= 0x3ff00000u) {  // |x| ≥ 1 or NaN
    if (ix == 0x3ff00000u && static_cast<std::uint32_t>(bits) == 0) return x * pio2_hi;  // ±π/2
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (ix < 0x3fe00000u) {                                 // |x| < 1/2
    if (ix < 0x3e500000u && ix >= 0x00100000u) return x;  // 2^-1022 ≤ |x| < 2^-26: asin x = x
    return x + x * asin_rational(x * x);
  }
  const double z = (1 - std::fabs(x)) * 0.5, s = std::sqrt(z), r = asin_rational(z);
  double y;
  if (ix >= 0x3fef3333u) {  // |x| > 0.975
    y = pio2_hi - (2 * (s + s * r) - pio2_lo);
  } else {
    const double f = inverse_trig_high_half(s), c = (z - f * f) / (s + f);  // f + c = √z
    y = 0.5 * pio2_hi - (2 * s * r - (pio2_lo - 2 * c) - (0.5 * pio2_hi - 2 * f));
  }
  return (hx >> 31) ? -y : y;
}

// acos x in [0, π], as std::acos.  |x| < 1/2: π/2 − (x + x·R(x²)); x ≤ −1/2:
// π − 2·asin √((1 + x)/2); x ≥ 1/2: 2·asin √((1 − x)/2), with √ split into a high half and its rest.
inline double portable_acos(double x) {
  using namespace portable_inverse_trig_detail;
  const std::uint64_t bits = inverse_trig_bits(x);
  const std::uint32_t hx = static_cast<std::uint32_t>(bits >> 32), ix = hx & 0x7fffffffu;
  if (ix >= 0x3ff00000u) {  // |x| ≥ 1 or NaN
    if (ix == 0x3ff00000u && static_cast<std::uint32_t>(bits) == 0) return (hx >> 31) ? 2 * pio2_hi : 0.0;
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (ix < 0x3fe00000u) {                      // |x| < 1/2
    if (ix <= 0x3c600000u) return pio2_hi;     // |x| < 2^-57: acos x = π/2 to double precision
    return pio2_hi - (x - (pio2_lo - x * asin_rational(x * x)));
  }
  if (hx >> 31) {  // x ≤ −1/2
    const double z = (1.0 + x) * 0.5, s = std::sqrt(z), w = asin_rational(z) * s - pio2_lo;
    return 2 * (pio2_hi - (s + w));
  }
  const double z = (1.0 - x) * 0.5, s = std::sqrt(z), df = inverse_trig_high_half(s);
  const double c = (z - df * df) / (s + df), w = asin_rational(z) * s + c;
  return 2 * (df + w);
}

// atan x in [−π/2, π/2], as std::atan: fdlibm's s_atan.c (portable_atan2.h holds it).
inline double portable_atan(double x) { return portable_atan2_detail::atan(x); }

}  // namespace softgfx
