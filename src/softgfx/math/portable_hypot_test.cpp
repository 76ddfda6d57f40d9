#include <softgfx/math/portable_hypot.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// √(x² + y²) in x87 long double (64-bit significand, exponents far beyond double's, so nothing
// overflows or underflows): within about 2^-11 ulp of the exact value; a second method, without
// the exact squares.
long double hypot_reference(double x, double y) {
  const long double lx = x, ly = y;
  return std::sqrt(lx * lx + ly * ly);
}

// |h − r| in units in the last place of the double nearest r (the larger one at a power of two).
double hypot_error_ulps(double h, long double r) {
  const double rd = static_cast<double>(r);
  const double ulp = std::nextafter(rd, std::numeric_limits<double>::infinity()) - rd;
  return static_cast<double>(std::fabs(static_cast<long double>(h) - r) / ulp);
}

TEST(PortableHypot, ErrorBelowOneUlpOverTheWholeRange) {
  // Magnitudes from the subnormals to near DBL_MAX, of one size or far apart, both signs: the
  // two roundings of the sum of the exact squares and the one of sqrt stay below 1 ulp (fdlibm's
  // and musl's bound; 0.94 ulp is the worst seen), and the result is correctly rounded almost
  // always.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mant(1, 2), expo(-1070, 1020), near(-30, 30), sign(-1, 1);
  double worst = 0;
  int exact = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double e = expo(rng), f = i % 2 ? e + near(rng) : expo(rng);
    const double x = std::copysign(std::ldexp(mant(rng), static_cast<int>(e)), sign(rng));
    const double y = std::copysign(std::ldexp(mant(rng), static_cast<int>(std::clamp(f, -1070.0, 1020.0))), sign(rng));
    const double h = portable_hypot(x, y);
    const long double r = hypot_reference(x, y);
    worst = std::max(worst, hypot_error_ulps(h, r));
    exact += h == static_cast<double>(r);
  }
  EXPECT_LT(worst, 1.0);
  EXPECT_GT(exact, n * 0.9);
}

TEST(PortableHypot, PythagoreanTriplesAreExact) {
  // When √(x² + y²) is a double, a result within 1 ulp that is correctly rounded is that double.
  EXPECT_EQ(portable_hypot(3, 4), 5);
  EXPECT_EQ(portable_hypot(-5, 12), 13);
  EXPECT_EQ(portable_hypot(20, -21), 29);
  EXPECT_EQ(portable_hypot(65, 72), 97);
  EXPECT_EQ(portable_hypot(0x3p900, 0x4p900), 0x5p900);  // x² alone would overflow
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(portable_hypot(3 * tiny, 4 * tiny), 5 * tiny);  // x² alone would underflow to 0
  EXPECT_EQ(portable_hypot(0x1p-600, 0x1p-600), std::numbers::sqrt2 * 0x1p-600);
  EXPECT_EQ(portable_hypot(7, 0), 7);
  EXPECT_EQ(portable_hypot(1e200, 1e-200), 1e200);  // y²/x² far below an ulp
}

TEST(PortableHypot, SymmetricInItsArgumentsAndTheirSigns) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> v(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double x = v(rng), y = v(rng), h = portable_hypot(x, y);
    EXPECT_EQ(portable_hypot(y, x), h);
    EXPECT_EQ(portable_hypot(-x, y), h);
    EXPECT_EQ(portable_hypot(-y, -x), h);
  }
}

TEST(PortableHypot, SpecialCasesAreCs) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(portable_hypot(inf, nan), inf);  // C: an infinity wins over NaN
  EXPECT_EQ(portable_hypot(nan, -inf), inf);
  EXPECT_EQ(portable_hypot(-inf, 2), inf);
  EXPECT_TRUE(std::isnan(portable_hypot(nan, 2)));
  EXPECT_TRUE(std::isnan(portable_hypot(3, nan)));
  EXPECT_EQ(portable_hypot(0.0, -0.0), 0.0);
  EXPECT_FALSE(std::signbit(portable_hypot(-0.0, -0.0)));
  EXPECT_EQ(portable_hypot(std::numeric_limits<double>::max(), std::numeric_limits<double>::max()), inf);
}

}  // namespace
}  // namespace softgfx
