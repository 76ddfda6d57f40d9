// Line-by-line scanning of text file formats (OBJ, MTL, ASCII PLY) without copying: a cursor
// over the current line, strict number scanning with std::from_chars (no NaN/inf, no trailing
// garbage), and errors that name "file:line" (and the column) but never quote the text.
// Invariant: begin_ ≤ p ≤ eol ≤ end_; `eol` excludes the line's '\n' and a '\r' before it.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <string_view>

#include <softgfx/util/double_chars.h>
#include <softgfx/util/error.h>

namespace softgfx {

constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Scans a finite double at p (optional '+' or '-'), which must end at a blank or `end`.
inline bool scan_double(const char*& p, const char* end, double& out) {
  const char* s = p;
  if (s < end && *s == '+') {
    ++s;
    if (s < end && *s == '-') return false;
  }
  const auto [ptr, ec] = double_from_chars(s, end, out);
  if (ec != std::errc{} || ptr == s || !std::isfinite(out)) return false;
  if (ptr < end && !is_blank(*ptr)) return false;
  p = ptr;
  return true;
}

// Scans an optionally signed decimal integer of at most 18 digits (no overflow possible).
// Stops at the first non-digit; the caller checks what follows.
inline bool scan_integer(const char*& p, const char* end, long long& out) {
  const char* s = p;
  bool neg = false;
  if (s < end && (*s == '-' || *s == '+')) neg = *s++ == '-';
  long long v = 0;
  const char* digits = s;
  while (s < end && *s >= '0' && *s <= '9') {
    if (s - digits >= 18) return false;
    v = v * 10 + (*s++ - '0');
  }
  if (s == digits) return false;
  out = neg ? -v : v;
  p = s;
  return true;
}

// Appends the shortest text that reads back to exactly v ("-0" as "0"): the writers' numbers.
inline void append_number(std::string& out, double v) {
  char buf[32];
  if (v == 0) v = 0;
  const auto r = double_to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
// "keyword a b c\n" with each value by append_number.
inline void append_statement(std::string& out, std::string_view keyword, std::initializer_list<double> values) {
  out += keyword;
  for (double v : values) {
    out += ' ';
    append_number(out, v);
  }
  out += '\n';
}

class LineScanner {
 public:
  LineScanner(std::string_view text, const std::string& name)
      : name_(name), next_(text.data()), end_(text.data() + text.size()) {
    // A UTF-8 byte order mark, as some Windows tools write, is not part of the first line.
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") next_ += 3;
  }

  // Moves to the next line; false at the end of the text.
  bool next_line() {
    if (next_ >= end_) return false;
    ++line_;
    p = line_start_ = next_;
    const void* nl = std::memchr(next_, '\n', static_cast<std::size_t>(end_ - next_));
    eol = nl ? static_cast<const char*>(nl) : end_;
    next_ = nl ? eol + 1 : end_;
    if (eol > p && eol[-1] == '\r') --eol;
    return true;
  }

  void skip_blanks() {
    while (p < eol && is_blank(*p)) ++p;
  }
  // True at the end of the line or at a comment ('#' starting a token runs to the end).
  bool at_eol() {
    skip_blanks();
    if (p < eol && *p == '#') p = eol;
    return p == eol;
  }
  // The next blank-delimited token (empty at the end of the line).
  std::string_view token() {
    skip_blanks();
    const char* s = p;
    while (p < eol && !is_blank(*p)) ++p;
    return {s, static_cast<std::size_t>(p - s)};
  }
  // The rest of the line without surrounding blanks.
  std::string_view rest() {
    skip_blanks();
    const char* e = eol;
    while (e > p && is_blank(e[-1])) --e;
    std::string_view r(p, static_cast<std::size_t>(e - p));
    p = eol;
    return r;
  }
  // A required number; `what` names it in the error.
  double number(const char* what) {
    skip_blanks();
    double v;
    if (!scan_double(p, eol, v)) error_at_token(std::string("expected a finite number for ") + what);
    return v;
  }
  // An optional number: false (nothing consumed) at the end of the line; an Error when the
  // next token is not a number.
  bool optional_number(double& v, const char* what) {
    if (at_eol()) return false;
    v = number(what);
    return true;
  }
  void expect_eol(const char* statement) {
    if (!at_eol()) error_at_token(std::string("unexpected text after ") + statement);
  }

  [[noreturn]] void error(const std::string& message) const {
    fail(name_ + ":" + std::to_string(line_) + ": " + message);
  }
  // The message and where on the line the offending token starts.  The token itself is not
  // shown: a path that names some other file must not have that file's text echoed.
  [[noreturn]] void error_at_token(const std::string& message) {
    skip_blanks();
    error(message + (p == eol ? std::string(", found the end of the line")
                              : " (column " + std::to_string(p - line_start_ + 1) + ")"));
  }

  long line() const { return line_; }
  // Where the line after the current one starts (the body of a PLY file after end_header).
  const char* next_line_start() const { return next_; }
  const std::string& name() const { return name_; }

  const char* p = nullptr;    // cursor in the current line
  const char* eol = nullptr;  // end of the current line

 private:
  std::string name_;
  const char* line_start_ = nullptr;
  const char* next_;
  const char* end_;
  long line_ = 0;
};

}  // namespace softgfx
