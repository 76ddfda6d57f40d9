#include <softgfx/math/payne_hanek_reduction.h>
#include <softgfx/math/portable_trig.h>

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(PayneHanekReduction, AgreesWithTheThreePartReductionBelowItsLimit) {
  // Below 2^20·π/2 the Cody–Waite reduction (three parts of π/2, exact products n·pio2_k) is a
  // second method: both must find the same n mod 8 and the same x − n·π/2, to the accuracy of the
  // Cody–Waite round that stopped (the first keeps π/2 to 85 bits: an error up to |x|·2^-85).
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> mant(1, 2), expo(1, 20.6), sign(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::copysign(std::ldexp(mant(rng), static_cast<int>(expo(rng))), sign(rng));
    double a0, a1, b0, b1;
    const int na = reduce_pio2_large(x, a0, a1);
    const int nb = portable_trig_detail::reduce_pio2(x, b0, b1);
    ASSERT_EQ(na & 7, nb & 7) << x;
    EXPECT_LE(std::fabs((a0 - b0) + (a1 - b1)), 0x1p-84 * std::fabs(x)) << x;
  }
}

TEST(PayneHanekReduction, MultiplesOfHalfPiAndTheDoubleClosestToOne) {
  // fl(k·π/2) lies within an ulp of k·π/2 (the product's rounding plus k·(π − fl π)/2 < half an
  // ulp here), so the remainder is below an ulp of x and n ≡ k (mod 8).
  for (int k : {1048577, 3000001, 12345679}) {
    const double x = k * std::numbers::pi / 2;
    double y0, y1;
    const int n = reduce_pio2_large(x, y0, y1);
    EXPECT_EQ(n & 7, k & 7) << k;
    EXPECT_LE(std::fabs(y0), std::nextafter(x, 2 * x) - x) << k;
  }
  // The double nearest a multiple of π/2 (Muller, Elementary Functions, ch. 11, after Kahan and
  // McDonald): 6381956970095103·2^797, at 4.6871659242546277e-19 above it; only the 1584-bit
  // table resolves the 61 cancelled bits.  With n the remainder is (x − r)/(π/2) mod 8 = 5.
  const double worst = std::ldexp(6381956970095103.0, 797);
  double y0, y1;
  EXPECT_EQ(reduce_pio2_large(worst, y0, y1) & 7, 5);
  EXPECT_NEAR(y0, 4.6871659242546277e-19, 1e-34);
  EXPECT_EQ(reduce_pio2_large(-worst, y0, y1) & 7, 3);  // −5 mod 8
  EXPECT_NEAR(y0, -4.6871659242546277e-19, 1e-34);
  // cos(worst) = cos(5π/2 + r) = −sin r = −r to rounding.
  EXPECT_NEAR(portable_cos(worst), -4.6871659242546277e-19, 1e-34);
  EXPECT_EQ(portable_sin(worst), 1.0);
}

}  // namespace
}  // namespace softgfx
