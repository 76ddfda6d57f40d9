// Payne–Hanek reduction of a large double by π/2: x − n·π/2 = y0 + y1, |y0 + y1| ≤ π/4, for every
// finite |x| ≥ 2^20·π/2, as fdlibm's e_rem_pio2.c (large case) and k_rem_pio2.c (precision 1, two
// doubles) compute it, in the form musl keeps (__rem_pio2.c, __rem_pio2_large.c).  Only n mod 8
// and its sign are returned; every step is an exact IEEE double operation or one whose rounding is
// fixed by the order written here, so the bits are the same natively and in WebAssembly.
//
// Derived from fdlibm's e_rem_pio2.c and k_rem_pio2.c, whose notice asks to be kept:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunPro, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted, provided
//   that this notice is preserved.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace softgfx {

namespace payne_hanek_detail {

// 2/π in 24-bit chunks: 2/π = Σ ipio2[i]·2^(−24(i+1)), 1584 bits, enough for every double
// exponent (fdlibm's table; the chunks beyond it serve only long double).
inline constexpr std::int32_t kTwoOverPi24[] = {
    0xA2F983, 0x6E4E44, 0x1529FC, 0x2757D1, 0xF534DD, 0xC0DB62, 0x95993C, 0x439041, 0xFE5163, 0xABDEBB,
    0xC561B7, 0x246E3A, 0x424DD2, 0xE00649, 0x2EEA09, 0xD1921C, 0xFE1DEB, 0x1CB129, 0xA73EE8, 0x8235F5,
    0x2EBB44, 0x84E99C, 0x7026B4, 0x5F7E41, 0x3991D6, 0x398353, 0x39F49C, 0x845F8B, 0xBDF928, 0x3B1FF8,
    0x97FFDE, 0x05980F, 0xEF2F11, 0x8B5A0A, 0x6D1F6D, 0x367ECF, 0x27CB09, 0xB74F46, 0x3F669E, 0x5FEA2D,
    0x7527BA, 0xC7EBE5, 0xF17B3D, 0x0739F7, 0x8A5292, 0xEA6BFB, 0x5FB11F, 0x8D5D08, 0x560330, 0x46FC7B,
    0x6BABF0, 0xCFBC20, 0x9AF436, 0x1DA9E3, 0x91615E, 0xE61B08, 0x659985, 0x5F14A0, 0x68408D, 0xFFD880,
    0x4D7327, 0x310606, 0x1556CA, 0x73A8C9, 0x60E27B, 0xC08C6B,
};

// π/2 in pieces of 24 bits (each a double with its low 29 bits zero): π/2 ≈ Σ PIo2[k].
inline constexpr double kPiOverTwo24[] = {
    1.57079625129699707031e+00, 7.54978941586159635335e-08, 5.39030252995776476554e-15,
    3.28200341580791294123e-22, 1.27065575308067607349e-29, 1.22933308981111328932e-36,
    2.73370053816464559624e-44, 2.16741683877804819444e-51,
};

// k_rem_pio2 for precision 1 (jk = 4 terms of q beyond the integer part): x = Σ x[i]·2^(e0 − 24i),
// x[i] integers below 2^24, nx ≤ 3 of them, e0 the exponent of x[0] less 23.  Multiplies by the
// 2/π chunks that matter (dropping those whose product is a multiple of 8, which leave n mod 8
// and the fraction alone), splits off n, and multiplies the fraction back by π/2.
inline int rem_pio2_chunks(const double* x, double& y0, double& y1, int e0, int nx) {
  constexpr int jk = 4, jp = jk;
  std::int32_t iq[20] = {};
  double f[20] = {}, fq[20] = {}, q[20] = {};
  const int jx = nx - 1;
  int jv = (e0 - 3) / 24;
  if (jv < 0) jv = 0;
  int q0 = e0 - 24 * (jv + 1);
  // f[0 … jx + jk] = ipio2[jv − jx … jv + jk] (zero before the table starts).
  for (int i = 0, j = jv - jx; i <= jx + jk; ++i, ++j) f[i] = j < 0 ? 0.0 : static_cast<double>(kTwoOverPi24[j]);
  // q[i] = Σ_j x[j]·f[jx + i − j]: each product and sum exact (below 2^53).
  for (int i = 0; i <= jk; ++i) {
    double fw = 0.0;
    for (int j = 0; j <= jx; ++j) fw += x[j] * f[jx + i - j];
    q[i] = fw;
  }
  int jz = jk, n = 0, ih = 0;
  double z = 0.0;
  for (;;) {
    // Distil q[] into 24-bit integers iq[], the most significant carried into z.
    z = q[jz];
    for (int i = 0, j = jz; j > 0; ++i, --j) {
      const double fw = static_cast<double>(static_cast<std::int32_t>(0x1p-24 * z));
      iq[i] = static_cast<std::int32_t>(z - 0x1p24 * fw);
      z = q[j - 1] + fw;
    }
    z = std::ldexp(z, q0);            // exact: a power of two
    z -= 8.0 * std::floor(z * 0.125);  // n mod 8 suffices
    n = static_cast<std::int32_t>(z);
    z -= static_cast<double>(n);
    ih = 0;
    if (q0 > 0) {  // the integer part reaches into iq[jz − 1]
      const std::int32_t i = iq[jz - 1] >> (24 - q0);
      n += i;
      iq[jz - 1] -= i << (24 - q0);
      ih = iq[jz - 1] >> (23 - q0);
    } else if (q0 == 0) {
      ih = iq[jz - 1] >> 23;
    } else if (z >= 0.5) {
      ih = 2;
    }
    if (ih > 0) {  // fraction above 1/2: take n + 1 and the fraction 1 − q (negated at the end)
      n += 1;
      int carry = 0;
      for (int i = 0; i < jz; ++i) {
        const std::int32_t j = iq[i];
        if (carry == 0) {
          if (j != 0) {
            carry = 1;
            iq[i] = 0x1000000 - j;
          }
        } else {
          iq[i] = 0xffffff - j;
        }
      }
      if (q0 == 1) iq[jz - 1] &= 0x7fffff;
      if (q0 == 2) iq[jz - 1] &= 0x3fffff;
      if (ih == 2) {
        z = 1.0 - z;
        if (carry != 0) z -= std::ldexp(1.0, q0);
      }
    }
    // Too few bits left after cancellation (x very near a multiple of π/2): take more chunks.
    if (z != 0.0) break;
    std::int32_t any = 0;
    for (int i = jz - 1; i >= jk; --i) any |= iq[i];
    if (any != 0) break;
    int k = 1;
    while (iq[jk - k] == 0) ++k;
    for (int i = jz + 1; i <= jz + k; ++i) {
      f[jx + i] = static_cast<double>(kTwoOverPi24[jv + i]);
      double fw = 0.0;
      for (int j = 0; j <= jx; ++j) fw += x[j] * f[jx + i - j];
      q[i] = fw;
    }
    jz += k;
  }
  // Chop off zero chunks, or split z into 24-bit chunks.
  if (z == 0.0) {
    jz -= 1;
    q0 -= 24;
    while (iq[jz] == 0) {
      jz--;
      q0 -= 24;
    }
  } else {
    z = std::ldexp(z, -q0);
    if (z >= 0x1p24) {
      const double fw = static_cast<double>(static_cast<std::int32_t>(0x1p-24 * z));
      iq[jz] = static_cast<std::int32_t>(z - 0x1p24 * fw);
      jz += 1;
      q0 += 24;
      iq[jz] = static_cast<std::int32_t>(fw);
    } else {
      iq[jz] = static_cast<std::int32_t>(z);
    }
  }
  // The fraction's chunks as doubles, then fq = PIo2 · q (the fraction times π/2), summed from
  // the smallest term for y0 and the rounding error of that sum for y1.
  double fw = std::ldexp(1.0, q0);
  for (int i = jz; i >= 0; --i) {
    q[i] = fw * static_cast<double>(iq[i]);
    fw *= 0x1p-24;
  }
  for (int i = jz; i >= 0; --i) {
    fw = 0.0;
    for (int k = 0; k <= jp && k <= jz - i; ++k) fw += kPiOverTwo24[k] * q[i + k];
    fq[jz - i] = fw;
  }
  fw = 0.0;
  for (int i = jz; i >= 0; --i) fw += fq[i];
  y0 = ih == 0 ? fw : -fw;
  fw = fq[0] - fw;
  for (int i = 1; i <= jz; ++i) fw += fq[i];
  y1 = ih == 0 ? fw : -fw;
  return n & 7;
}

}  // namespace payne_hanek_detail

