// Conversions between doubles and text with std::to_chars / std::from_chars semantics, and a
// portable implementation of them on snprintf/strtod for standard libraries that lack the
// floating-point overloads (the libc++ of Emscripten 3.1): the same characters, byte for byte.
#pragma once

#include <charconv>

namespace softgfx {

// std::to_chars(first, last, v): the shortest text that reads back to v, fixed or scientific,
// whichever is shorter (fixed on a tie).  Needs last - first >= 32 (327 for fixed forms of huge
// integers are never chosen: scientific is shorter there).
std::to_chars_result double_to_chars(char* first, char* last, double v);
// std::to_chars(first, last, v, std::chars_format::fixed, digits).
std::to_chars_result double_to_chars_fixed(char* first, char* last, double v, int digits);
// std::from_chars(first, last, v) (chars_format::general): optional '-', decimal digits with an
// optional point and exponent, or inf/infinity/nan; result_out_of_range (v untouched) when the
// value overflows or underflows to zero.
std::from_chars_result double_from_chars(const char* first, const char* last, double& v);

// The snprintf/strtod implementations, used by the functions above where the standard library
// has no floating-point charconv; always compiled, so that they are tested against it natively.
std::to_chars_result portable_double_to_chars(char* first, char* last, double v);
std::to_chars_result portable_double_to_chars_fixed(char* first, char* last, double v, int digits);
std::from_chars_result portable_double_from_chars(const char* first, const char* last, double& v);

}  // namespace softgfx
