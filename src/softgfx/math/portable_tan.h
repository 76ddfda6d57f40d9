// tan computed the same way on every platform: fdlibm's argument reduction by π/2 (the one of
// portable_trig.h) and its kernel k_tan.c (Sun Microsystems, 1993; also musl's __tan.c), in plain
// IEEE double operations, so a build that does not contract them into FMAs gets the same bits
// natively and in WebAssembly, where std::tan comes from two C libraries (glibc and musl round
// about one argument in thirty differently).  Error below 1 ulp, like fdlibm's.  Domain: every
// finite x, reduced as in portable_trig.h (Payne–Hanek beyond 2^20·π/2), as musl does.
//
// Derived from fdlibm's s_tan.c and k_tan.c, whose notice asks to be kept:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
#pragma once

#include <softgfx/math/portable_trig.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace softgfx {

namespace portable_tan_detail {

// x with its low 32 bits cleared (exact: the high half of the significand).
inline double tan_high_half(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  b &= 0xffffffff00000000ull;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// tan(x + y) (odd: −1/tan(x + y)) for |x| ≤ π/4, y the tail of the reduced argument.
// tan t = t + t³·(T0 + t²·T1 + … + t²⁴·T12), fdlibm's minimax coefficients; for |x| ≥ 0.6744 the
// argument is first moved to π/4 − x (tan(π/4 − t) = (1 − tan t)/(1 + tan t)), where the series
// converges fast; −1/w is computed as a0 + a·(1 + a0·w0 + a0·v) with a0, w0 the high halves, since
// the division alone would have up to 2 ulp of error.
inline double kernel_tan(double x, double y, bool odd) {
  constexpr double T[] = {3.33333333333334091986e-01,  1.33333333333201242699e-01,  5.39682539762260521377e-02,
                          2.18694882948595424599e-02,  8.86323982359930005737e-03,  3.59207910759131235356e-03,
                          1.45620945432529025516e-03,  5.88041240820264096874e-04,  2.46463134818469906812e-04,
                          7.81794442939557092300e-05,  7.14072491382608190305e-05,  -1.85586374855275456654e-05,
                          2.59073051863633712884e-05};
  constexpr double pio4 = 7.85398163397448278999e-01, pio4lo = 3.06161699786838301793e-17;
  const std::uint32_t hx = portable_trig_detail::trig_high_word(x);
  const bool big = (hx & 0x7fffffffu) >= 0x3fe59428u;  // |x| ≥ 0.6744
  const bool negative = (hx >> 31) != 0;
  if (big) {
    if (negative) {
      x = -x;
      y = -y;
    }
    x = (pio4 - x) + (pio4lo - y);
    y = 0.0;
  }
  const double z = x * x, w = z * z;
  // Odd and even powers of w apart, as fdlibm writes them (the order of the operations is the result).
  double r = T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * (T[9] + w * T[11]))));
  double v = z * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * (T[10] + w * T[12])))));
  double s = z * x;
  r = y + z * (s * (r + v) + y) + s * T[0];
  const double wx = x + r;
  if (big) {
    s = odd ? -1.0 : 1.0;
    v = s - 2.0 * (x + (r - wx * wx / (wx + s)));
    return negative ? -v : v;
  }
  if (!odd) return wx;
  const double w0 = tan_high_half(wx);
  v = r - (w0 - x);  // w0 + v = r + x
  const double a = -1.0 / wx, a0 = tan_high_half(a);
  return a0 + a * (1.0 + a0 * w0 + a0 * v);
}

}  // namespace portable_tan_detail

// tan x, as std::tan (NaN for ±∞ and NaN).
inline double portable_tan(double x) {
  using namespace portable_trig_detail;
  const std::uint32_t ix = trig_high_word(x) & 0x7fffffffu;
  if (ix <= kPio4HighWord) {
    if (ix < 0x3e400000u) return x;  // |x| < 2^-27: tan x = x
    return portable_tan_detail::kernel_tan(x, 0.0, false);
  }
  if (ix >= 0x7ff00000u) return x - x;
  double y0, y1;
  const int n = reduce_pio2_any(x, y0, y1);
  return portable_tan_detail::kernel_tan(y0, y1, (n & 1) != 0);
}

}  // namespace softgfx