// x − n·π/2 = y0 + y1 for finite |x| ≥ 2^20·π/2 (valid down to π/4, where the three-part
// reduction is used instead); returns n mod 8 with the sign of x.  |x| is split into three
// 24-bit integers times powers of two (exact), which the chunked product above takes.
inline int reduce_pio2_large(double x, double& y0, double& y1) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  const bool negative = (b >> 63) != 0;
  const int exponent = static_cast<int>((b >> 52) & 0x7ff);
  b &= ~std::uint64_t{0} >> 12;
  b |= static_cast<std::uint64_t>(0x3ff + 23) << 52;  // z = |x| scaled to [2^23, 2^24)
  double z;
  std::memcpy(&z, &b, sizeof z);
  double tx[3];
  int i = 0;
  for (; i < 2; ++i) {
    tx[i] = static_cast<double>(static_cast<std::int32_t>(z));
    z = (z - tx[i]) * 0x1p24;
  }
  tx[2] = z;
  while (tx[i] == 0.0) --i;  // the first chunk is never zero
  double r0, r1;
  const int n = payne_hanek_detail::rem_pio2_chunks(tx, r0, r1, exponent - (0x3ff + 23), i + 1);
  y0 = negative ? -r0 : r0;
  y1 = negative ? -r1 : r1;
  return negative ? -n : n;
}

}  // namespace softgfx
