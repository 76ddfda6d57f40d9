// The CLI's names for the library's fields.  The library's errors name an options field or a
// parameter as the code spells it ("max_depth: must be at least 0", Error::field()); a command
// lets them through under the flag the user typed ("--max-depth: must be at least 0"), so every
// message reads in the CLI's own words without the library knowing about flags.
#pragma once

#include <span>
#include <string_view>
#include <utility>

#include <softgfx/util/error.h>

namespace softgfx::cli {

struct FieldFlag {
  std::string_view field;  // as the library names it: "max_depth"
  std::string_view flag;   // as the command takes it: "--max-depth"
};

// The fields whose errors command `command` ("render", "draw", ...) lets through, with its flags
// for them (empty for a command that has none).
std::span<const FieldFlag> flag_names_of(std::string_view command);

// The flag of `field` in `flags` ("" when it has none).
std::string_view flag_of(std::span<const FieldFlag> flags, std::string_view field);

// `e` in the CLI's words: when its field is in `flags`, the field becomes the flag, and so does
// each other field of `flags` that its detail names as an identifier with an '_' ("depth_in and
// color_in need the z-buffer" → "--depth-in and --color-in need the z-buffer").  An error about no
// field gets the same renaming of the fields its message names ("choose a larger patch_size" →
// "choose a larger --patch-size").  Any other error is returned as it is.
Error with_flag_names(const Error& e, std::span<const FieldFlag> flags);

// Runs `run`, rethrowing each Error it throws with_flag_names(e, flags).
template <typename Run>
decltype(auto) naming_flags(std::span<const FieldFlag> flags, Run&& run) {
  try {
    return std::forward<Run>(run)();
  } catch (const Error& e) {
    throw with_flag_names(e, flags);
  }
}

}  // namespace softgfx::cli
