#include <softgfx/math/portable_trig.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// sin and cos in x87 long double (64-bit significand, glibc's sinl/cosl, which reduce by π/2 with
// 128 bits of π), rounded to double: the correctly rounded value but for arguments within
// 2^-11 ulp of a rounding boundary, a second method independent of fdlibm's.
double trig_reference_sin(double x) { return static_cast<double>(std::sin(static_cast<long double>(x))); }
double trig_reference_cos(double x) { return static_cast<double>(std::cos(static_cast<long double>(x))); }

// Distance in units in the last place of b.
double trig_ulps(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

TEST(PortableTrig, WithinOneUlpOfTheLongDoubleValueAndMostlyCorrectlyRounded) {
  // Arguments from 2^-30 to 2^19 in both signs, fdlibm's bound is below 1 ulp; it is correctly
  // rounded for all but a few per cent.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(1, 2), expo(-30, 19), sign(-1, 1);
  double worst = 0;
  int exact = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = std::copysign(std::ldexp(mant(rng), static_cast<int>(expo(rng))), sign(rng));
    const double s = portable_sin(x), c = portable_cos(x), rs = trig_reference_sin(x), rc = trig_reference_cos(x);
    // (Relative also near a zero of sin or cos: the reduction keeps 85 to 151 bits of x − nπ/2.)
    worst = std::max({worst, trig_ulps(s, rs), trig_ulps(c, rc)});
    exact += (s == rs) + (c == rc);
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(exact, 2 * n * 0.95);
}

TEST(PortableTrig, TessellationAnglesAreWithinOneUlp) {
  // The angles a UV sphere uses, π·i/R and 2π·j/S, for every ring and segment count to 256.
  for (int n = 2; n <= 256; ++n)
    for (int i = 0; i <= n; ++i) {
      const double a = std::numbers::pi * i / n, b = 2 * std::numbers::pi * i / n;
      for (double x : {a, b}) {
        EXPECT_LE(trig_ulps(portable_sin(x), trig_reference_sin(x)), 1.0) << x;
        EXPECT_LE(trig_ulps(portable_cos(x), trig_reference_cos(x)), 1.0) << x;
      }
    }
}

TEST(PortableTrig, PublishedValuesAndIdentities) {
  const double pi = std::numbers::pi;
  EXPECT_EQ(portable_sin(0.0), 0.0);
  EXPECT_TRUE(std::signbit(portable_sin(-0.0)));
  EXPECT_EQ(portable_cos(0.0), 1.0);
  EXPECT_EQ(portable_sin(1e-300), 1e-300);  // sin t = t below 2^-27
  EXPECT_NEAR(portable_sin(pi / 6), 0.5, 1e-16);
  EXPECT_NEAR(portable_cos(pi / 3), 0.5, 2e-16);
  EXPECT_NEAR(portable_sin(pi / 4), std::numbers::sqrt2 / 2, 1.2e-16);
  // sin(π as a double) = π − fl(π) = 1.2246467991473532e-16 (the tail of π), to its own precision.
  EXPECT_NEAR(portable_sin(pi), 1.2246467991473532e-16, 1e-31);
  EXPECT_EQ(portable_cos(pi), -1.0);
  EXPECT_NEAR(portable_cos(pi / 2), 6.123233995736766e-17, 1e-32);  // (π − fl(π))/2
  // sin 1 and cos 1 (published to 20 digits), sin 10^5 near a large reduction.
  EXPECT_EQ(portable_sin(1.0), 0.84147098480789650665);
  EXPECT_EQ(portable_cos(1.0), 0.54030230586813971740);
  EXPECT_NEAR(portable_sin(100000.0), 0.035748797972016509, 1e-17);
  // Odd and even functions exactly; sin² + cos² = 1 to rounding.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> arg(-100, 100);
  for (int i = 0; i < 10000; ++i) {
    const double x = arg(rng), s = portable_sin(x), c = portable_cos(x);
    EXPECT_EQ(portable_sin(-x), -s);
    EXPECT_EQ(portable_cos(-x), c);
    EXPECT_NEAR(s * s + c * c, 1.0, 4e-16);
  }
}

TEST(PortableTrig, SpecialCasesAreCs) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(portable_sin(inf)));
  EXPECT_TRUE(std::isnan(portable_cos(-inf)));
  EXPECT_TRUE(std::isnan(portable_sin(std::numeric_limits<double>::quiet_NaN())));
  // The largest doubles reduce too.
  EXPECT_TRUE(std::isfinite(portable_sin(std::numeric_limits<double>::max())));
  EXPECT_EQ(portable_cos(-std::numeric_limits<double>::max()), portable_cos(std::numeric_limits<double>::max()));
}

TEST(PortableTrig, HugeArgumentsStayOnTheUnitCircle) {
  // Exponents 20 … 1023, both signs: the reduction by the 1584-bit table of 2/π leaves a remainder
  // good to about 2^-100, so sin² + cos² = 1 to the kernels' rounding, sin odd and cos even.
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> mant(1, 2), expo(20, 1024);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::ldexp(mant(rng), static_cast<int>(expo(rng))), s = portable_sin(x), c = portable_cos(x);
    EXPECT_NEAR(s * s + c * c, 1.0, 4.5e-16) << x;
    EXPECT_EQ(portable_sin(-x), -s);
    EXPECT_EQ(portable_cos(-x), c);
  }
}

}  // namespace
}  // namespace softgfx
