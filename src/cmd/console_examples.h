// The console examples of the README and docs/*.md, run in-process and compared with what the
// markdown shows (docs/library.md, "Console examples are tests", is the user's description):
//   - every line "$ softgfx ARGS" or "$ build/softgfx ARGS" inside a ``` fence is an example; a
//     trailing '\' continues it on the next line, an unquoted " #" starts a comment;
//   - the lines after it, up to the next "$ " line or the fence, are its output: lines starting
//     "softgfx: warning:" or "softgfx: error:" are compared with those lines of stderr, the rest
//     with stdout; an output showing "softgfx: error:" expects a failing status, else 0;
//   - "..." in a line matches any text, a line that is only "..." any number of lines; a JSON
//     line wrapped onto lines that start with one space is joined again; timings ("1.454 ms")
//     and trailing blank lines are not compared;
//   - the comment <!-- console: run-only --> as the last line before a fence makes its examples
//     run-only: they must succeed, their output is not compared.
// Files the examples read are found in the source tree; files they write go to a scratch folder
// (both folder names are taken out of what the commands print).
#pragma once

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cmd/cli.h"
#include "cmd/shell_words.h"
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::cli::testing {

struct ConsoleExample {
  int line = 0;  // of the "$ " line in its file
  std::string command;
  std::vector<std::string> output;
  bool run_only = false;
};

// `line` without an unquoted " # comment".
inline std::string strip_comment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && i > 0 && line[i - 1] == ' ') {
      std::string s = line.substr(0, i);
      while (!s.empty() && s.back() == ' ') s.pop_back();
      return s;
    }
  }
  return line;
}

inline std::vector<ConsoleExample> console_examples(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<ConsoleExample> out;
  bool inside = false, run_only = false, collecting = false, continued = false;
  std::string previous;  // the last non-blank line outside a fence
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind("```", 0) == 0) {
      inside = !inside;
      if (inside) run_only = previous.find("<!-- console: run-only -->") != std::string::npos;
      collecting = continued = false;
      continue;
    }
    if (!inside) {
      if (line.find_first_not_of(' ') != std::string::npos) previous = line;
      continue;
    }
    if (continued) {
      std::string more = line.substr(std::min(line.find_first_not_of(' '), line.size()));
      continued = !more.empty() && more.back() == '\\';
      if (continued) more.pop_back();
      more = strip_comment(more);
      while (!more.empty() && more.back() == ' ') more.pop_back();
      out.back().command += " " + more;
      continue;
    }
    if (line.rfind("$ ", 0) == 0) {
      collecting = false;
      for (const char* prompt : {"$ softgfx ", "$ build/softgfx "})
        if (line.rfind(prompt, 0) == 0) {
          std::string cmd = line.substr(std::string(prompt).size());
          continued = !cmd.empty() && cmd.back() == '\\';
          if (continued) cmd.pop_back();
          cmd = strip_comment(cmd);
          while (!cmd.empty() && cmd.back() == ' ') cmd.pop_back();
          out.push_back({n, cmd, {}, run_only});
          collecting = true;
        }
      continue;
    }
    if (!collecting) continue;
    std::vector<std::string>& o = out.back().output;
    // A JSON object wrapped for the page: its continuation lines start with one space.
    if (!o.empty() && !o.back().empty() && o.back()[0] == '{' && line.size() > 1 && line[0] == ' ' && line[1] != ' ')
      o.back() += line.substr(1);
    else
      o.push_back(line);
  }
  for (ConsoleExample& e : out)
    while (!e.output.empty() && e.output.back().find_first_not_of(' ') == std::string::npos) e.output.pop_back();
  return out;
}

// Timings differ from run to run: "0.173 ms" reads "# ms" on both sides.
inline std::string without_timings(const std::string& s) {
  static const std::regex ms(R"(\b\d+(\.\d+)? ms\b)");
  return std::regex_replace(s, ms, "# ms");
}

inline bool line_matches(const std::string& pattern, const std::string& got) {
  if (pattern.find("...") == std::string::npos) return pattern == got;
  std::string re;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern.compare(i, 3, "...") == 0) {
      re += ".*";
      i += 2;
    } else if (std::string_view("\\^$.|?*+()[]{}").find(pattern[i]) != std::string_view::npos) {
      re += std::string("\\") + pattern[i];
    } else {
      re += pattern[i];
    }
  }
  return std::regex_match(got, std::regex(re));
}

// Whether `got` is `want` line for line, "..." lines matching any number of lines.
inline bool lines_match(const std::vector<std::string>& want, std::size_t w, const std::vector<std::string>& got,
                        std::size_t g) {
  if (w == want.size()) return g == got.size();
  if (want[w] == "...") {
    for (std::size_t k = g; k <= got.size(); ++k)
      if (lines_match(want, w + 1, got, k)) return true;
    return false;
  }
  return g < got.size() && line_matches(want[w], got[g]) && lines_match(want, w + 1, got, g + 1);
}

