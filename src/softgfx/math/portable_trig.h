// sin and cos computed the same way on every platform: fdlibm's argument reduction by π/2 (the
// three-part Cody–Waite constants of e_rem_pio2.c, in the form musl keeps, without its table) and
// its kernel polynomials k_sin.c / k_cos.c (Sun Microsystems, 1993; also musl's), in plain IEEE
// double operations, so a build that does not contract them into FMAs gets the same bits natively
// and in WebAssembly, where std::sin and std::cos come from two C libraries (glibc and musl round
// about one argument in thirty differently).  Error below 1 ulp, like fdlibm's.  Domain: every
// finite x; below 2^20·π/2 (about 1.65·10^6, every angle of a tessellation or a view) the three-part
// reduction here, beyond it fdlibm's Payne–Hanek reduction with its 1584-bit table of 2/π
// (payne_hanek_reduction.h), as musl does.
//
// Derived from fdlibm's s_sin.c, s_cos.c, k_sin.c, k_cos.c and e_rem_pio2.c, whose notice asks to
// be kept:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
#pragma once

#include <softgfx/math/payne_hanek_reduction.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace softgfx {

namespace portable_trig_detail {

// (memcpy, not std::bit_cast: the playground's libc++ has none.)
inline std::uint32_t trig_high_word(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return static_cast<std::uint32_t>(b >> 32);
}

// sin(x + y) for |x| ≤ π/4, y the tail of the reduced argument (y_is_zero: y = 0):
// x + x³·(S1 + x²·S2 + … + x¹⁰·S6), fdlibm's minimax coefficients.
inline double kernel_sin(double x, double y, bool y_is_zero) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  if ((trig_high_word(x) & 0x7fffffffu) < 0x3e400000u) return x;  // |x| < 2^-27: sin x = x
  const double z = x * x, v = z * x, r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  if (y_is_zero) return x + v * (S1 + z * r);
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

// cos(x + y) for |x| ≤ π/4: 1 − x²/2 + x⁴·(C1 + … + x¹⁰·C6), with fdlibm's splitting of 1 − x²/2
// as (1 − qx) − (x²/2 − qx), qx ≈ |x|/4 exact, where x²/2 is large enough to lose bits.
inline double kernel_cos(double x, double y) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const std::uint32_t ix = trig_high_word(x) & 0x7fffffffu;
  if (ix < 0x3e400000u) return 1.0;  // |x| < 2^-27: cos x = 1
  const double z = x * x, r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  if (ix < 0x3fd33333u) return 1.0 - (0.5 * z - (z * r - x * y));  // |x| < 0.3
  double qx;
  if (ix > 0x3fe90000u) {  // |x| > 0.78125
    qx = 0.28125;
  } else {  // x/4 with its low word cleared: exact
    const std::uint64_t b = static_cast<std::uint64_t>(ix - 0x00200000u) << 32;
    std::memcpy(&qx, &b, sizeof qx);
  }
  const double hz = 0.5 * z - qx, a = 1.0 - qx;
  return a - (hz - (z * r - x * y));
}

// x − n·π/2 = y0 + y1 with |y0 + y1| ≤ π/4 (about), for 2^-27 ≤ |x| < 2^20·π/2; returns n.
// n = round(x·2/π); π/2 in three parts of 33 bits (pio2_1 + pio2_2 + pio2_3, each with its tail)
// so that n·pio2_k is exact; the second and third parts are used only where the first
// subtraction cancelled more than 16 (then 49) bits, i.e. x near a multiple of π/2.
inline int reduce_pio2(double x, double& y0, double& y1) {
  constexpr double invpio2 = 6.36619772367581382433e-01, pio2_1 = 1.57079632673412561417e+00,
                   pio2_1t = 6.07710050650619224932e-11, pio2_2 = 6.07710050630396597660e-11,
                   pio2_2t = 2.02226624879595063154e-21, pio2_3 = 2.02226624871116645580e-21,
                   pio2_3t = 8.47842766036889956997e-32;
  constexpr double toint = 1.5 / 2.220446049250313080847e-16;  // adding it rounds to an integer
  const std::uint32_t ix = trig_high_word(x) & 0x7fffffffu;
  const double fn = (x * invpio2 + toint) - toint;
  const int n = static_cast<int>(fn);
  double r = x - fn * pio2_1, w = fn * pio2_1t;  // first round, good to 85 bits
  y0 = r - w;
  const int ex = static_cast<int>(ix >> 20);
  if (ex - static_cast<int>((trig_high_word(y0) >> 20) & 0x7ffu) > 16) {  // second round, 118 bits
    double t = r;
    w = fn * pio2_2;
    r = t - w;
    w = fn * pio2_2t - ((t - r) - w);
    y0 = r - w;
    if (ex - static_cast<int>((trig_high_word(y0) >> 20) & 0x7ffu) > 49) {  // third round, 151 bits
      t = r;
      w = fn * pio2_3;
      r = t - w;
      w = fn * pio2_3t - ((t - r) - w);
      y0 = r - w;
    }
  }
  y1 = (r - y0) - w;
  return n;
}

constexpr std::uint32_t kPio4HighWord = 0x3fe921fbu;      // |x| ≤ π/4 (about)
constexpr std::uint32_t kReductionLimitWord = 0x413921fbu;  // |x| < 2^20·π/2 (fdlibm's medium case)

// x − n·π/2 = y0 + y1 for every finite |x| > π/4 (about); returns n (mod 8 beyond 2^20·π/2).
inline int reduce_pio2_any(double x, double& y0, double& y1) {
  if ((trig_high_word(x) & 0x7fffffffu) >= kReductionLimitWord) return reduce_pio2_large(x, y0, y1);
  return reduce_pio2(x, y0, y1);
}

}  // namespace portable_trig_detail

// sin x, as std::sin (NaN for ±∞ and NaN).
inline double portable_sin(double x) {
  using namespace portable_trig_detail;
  const std::uint32_t ix = trig_high_word(x) & 0x7fffffffu;
  if (ix <= kPio4HighWord) return kernel_sin(x, 0.0, true);
  if (ix >= 0x7ff00000u) return x - x;
  double y0, y1;
  switch (reduce_pio2_any(x, y0, y1) & 3) {
    case 0: return kernel_sin(y0, y1, false);
    case 1: return kernel_cos(y0, y1);
    case 2: return -kernel_sin(y0, y1, false);
    default: return -kernel_cos(y0, y1);
  }
}

// cos x, as std::cos (NaN for ±∞ and NaN).
inline double portable_cos(double x) {
  using namespace portable_trig_detail;
  const std::uint32_t ix = trig_high_word(x) & 0x7fffffffu;
  if (ix <= kPio4HighWord) return kernel_cos(x, 0.0);
  if (ix >= 0x7ff00000u) return x - x;
  double y0, y1;
  switch (reduce_pio2_any(x, y0, y1) & 3) {
    case 0: return kernel_cos(y0, y1);
    case 1: return -kernel_sin(y0, y1, false);
    case 2: return -kernel_cos(y0, y1);
    default: return kernel_sin(y0, y1, false);
  }
}

}  // namespace softgfx
