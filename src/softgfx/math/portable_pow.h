// pow, powf and expf computed the same way on every platform, in plain IEEE operations, so a build
// that does not contract them into FMAs gets the same bits natively and in WebAssembly, where the
// std:: functions come from two C libraries: the algorithms are Szabolcs Nagy's (ARM's
// optimized-routines, 2017–2018), which musl (the playground's C library) and glibc both use, but
// glibc's x86-64 build picks an FMA variant on processors that have FMA, which rounds about one
// argument in a thousand otherwise.  pow: log x to about 68 bits (a 128-entry table of 1/c, log c
// and a degree-8 polynomial of log1p(z/c − 1)), y·log x split into two doubles, e^(y·log x) with the
// table of portable_exp.h (error 0.54 ulp).  powf: log2 x in double from a 16-entry table and a
// degree-5 polynomial, 2^(y·log2 x) from a 32-entry table and a cubic (error 0.82 ulp); expf the
// same 2^ part.  Special cases (zeros, infinities, NaN, negative x with integer y, overflow and
// underflow) are C's.
//
// The tables and the order of the operations are those of musl's pow.c, pow_data.c, powf.c,
// powf_data.c and expf.c: Copyright (c) 2017-2018, Arm Limited. SPDX-License-Identifier: MIT.
#pragma once

#include <softgfx/math/portable_exp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace softgfx {