inline std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  while (!lines.empty() && lines.back().find_first_not_of(' ') == std::string::npos) lines.pop_back();
  return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// The arguments of an example as files resolve for it: an image it writes (after -o, --output,
// --png or --depth-out, or any image name not in the source tree) goes to `scratch`; a file of
// the source tree is read from there.  Quoted softgfx commands inside (compare's "... {}") too.
inline std::string place_file(const std::string& a, const std::string& before, const std::filesystem::path& source,
                              const std::filesystem::path& scratch) {
  namespace fs = std::filesystem;
  if (a.empty() || a[0] == '-' || fs::path(a).is_absolute()) return a;
  const bool output_flag = before == "-o" || before == "--output" || before == "--png" || before == "--depth-out";
  const std::string ext = fs::path(a).extension().string();
  const bool image = ext == ".png" || ext == ".ppm" || ext == ".pfm" || ext == ".exr" || ext == ".svg";
  std::error_code ec;
  if (output_flag || (image && !fs::exists(source / a, ec))) {
    fs::create_directories((scratch / a).parent_path(), ec);
    return (scratch / a).string();
  }
  if (a.find('/') != std::string::npos || a.find('.') != std::string::npos)
    if (fs::exists(source / a, ec)) return (source / a).string();
  return a;
}

inline std::vector<std::string> placed_args(const std::string& command, const std::filesystem::path& source,
                                            const std::filesystem::path& scratch) {
  std::vector<std::string> args = shell_words(command);
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k].find("{}") != std::string::npos && args[k].find(' ') != std::string::npos) {
      // A quoted command: its file words placed the same way (it runs in this process too).
      std::vector<std::string> inner = shell_words(args[k]);
      std::string joined;
      for (std::size_t i = 0; i < inner.size(); ++i) {
        const std::string w = inner[i] == "{}" ? inner[i] : place_file(inner[i], i ? inner[i - 1] : "", source, scratch);
        joined += (i ? " " : "") + (w.find(' ') != std::string::npos ? "\"" + w + "\"" : w);
      }
      args[k] = joined;
      continue;
    }
    args[k] = place_file(args[k], k ? args[k - 1] : "", source, scratch);
  }
  return args;
}

// Runs every console example of `file` (a markdown file of the source tree) and checks it.
inline void check_console_examples(const std::filesystem::path& file, bool must_have_examples = false) {
  namespace fs = std::filesystem;
  const fs::path source = SOFTGFX_SOURCE_DIR;
  const auto examples = console_examples(file);
  if (must_have_examples) {
    ASSERT_FALSE(examples.empty()) << "no console examples in " << file;
  }
  if (examples.empty()) return;
  const fs::path scratch = fs::temp_directory_path() / ("softgfx-console-" + file.stem().string());
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path old = fs::current_path();
  fs::current_path(scratch);  // a default output (render's softgfx.png) lands here too
  const std::string name = fs::relative(file, source).string();
  for (const ConsoleExample& e : examples) {
    const std::vector<std::string> args = placed_args(e.command, source, scratch);
    std::ostringstream out, err;
    const int status = run(args, out, err);
    auto cleaned = [&](std::string s) {
      replace_all(s, scratch.string() + "/", "");
      replace_all(s, source.string() + "/", "");
      return without_timings(s);
    };
    const std::string got_out = cleaned(out.str()), got_err = cleaned(err.str());
    std::vector<std::string> want_out, want_err;
    bool wants_error = false;
    for (const std::string& l : e.output) {
      const bool diagnostic = l.rfind("softgfx: warning:", 0) == 0 || l.rfind("softgfx: error:", 0) == 0;
      wants_error = wants_error || l.rfind("softgfx: error:", 0) == 0;
      (diagnostic ? want_err : want_out).push_back(without_timings(l));
    }
    const std::string where = name + ":" + std::to_string(e.line) + ": softgfx " + e.command;
    if (wants_error) {
      EXPECT_NE(status, 0) << where << " should fail";
    } else {
      EXPECT_EQ(status, 0) << where << "\n" << got_err;
    }
    if (e.run_only) continue;
    std::vector<std::string> diagnostics;
    for (const std::string& l : split_lines(got_err))
      if (l.rfind("softgfx: ", 0) == 0) diagnostics.push_back(l);
    const std::vector<std::string> got_lines = split_lines(got_out);
    EXPECT_TRUE(lines_match(want_out, 0, got_lines, 0))
        << where << "\n--- the docs show:\n" << join_lines(want_out) << "--- it prints:\n" << join_lines(got_lines);
    EXPECT_TRUE(lines_match(want_err, 0, diagnostics, 0))
        << where << "\n--- the docs show on stderr:\n" << join_lines(want_err) << "--- it prints:\n" << join_lines(diagnostics);
  }
  fs::current_path(old);
  fs::remove_all(scratch);
}

}  // namespace softgfx::cli::testing
