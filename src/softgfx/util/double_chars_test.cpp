// The portable conversions against the standard library's own, character for character.
#include <softgfx/util/double_chars.h>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace softgfx {
namespace {

#if defined(__cpp_lib_to_chars)
std::string std_shortest(double v) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string portable_shortest(double v) {
  char buf[400];
  const auto r = portable_double_to_chars(buf, buf + sizeof buf, v);
  EXPECT_EQ(r.ec, std::errc{});
  return std::string(buf, r.ptr);
}
std::string std_fixed(double v, int d) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, d);
  return std::string(buf, r.ptr);
}
std::string portable_fixed(double v, int d) {
  char buf[400];
  const auto r = portable_double_to_chars_fixed(buf, buf + sizeof buf, v, d);
  return std::string(buf, r.ptr);
}

std::vector<double> sample_values() {
  std::vector<double> v = {0.0, -0.0, 1, -1, 0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, 100, 1e15, 1e16, 1e17, 1e21, 1e22,
                           1e23, 123456789012345680000.0, 9007199254740992.0, 9007199254740993.0, 5e-324, 1e-320,
                           2.2250738585072014e-308, 1.7976931348623157e308, 6.123233995736766e-17, 1e-5, 1e-4,
                           0.001, 12345.678, 1.5, 299792458, std::ldexp(1.0, 70), std::ldexp(1.0, 1000),
                           std::ldexp(1.0, -1000), 4.35, 0.07, 1e100, 1.2e-7};
  for (int e = -30; e <= 30; ++e) v.push_back(std::pow(10.0, e));
  for (int e = -1074; e <= 1023; e += 7) v.push_back(std::ldexp(1.0, e));  // powers of two: asymmetric intervals
  std::mt19937_64 rng(20261224);
  for (int i = 0; i < 8000; ++i) {
    double d = std::bit_cast<double>(rng());
    if (std::isfinite(d)) v.push_back(d);
  }
  std::uniform_real_distribution<double> unit(-1000, 1000);
  for (int i = 0; i < 5000; ++i) v.push_back(unit(rng));
  std::uniform_int_distribution<std::int64_t> ints(-(std::int64_t{1} << 60), std::int64_t{1} << 60);
  for (int i = 0; i < 3000; ++i) v.push_back(static_cast<double>(ints(rng)));
  for (int i = 0; i < 3000; ++i) v.push_back(static_cast<double>(ints(rng) % 100000) / 1000);
  return v;
}

TEST(DoubleChars, PortableShortestEqualsStdToChars) {
  for (double v : sample_values()) ASSERT_EQ(portable_shortest(v), std_shortest(v)) << std::bit_cast<std::uint64_t>(v);
  EXPECT_EQ(portable_shortest(std::numeric_limits<double>::infinity()), std_shortest(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(portable_shortest(-std::numeric_limits<double>::infinity()), std_shortest(-std::numeric_limits<double>::infinity()));
  EXPECT_EQ(portable_shortest(std::nan("")), std_shortest(std::nan("")));
}

TEST(DoubleChars, PortableFixedEqualsStdToChars) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1e6, 1e6);
  const std::vector<double> special = {0.0, -0.0, 0.5, 1.5, 2.5, 0.125, 1e-20, -1e-20, 6.123233995736766e-17, 1e300};
  for (double v : special)
    for (int d = 0; d <= 15; ++d) ASSERT_EQ(portable_fixed(v, d), std_fixed(v, d)) << v << " " << d;
  for (int i = 0; i < 20000; ++i) {
    const double v = unit(rng);
    const int d = static_cast<int>(rng() % 16);
    ASSERT_EQ(portable_fixed(v, d), std_fixed(v, d)) << v << " " << d;
  }
}

TEST(DoubleChars, PortableFromCharsEqualsStdFromChars) {
  const std::vector<std::string> inputs = {
      "0", "-0", "1", "1.5", "-2.25e3", ".5", "5.", "1e", "1e+", "1e-2x", "abc", "", "-", "+1", " 1", "0x1p3",
      "inf", "-inf", "Infinity", "infinit", "nan", "NaN(abc)", "nan(", "1e400", "-1e400", "1e-400", "1e-320",
      "00012.5000", "3.14159265358979323846264338", "1.7976931348623157e308", "1.7976931348623159e308",
      "2.4703282292062327e-324", "2.4703282292062328e-324", "1..2", "1.2.3", "-.e1", "9e99999999999"};
  for (const std::string& t : inputs) {
    double a = 42, b = 42;
    const auto ra = std::from_chars(t.data(), t.data() + t.size(), a);
    const auto rb = portable_double_from_chars(t.data(), t.data() + t.size(), b);
    EXPECT_EQ(ra.ec, rb.ec) << t;
    EXPECT_EQ(ra.ptr - t.data(), rb.ptr - t.data()) << t;
    if (!std::isnan(a) || !std::isnan(b)) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << t;
    }
  }
  std::mt19937_64 rng(11);
  for (int i = 0; i < 5000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const std::string t = std_shortest(v);
    double b = 0;
    portable_double_from_chars(t.data(), t.data() + t.size(), b);
    ASSERT_EQ(b, v) << t;
  }
}
#endif

// Independent of the standard library: values whose shortest forms are known by hand.
TEST(DoubleChars, PortableShortestKnownForms) {
  char buf[64];
  auto text = [&](double v) {
    const auto r = portable_double_to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  };
  EXPECT_EQ(text(0.1), "0.1");
  EXPECT_EQ(text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(text(1e22), "1e+22");
  EXPECT_EQ(text(123456), "123456");
  EXPECT_EQ(text(1e-7), "1e-07");
  EXPECT_EQ(text(0.001), "0.001");  // 5 characters, as "1e-03": fixed wins the tie
  EXPECT_EQ(text(0.0001), "1e-04");  // scientific is shorter than "0.0001"
  EXPECT_EQ(text(-1.5), "-1.5");
  EXPECT_EQ(text(5e-324), "5e-324");
}

}  // namespace
}  // namespace softgfx
