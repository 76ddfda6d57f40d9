#include <softgfx/math/portable_inverse_trig.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

double inverse_trig_test_from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// Distance in units in the last place of b.
double inverse_trig_test_ulps(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

// {x, f(x)} as Emscripten 3.1.6's musl (the playground's C library) computes them; in each table
// the first twelve rows are arguments where glibc gives another last bit, the last four where both
// agree.
constexpr std::uint64_t kMuslAcos[][2] = {
      {0x3fcf176a0c16e910ull, 0x3ff5350084bde472ull},  // 0.24290204611117661
      {0x3fd7e32ed1909e20ull, 0x3ff30342d029acc8ull},  // 0.37324114289592281
      {0xbfe4131ceeb3031cull, 0x4001fdc9e6608910ull},  // -0.62733313198995999
      {0xbfc192dc24a5e678ull, 0x3ffb561f01834a64ull},  // -0.13729430951552835
      {0x3fbe69c0e03b1da0ull, 0x3ff73a385e50aaaeull},  // 0.11880116915118899
      {0x3fd20dbf3f0108c4ull, 0x3ff48ea51b74700eull},  // 0.28208905365694315
      {0xbfd3aacf6a828030ull, 0x3ffe21632b56c712ull},  // -0.30730042840332583
      {0x3fd615864b4a6390ull, 0x3ff37eeef71e1896ull},  // 0.34506375649066801
      {0xbfe3a56d500c08caull, 0x4001dad0bb9596daull},  // -0.61394372591191737
      {0xbfea20fd2e19e6a2ull, 0x400435964e537600ull},  // -0.81652697567115617
      {0x3fdf9e39cb7d27a0ull, 0x3ff0dd7d8ebaa2ceull},  // 0.49403233406030189
      {0x3fb36dcebe60e710ull, 0x3ff7ead1cfe3f574ull},  // 0.075894280890590915
      {0x3fe6e71566246522ull, 0x3fe8bdb69a899c73ull},  // 0.71570844602243633
      {0xbfad0db6084b2b00ull, 0x3ffa0a88ff2fbdc8ull},  // -0.05674523211708582
      {0x3fd56b8f3ae6f15cull, 0x3ff3ac1d5b15968cull},  // 0.3346899104324359
      {0xbfcd7f6c752a5f00ull, 0x3ffcda788dbf531full},  // -0.23045116158458967
};
constexpr std::uint64_t kMuslAsin[][2] = {
      {0xbfe15a40f023144aull, 0xbfe2571b91c75c82ull},  // -0.54226729299319598
      {0xbfdce286625cf0ecull, 0xbfddf7d1d75996dcull},  // -0.45132598500982968
      {0xbfea027317c1d54aull, 0xbfee5db96cd5d698ull},  // -0.81279902114935365
      {0xbfe2d8ac06ac2760ull, 0xbfe426fa4badfab2ull},  // -0.58894921591966565
      {0xbfe3a56d500c08caull, 0xbfe5274c45ce013aull},  // -0.61394372591191737
      {0x3fed48928183a3d6ull, 0x3ff27e110c5766a2ull},  // 0.91510892196412885
      {0x3fec7cef8bf4a63eull, 0x3ff190fb37317604ull},  // 0.89025094351854483
      {0x3fe8119b92a17edaull, 0x3feb3dfe8218fe80ull},  // 0.75214937819324779
      {0x3fe80c6bdd1d3324ull, 0x3feb3620db163feaull},  // 0.75151627718296199
      {0xbfe17c0a7bcbce9cull, 0xbfe27f6285f3ddceull},  // -0.54639171770982697
      {0x3fe9b293fe099852ull, 0x3fedd62cbd92ba5eull},  // 0.80304908386893659
      {0x3fe005e268f3a660ull, 0x3fe0c81e16b73e74ull},  // 0.50071831224813579
      {0x3fe6e71566246522ull, 0x3fe986400dfebdbdull},  // 0.71570844602243633
      {0xbfad0db6084b2b00ull, 0xbfad11b55d7215f4ull},  // -0.05674523211708582
      {0x3fd56b8f3ae6f15cull, 0x3fd5d777e4ba5a32ull},  // 0.3346899104324359
      {0xbfcd7f6c752a5f00ull, 0xbfcdc3e9cbd93035ull},  // -0.23045116158458967
};
constexpr std::uint64_t kMuslAtan[][2] = {
      {0x40137db13958f638ull, 0x3ff5e4e643a9df38ull},  // 4.8727463684604615
      {0x4010ff61644fac9aull, 0x3ff56f4dea5f5a10ull},  // 4.2493949578885353
      {0xc000590f198c1b98ull, 0xbff1d9e513d8f5c6ull},  // -2.0434858318216804
      {0xc00ce286625cf0ecull, 0xbff4cf49944f0330ull},  // -3.6106078800786374
      {0xc00bad2c1dc7ffdcull, 0xbff4a16dd939f0a2ull},  // -3.4595568014774312
      {0xc00d8eb5358d1350ull, 0xbff4e74d29d0caf8ull},  // -3.6946815665891464
      {0x4009b5a933258f2cull, 0x3ff44e56c756cab4ull},  // 3.2137016292416742
      {0xc016eafd53cf69b0ull, 0xbff65e365abf639aull},  // -5.7294819922775986
      {0x400ec892c3a63b10ull, 0x3ff5108d601233ecull},  // 3.8479361806015575
      {0x4006f2f12ae41340ull, 0x3ff3c413544b8556ull},  // 2.8686240530827547
      {0x3ff46fd86fb44810ull, 0x3fed02a10b19dcbcull},  // 1.2773060191580079
      {0xbfe7346e152d2b50ull, 0xbfe413b702de5490ull},  // -0.72515014778159959
      {0x4016e71566246522ull, 0x3ff65dc009a34293ull},  // 5.7256675681794906
      {0xbfdd0db6084b2b00ull, 0xbfdb45f04f84715full},  // -0.45396185693668656
      {0x40056b8f3ae6f15cull, 0x3ff369eb03a1b1feull},  // 2.6775192834594872
      {0xbffd7f6c752a5f00ull, 0xbff12e4470448b83ull},  // -1.8436092926767174
};

TEST(PortableInverseTrig, BitForBitMuslsOnArgumentsWhereGlibcRoundsOtherwise) {
  for (const auto& row : kMuslAcos) {
    const double x = inverse_trig_test_from_bits(row[0]);
    EXPECT_EQ(portable_acos(x), inverse_trig_test_from_bits(row[1])) << x;
  }
  for (const auto& row : kMuslAsin) {
    const double x = inverse_trig_test_from_bits(row[0]);
    EXPECT_EQ(portable_asin(x), inverse_trig_test_from_bits(row[1])) << x;
  }
  for (const auto& row : kMuslAtan) {
    const double x = inverse_trig_test_from_bits(row[0]);
    EXPECT_EQ(portable_atan(x), inverse_trig_test_from_bits(row[1])) << x;
  }
}

TEST(PortableInverseTrig, WithinOneUlpOfTheLongDoubleValues) {
  // The reference: x87 long double asin, acos, atan (glibc's, 64-bit significand) rounded to
  // double.  Arguments uniform on [−1, 1], near 0 (2^-60 … 1), and near ±1 (1 − 2^-50 … 1), where
  // the reduction through √((1 − |x|)/2) is used.
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> unit(-1, 1), expo(-60, 0);
  double worst = 0;
  int exact = 0, n = 0;
  auto check = [&](double x) {
    const long double lx = x;
    const double a = portable_acos(x), s = portable_asin(x);
    const double ra = static_cast<double>(std::acos(lx)), rs = static_cast<double>(std::asin(lx));
    worst = std::max({worst, inverse_trig_test_ulps(a, ra), inverse_trig_test_ulps(s, rs)});
    exact += (a == ra) + (s == rs);
    n += 2;
  };
  for (int i = 0; i < 100000; ++i) {
    const double u = unit(rng), e = expo(rng);
    check(u);
    check(std::ldexp(u, static_cast<int>(e)));
    check(std::copysign(1 - std::ldexp(std::fabs(u), static_cast<int>(e * 50 / 60)), u));
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(exact, n * 0.9);
  std::uniform_real_distribution<double> mant(1, 2), big(-40, 70);
  worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = std::copysign(std::ldexp(mant(rng), static_cast<int>(big(rng))), unit(rng));
    worst = std::max(worst, inverse_trig_test_ulps(portable_atan(x), static_cast<double>(std::atan(static_cast<long double>(x)))));
  }
  EXPECT_LE(worst, 1.0);
}

TEST(PortableInverseTrig, PublishedValuesIdentitiesAndSpecialCases) {
  const double pi = std::numbers::pi, nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(portable_acos(1.0), 0.0);
  EXPECT_EQ(portable_acos(-1.0), pi);
  EXPECT_EQ(portable_acos(0.0), pi / 2);
  EXPECT_EQ(portable_asin(1.0), pi / 2);
  EXPECT_EQ(portable_asin(-1.0), -pi / 2);
  EXPECT_TRUE(std::signbit(portable_asin(-0.0)));
  EXPECT_EQ(portable_asin(1e-300), 1e-300);  // asin t = t for tiny t
  EXPECT_NEAR(portable_acos(0.5), pi / 3, 2.3e-16);
  EXPECT_NEAR(portable_acos(-0.5), 2 * pi / 3, 4.5e-16);
  EXPECT_NEAR(portable_asin(0.5), pi / 6, 1.2e-16);
  EXPECT_NEAR(portable_acos(std::numbers::sqrt2 / 2), pi / 4, 1.2e-16);
  EXPECT_NEAR(portable_atan(1.0), pi / 4, 1.2e-16);
  EXPECT_NEAR(portable_atan(std::sqrt(3.0)), pi / 3, 2.3e-16);
  // acos 0.1, asin 0.9 (published to 20 digits).
  EXPECT_EQ(portable_acos(0.1), 1.4706289056333368229);
  EXPECT_EQ(portable_asin(0.9), 1.1197695149986341867);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 10000; ++i) {
    const double x = unit(rng);
    EXPECT_EQ(portable_asin(-x), -portable_asin(x));
    EXPECT_NEAR(portable_acos(x) + portable_asin(x), pi / 2, 4.5e-16);  // acos + asin = π/2
    EXPECT_NEAR(portable_acos(-x), pi - portable_acos(x), 9e-16);
  }
  EXPECT_TRUE(std::isnan(portable_acos(1.0 + 1e-15)));
  EXPECT_TRUE(std::isnan(portable_asin(-2.0)));
  EXPECT_TRUE(std::isnan(portable_acos(nan)));
  EXPECT_TRUE(std::isnan(portable_asin(nan)));
}

}  // namespace
}  // namespace softgfx
