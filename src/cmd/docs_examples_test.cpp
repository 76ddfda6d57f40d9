// The console examples of docs/curves.md, docs/projections.md, docs/radiosity.md, docs/raster2d.md,
// docs/raster2d-fill-clip.md, docs/visibility.md and docs/raster.md, run in-process: the
// documentation shows exactly what the commands print.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cmd/cli.h"

namespace softgfx::cli {
namespace {

struct Example {
  std::vector<std::string> args;
  std::string expected;
  int line;
};

// Splits a command line at spaces, keeping "double-quoted" words together.
std::vector<std::string> split_command(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, any = false;
  for (char c : s) {
    if (c == '"') {
      quoted = !quoted;
      any = true;
    } else if (c == ' ' && !quoted) {
      if (any) out.push_back(cur);
      cur.clear();
      any = false;
    } else {
      cur += c;
      any = true;
    }
  }
  if (any) out.push_back(cur);
  return out;
}

std::vector<Example> console_examples(const std::string& file) {
  std::ifstream in(file);
  std::vector<Example> out;
  std::string line;
  bool inside = false;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!inside && line == "```console") {
      inside = true;
      continue;
    }
    if (inside && line == "```") {
      inside = false;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("$ softgfx ", 0) == 0) {
      out.push_back({split_command(line.substr(10)), "", n});
    } else if (!out.empty()) {
      out.back().expected += line + "\n";
    }
  }
  return out;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

void run_examples(const std::string& doc) {
  const std::string file = std::string(SOFTGFX_SOURCE_DIR) + "/docs/" + doc;
  const auto examples = console_examples(file);
  ASSERT_FALSE(examples.empty()) << "no console examples in " << file;
  const auto dir = std::filesystem::temp_directory_path() / ("softgfx_docs_" + doc);
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;  // the files earlier examples wrote, which later ones may read
  for (Example e : examples) {
    // Output files (-o, --png) go to a scratch folder; the printed name follows, and so does a
    // later example that reads the file.
    for (std::size_t k = 0; k + 1 < e.args.size(); ++k)
      if (e.args[k] == "-o" || e.args[k] == "--png") {
        written.push_back(e.args[k + 1]);
        const std::string scratch = (dir / e.args[k + 1]).string();
        replace_all(e.expected, e.args[k + 1], scratch);
        e.args[k + 1] = scratch;
      } else if (std::find(written.begin(), written.end(), e.args[k]) != written.end()) {
        e.args[k] = (dir / e.args[k]).string();
      }
    std::ostringstream out, err;
    const int status = run(e.args, out, err);
    EXPECT_EQ(status, 0) << doc << ":" << e.line << ": " << err.str();
    EXPECT_EQ(out.str(), e.expected) << doc << ":" << e.line;
  }
  std::filesystem::remove_all(dir);
}

TEST(DocsExamples, Curves) { run_examples("curves.md"); }
TEST(DocsExamples, Projections) { run_examples("projections.md"); }
TEST(DocsExamples, Radiosity) { run_examples("radiosity.md"); }
TEST(DocsExamples, Raster2d) { run_examples("raster2d.md"); }
TEST(DocsExamples, Raster2dFillClip) { run_examples("raster2d-fill-clip.md"); }
TEST(DocsExamples, Visibility) { run_examples("visibility.md"); }
TEST(DocsExamples, Raster) { run_examples("raster.md"); }

}  // namespace
}  // namespace softgfx::cli
