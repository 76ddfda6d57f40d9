// Numbers shown to a chosen number of decimal places (`transform --digits N`): for reading, not
// for reading back (format.h's shortest exact form stays the default everywhere).
#pragma once

#include <string>

namespace softgfx {

// The most digits after the decimal point a display may ask for (a double holds about 17
// significant digits; more would only show the binary expansion).
inline constexpr int kMaxDisplayDigits = 15;

// `v` rounded to `digits` (0..kMaxDisplayDigits, clamped) decimal places: to_chars' correctly
// rounded fixed form of the exact binary value, read back to the nearest double, so
// 6.123233995736766e-17 at 6 digits is 0 and 0.1 stays 0.1.  -0 becomes 0; NaN and infinities
// are returned as they are.
double round_to_digits(double v, int digits);

// format_number(round_to_digits(v, digits)): "0" for rotate(90)'s 6.1e-17 at 6 digits.
std::string format_number(double v, int digits);

}  // namespace softgfx
