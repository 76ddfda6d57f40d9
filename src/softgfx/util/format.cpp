#include <softgfx/util/format.h>
#include <softgfx/util/format_digits.h>
#include <softgfx/util/double_chars.h>

#include <charconv>
#include <cmath>

namespace softgfx {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0) v = 0;  // print -0 as 0
  char buf[64];
  auto [end, ec] = double_to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return ec == std::errc{} ? std::string(buf, end) : std::string("nan");
}

double round_to_digits(double v, int digits) {
  if (!std::isfinite(v)) return v;
  digits = digits < 0 ? 0 : digits > kMaxDisplayDigits ? kMaxDisplayDigits : digits;
  // The fixed form of a double up to 1.8e308 has at most 309 integer digits.
  char buf[400];
  auto [end, ec] = double_to_chars_fixed(buf, buf + sizeof buf, v, digits);
  if (ec != std::errc{}) return v;
  double r = v;
  double_from_chars(buf, end, r);  // (a fixed form: no exponent)
  return r == 0 ? 0.0 : r;  // -0 (from -1e-20) reads as 0
}

std::string format_number(double v, int digits) { return format_number(round_to_digits(v, digits)); }

}  // namespace softgfx
