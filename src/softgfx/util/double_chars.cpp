// Shortest round-trip printing by search: the correctly rounded p-significant-digit form
// (snprintf "%.*e") for p = 1, 2, ..., 17, together with its neighbours one unit in the last
// digit away, until one reads back (strtod) to the same double; among several that do, the one
// nearest the value.  That is the decimal std::to_chars picks (fewest digits, then nearest), which
// is then laid out fixed or scientific as to_chars does.
#include <softgfx/util/double_chars.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace softgfx {
namespace {

#if defined(__cpp_lib_to_chars)
constexpr bool kStdFloatCharconv = true;
#else
constexpr bool kStdFloatCharconv = false;
#endif

std::to_chars_result copy_out(char* first, char* last, const std::string& s) {
  if (static_cast<std::size_t>(last - first) < s.size()) return {last, std::errc::value_too_large};
  std::memcpy(first, s.data(), s.size());
  return {first + s.size(), std::errc{}};
}

// The decimal significand `digits` (no leading zero) and exponent e of |v| = d.ddd × 10^e.
struct Decimal {
  std::string digits;
  int exponent = 0;
};

// Parses snprintf's "%.*e" of a positive finite value.
Decimal parse_scientific(const char* s) {
  Decimal d;
  for (; *s && *s != 'e'; ++s)
    if (*s != '.') d.digits.push_back(*s);
  d.exponent = *s == 'e' ? std::atoi(s + 1) : 0;
  return d;
}

double read_back(const Decimal& d) {
  const std::string text = d.digits + "e" + std::to_string(d.exponent - static_cast<int>(d.digits.size()) + 1);
  return std::strtod(text.c_str(), nullptr);
}

// d's significand plus `step` (±1) in the last digit; empty when that leaves p digits.
Decimal neighbour(const Decimal& d, int step) {
  Decimal n = d;
  int i = static_cast<int>(n.digits.size()) - 1;
  if (step > 0) {
    while (i >= 0 && n.digits[i] == '9') n.digits[i--] = '0';
    if (i < 0) return {};
    ++n.digits[i];
  } else {
    while (i >= 0 && n.digits[i] == '0') n.digits[i--] = '9';
    if (i < 0) return {};
    --n.digits[i];
    if (n.digits[0] == '0') return {};
  }
  return n;
}

Decimal shortest_decimal(double a) {  // a > 0, finite
  char buf[64];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*e", p - 1, a);
    const Decimal d = parse_scientific(buf);
    if (read_back(d) == a) return d;
    // The nearest p-digit decimal misses a's interval, but on the narrow side of a power of two
    // the other neighbour may still hit it.
    for (int step : {-1, 1}) {
      const Decimal n = neighbour(d, step);
      if (!n.digits.empty() && read_back(n) == a) return n;
    }
  }
  std::snprintf(buf, sizeof buf, "%.16e", a);
  return parse_scientific(buf);
}

std::string layout(const Decimal& d, bool negative) {
  const int p = static_cast<int>(d.digits.size());
  const int e = d.exponent;
  std::string sci = negative ? "-" : "";
  sci += d.digits[0];
  if (p > 1) {
    sci += '.';
    sci.append(d.digits, 1);
  }
  sci += e < 0 ? "e-" : "e+";
  const int ae = e < 0 ? -e : e;
  if (ae < 10) sci += '0';
  sci += std::to_string(ae);
  std::string fixed = negative ? "-" : "";
  if (e >= p - 1) {
    fixed += d.digits;
    fixed.append(static_cast<std::size_t>(e - (p - 1)), '0');
  } else if (e >= 0) {
    fixed.append(d.digits, 0, static_cast<std::size_t>(e + 1));
    fixed += '.';
    fixed.append(d.digits, static_cast<std::size_t>(e + 1));
  } else {
    fixed += "0.";
    fixed.append(static_cast<std::size_t>(-e - 1), '0');
    fixed += d.digits;
  }
  return fixed.size() <= sci.size() ? fixed : sci;
}

}  // namespace

