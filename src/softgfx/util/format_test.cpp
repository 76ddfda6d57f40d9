#include <softgfx/util/format.h>
#include <softgfx/util/format_digits.h>

#include <cmath>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(Format, ShortestRoundTripForm) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(std::cos(M_PI / 2)), "6.123233995736766e-17");
}

TEST(Format, DigitsRoundToDecimalPlaces) {
  // cos(90°) in doubles is 6.1e-17: zero at any display precision below 16 places.
  EXPECT_EQ(format_number(std::cos(M_PI / 2), 6), "0");
  EXPECT_EQ(format_number(-1e-20, 6), "0");  // no "-0"
  EXPECT_EQ(format_number(0.1, 6), "0.1");
  EXPECT_EQ(format_number(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(format_number(-2.0 / 3.0, 0), "-1");
  EXPECT_EQ(format_number(1234.5678, 2), "1234.57");
  EXPECT_EQ(format_number(1e300, 6), "1e+300");
  EXPECT_TRUE(std::isnan(round_to_digits(std::nan(""), 3)));
  EXPECT_EQ(round_to_digits(-INFINITY, 3), -INFINITY);
}

TEST(Format, DigitsBeyondTheLimitAreClamped) {
  EXPECT_EQ(round_to_digits(1.0 / 3.0, 40), round_to_digits(1.0 / 3.0, kMaxDisplayDigits));
  EXPECT_EQ(round_to_digits(2.6, -3), 3);  // as 0 places
}

}  // namespace
}  // namespace softgfx
