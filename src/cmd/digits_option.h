// --digits N (transform, curve, clip): the results shown rounded to N decimal places, for reading
// (util/format_digits.h's round_to_digits); without it every number keeps the shortest form that
// reads back exactly, so the default output is unchanged.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <softgfx/util/error.h>
#include <softgfx/util/format_digits.h>

namespace softgfx::cli {

struct DigitsOption {
  int digits = -1;  // decimal places shown; -1 = every digit (the shortest exact form)
  bool given = false;

  // A number as shown: as it is, or rounded to `digits` decimal places (6.1e-17 shows as 0).
  double operator()(double v) const { return digits < 0 ? v : round_to_digits(v, digits); }

  // The one error of the option: a value outside 0..kMaxDisplayDigits.
  void check() const {
    if (given && (digits < 0 || digits > kMaxDisplayDigits))
      fail("--digits: must be an integer from 0 to " + std::to_string(kMaxDisplayDigits) + " (decimal places shown), got " +
           std::to_string(digits));
  }
};

// Adds --digits to `sub`; `d` must outlive the parse (it lives in the command's options).
// `example` ends the help text's parenthesis ("rotate(90)'s 6.1e-17 shows as 0").
inline void add_digits_option(CLI::App& sub, DigitsOption& d, const std::string& example) {
  sub.add_option("--digits", d.digits, "Show numbers rounded to N decimal places (0..15; " + example + ") [every digit]")
      ->each([&d](const std::string&) { d.given = true; });
}

}  // namespace softgfx::cli
