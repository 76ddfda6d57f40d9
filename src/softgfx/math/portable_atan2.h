// atan2 computed the same way on every platform: the argument reduction and minimax polynomial of
// fdlibm's atan/atan2 (Sun Microsystems, 1993; also musl's), in plain IEEE double operations, so a
// build that does not contract them into FMAs gets the same bits natively and in WebAssembly, where
// std::atan2 comes from two different C libraries (glibc and musl round about one argument in six
// differently).  Error below 1 ulp, like fdlibm's; the special cases (zeros, infinities, NaN) are
// those of C's atan2.
//
// Derived from fdlibm's s_atan.c and e_atan2.c, whose notice asks to be kept:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace softgfx {

namespace portable_atan2_detail {

// (memcpy, not std::bit_cast: the playground's libc++ has none.)
inline std::uint64_t double_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline std::uint32_t high_word(double x) { return static_cast<std::uint32_t>(double_bits(x) >> 32); }
inline std::uint32_t low_word(double x) { return static_cast<std::uint32_t>(double_bits(x)); }

// atan(x): |x| reduced to [0, 7/16] by atan(x) = atan(c) + atan((x − c)/(1 + x·c)) for
// c = 0, 1/2, 1, 3/2, ∞ (atanhi + atanlo = atan(c) to twice double precision), then
// atan(t) = t − t·(t²·P(t⁴) + t⁴·Q(t⁴)) with fdlibm's coefficients.
inline double atan(double x) {
  constexpr double atanhi[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                               1.57079632679489655800e+00};
  constexpr double atanlo[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                               6.12323399573676603587e-17};
  constexpr double aT[] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                           -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                           6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                           -3.65315727442169155270e-02, 1.62858201153657823623e-02};
  const std::uint32_t hx = high_word(x), ix = hx & 0x7fffffffu;
  const bool negative = (hx >> 31) != 0;
  if (ix >= 0x44100000u) {  // |x| ≥ 2^66, or NaN
    if (std::isnan(x)) return x + x;
    return negative ? -(atanhi[3] + atanlo[3]) : atanhi[3] + atanlo[3];
  }
  int id;
  if (ix < 0x3fdc0000u) {             // |x| < 0.4375
    if (ix < 0x3e400000u) return x;   // |x| < 2^-27: atan(x) = x to double precision
    id = -1;
  } else {
    x = std::fabs(x);
    if (ix < 0x3ff30000u) {           // |x| < 1.1875
      if (ix < 0x3fe60000u) {         // 7/16 ≤ |x| < 11/16
        id = 0;
        x = (2.0 * x - 1.0) / (2.0 + x);
      } else {                        // 11/16 ≤ |x| < 19/16
        id = 1;
        x = (x - 1.0) / (x + 1.0);
      }
    } else if (ix < 0x40038000u) {    // |x| < 2.4375
      id = 2;
      x = (x - 1.5) / (1.0 + 1.5 * x);
    } else {                          // 2.4375 ≤ |x| < 2^66
      id = 3;
      x = -1.0 / x;
    }
  }
  const double z = x * x, w = z * z;
  // Odd and even terms apart, as fdlibm writes them (the order of the operations is the result).
  const double s1 = z * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
  const double s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
  if (id < 0) return x - x * (s1 + s2);
  const double r = atanhi[id] - ((x * (s1 + s2) - atanlo[id]) - x);
  return negative ? -r : r;
}

}  // namespace portable_atan2_detail

// The angle of (x, y) in (−π, π], as std::atan2(y, x).
inline double portable_atan2(double y, double x) {
  using namespace portable_atan2_detail;
  constexpr double pi_o_4 = 7.8539816339744827900e-01, pi_o_2 = 1.5707963267948965580e+00,
                   pi = 3.1415926535897931160e+00, pi_lo = 1.2246467991473531772e-16;
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const std::uint32_t hx = high_word(x), hy = high_word(y), ix = hx & 0x7fffffffu, iy = hy & 0x7fffffffu;
  if (hx == 0x3ff00000u && low_word(x) == 0) return portable_atan2_detail::atan(y);  // x = 1
  const int m = static_cast<int>(((hy >> 31) & 1u) | ((hx >> 30) & 2u));             // 2·sign(x) + sign(y)
  if (y == 0) return m <= 1 ? y : m == 2 ? pi : -pi;                                  // atan(±0, ±x)
  if (x == 0) return (hy >> 31) ? -pi_o_2 : pi_o_2;
  if (std::isinf(x)) {
    if (std::isinf(y)) {
      constexpr double both[] = {pi_o_4, -pi_o_4, 3 * pi_o_4, -3 * pi_o_4};
      return both[m];
    }
    constexpr double only_x[] = {0.0, -0.0, pi, -pi};
    return only_x[m];
  }
  if (std::isinf(y)) return (hy >> 31) ? -pi_o_2 : pi_o_2;
  // |y/x| beyond 2^60 or below 2^-60 (x < 0): the quotient's angle is ±π/2 or 0 to double precision.
  const int k = (static_cast<int>(iy) - static_cast<int>(ix)) >> 20;
  double z;
  if (k > 60) {
    z = pi_o_2 + 0.5 * pi_lo;
    return (m & 1) ? -z : z;
  }
  if ((hx >> 31) && k < -60) z = 0.0;
  else z = portable_atan2_detail::atan(std::fabs(y / x));
  switch (m) {
    case 0: return z;
    case 1: return -z;
    case 2: return pi - (z - pi_lo);
    default: return (z - pi_lo) - pi;
  }
}

}  // namespace softgfx
