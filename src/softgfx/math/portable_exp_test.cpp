#include <softgfx/math/portable_exp.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// Distance in units in the last place of b (the ulp of a subnormal is 2^-1074).
double exp_test_ulps(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

// The reference: the same function in x87 long double (64-bit significand) rounded to double, the
// correctly rounded value but within 2^-11 ulp of a rounding boundary.
template <typename F, typename G>
void expect_within_ulps(const char* name, F portable, G reference, double lo, double hi, int n, double max_ulps,
                        double exact_share) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> arg(lo, hi);
  double worst = 0;
  int exact = 0;
  for (int i = 0; i < n; ++i) {
    const double x = arg(rng), got = portable(x), want = static_cast<double>(reference(static_cast<long double>(x)));
    worst = std::max(worst, exp_test_ulps(got, want));
    exact += got == want;
  }
  EXPECT_LE(worst, max_ulps) << name << " " << lo << " .. " << hi;
  EXPECT_GE(exact, n * exact_share) << name << " " << lo << " .. " << hi;
}

TEST(PortableExp, ExpWithinOneUlpOfLongDoubleAndAlmostAlwaysCorrectlyRounded) {
  auto e = [](long double x) { return std::exp(x); };
  expect_within_ulps("exp", portable_exp, e, -1, 1, 100000, 1.0, 0.999);
  expect_within_ulps("exp", portable_exp, e, -40, 40, 100000, 1.0, 0.999);
  expect_within_ulps("exp", portable_exp, e, -708, 709.7, 100000, 1.0, 0.999);
  expect_within_ulps("exp", portable_exp, e, -745, -708, 20000, 1.0, 0.99);  // subnormal results
}

TEST(PortableExp, Expm1SinhCoshWithinOneUlpOfLongDouble) {
  auto em1 = [](long double x) { return std::expm1(x); };
  auto sh = [](long double x) { return std::sinh(x); };
  auto ch = [](long double x) { return std::cosh(x); };
  for (auto [lo, hi] : {std::pair{-0.01, 0.01}, {-1.0, 1.0}, {-30.0, 30.0}, {-700.0, 700.0}}) {
    // fdlibm's bounds (glibc's algorithms): expm1 and cosh below 1 ulp, sinh below 2 ulp (its
    // h·(2t − t²/(t + 1)) near 0); correctly rounded for at least 90, 84 and 70 % of arguments.
    expect_within_ulps("expm1", portable_expm1, em1, lo, hi, 50000, 1.0, 0.90);
    expect_within_ulps("sinh", portable_sinh, sh, lo, hi, 50000, 2.0, 0.70);
    expect_within_ulps("cosh", portable_cosh, ch, lo, hi, 50000, 1.0, 0.84);
  }
  // The tanh-sinh nodes' arguments: k·h for h = 1/2^m, and π/2·sinh of them.
  for (int m = 1; m <= 6; ++m)
    for (int k = -200; k <= 200; ++k) {
      const double t = std::ldexp(k, -m);
      if (std::fabs(t) > 3.2) continue;
      const double s = std::numbers::pi / 2 * portable_sinh(t);
      EXPECT_LE(exp_test_ulps(portable_sinh(t), static_cast<double>(std::sinh(static_cast<long double>(t)))), 2.0) << t;
      EXPECT_LE(exp_test_ulps(portable_cosh(t), static_cast<double>(std::cosh(static_cast<long double>(t)))), 1.0) << t;
      EXPECT_LE(exp_test_ulps(portable_cosh(s), static_cast<double>(std::cosh(static_cast<long double>(s)))), 1.0) << s;
      EXPECT_LE(exp_test_ulps(portable_exp(-2 * s), static_cast<double>(std::exp(-2 * static_cast<long double>(s)))), 1.0) << s;
    }
}

TEST(PortableExp, TableIsTwoToTheIOver128) {
  // s_i·(1 + tail_i) = 2^(i/128): s_i the double nearest exp2l(i/128), tail_i the rest to the
  // precision long double leaves (2^-64 relative, 2^-11 of tail's own magnitude).
  for (int i = 0; i < 128; ++i) {
    const std::uint64_t sbits = portable_exp_detail::kExpTable[2 * i + 1] + (static_cast<std::uint64_t>(i) << 45);
    double s, tail;
    std::memcpy(&s, &sbits, sizeof s);
    std::memcpy(&tail, &portable_exp_detail::kExpTable[2 * i], sizeof tail);
    const long double v = std::exp2(static_cast<long double>(i) / 128);
    EXPECT_EQ(s, static_cast<double>(v)) << i;
    EXPECT_NEAR(static_cast<double>((v - s) / s), tail, 0x1p-62) << i;
  }
}

TEST(PortableExp, PublishedValuesIdentitiesAndSpecialCases) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(portable_exp(0.0), 1.0);
  EXPECT_EQ(portable_exp(1.0), std::numbers::e);             // e, correctly rounded
  EXPECT_EQ(portable_exp(std::numbers::ln2), 2.0);           // ln 2 as a double: e^x = 2 to rounding
  EXPECT_EQ(portable_exp(-inf), 0.0);
  EXPECT_EQ(portable_exp(inf), inf);
  EXPECT_EQ(portable_exp(710.0), inf);                       // beyond ln(DBL_MAX) = 709.78
  EXPECT_EQ(portable_exp(-746.0), 0.0);                      // below ln(2^-1075)
  EXPECT_EQ(portable_exp(-1074 * std::numbers::ln2), 0x1p-1074);  // the least subnormal
  EXPECT_TRUE(std::isnan(portable_exp(nan)));
  EXPECT_EQ(portable_expm1(1e-300), 1e-300);                 // e^x − 1 = x for tiny x
  EXPECT_EQ(portable_expm1(-100.0), -1.0);
  EXPECT_EQ(portable_expm1(inf), inf);
  EXPECT_EQ(portable_expm1(-inf), -1.0);
  EXPECT_EQ(portable_cosh(0.0), 1.0);
  EXPECT_EQ(portable_sinh(-0.0), 0.0);
  EXPECT_TRUE(std::signbit(portable_sinh(-0.0)));
  EXPECT_EQ(portable_cosh(-inf), inf);
  EXPECT_EQ(portable_sinh(-inf), -inf);
  EXPECT_LE(exp_test_ulps(portable_cosh(710.0), static_cast<double>(std::cosh(710.0L))), 1.0);  // e^710/2 < DBL_MAX
  EXPECT_EQ(portable_sinh(711.0), inf);                      // e^711/2 > DBL_MAX
  EXPECT_EQ(portable_cosh(-711.0), inf);
  // sinh 1 and cosh 1 (published: (e − 1/e)/2, (e + 1/e)/2 to 20 digits).
  EXPECT_NEAR(portable_sinh(1.0), 1.1752011936438014569, 2.3e-16);
  EXPECT_NEAR(portable_cosh(1.0), 1.5430806348152437785, 2.3e-16);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> arg(-20, 20);
  for (int i = 0; i < 10000; ++i) {
    const double x = arg(rng), a = std::fabs(x);
    EXPECT_EQ(portable_sinh(-x), -portable_sinh(x));
    EXPECT_EQ(portable_cosh(-x), portable_cosh(x));
    // e^x·e^-x = 1, cosh + sinh = e^x (x ≥ 0: no cancellation), to a few roundings.
    EXPECT_NEAR(portable_exp(x) * portable_exp(-x), 1.0, 4.5e-16);
    EXPECT_NEAR((portable_cosh(a) + portable_sinh(a)) / portable_exp(a), 1.0, 8.9e-16);
  }
}

}  // namespace
}  // namespace softgfx
