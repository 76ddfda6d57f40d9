#include <softgfx/math/portable_atan2.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// Distance in units in the last place between two finite doubles of one sign.
double ulps_apart(double a, double b) {
  if (a == b) return 0;
  return std::fabs(a - b) / (std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b));
}

TEST(PortableAtan2, WithinOneUlpOfTheCLibraryOverManyMagnitudes) {
  // fdlibm's bound is below 1 ulp and the C library's is about as tight, so the two differ by at
  // most 1 ulp; arguments from 2^-70 to 2^70 in all four quadrants, and near the reduction
  // boundaries of atan (|y/x| = 7/16, 11/16, 19/16, 39/16).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(1, 2), expo(-70, 70), sign(-1, 1);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double y = std::copysign(std::ldexp(mant(rng), static_cast<int>(expo(rng))), sign(rng));
    const double x = std::copysign(std::ldexp(mant(rng), static_cast<int>(expo(rng) / 8)), sign(rng));
    worst = std::max(worst, ulps_apart(portable_atan2(y, x), std::atan2(y, x)));
  }
  for (double c : {7.0 / 16, 11.0 / 16, 19.0 / 16, 39.0 / 16, 1.0, 0.5, 1.5})
    for (int k = -50; k <= 50; ++k) {
      const double y = c + k * 1e-15;
      worst = std::max(worst, ulps_apart(portable_atan2(y, 1.0), std::atan2(y, 1.0)));
      worst = std::max(worst, ulps_apart(portable_atan2(y, 3.0), std::atan2(y, 3.0)));
    }
  EXPECT_LE(worst, 1.0);
}

TEST(PortableAtan2, QuadrantsByHand) {
  const double pi = std::numbers::pi;
  EXPECT_NEAR(portable_atan2(1, 1), pi / 4, 1e-16);
  EXPECT_NEAR(portable_atan2(1, -1), 3 * pi / 4, 4e-16);
  EXPECT_NEAR(portable_atan2(-1, -1), -3 * pi / 4, 4e-16);
  EXPECT_NEAR(portable_atan2(-1, 1), -pi / 4, 1e-16);
  EXPECT_NEAR(portable_atan2(std::sqrt(3.0), 1), pi / 3, 3e-16);  // tan 60° = √3
  EXPECT_NEAR(portable_atan2(1, std::sqrt(3.0)), pi / 6, 2e-16);
  EXPECT_EQ(portable_atan2(1e-300, 1), 1e-300);                   // atan t = t for tiny t
  EXPECT_EQ(portable_atan2(1e300, 1e-300), pi / 2);               // |y/x| > 2^60
}

TEST(PortableAtan2, SpecialCasesAreCs) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (double y : {0.0, -0.0, 1.0, -1.0, inf, -inf})
    for (double x : {0.0, -0.0, 2.0, -2.0, inf, -inf}) {
      const double got = portable_atan2(y, x), want = std::atan2(y, x);
      EXPECT_EQ(got, want) << y << " " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << " " << x;
    }
  EXPECT_TRUE(std::isnan(portable_atan2(nan, 1)));
  EXPECT_TRUE(std::isnan(portable_atan2(1, nan)));
}

}  // namespace
}  // namespace softgfx
