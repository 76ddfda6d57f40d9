// The words of a command line as a POSIX shell splits a simple one: blanks separate words, '...'
// and "..." quote (no escapes, no expansions). Used where a command is given as one string: the
// quoted commands of `softgfx compare`, and the console examples of the docs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace softgfx::cli {

// Throws softgfx::Error for an unclosed quote.
std::vector<std::string> shell_words(std::string_view line);

}  // namespace softgfx::cli
