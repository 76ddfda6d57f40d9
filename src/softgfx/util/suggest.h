// "Did you mean ...?": the known name nearest a misspelt one, by the edit distance of Damerau and
// Levenshtein in its "optimal string alignment" form (inserting, deleting or substituting one
// character, or swapping two neighbours, costs 1).  Used by the CLI for
// misspelt commands and options; any front end may use it for its own names.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace softgfx {

// The optimal-string-alignment distance between `a` and `b` (dynamic programming over three
// rows, O(|a|·|b|)).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The name of `names` nearest `word`, or nullopt when none is near enough to be a likely
// misspelling: at most 2 edits for words of 5 characters or more, 1 for shorter ones, or a name
// that `word` is a prefix of (at least 2 characters typed).  Ties go to the first name listed.
std::optional<std::string> nearest_name(std::string_view word, std::span<const std::string> names);

// The names as prose: "a", "a or b", "a, b or c" (`conjunction` "or"/"and").
std::string list_names(std::span<const std::string> names, std::string_view conjunction = "or");

}  // namespace softgfx
