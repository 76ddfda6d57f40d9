// The SVG number scanner against the C++ library's correctly rounded reader (from_chars, through
// double_chars): every decimal it takes by Clinger's fast path (at most 15 digits, no exponent)
// must be the same double, and the position after it the end of the number's text.
#include <softgfx/raster2d/svg_number_scanner.h>

#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <softgfx/util/double_chars.h>

namespace softgfx {
namespace {

// The double std::from_chars reads from `text` (which has no '+', as from_chars wants).
double scanner_reference(const std::string& text) {
  double v = 0;
  const auto r = double_from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_EQ(r.ptr, text.data() + text.size()) << text;
  return v;
}

bool scanner_same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SvgNumberScanner, DecimalsAreTheCorrectlyRoundedDouble) {
  const char* const cases[] = {"0",      "-0",        "-0.0",          "1",      "517.5",  ".5",
                               "-.5",    "1.",        "0.1",           "0.3",    "2.675",  "1023.5",
                               "123456789012345",    "999999999999999", "0.000000000000001", "000000000000001.5",
                               "3.14159265358979", "-98765.4321",  "4.35",   "1e3",    "1E-3",   "2.5e+2",
                               "123456789.0123456",  "0.12345678901234567"};
  for (const char* c : cases) {
    SvgNumberScanner s(c);
    double v = -1;
    ASSERT_TRUE(s.number(v)) << c;
    EXPECT_TRUE(scanner_same_bits(v, scanner_reference(c))) << c << ": " << v;
    EXPECT_EQ(s.pos(), std::strlen(c)) << c;
  }
}

TEST(SvgNumberScanner, RandomShortDecimalsMatchFromChars) {
  // Up to 15 significant digits with the point anywhere: the fast path's whole domain, sampled.
  std::mt19937_64 rng(11);
  for (int n = 0; n < 20000; ++n) {
    const int digits = 1 + static_cast<int>(rng() % 15), point = static_cast<int>(rng() % (digits + 1));
    std::string t = rng() % 2 ? "-" : "";
    for (int i = 0; i < digits; ++i) {
      if (i == point) t += '.';
      t += static_cast<char>('0' + rng() % 10);
    }
    SvgNumberScanner s(t);
    double v = 0;
    ASSERT_TRUE(s.number(v)) << t;
    EXPECT_TRUE(scanner_same_bits(v, scanner_reference(t))) << t;
  }
}

TEST(SvgNumberScanner, SignUnitAndExponentEnds) {
  double v = 0;
  SvgNumberScanner plus("+2.5");
  ASSERT_TRUE(plus.number(v));
  EXPECT_EQ(v, 2.5);
  // "2em" is the number 2 and the unit "em"; "3e" a 3 followed by a letter.
  SvgNumberScanner em("2em");
  ASSERT_TRUE(em.number(v));
  EXPECT_EQ(v, 2);
  EXPECT_EQ(em.pos(), 1u);
  SvgNumberScanner e("3e+");
  ASSERT_TRUE(e.number(v));
  EXPECT_EQ(v, 3);
  EXPECT_EQ(e.pos(), 1u);
  // "1.5.5" is 1.5 then .5; "10-20" is 10 then -20.
  SvgNumberScanner two("1.5.5"), minus("10-20");
  ASSERT_TRUE(two.number(v));
  EXPECT_EQ(v, 1.5);
  ASSERT_TRUE(two.number(v));
  EXPECT_EQ(v, 0.5);
  ASSERT_TRUE(minus.number(v));
  EXPECT_EQ(v, 10);
  ASSERT_TRUE(minus.number(v));
  EXPECT_EQ(v, -20);
  SvgNumberScanner none("."), sign("-x");
  EXPECT_FALSE(none.number(v));
  EXPECT_FALSE(sign.number(v));
}

TEST(SvgNumberScanner, MagnitudesOverTheBoundAreRefusedWithTheirText) {
  double v = 0;
  SvgNumberScanner big("1000000000000001"), huge("-2e15");
  EXPECT_FALSE(big.number(v));
  EXPECT_EQ(big.out_of_range(), "1000000000000001");
  EXPECT_FALSE(huge.number(v));
  EXPECT_EQ(huge.out_of_range(), "-2e15");
  SvgNumberScanner edge("1e15");
  ASSERT_TRUE(edge.number(v));
  EXPECT_EQ(v, kMaxSvgNumber);
}

}  // namespace
}  // namespace softgfx
