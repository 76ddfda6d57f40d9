// hypot computed the same way on every platform: √(x² + y²) with each square formed exactly as
// the sum of two doubles (Dekker's product on Veltkamp's splitting), the four parts added smallest
// first and rounded once more by sqrt, which IEEE 754 rounds correctly everywhere.  Plain IEEE
// double operations, so a build that does not contract them into FMAs gets the same bits natively
// and in WebAssembly, where std::hypot comes from two C libraries (glibc and musl round about one
// argument in ten differently).  The formulation is musl's (src/math/hypot.c), so the page's
// results are those it had.  Error below 1 ulp; no overflow or underflow in between (the
// arguments are scaled by 2^±700 first); the special cases are C's (hypot(±∞, NaN) = +∞).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

namespace softgfx {

namespace portable_hypot_detail {

// (memcpy, not std::bit_cast: the playground's libc++ has none.)
inline std::uint64_t hypot_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline double hypot_from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// x² = hi + lo exactly (Dekker 1971): Veltkamp's split x = xh + xl into two halves of 26 and 27
// bits (by c = (2^27 + 1)·x, xh = (x − c) + c), whose products are exact, so
// lo = ((xh² − hi) + 2·xh·xl) + xl² recovers what rounding x·x to hi dropped.
inline void exact_square(double x, double& hi, double& lo) {
  constexpr double split = 0x1p27 + 1;
  const double c = x * split;
  const double xh = x - c + c;
  const double xl = x - xh;
  hi = x * x;
  lo = xh * xh - hi + 2 * xh * xl + xl * xl;
}

}  // namespace portable_hypot_detail

// √(x² + y²), as std::hypot.
inline double portable_hypot(double x, double y) {
  using namespace portable_hypot_detail;
  std::uint64_t ux = hypot_bits(x) & ~(1ull << 63), uy = hypot_bits(y) & ~(1ull << 63);
  if (ux < uy) std::swap(ux, uy);  // |x| ≥ |y| (the bits of non-negative doubles order as the values)
  const int ex = static_cast<int>(ux >> 52), ey = static_cast<int>(uy >> 52);
  x = hypot_from_bits(ux);
  y = hypot_from_bits(uy);
  if (ey == 0x7ff) return y;                 // both ∞ or NaN (∞ when either is ∞: its bits are the smaller)
  if (ex == 0x7ff || uy == 0) return x;
  if (ex - ey > 64) return x + y;            // y²/x² below 2^-128: √(x² + y²) = x to double precision
  // Keep x² below the overflow threshold and y's low half's square above the underflow one.
  double scale = 1;
  if (ex > 0x3ff + 510) {
    scale = 0x1p700;
    x *= 0x1p-700;
    y *= 0x1p-700;
  } else if (ey < 0x3ff - 450) {
    scale = 0x1p-700;
    x *= 0x1p700;
    y *= 0x1p700;
  }
  double hx, lx, hy, ly;
  exact_square(x, hx, lx);
  exact_square(y, hy, ly);
  return scale * std::sqrt(ly + lx + hy + hx);
}

}  // namespace softgfx
