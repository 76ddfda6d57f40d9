// The number reader of SVG attribute values (points, viewBox, path data, transforms, lengths):
// decimal numbers with optional exponent, Clinger's fast path for up to 15 digits (one correctly
// rounded division, the same double as from_chars), every value bounded by kMaxSvgNumber.
// Header-only: it is the inner loop of SVG loading and is inlined into its callers.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>

#include <softgfx/raster2d/svg.h>
#include <softgfx/util/double_chars.h>

namespace softgfx {

inline bool svg_is_ws(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

inline std::string_view svg_trim(std::string_view t) {
  while (!t.empty() && svg_is_ws(t.front())) t.remove_prefix(1);
  while (!t.empty() && svg_is_ws(t.back())) t.remove_suffix(1);
  return t;
}

inline char svg_lower_ascii(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

// Whether t, lower-cased (ASCII), equals the lower-case `lc`.
inline bool svg_iequals(std::string_view t, std::string_view lc) {
  if (t.size() != lc.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (svg_lower_ascii(t[i]) != lc[i]) return false;
  return true;
}

// A reader of the number lists of SVG attributes (points, viewBox, path data, transforms):
// numbers separated by whitespace and/or one comma, "1.5.5" read as 1.5 and .5, "10-20" as 10 and
// −20, exponents allowed.
class SvgNumberScanner {
 public:
  explicit SvgNumberScanner(std::string_view t) : t_(t) {}
  void skip_ws() {
    while (i_ < t_.size() && svg_is_ws(t_[i_])) ++i_;
  }
  // Whitespace, then at most one comma with whitespace around it.
  void skip_sep() {
    skip_ws();
    if (i_ < t_.size() && t_[i_] == ',') {
      ++i_;
      skip_ws();
    }
  }
  bool done() {
    skip_ws();
    return i_ >= t_.size();
  }
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
  void advance() { ++i_; }
  std::size_t pos() const { return i_; }

  bool at_number() {
    skip_ws();
    const char c = peek();
    return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
  }

  // The number at the current position (after whitespace), or false.
  bool number(double& v) {
    skip_ws();
    const std::size_t start = i_;
    std::size_t j = i_;
    const bool neg = j < t_.size() && t_[j] == '-';
    if (j < t_.size() && (t_[j] == '+' || t_[j] == '-')) ++j;
    // The digits gathered into m as they are scanned, for Clinger's fast path (below) in one pass.
    std::uint64_t m = 0;
    const std::size_t digits_start = j;
    j = gather_digits(j, m);
    std::size_t digits = j - digits_start, frac = 0;
    bool any = digits > 0;
    if (j < t_.size() && t_[j] == '.') {
      ++j;
      const std::size_t f = j;
      j = gather_digits(j, m);
      frac = j - f;
      digits += frac;
      any = any || frac > 0;
    }
    if (!any) return false;
    bool exponent = false;
    if (j < t_.size() && (t_[j] == 'e' || t_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < t_.size() && (t_[k] == '+' || t_[k] == '-')) ++k;
      const std::size_t e = k;
      while (k < t_.size() && t_[k] >= '0' && t_[k] <= '9') ++k;
      if (k > e) {  // "2em" is 2 followed by a unit, not an exponent
        j = k;
        exponent = true;
      }
    }
    if (!exponent && digits <= 15) {  // m has not wrapped; at most 10^15 − 1 in magnitude
      const double r = static_cast<double>(m) / kPow10[frac];
      v = neg ? -r : r;
      i_ = j;
      return true;
    }
    std::string_view num = t_.substr(start, j - start);
    if (!num.empty() && num.front() == '+') num.remove_prefix(1);
    double r = 0;
    auto [end, ec] = double_from_chars(num.data(), num.data() + num.size(), r);
    if (end != num.data() + num.size()) return false;
    if (ec == std::errc::result_out_of_range) {
      // Overflow or underflow: strtod tells them apart (±HUGE_VAL or a value below 1); an
      // underflow is the nearest double, zero.
      const double s = std::strtod(std::string(num).c_str(), nullptr);
      if (std::fabs(s) < 1) r = 0 * s;
      else r = s;
    } else if (ec != std::errc{}) {
      return false;
    }
    // Huge values are refused here, before any arithmetic: every product of geometry and
    // transforms then stays finite (see kMaxSvgNumber).
    if (!(std::fabs(r) <= kMaxSvgNumber)) {
      out_of_range_ = std::string(t_.substr(start, j - start));
      return false;
    }
    v = r;
    i_ = j;
    return true;
  }
  // Clinger's fast path: a decimal "[-]d…d[.d…d]" of at most 15 digits is m / 10^k with the
  // integer m < 2^53 and 10^k (k ≤ 15) exact doubles, so the one IEEE division is the correctly
  // rounded value, the same double as from_chars' (−0 included).
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

  // The end of the digits from j, each appended to m (m·10 + d; it wraps past 19 digits).
  std::size_t gather_digits(std::size_t j, std::uint64_t& m) const {
    const std::size_t n = t_.size();
    const char* const p = t_.data();
    std::uint64_t acc = m;
    for (; j < n; ++j) {
      const auto d = static_cast<unsigned>(static_cast<unsigned char>(p[j])) - unsigned{'0'};
      if (d > 9) break;
      acc = acc * 10 + d;
    }
    m = acc;
    return j;
  }

  // After number() failed: the number it refused for its magnitude, else empty.
  const std::string& out_of_range() const { return out_of_range_; }

  // An arc flag: a single '0' or '1' (they may be written without separators: "a1 1 0 00 10 10").
  bool flag(bool& f) {
    skip_ws();
    if (peek() == '0' || peek() == '1') {
      f = peek() == '1';
      ++i_;
      return true;
    }
    return false;
  }

 private:
  std::string_view t_;
  std::size_t i_ = 0;
  std::string out_of_range_;
};

}  // namespace softgfx