std::to_chars_result portable_double_to_chars(char* first, char* last, double v) {
  if (std::isnan(v)) return copy_out(first, last, std::signbit(v) ? "-nan" : "nan");
  if (std::isinf(v)) return copy_out(first, last, v < 0 ? "-inf" : "inf");
  if (v == 0) return copy_out(first, last, std::signbit(v) ? "-0" : "0");
  const bool negative = v < 0;
  const Decimal d = shortest_decimal(std::fabs(v));
  std::string text = layout(d, negative);
  // A fixed form longer than the 17 significant digits is an integer of 2^53 or more: to_chars
  // writes its exact value there (the nearest of the equally short fixed forms).
  if (text.find('e') == std::string::npos && text.find('.') == std::string::npos &&
      static_cast<int>(d.digits.size()) <= d.exponent) {
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    text = buf;
  }
  return copy_out(first, last, text);
}

std::to_chars_result portable_double_to_chars_fixed(char* first, char* last, double v, int digits) {
  if (std::isnan(v)) return copy_out(first, last, std::signbit(v) ? "-nan" : "nan");
  if (std::isinf(v)) return copy_out(first, last, v < 0 ? "-inf" : "inf");
  char buf[400];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  if (n < 0 || n >= static_cast<int>(sizeof buf)) return {last, std::errc::value_too_large};
  return copy_out(first, last, std::string(buf, static_cast<std::size_t>(n)));
}

std::from_chars_result portable_double_from_chars(const char* first, const char* last, double& v) {
  const char* s = first;
  const bool negative = s < last && *s == '-';
  if (negative) ++s;
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  auto match = [&](const char* at, const char* word) {
    const std::size_t n = std::strlen(word);
    if (static_cast<std::size_t>(last - at) < n) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (lower(at[i]) != word[i]) return false;
    return true;
  };
  if (match(s, "inf")) {
    v = negative ? -HUGE_VAL : HUGE_VAL;
    return {s + (match(s, "infinity") ? 8 : 3), std::errc{}};
  }
  if (match(s, "nan")) {
    const char* end = s + 3;
    if (end < last && *end == '(') {
      const char* q = end + 1;
      while (q < last && (*q == '_' || (*q >= '0' && *q <= '9') || (lower(*q) >= 'a' && lower(*q) <= 'z'))) ++q;
      if (q < last && *q == ')') end = q + 1;
    }
    v = negative ? -std::nan("") : std::nan("");
    return {end, std::errc{}};
  }
  // The longest prefix of the form digits [. digits] [e [sign] digits], one digit at least.
  const char* q = s;
  bool any = false;
  bool nonzero = false;
  while (q < last && *q >= '0' && *q <= '9') nonzero |= *q++ != '0', any = true;
  if (q < last && *q == '.') {
    ++q;
    while (q < last && *q >= '0' && *q <= '9') nonzero |= *q++ != '0', any = true;
  }
  if (!any) return {first, std::errc::invalid_argument};
  if (q < last && (*q == 'e' || *q == 'E')) {
    const char* x = q + 1;
    if (x < last && (*x == '+' || *x == '-')) ++x;
    const char* digits = x;
    while (x < last && *x >= '0' && *x <= '9') ++x;
    if (x > digits) q = x;
  }
  const std::string text(first, q);
  errno = 0;
  const double r = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && (std::isinf(r) || (r == 0 && nonzero))) return {q, std::errc::result_out_of_range};
  v = r;
  return {q, std::errc{}};
}

std::to_chars_result double_to_chars(char* first, char* last, double v) {
  if constexpr (kStdFloatCharconv) {
#if defined(__cpp_lib_to_chars)
    return std::to_chars(first, last, v);
#endif
  }
  return portable_double_to_chars(first, last, v);
}

std::to_chars_result double_to_chars_fixed(char* first, char* last, double v, int digits) {
  if constexpr (kStdFloatCharconv) {
#if defined(__cpp_lib_to_chars)
    return std::to_chars(first, last, v, std::chars_format::fixed, digits);
#endif
  }
  return portable_double_to_chars_fixed(first, last, v, digits);
}

std::from_chars_result double_from_chars(const char* first, const char* last, double& v) {
  if constexpr (kStdFloatCharconv) {
#if defined(__cpp_lib_to_chars)
    return std::from_chars(first, last, v);
#endif
  }
  return portable_double_from_chars(first, last, v);
}

}  // namespace softgfx
