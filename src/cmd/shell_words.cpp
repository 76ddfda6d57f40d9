#include "cmd/shell_words.h"

#include <softgfx/util/error.h>

namespace softgfx::cli {

std::vector<std::string> shell_words(std::string_view line) {
  std::vector<std::string> words;
  std::string cur;
  bool in_word = false;  // (a quoted empty string is a word)
  char quote = 0;
  for (char c : line) {
    if (quote) {
      if (c == quote) quote = 0;
      else cur += c;
    } else if (c == '"' || c == '\'') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(cur);
      cur.clear();
      in_word = false;
    } else {
      cur += c;
      in_word = true;
    }
  }
  if (quote) fail("the command has an unclosed quote: " + std::string(line));
  if (in_word) words.push_back(cur);
  return words;
}

}  // namespace softgfx::cli
