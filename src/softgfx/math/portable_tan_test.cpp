#include <softgfx/math/portable_tan.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

double tan_test_from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// Distance in units in the last place of b.
double tan_test_ulps(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

TEST(PortableTan, BitForBitMuslsTanOnArgumentsWhereGlibcRoundsOtherwise) {
  // {x, tan x} as Emscripten 3.1.6's musl (the playground's C library) computes them, the first
  // twelve rows arguments where glibc's tan gives another last bit, the last four where both agree.
  constexpr std::uint64_t musl[][2] = {
      {0xc02df6ea100c96d8ull, 0x3fec6419357d696cull},  // -14.98225450662305
      {0xc0146f52dfef227eull, 0x40031e08ab3940f1ull},  // -5.1087145795542011
      {0xc0174ef96a73e6aeull, 0x3fdf653b01628a5eull},  // -5.8271233208885587
      {0x400db356d6cf68d0ull, 0x3fe48e1804f78e5eull},  // 3.7125679761930783
      {0x40281b3ed774a3dcull, 0xbfe208474d26bdd0ull},  // 12.053213818538943
      {0x3fd731a49f2c6580ull, 0x3fd84402c48396d4ull},  // 0.36240497154502549
      {0xc025db0d1abec243ull, 0xc02d7ac10f2bc685ull},  // -10.927834354196539
      {0x4024f57f9af5d738ull, 0x3ffc3335a6248ef9ull},  // 10.47948917628274
      {0xc022605ca7215ad8ull, 0x3fcedbe37739a46eull},  // -9.1882068851677303
      {0x40108f0c12a4f8e4ull, 0x3ff8d096692074a1ull},  // 4.1396944916907366
      {0x40301f9bda4a3c90ull, 0x3fdc3c8ef5a88955ull},  // 16.123471873401797
      {0x4027c3dfcc055074ull, 0xbfea1440467a4bc4ull},  // 11.882566810272898
      {0x402ca0dabfad7e6cull, 0xc0165cb3ea9f77a4ull},  // 14.314168920448729
      {0xbff22891c52efae0ull, 0xc0012d01e8323f09ull},  // -1.1349046423417164
      {0x401ac67309a0adb4ull, 0x3fdbdcf0866f349dull},  // 6.6937982086487189
      {0xc0126fa3c93a7b60ull, 0xc02347a19726b349ull},  // -4.6090232316917934
  };
  for (const auto& row : musl) {
    const double x = tan_test_from_bits(row[0]);
    EXPECT_EQ(portable_tan(x), tan_test_from_bits(row[1])) << x;
  }
}

TEST(PortableTan, WithinOneUlpOfTheLongDoubleValueAndMostlyCorrectlyRounded) {
  // The reference: x87 long double tan (glibc's tanl, 64-bit significand) rounded to double.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> mant(1, 2), expo(-30, 19), sign(-1, 1);
  double worst = 0;
  int exact = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = std::copysign(std::ldexp(mant(rng), static_cast<int>(expo(rng))), sign(rng));
    const double got = portable_tan(x), want = static_cast<double>(std::tan(static_cast<long double>(x)));
    worst = std::max(worst, tan_test_ulps(got, want));
    exact += got == want;
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(exact, n * 0.95);
}

TEST(PortableTan, FieldOfViewAnglesAreWithinOneUlp) {
  // Half fields of view, whole degrees 1 … 179, as radians(fov)/2 computes them.
  for (int deg = 1; deg < 180; ++deg) {
    const double x = deg * (std::numbers::pi / 180.0) / 2;
    EXPECT_LE(tan_test_ulps(portable_tan(x), static_cast<double>(std::tan(static_cast<long double>(x)))), 1.0) << deg;
  }
}

TEST(PortableTan, PublishedValuesIdentitiesAndSpecialCases) {
  const double pi = std::numbers::pi, inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(portable_tan(0.0), 0.0);
  EXPECT_TRUE(std::signbit(portable_tan(-0.0)));
  EXPECT_EQ(portable_tan(1e-300), 1e-300);  // tan t = t below 2^-27
  // fl(π/4) is π/4 − 3.06e-17, so tan fl(π/4) = 1 − 6.1e-17, nearer 1 − 2^-53 than 1.
  EXPECT_EQ(portable_tan(pi / 4), 1.0 - 0x1p-53);
  EXPECT_EQ(portable_tan(1.0), 1.5574077246549022305);  // published to 20 digits
  EXPECT_NEAR(portable_tan(pi / 3), std::sqrt(3.0), 4.5e-16);
  EXPECT_NEAR(portable_tan(pi / 6), 1 / std::sqrt(3.0), 1.2e-16);
  // tan(fl(π/2)) = 1/(π/2 − fl(π/2)) = 1/6.123233995736766e-17 (the odd branch: −1/tan of the rest).
  EXPECT_NEAR(portable_tan(pi / 2), 1.633123935319537e16, 2);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> arg(-100, 100);
  for (int i = 0; i < 10000; ++i) {
    const double x = arg(rng), t = portable_tan(x);
    EXPECT_EQ(portable_tan(-x), -t);
    // tan = sin/cos, relative to the size of tan (its condition number near a pole is large).
    EXPECT_NEAR(t, portable_sin(x) / portable_cos(x), 4e-16 * (1 + t * t)) << x;
  }
  EXPECT_TRUE(std::isnan(portable_tan(inf)));
  EXPECT_TRUE(std::isnan(portable_tan(-inf)));
  EXPECT_TRUE(std::isnan(portable_tan(std::numeric_limits<double>::quiet_NaN())));
}

TEST(PortableTan, BitForBitMuslsTanAtLargeArgumentsWhereGlibcRoundsOtherwise) {
  // {x, tan x} as Emscripten 3.1.6's musl computes them beyond the three-part reduction's limit
  // (2^20·π/2, but the first row), where the reduction uses the 1584-bit table of 2/π: the first
  // twelve rows arguments where glibc's tan gives other bits, the last four where both agree.
  constexpr std::uint64_t musl[][2] = {
      {0x41217da7a001a0caull, 0x3fcbf948deba6e18ull},  // 573139.81251242128
      {0xc2a650a0ca761739ull, 0x3ff7e47b9757d0adull},  // -12267775408907.611
      {0xc50629d06420e8e4ull, 0xbfe7010d8aa2fa50ull},  // -3.3492286493886872e+24
      {0x4b5a8e3f08e5da0dull, 0x3ff8dd4221cfaa8aull},  // 1.0174103547313064e+55
      {0xd20fd2c5ea1d40feull, 0xbfd9e4f85abd4cfcull},  // -1.9783103350360551e+87
      {0x58a0ff791f30de87ull, 0x3fe0e80c49bf4f50ull},  // 8.5728385658904545e+118
      {0x5f7503f73393d84eull, 0xc02d89e57e08c43full},  // 6.8791910025528992e+151
      {0xe5763bf1391918beull, 0xbfde4db738dfdf52ull},  // -5.7663093500110182e+180
      {0x6c54f9bdc58781e2ull, 0xbfeac5d040703682ull},  // 7.0613922423695311e+213
      {0xf30a07999dcb0000ull, 0xbfead8e74e88d358ull},  // -1.4218554048497685e+246
      {0xf969299c88297e60ull, 0xbfe3fe4a0379c7b2ull},  // -6.9694834731942931e+276
      {0x7fef53669894db49ull, 0x4002ae69dfc8a5a0ull},  // 1.7598171023222334e+308
      {0x41200406ca5304e9ull, 0x3fd6cf94aa7d10acull},  // 524803.39516463608
      {0xd01fe0dd93a9f35full, 0xbf99f3bda070f5a2ull},  // -9.2281608419483592e+77
      {0x68254c6ac91f3113ull, 0xbffeb363f8e59d84ull},  // 4.8586580828921705e+193
      {0x7fefa831b6fa543dull, 0x40118eabf3e82ee8ull},  // 1.778424593972373e+308
  };
  for (const auto& row : musl) {
    const double x = tan_test_from_bits(row[0]);
    EXPECT_EQ(portable_tan(x), tan_test_from_bits(row[1])) << x;
  }
}

TEST(PortableTan, HugeArgumentsAreOddAndSineOverCosine) {
  // Exponents 20 … 1023: the reduced argument is shared, so tan = sin/cos to the rounding of the
  // three (relative to 1 + tan², tan's condition number).
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> mant(1, 2), expo(20, 1024);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::ldexp(mant(rng), static_cast<int>(expo(rng))), t = portable_tan(x);
    EXPECT_EQ(portable_tan(-x), -t);
    EXPECT_NEAR(t, portable_sin(x) / portable_cos(x), 4e-16 * (1 + t * t)) << x;
  }
}

}  // namespace
}  // namespace softgfx