namespace portable_pow_detail {

using portable_exp_detail::exp_bits;
using portable_exp_detail::exp_from_bits;

inline std::uint32_t float_bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline float float_from_bits(std::uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// The log table of pow: x = 2^k·z with z in [0x1.69555p-1, 0x1.69555p0) split into 128
// subintervals; for the ith, 1/c = invc (a few bits only, so z·invc − 1 is exact), log c =
// logc + logctail (logc rounded to a multiple of 2^-43, so k·ln2_hi + logc is exact).
struct PowLogEntry {
  double invc, logc, logctail;
};
inline constexpr PowLogEntry kPowLogTable[128] = {
    {0x1.6a00000000000p+0, -0x1.62c82f2b9c800p-2, 0x1.ab42428375680p-48},
    {0x1.6800000000000p+0, -0x1.5d1bdbf580800p-2, -0x1.ca508d8e0f720p-46},
    {0x1.6600000000000p+0, -0x1.5767717455800p-2, -0x1.362a4d5b6506dp-45},
    {0x1.6400000000000p+0, -0x1.51aad872df800p-2, -0x1.684e49eb067d5p-49},
    {0x1.6200000000000p+0, -0x1.4be5f95777800p-2, -0x1.41b6993293ee0p-47},
    {0x1.6000000000000p+0, -0x1.4618bc21c6000p-2, 0x1.3d82f484c84ccp-46},
    {0x1.5e00000000000p+0, -0x1.404308686a800p-2, 0x1.c42f3ed820b3ap-50},
    {0x1.5c00000000000p+0, -0x1.3a64c55694800p-2, 0x1.0b1c686519460p-45},
    {0x1.5a00000000000p+0, -0x1.347dd9a988000p-2, 0x1.5594dd4c58092p-45},
    {0x1.5800000000000p+0, -0x1.2e8e2bae12000p-2, 0x1.67b1e99b72bd8p-45},
    {0x1.5600000000000p+0, -0x1.2895a13de8800p-2, 0x1.5ca14b6cfb03fp-46},
    {0x1.5600000000000p+0, -0x1.2895a13de8800p-2, 0x1.5ca14b6cfb03fp-46},
    {0x1.5400000000000p+0, -0x1.22941fbcf7800p-2, -0x1.65a242853da76p-46},
    {0x1.5200000000000p+0, -0x1.1c898c1699800p-2, -0x1.fafbc68e75404p-46},
    {0x1.5000000000000p+0, -0x1.1675cababa800p-2, 0x1.f1fc63382a8f0p-46},
    {0x1.4e00000000000p+0, -0x1.1058bf9ae4800p-2, -0x1.6a8c4fd055a66p-45},
    {0x1.4c00000000000p+0, -0x1.0a324e2739000p-2, -0x1.c6bee7ef4030ep-47},
    {0x1.4a00000000000p+0, -0x1.0402594b4d000p-2, -0x1.036b89ef42d7fp-48},
    {0x1.4a00000000000p+0, -0x1.0402594b4d000p-2, -0x1.036b89ef42d7fp-48},
    {0x1.4800000000000p+0, -0x1.fb9186d5e4000p-3, 0x1.d572aab993c87p-47},
    {0x1.4600000000000p+0, -0x1.ef0adcbdc6000p-3, 0x1.b26b79c86af24p-45},
    {0x1.4400000000000p+0, -0x1.e27076e2af000p-3, -0x1.72f4f543fff10p-46},
    {0x1.4200000000000p+0, -0x1.d5c216b4fc000p-3, 0x1.1ba91bbca681bp-45},
    {0x1.4000000000000p+0, -0x1.c8ff7c79aa000p-3, 0x1.7794f689f8434p-45},
    {0x1.4000000000000p+0, -0x1.c8ff7c79aa000p-3, 0x1.7794f689f8434p-45},
    {0x1.3e00000000000p+0, -0x1.bc286742d9000p-3, 0x1.94eb0318bb78fp-46},
    {0x1.3c00000000000p+0, -0x1.af3c94e80c000p-3, 0x1.a4e633fcd9066p-52},
    {0x1.3a00000000000p+0, -0x1.a23bc1fe2b000p-3, -0x1.58c64dc46c1eap-45},
    {0x1.3a00000000000p+0, -0x1.a23bc1fe2b000p-3, -0x1.58c64dc46c1eap-45},
    {0x1.3800000000000p+0, -0x1.9525a9cf45000p-3, -0x1.ad1d904c1d4e3p-45},
    {0x1.3600000000000p+0, -0x1.87fa06520d000p-3, 0x1.bbdbf7fdbfa09p-45},
    {0x1.3400000000000p+0, -0x1.7ab890210e000p-3, 0x1.bdb9072534a58p-45},
    {0x1.3400000000000p+0, -0x1.7ab890210e000p-3, 0x1.bdb9072534a58p-45},
    {0x1.3200000000000p+0, -0x1.6d60fe719d000p-3, -0x1.0e46aa3b2e266p-46},
    {0x1.3000000000000p+0, -0x1.5ff3070a79000p-3, -0x1.e9e439f105039p-46},
    {0x1.3000000000000p+0, -0x1.5ff3070a79000p-3, -0x1.e9e439f105039p-46},
    {0x1.2e00000000000p+0, -0x1.526e5e3a1b000p-3, -0x1.0de8b90075b8fp-45},
    {0x1.2c00000000000p+0, -0x1.44d2b6ccb8000p-3, 0x1.70cc16135783cp-46},
    {0x1.2c00000000000p+0, -0x1.44d2b6ccb8000p-3, 0x1.70cc16135783cp-46},
    {0x1.2a00000000000p+0, -0x1.371fc201e9000p-3, 0x1.178864d27543ap-48},
    {0x1.2800000000000p+0, -0x1.29552f81ff000p-3, -0x1.48d301771c408p-45},
    {0x1.2600000000000p+0, -0x1.1b72ad52f6000p-3, -0x1.e80a41811a396p-45},
    {0x1.2600000000000p+0, -0x1.1b72ad52f6000p-3, -0x1.e80a41811a396p-45},
    {0x1.2400000000000p+0, -0x1.0d77e7cd09000p-3, 0x1.a699688e85bf4p-47},
    {0x1.2400000000000p+0, -0x1.0d77e7cd09000p-3, 0x1.a699688e85bf4p-47},
    {0x1.2200000000000p+0, -0x1.fec9131dbe000p-4, -0x1.575545ca333f2p-45},
    {0x1.2000000000000p+0, -0x1.e27076e2b0000p-4, 0x1.a342c2af0003cp-45},
    {0x1.2000000000000p+0, -0x1.e27076e2b0000p-4, 0x1.a342c2af0003cp-45},
    {0x1.1e00000000000p+0, -0x1.c5e548f5bc000p-4, -0x1.d0c57585fbe06p-46},
    {0x1.1c00000000000p+0, -0x1.a926d3a4ae000p-4, 0x1.53935e85baac8p-45},
    {0x1.1c00000000000p+0, -0x1.a926d3a4ae000p-4, 0x1.53935e85baac8p-45},
    {0x1.1a00000000000p+0, -0x1.8c345d631a000p-4, 0x1.37c294d2f5668p-46},
    {0x1.1a00000000000p+0, -0x1.8c345d631a000p-4, 0x1.37c294d2f5668p-46},
    {0x1.1800000000000p+0, -0x1.6f0d28ae56000p-4, -0x1.69737c93373dap-45},
    {0x1.1600000000000p+0, -0x1.51b073f062000p-4, 0x1.f025b61c65e57p-46},
    {0x1.1600000000000p+0, -0x1.51b073f062000p-4, 0x1.f025b61c65e57p-46},
    {0x1.1400000000000p+0, -0x1.341d7961be000p-4, 0x1.c5edaccf913dfp-45},
    {0x1.1400000000000p+0, -0x1.341d7961be000p-4, 0x1.c5edaccf913dfp-45},
    {0x1.1200000000000p+0, -0x1.16536eea38000p-4, 0x1.47c5e768fa309p-46},
    {0x1.1000000000000p+0, -0x1.f0a30c0118000p-5, 0x1.d599e83368e91p-45},
    {0x1.1000000000000p+0, -0x1.f0a30c0118000p-5, 0x1.d599e83368e91p-45},
    {0x1.0e00000000000p+0, -0x1.b42dd71198000p-5, 0x1.c827ae5d6704cp-46},
    {0x1.0e00000000000p+0, -0x1.b42dd71198000p-5, 0x1.c827ae5d6704cp-46},
    {0x1.0c00000000000p+0, -0x1.77458f632c000p-5, -0x1.cfc4634f2a1eep-45},
    {0x1.0c00000000000p+0, -0x1.77458f632c000p-5, -0x1.cfc4634f2a1eep-45},
    {0x1.0a00000000000p+0, -0x1.39e87b9fec000p-5, 0x1.502b7f526feaap-48},
    {0x1.0a00000000000p+0, -0x1.39e87b9fec000p-5, 0x1.502b7f526feaap-48},
    {0x1.0800000000000p+0, -0x1.f829b0e780000p-6, -0x1.980267c7e09e4p-45},
    {0x1.0800000000000p+0, -0x1.f829b0e780000p-6, -0x1.980267c7e09e4p-45},
    {0x1.0600000000000p+0, -0x1.7b91b07d58000p-6, -0x1.88d5493faa639p-45},
    {0x1.0400000000000p+0, -0x1.fc0a8b0fc0000p-7, -0x1.f1e7cf6d3a69cp-50},
    {0x1.0400000000000p+0, -0x1.fc0a8b0fc0000p-7, -0x1.f1e7cf6d3a69cp-50},
    {0x1.0200000000000p+0, -0x1.fe02a6b100000p-8, -0x1.9e23f0dda40e4p-46},
    {0x1.0200000000000p+0, -0x1.fe02a6b100000p-8, -0x1.9e23f0dda40e4p-46},
    {0x1.0000000000000p+0, 0x0.0000000000000p+0, 0x0.0000000000000p+0},
    {0x1.0000000000000p+0, 0x0.0000000000000p+0, 0x0.0000000000000p+0},
    {0x1.fc00000000000p-1, 0x1.0101575890000p-7, -0x1.0c76b999d2be8p-46},
    {0x1.f800000000000p-1, 0x1.0205658938000p-6, -0x1.3dc5b06e2f7d2p-45},
    {0x1.f400000000000p-1, 0x1.8492528c90000p-6, -0x1.aa0ba325a0c34p-45},
    {0x1.f000000000000p-1, 0x1.0415d89e74000p-5, 0x1.111c05cf1d753p-47},
    {0x1.ec00000000000p-1, 0x1.466aed42e0000p-5, -0x1.c167375bdfd28p-45},
    {0x1.e800000000000p-1, 0x1.894aa149fc000p-5, -0x1.97995d05a267dp-46},
    {0x1.e400000000000p-1, 0x1.ccb73cdddc000p-5, -0x1.a68f247d82807p-46},
    {0x1.e200000000000p-1, 0x1.eea31c006c000p-5, -0x1.e113e4fc93b7bp-47},
    {0x1.de00000000000p-1, 0x1.1973bd1466000p-4, -0x1.5325d560d9e9bp-45},
    {0x1.da00000000000p-1, 0x1.3bdf5a7d1e000p-4, 0x1.cc85ea5db4ed7p-45},
    {0x1.d600000000000p-1, 0x1.5e95a4d97a000p-4, -0x1.c69063c5d1d1ep-45},
    {0x1.d400000000000p-1, 0x1.700d30aeac000p-4, 0x1.c1e8da99ded32p-49},
    {0x1.d000000000000p-1, 0x1.9335e5d594000p-4, 0x1.3115c3abd47dap-45},
    {0x1.cc00000000000p-1, 0x1.b6ac88dad6000p-4, -0x1.390802bf768e5p-46},
    {0x1.ca00000000000p-1, 0x1.c885801bc4000p-4, 0x1.646d1c65aacd3p-45},
    {0x1.c600000000000p-1, 0x1.ec739830a2000p-4, -0x1.dc068afe645e0p-45},
    {0x1.c400000000000p-1, 0x1.fe89139dbe000p-4, -0x1.534d64fa10afdp-45},
    {0x1.c000000000000p-1, 0x1.1178e8227e000p-3, 0x1.1ef78ce2d07f2p-45},
    {0x1.be00000000000p-1, 0x1.1aa2b7e23f000p-3, 0x1.ca78e44389934p-45},
    {0x1.ba00000000000p-1, 0x1.2d1610c868000p-3, 0x1.39d6ccb81b4a1p-47},
    {0x1.b800000000000p-1, 0x1.365fcb0159000p-3, 0x1.62fa8234b7289p-51},
    {0x1.b400000000000p-1, 0x1.4913d8333b000p-3, 0x1.5837954fdb678p-45},
    {0x1.b200000000000p-1, 0x1.527e5e4a1b000p-3, 0x1.633e8e5697dc7p-45},
    {0x1.ae00000000000p-1, 0x1.6574ebe8c1000p-3, 0x1.9cf8b2c3c2e78p-46},
    {0x1.ac00000000000p-1, 0x1.6f0128b757000p-3, -0x1.5118de59c21e1p-45},
    {0x1.aa00000000000p-1, 0x1.7898d85445000p-3, -0x1.c661070914305p-46},
    {0x1.a600000000000p-1, 0x1.8beafeb390000p-3, -0x1.73d54aae92cd1p-47},
    {0x1.a400000000000p-1, 0x1.95a5adcf70000p-3, 0x1.7f22858a0ff6fp-47},
    {0x1.a000000000000p-1, 0x1.a93ed3c8ae000p-3, -0x1.8724350562169p-45},
    {0x1.9e00000000000p-1, 0x1.b31d8575bd000p-3, -0x1.c358d4eace1aap-47},
    {0x1.9c00000000000p-1, 0x1.bd087383be000p-3, -0x1.d4bc4595412b6p-45},
    {0x1.9a00000000000p-1, 0x1.c6ffbc6f01000p-3, -0x1.1ec72c5962bd2p-48},
    {0x1.9600000000000p-1, 0x1.db13db0d49000p-3, -0x1.aff2af715b035p-45},
    {0x1.9400000000000p-1, 0x1.e530effe71000p-3, 0x1.212276041f430p-51},
    {0x1.9200000000000p-1, 0x1.ef5ade4dd0000p-3, -0x1.a211565bb8e11p-51},
    {0x1.9000000000000p-1, 0x1.f991c6cb3b000p-3, 0x1.bcbecca0cdf30p-46},
    {0x1.8c00000000000p-1, 0x1.07138604d5800p-2, 0x1.89cdb16ed4e91p-48},
    {0x1.8a00000000000p-1, 0x1.0c42d67616000p-2, 0x1.7188b163ceae9p-45},
    {0x1.8800000000000p-1, 0x1.1178e8227e800p-2, -0x1.c210e63a5f01cp-45},
    {0x1.8600000000000p-1, 0x1.16b5ccbacf800p-2, 0x1.b9acdf7a51681p-45},
    {0x1.8400000000000p-1, 0x1.1bf99635a6800p-2, 0x1.ca6ed5147bdb7p-45},
    {0x1.8200000000000p-1, 0x1.214456d0eb800p-2, 0x1.a87deba46baeap-47},
    {0x1.7e00000000000p-1, 0x1.2bef07cdc9000p-2, 0x1.a9cfa4a5004f4p-45},
    {0x1.7c00000000000p-1, 0x1.314f1e1d36000p-2, -0x1.8e27ad3213cb8p-45},
    {0x1.7a00000000000p-1, 0x1.36b6776be1000p-2, 0x1.16ecdb0f177c8p-46},
    {0x1.7800000000000p-1, 0x1.3c25277333000p-2, 0x1.83b54b606bd5cp-46},
    {0x1.7600000000000p-1, 0x1.419b423d5e800p-2, 0x1.8e436ec90e09dp-47},
    {0x1.7400000000000p-1, 0x1.4718dc271c800p-2, -0x1.f27ce0967d675p-45},
    {0x1.7200000000000p-1, 0x1.4c9e09e173000p-2, -0x1.e20891b0ad8a4p-45},
    {0x1.7000000000000p-1, 0x1.522ae0738a000p-2, 0x1.ebe708164c759p-45},
    {0x1.6e00000000000p-1, 0x1.57bf753c8d000p-2, 0x1.fadedee5d40efp-46},
    {0x1.6c00000000000p-1, 0x1.5d5bddf596000p-2, -0x1.a0b2a08a465dcp-47},
};
constexpr double kPowLn2Hi = 0x1.62e42fefa3800p-1, kPowLn2Lo = 0x1.ef35793c76730p-45;
// log1p(r) − r + r²/2 ≈ A0·r² + r³·(A1 + r·A2 + …), scaled as the evaluation uses them.
inline constexpr double kPowLogPoly[7] = {-0x1p-1,
                                          0x1.555555555556p-2 * -2,
                                          -0x1.0000000000006p-2 * -2,
                                          0x1.999999959554ep-3 * 4,
                                          -0x1.555555529a47ap-3 * 4,
                                          0x1.2495b9b4845e9p-3 * -8,
                                          -0x1.0002b8b263fc3p-3 * -8};
constexpr std::uint64_t kPowLogOff = 0x3fe6955500000000ull;
constexpr std::uint32_t kPowSignBias = 0x800u << 7;

inline std::uint32_t top12(double x) { return static_cast<std::uint32_t>(exp_bits(x) >> 52); }

// log x = hi + tail (tail about 15 bits beyond hi), ix the bits of x > 0 (a subnormal normalised
// with a negative exponent field).  log x = k·ln2 + log c + log1p(r), r = z/c − 1 computed exactly
// by splitting z into a 21-bit high part and the rest.
inline double pow_log(std::uint64_t ix, double& tail) {
  const std::uint64_t tmp = ix - kPowLogOff;
  const int i = static_cast<int>((tmp >> (52 - 7)) % 128);
  const int k = static_cast<int>(static_cast<std::int64_t>(tmp) >> 52);
  const std::uint64_t iz = ix - (tmp & (0xfffull << 52));
  const double z = exp_from_bits(iz), kd = k;
  const double invc = kPowLogTable[i].invc, logc = kPowLogTable[i].logc, logctail = kPowLogTable[i].logctail;
  const double zhi = exp_from_bits((iz + (1ull << 31)) & (~0ull << 32)), zlo = z - zhi;
  const double rhi = zhi * invc - 1.0, rlo = zlo * invc, r = rhi + rlo;
  const double t1 = kd * kPowLn2Hi + logc, t2 = t1 + r;  // k·ln2 + log c + r
  const double lo1 = kd * kPowLn2Lo + logctail, lo2 = t1 - t2 + r;
  const double* A = kPowLogPoly;
  const double ar = A[0] * r, ar2 = r * ar, ar3 = r * ar2;
  const double arhi = A[0] * rhi, arhi2 = rhi * arhi;  // A0·r² with its rounding error in lo3, lo4
  const double hi = t2 + arhi2, lo3 = rlo * (ar + arhi), lo4 = t2 - hi + arhi2;
  const double p = ar3 * (A[1] + r * A[2] + ar2 * (A[3] + r * A[4] + ar2 * (A[5] + r * A[6])));
  const double lo = lo1 + lo2 + lo3 + lo4 + p, y = hi + lo;
  tail = hi - y + lo;
  return y;
}

// scale·(1 + tmp) where the scale's exponent (bits sbits, k = (int32)ki) may have left the normal
// range: moved into range, then back by an exact multiplication (a subnormal result first rounded
// to its own precision, avoiding a double rounding).  sbits may carry the result's sign.
inline double pow_exp_special_case(double tmp, std::uint64_t sbits, std::uint64_t ki) {
  if ((ki & 0x80000000u) == 0) {  // k > 0: the exponent may have overflowed by up to 460
    const double scale = exp_from_bits(sbits - (1009ull << 52));
    return 0x1p1009 * (scale + scale * tmp);
  }
  sbits += 1022ull << 52;
  const double scale = exp_from_bits(sbits);
  double y = scale + scale * tmp;
  if (std::fabs(y) < 1.0) {
    const double one = y < 0.0 ? -1.0 : 1.0;
    double lo = scale - y + scale * tmp;
    const double hi = one + y;
    lo = one - hi + y + lo;
    y = (hi + lo) - one;
    if (y == 0.0) y = exp_from_bits(sbits & 0x8000000000000000ull);  // the sign of zero
  }
  return 0x1p-1022 * y;
}

// ±e^(x + xtail), |xtail| < 2^-15·|x| (sign_bias: kPowSignBias for −): portable_exp's algorithm
// with the tail added to the reduced argument.
inline double pow_exp(double x, double xtail, std::uint32_t sign_bias) {
  using portable_exp_detail::kExpTable;
  constexpr double inv_ln2_n = 0x1.71547652b82fep0 * 128, neg_ln2_hi_n = -0x1.62e42fefa0000p-8,
                   neg_ln2_lo_n = -0x1.cf79abc9e3b3ap-47, shift = 0x1.8p52;
  constexpr double C2 = 0x1.ffffffffffdbdp-2, C3 = 0x1.555555555543cp-3, C4 = 0x1.55555cf172b91p-5,
                   C5 = 0x1.1111167a4d017p-7;
  constexpr double huge = std::numeric_limits<double>::infinity();
  std::uint32_t abstop = top12(x) & 0x7ffu;
  if (abstop - top12(0x1p-54) >= top12(512.0) - top12(0x1p-54)) {
    if (abstop - top12(0x1p-54) >= 0x80000000u) {  // |x| < 2^-54
      const double one = 1.0 + x;
      return sign_bias ? -one : one;
    }
    if (abstop >= top12(1024.0)) {  // overflow or underflow (∞ and NaN were handled before)
      if (exp_bits(x) >> 63) return sign_bias ? -0.0 : 0.0;
      return sign_bias ? -huge : huge;
    }
    abstop = 0;  // 512 ≤ |x| < 1024: the special case below
  }
  const double z = inv_ln2_n * x;
  double kd = z + shift;  // rounds z to an integer k, held in the low bits
  const std::uint64_t ki = exp_bits(kd);
  kd -= shift;
  const double r = x + kd * neg_ln2_hi_n + kd * neg_ln2_lo_n + xtail;
  const std::uint64_t idx = 2 * (ki % 128), top = (ki + sign_bias) << 45;
  const double tail = exp_from_bits(kExpTable[idx]);
  const std::uint64_t sbits = kExpTable[idx + 1] + top;
  const double r2 = r * r;
  const double tmp = tail + r + r2 * (C2 + r * C3) + r2 * r2 * (C4 + r * C5);
  if (abstop == 0) return pow_exp_special_case(tmp, sbits, ki);
  const double scale = exp_from_bits(sbits);
  return scale + scale * tmp;
}

// 0: not an integer, 1: an odd integer, 2: an even one (iy the bits of a finite y ≠ 0).
inline int pow_integer_kind(std::uint64_t iy) {
  const int e = static_cast<int>(iy >> 52 & 0x7ff);
  if (e < 0x3ff) return 0;
  if (e > 0x3ff + 52) return 2;
  if (iy & ((1ull << (0x3ff + 52 - e)) - 1)) return 0;
  if (iy & (1ull << (0x3ff + 52 - e))) return 1;
  return 2;
}
// The bits of 0, ±∞ or NaN (of either sign).
inline bool pow_zero_inf_nan(std::uint64_t i) { return 2 * i - 1 >= 2 * exp_bits(std::numeric_limits<double>::infinity()) - 1; }

}  // namespace portable_pow_detail

// x^y, as std::pow.
inline double portable_pow(double x, double y) {
  using namespace portable_pow_detail;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::uint32_t sign_bias = 0;
  std::uint64_t ix = exp_bits(x);
  const std::uint64_t iy = exp_bits(y);
  std::uint32_t topx = top12(x);
  const std::uint32_t topy = top12(y);
  // x < 2^-1022, ∞ or NaN (or negative), or |y| < 2^-65, |y| ≥ 2^63 or NaN.
  if (topx - 0x001u >= 0x7ffu - 0x001u || (topy & 0x7ffu) - 0x3beu >= 0x43eu - 0x3beu) {
    if (pow_zero_inf_nan(iy)) {
      if (2 * iy == 0) return 1.0;       // x^0 = 1
      if (ix == exp_bits(1.0)) return 1.0;  // 1^y = 1
      if (2 * ix > 2 * exp_bits(inf) || 2 * iy > 2 * exp_bits(inf)) return x + y;  // NaN
      if (2 * ix == 2 * exp_bits(1.0)) return 1.0;  // (−1)^±∞
      if ((2 * ix < 2 * exp_bits(1.0)) == !(iy >> 63)) return 0.0;  // |x| < 1, y = ∞ or |x| > 1, y = −∞
      return y * y;
    }
    if (pow_zero_inf_nan(ix)) {  // x = ±0 or ±∞
      double x2 = x * x;
      if ((ix >> 63) && pow_integer_kind(iy) == 1) x2 = -x2;
      return (iy >> 63) ? 1 / x2 : x2;
    }
    if (ix >> 63) {  // finite x < 0: only integer y
      const int yint = pow_integer_kind(iy);
      if (yint == 0) return std::numeric_limits<double>::quiet_NaN();
      if (yint == 1) sign_bias = kPowSignBias;
      ix &= 0x7fffffffffffffffull;
      topx &= 0x7ffu;
    }
    if ((topy & 0x7ffu) - 0x3beu >= 0x43eu - 0x3beu) {
      if (ix == exp_bits(1.0)) return 1.0;
      if ((topy & 0x7ffu) < 0x3beu) return ix > exp_bits(1.0) ? 1.0 + y : 1.0 - y;  // |y| < 2^-65
      return (ix > exp_bits(1.0)) == (topy < 0x800u) ? inf : 0.0;                   // |y| ≥ 2^63
    }
    if (topx == 0) {  // subnormal x: normalised, its exponent field negative
      ix = exp_bits(x * 0x1p52);
      ix &= 0x7fffffffffffffffull;
      ix -= 52ull << 52;
    }
  }
  double lo;
  const double hi = pow_log(ix, lo);
  // y·(hi + lo) = ehi + elo: y and hi each split at 26 bits, so yhi·lhi is exact.
  const double yhi = exp_from_bits(iy & (~0ull << 27)), ylo = y - yhi;
  const double lhi = exp_from_bits(exp_bits(hi) & (~0ull << 27)), llo = hi - lhi + lo;
  const double ehi = yhi * lhi, elo = ylo * lhi + y * llo;
  return pow_exp(ehi, elo, sign_bias);
}

namespace portable_pow_detail {

// The log2 table of powf: x = 2^k·z with z in [0x1.66p-1, 0x1.66p0) split into 16 subintervals;
// for the ith, invc ≈ 1/c and logc = log2 c.
inline constexpr double kPowfLog2Table[16][2] = {
    {0x1.661ec79f8f3bep+0, -0x1.efec65b963019p-2},
    {0x1.571ed4aaf883dp+0, -0x1.b0b6832d4fca4p-2},
    {0x1.49539f0f010bp+0, -0x1.7418b0a1fb77bp-2},
    {0x1.3c995b0b80385p+0, -0x1.39de91a6dcf7bp-2},
    {0x1.30d190c8864a5p+0, -0x1.01d9bf3f2b631p-2},
    {0x1.25e227b0b8eap+0, -0x1.97c1d1b3b7afp-3},
    {0x1.1bb4a4a1a343fp+0, -0x1.2f9e393af3c9fp-3},
    {0x1.12358f08ae5bap+0, -0x1.960cbbf788d5cp-4},
    {0x1.0953f419900a7p+0, -0x1.a6f9db6475fcep-5},
    {0x1p+0, 0x0p+0},
    {0x1.e608cfd9a47acp-1, 0x1.338ca9f24f53dp-4},
    {0x1.ca4b31f026aap-1, 0x1.476a9543891bap-3},
    {0x1.b2036576afce6p-1, 0x1.e840b4ac4e4d2p-3},
    {0x1.9c2d163a1aa2dp-1, 0x1.40645f0c6651cp-2},
    {0x1.886e6037841edp-1, 0x1.88e9c2c1b9ff8p-2},
    {0x1.767dcf5534862p-1, 0x1.ce0a44eb17bccp-2},
};
// log1p(r)/ln2 ≈ A0·r⁵ + A1·r⁴ + A2·r³ + A3·r² + A4·r.
inline constexpr double kPowfLog2Poly[5] = {0x1.27616c9496e0bp-2, -0x1.71969a075c67ap-2, 0x1.ec70a6ca7baddp-2,
                                            -0x1.7154748bef6c8p-1, 0x1.71547652ab82bp0};
// 2^r ≈ C0·r³ + C1·r² + C2·r + 1 on |r| ≤ 1/64.
inline constexpr double kExp2fPoly[3] = {0x1.c6af84b912394p-5, 0x1.ebfce50fac4f3p-3, 0x1.62e42ff0c52d6p-1};
constexpr std::uint32_t kPowfSignBias = 1u << (5 + 11);

// 2^(i/32) as bits less i·2^47 (the exponent field less i/32): entry 4i of exp's table of
// 2^(i/128).
inline std::uint64_t exp2f_table(std::uint64_t i) { return portable_exp_detail::kExpTable[8 * i + 1]; }

// log2 x in double, ix the bits of x > 0 (a subnormal normalised with a negative exponent field).
inline double powf_log2(std::uint32_t ix) {
  const std::uint32_t tmp = ix - 0x3f330000u;
  const int i = static_cast<int>((tmp >> (23 - 4)) % 16);
  const std::uint32_t top = tmp & 0xff800000u, iz = ix - top;
  const int k = static_cast<std::int32_t>(top) >> 23;
  const double invc = kPowfLog2Table[i][0], logc = kPowfLog2Table[i][1];
  const double z = static_cast<double>(float_from_bits(iz));
  const double* A = kPowfLog2Poly;
  const double r = z * invc - 1, y0 = logc + static_cast<double>(k);  // log2 x = log1p(r)/ln2 + log2 c + k
  const double r2 = r * r;
  double y = A[0] * r + A[1];
  const double p = A[2] * r + A[3], r4 = r2 * r2;
  double q = A[4] * r + y0;
  q = p * r2 + q;
  y = y * r4 + q;
  return y;
}

// ±2^xd rounded to float, xd in [−1021, 1023]: xd = k/32 + r, |r| ≤ 1/64.
inline float powf_exp2(double xd, std::uint32_t sign_bias) {
  constexpr double shift = 0x1.8p52 / 32;
  double kd = xd + shift;
  const std::uint64_t ki = exp_bits(kd);
  kd -= shift;
  const double r = xd - kd;
  const std::uint64_t t = exp2f_table(ki % 32) + ((ki + sign_bias) << (52 - 5));
  const double s = exp_from_bits(t);
  const double* C = kExp2fPoly;
  const double z = C[0] * r + C[1], r2 = r * r;
  double y = C[2] * r + 1;
  y = z * r2 + y;
  return static_cast<float>(y * s);
}

inline int powf_integer_kind(std::uint32_t iy) {
  const int e = static_cast<int>(iy >> 23 & 0xff);
  if (e < 0x7f) return 0;
  if (e > 0x7f + 23) return 2;
  if (iy & ((1u << (0x7f + 23 - e)) - 1)) return 0;
  if (iy & (1u << (0x7f + 23 - e))) return 1;
  return 2;
}
inline bool powf_zero_inf_nan(std::uint32_t i) { return 2 * i - 1 >= 2u * 0x7f800000u - 1; }

}  // namespace portable_pow_detail

// x^y in float, as std::pow(float, float).
inline float portable_powf(float x, float y) {
  using namespace portable_pow_detail;
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::uint32_t sign_bias = 0, ix = float_bits(x);
  const std::uint32_t iy = float_bits(y);
  if (ix - 0x00800000u >= 0x7f800000u - 0x00800000u || powf_zero_inf_nan(iy)) {
    if (powf_zero_inf_nan(iy)) {
      if (2 * iy == 0) return 1.0f;
      if (ix == 0x3f800000u) return 1.0f;
      if (2 * ix > 2u * 0x7f800000u || 2 * iy > 2u * 0x7f800000u) return x + y;
      if (2 * ix == 2 * 0x3f800000u) return 1.0f;
      if ((2 * ix < 2 * 0x3f800000u) == !(iy & 0x80000000u)) return 0.0f;
      return y * y;
    }
    if (powf_zero_inf_nan(ix)) {
      float x2 = x * x;
      if ((ix & 0x80000000u) && powf_integer_kind(iy) == 1) x2 = -x2;
      return (iy & 0x80000000u) ? 1 / x2 : x2;
    }
    if (ix & 0x80000000u) {
      const int yint = powf_integer_kind(iy);
      if (yint == 0) return std::numeric_limits<float>::quiet_NaN();
      if (yint == 1) sign_bias = kPowfSignBias;
      ix &= 0x7fffffffu;
    }
    if (ix < 0x00800000u) {  // subnormal x
      ix = float_bits(x * 0x1p23f);
      ix &= 0x7fffffffu;
      ix -= 23u << 23;
    }
  }
  const double logx = powf_log2(ix), ylogx = y * logx;  // exact enough: y has 24 bits
  if ((exp_bits(ylogx) >> 47 & 0xffff) >= exp_bits(126.0) >> 47) {  // |y·log2 x| ≥ 126
    if (ylogx > 0x1.fffffffd1d571p+6) return sign_bias ? -inf : inf;
    if (ylogx <= -150.0) return sign_bias ? -0.0f : 0.0f;
  }
  return powf_exp2(ylogx, sign_bias);
}

// e^x in float, as std::exp(float): x·32/ln2 = k + r, e^x = 2^(k/32)·2^(r/32).
inline float portable_expf(float x) {
  using namespace portable_pow_detail;
  constexpr double inv_ln2_n = 0x1.71547652b82fep+0 * 32, shift = 0x1.8p52;
  constexpr double C0 = kExp2fPoly[0] / 32 / 32 / 32, C1 = kExp2fPoly[1] / 32 / 32, C2 = kExp2fPoly[2] / 32;
  const std::uint32_t abstop = (float_bits(x) >> 20) & 0x7ffu;
  if (abstop >= (float_bits(88.0f) >> 20)) {  // |x| ≥ 88 or NaN
    if (float_bits(x) == float_bits(-std::numeric_limits<float>::infinity())) return 0.0f;
    if (abstop >= (float_bits(std::numeric_limits<float>::infinity()) >> 20)) return x + x;
    if (x > 0x1.62e42ep6f) return std::numeric_limits<float>::infinity();  // beyond ln(2^128)
    if (x < -0x1.9fe368p6f) return 0.0f;                                   // below ln(2^-150)
  }
  const double z = inv_ln2_n * static_cast<double>(x);
  double kd = z + shift;
  const std::uint64_t ki = exp_bits(kd);
  kd -= shift;
  const double r = z - kd;
  const double s = exp_from_bits(exp2f_table(ki % 32) + (ki << (52 - 5)));
  const double zp = C0 * r + C1, r2 = r * r;
  double y = C2 * r + 1;
  y = zp * r2 + y;
  return static_cast<float>(y * s);
}

// The float overloads, for templates on the precision (shading's Brdf<M, T>): powf and expf.
inline float portable_pow(float x, float y) { return portable_powf(x, y); }
inline float portable_exp(float x) { return portable_expf(x); }

}  // namespace softgfx
