#include <softgfx/math/portable_pow.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

double pow_test_from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
float pow_test_from_bits32(std::uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// Distance in units in the last place of b (double or float).
template <typename T> double pow_test_ulps(T a, T b) {
  if (a == b) return 0;
  const T ulp = std::nextafter(std::fabs(b), std::numeric_limits<T>::infinity()) - std::fabs(b);
  return static_cast<double>(std::fabs(a - b) / ulp);
}

TEST(PortablePow, BitForBitMuslsPowOnSpecularArgumentsWhereGlibcRoundsOtherwise) {
  // {x, y, x^y} as Emscripten 3.1.6's musl (the playground's C library) computes them: x in
  // [0, 1), y in [1, 128), a specular term's cosine and exponent.  The first rows are arguments
  // where glibc's pow (its FMA variant) gives another last bit, the last four where both agree.
  constexpr std::uint64_t musl[][3] = {
      {0x3fef41798e64fef1ull, 0x405b97c976228860ull, 0x3fb310d0f6f8ec08ull},  // 0.9767425328390954^110.37167123195968
      {0x3fd8c6329a17a016ull, 0x405b4b3a0c02e1baull, 0x3696d6c9ffd34d2eull},  // 0.38709702537608004^109.17541790276928
      {0x3fef8e7f9a763333ull, 0x404d9e517590a68cull, 0x3fdc0174974365baull},  // 0.98614483040146295^59.236860938673175
      {0x3fc9d8c16f6ecd54ull, 0x403264c05d17bf8dull, 0x3d475c30f0b86a98ull},  // 0.20192735615783397^18.393560236261283
      {0x3fdb0c480aa37090ull, 0x4053f240c7474d94ull, 0x39bd18c5953b522cull},  // 0.42262459792051121^79.785203761703372
      {0x3fda6c418e99e7a0ull, 0x4050c7da5b77138bull, 0x3a9425152f33f9a4ull},  // 0.41285742689034954^67.122702471051682
      {0x3f7b9a28881fbf80ull, 0x4054f5a014953f7dull, 0x1a23110d91c7912eull},  // 0.0067388137122036396^83.837895532369615
      {0x3fd753a57ca4eb1aull, 0x40533efcf164022full, 0x38edf25d0a589f40ull},  // 0.36448037311827053^76.984188411392765
      {0x3fe700f201b87310ull, 0x40585d72496efdd1ull, 0x3d0810ad511dc558ull},  // 0.71886539779697678^97.460100515737636
      {0x3feb738ab3123291ull, 0x404e72c6563c56b5ull, 0x3f171a055e16b38dull},  // 0.85785422301121816^60.896677760565048
      {0x3fe55ae3ceb9bc57ull, 0x4048eee498effd70ull, 0x3e1dec7319defb84ull},  // 0.66734495521621795^49.86635123937856
      {0x3fe954d383c0f31full, 0x40575036a6126ef2ull, 0x3df795f33ea256aeull},  // 0.79160476430078919^93.253335493089054
      {0x3fee7f0ea38cace7ull, 0x4059cb5aeb732226ull, 0x3f7c8e21c33cebcdull},  // 0.95300991004242241^103.17742429965492
  };
  for (const auto& row : musl) {
    const double x = pow_test_from_bits(row[0]), y = pow_test_from_bits(row[1]);
    EXPECT_EQ(portable_pow(x, y), pow_test_from_bits(row[2])) << x << "^" << y;
  }
  // The same for powf (the rasterizer's float shading); glibc's agrees on these.
  constexpr std::uint32_t musl_f[][3] = {
      {0x3f5b9c56u, 0x42739633u, 0x38b8d03du},  // 0.857854247^60.8966789
      {0x3f2ad71eu, 0x42477725u, 0x30ef6373u},  // 0.667344928^49.8663521
      {0x3f4aa69cu, 0x42ba81b5u, 0x2fbcaf94u},  // 0.791604757^93.253334
      {0x3f73f875u, 0x42ce5ad7u, 0x3be47105u},  // 0.953009903^103.177422
      {0x3eab70e3u, 0x41f1beb8u, 0x279de308u},  // 0.334845632^30.2181244
      {0x3eab9752u, 0x42e71315u, 0x00000000u},  // 0.335138857^115.53727
      {0x3ea32ac5u, 0x4212977fu, 0x2139e864u},  // 0.318685681^36.6479454
      {0x3f24ae3du, 0x41a79742u, 0x38cb2e31u},  // 0.643283665^20.9488564
      {0x3e6a5bf1u, 0x4222107fu, 0x145fa6c8u},  // 0.228866354^40.5161095
      {0x3f1f176au, 0x429659d3u, 0x25a9d761u},  // 0.62145102^75.1754379
      {0x3f22c822u, 0x42a78effu, 0x241ae06eu},  // 0.635866284^83.7792892
      {0x3f2fc65eu, 0x41a2782cu, 0x39fd394cu},  // 0.686620593^20.3086777
  };
  for (const auto& row : musl_f) {
    const float x = pow_test_from_bits32(row[0]), y = pow_test_from_bits32(row[1]);
    EXPECT_EQ(portable_powf(x, y), pow_test_from_bits32(row[2])) << x << "^" << y;
  }
}

TEST(PortablePow, WithinOneUlpOfTheLongDoubleValue) {
  // The reference: x87 long double pow (glibc's powl, 64-bit significand) rounded, the correctly
  // rounded value but within 2^-11 ulp of a rounding boundary.  pow's bound is 0.54 ulp, powf's
  // 0.82 ulp (of float), expf's below 0.51.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> unit(0, 1), shin(0, 200), mant(1, 2), expo(-100, 100), wide(-20, 20);
  double worst = 0, worst_f = 0;
  int exact = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    double x = unit(rng), y = shin(rng);
    if (i % 2) {
      x = std::ldexp(mant(rng), static_cast<int>(expo(rng)));
      y = wide(rng);
    }
    const double got = portable_pow(x, y);
    const double want = static_cast<double>(std::pow(static_cast<long double>(x), static_cast<long double>(y)));
    if (want == 0 || std::isinf(want) || std::fabs(want) < 0x1p-1022) continue;
    worst = std::max(worst, pow_test_ulps(got, want));
    exact += got == want;
    const float xf = static_cast<float>(x), yf = static_cast<float>(y);
    const float want_f = static_cast<float>(std::pow(static_cast<long double>(xf), static_cast<long double>(yf)));
    if (want_f != 0 && !std::isinf(want_f) && std::fabs(want_f) >= 0x1p-126f)
      worst_f = std::max(worst_f, pow_test_ulps(portable_powf(xf, yf), want_f));
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(exact, n / 2 * 0.99);
  EXPECT_LE(worst_f, 1.0);
  std::uniform_real_distribution<float> earg(-87, 88);
  double worst_e = 0;
  for (int i = 0; i < n; ++i) {
    const float x = earg(rng);
    worst_e = std::max(worst_e, pow_test_ulps(portable_expf(x), static_cast<float>(std::exp(static_cast<long double>(x)))));
  }
  EXPECT_LE(worst_e, 1.0);
}

TEST(PortablePow, IntegerPowersAreExactWhereRepresentable) {
  // x^n for small integers: the exact integer (pow's 0.54 ulp bound rounds to it).
  for (int x = -12; x <= 12; ++x)
    for (int k = 0; k <= 15; ++k) {
      double exact = 1;
      for (int j = 0; j < k; ++j) exact *= x;
      EXPECT_EQ(portable_pow(static_cast<double>(x), static_cast<double>(k)), exact) << x << "^" << k;
      if (std::fabs(exact) < 1 << 24) {
        EXPECT_EQ(portable_powf(static_cast<float>(x), static_cast<float>(k)), static_cast<float>(exact));
      }
    }
  EXPECT_EQ(portable_pow(2.0, -1074.0), 0x1p-1074);  // the least subnormal
  EXPECT_EQ(portable_pow(2.0, 1023.0), 0x1p1023);
  EXPECT_EQ(portable_pow(0.5, 3), 0.125);
  EXPECT_EQ(portable_pow(4, 0.5), 2.0);
  EXPECT_EQ(portable_powf(0.25f, 0.5f), 0.5f);
  EXPECT_EQ(portable_expf(0.0f), 1.0f);
  EXPECT_EQ(portable_expf(1.0f), 2.71828183f);  // e rounded to float
}

TEST(PortablePow, SpecialCasesAreCs) {
  // C's Annex F: the same values as the C library's pow for zeros, infinities, NaN, ±1, negative x.
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double v[] = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, -3.0, inf, -inf, 1e-310, -1e-310, 0x1p-66,
                      0x1p63, -0x1p63, 1075.0, -1075.0, 1023.5, 710.0, -745.5, 2.5, -7.0, 1e300};
  for (double x : v)
    for (double y : v) {
      const double got = portable_pow(x, y), want = std::pow(x, y);
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << x << "^" << y;
      } else {
        EXPECT_EQ(got, want) << x << "^" << y;
        EXPECT_EQ(std::signbit(got), std::signbit(want)) << x << "^" << y;
      }
      const float xf = static_cast<float>(x), yf = static_cast<float>(y);
      const float got_f = portable_powf(xf, yf), want_f = std::pow(xf, yf);
      if (std::isnan(want_f)) {
        EXPECT_TRUE(std::isnan(got_f)) << xf << "^" << yf;
      } else {
        EXPECT_EQ(got_f, want_f) << xf << "^" << yf;
        EXPECT_EQ(std::signbit(got_f), std::signbit(want_f)) << xf << "^" << yf;
      }
    }
  EXPECT_TRUE(std::isnan(portable_pow(-2, 0.5)));
  EXPECT_TRUE(std::isnan(portable_pow(nan, 2)));
  EXPECT_EQ(portable_pow(nan, 0), 1.0);
  EXPECT_EQ(portable_pow(1, nan), 1.0);
  EXPECT_TRUE(std::isnan(portable_powf(-2.0f, 0.5f)));
  EXPECT_EQ(portable_expf(-std::numeric_limits<float>::infinity()), 0.0f);
  EXPECT_EQ(portable_expf(89.0f), std::numeric_limits<float>::infinity());
  EXPECT_EQ(portable_expf(-105.0f), 0.0f);
  EXPECT_TRUE(std::isnan(portable_expf(std::numeric_limits<float>::quiet_NaN())));
}

TEST(PortablePow, Exp2fTableIsEveryFourthEntryOfExpsTable) {
  // 2^(i/32) rounded to double, as bits less i·2^47 (musl's __exp2f_data.tab): the table of
  // portable_exp.h at i/128 = 4i/128.
  for (std::uint64_t i = 0; i < 32; ++i) {
    const double s = pow_test_from_bits(portable_pow_detail::exp2f_table(i) + (i << 47));
    EXPECT_EQ(s, static_cast<double>(std::exp2(static_cast<long double>(i) / 32))) << i;
  }
}

}  // namespace
}  // namespace softgfx
