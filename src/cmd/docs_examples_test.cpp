// Every console example of docs/*.md, run in-process: the documentation shows exactly what the
// commands print (cmd/console_examples.h says how examples are found and compared).  The files are
// listed when the tests start, so a new page or a new example is tested without a change here.
// GCC 12 reports std::function inside <regex> as maybe uninitialized when the sanitizer build
// inlines it (a false positive in the library header); the pragma must precede every include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "cmd/console_examples.h"
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::cli {
namespace {

using testing::check_console_examples;
using testing::console_examples;
using testing::lines_match;

std::vector<std::string> docs_pages() {
  std::vector<std::string> pages;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SOFTGFX_SOURCE_DIR) + "/docs"))
    if (entry.path().extension() == ".md") pages.push_back(entry.path().filename().string());
  std::sort(pages.begin(), pages.end());
  return pages;
}

class DocsPage : public ::testing::TestWithParam<std::string> {};

TEST_P(DocsPage, ConsoleExamplesPrintWhatThePageShows) {
  check_console_examples(std::filesystem::path(SOFTGFX_SOURCE_DIR) / "docs" / GetParam());
}

INSTANTIATE_TEST_SUITE_P(Docs, DocsPage, ::testing::ValuesIn(docs_pages()),
                         [](const ::testing::TestParamInfo<std::string>& page) {
                           std::string name = page.param.substr(0, page.param.size() - 3);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(DocsExamples, TheHarnessFindsTheExamplesOfThePagesThatHaveThem) {
  // Pages known to hold console examples: a harness that found none would pass vacuously.
  for (const char* page : {"curves.md", "radiosity.md", "raytrace.md", "scenes.md", "color.md"})
    EXPECT_FALSE(console_examples(std::filesystem::path(SOFTGFX_SOURCE_DIR) / "docs" / page).empty()) << page;
}

TEST(DocsExamples, ParsingJoinsWrappedJsonContinuationsAndComments) {
  const auto file = std::filesystem::temp_directory_path() / "softgfx-console-parse-test.md";
  {
    std::ofstream out(file);
    out << "text\n```\n$ softgfx draw line 0 0 2 1 --json  # a comment\n{\"a\":1,\n \"b\":2}\n\n"
           "$ build/softgfx render \\\n    --quiet\nwrote x\n$ ls\nnot an output\n```\n"
           "<!-- console: run-only -->\n```console\n$ softgfx color rgb:1,0,0 --to hex\nanything\n```\n";
  }
  const auto ex = console_examples(file);
  std::filesystem::remove(file);
  ASSERT_EQ(ex.size(), 3u);
  EXPECT_EQ(ex[0].command, "draw line 0 0 2 1 --json");
  EXPECT_EQ(ex[0].output, std::vector<std::string>{"{\"a\":1,\"b\":2}"});
  EXPECT_FALSE(ex[0].run_only);
  EXPECT_EQ(ex[1].command, "render --quiet");
  EXPECT_EQ(ex[1].output, std::vector<std::string>{"wrote x"});
  EXPECT_TRUE(ex[2].run_only);
  EXPECT_EQ(ex[2].line, 15);
}

TEST(DocsExamples, EllipsesMatchAnyTextAndAnyLines) {
  EXPECT_TRUE(lines_match({"{\"dim\":3,\"matrix\":[...],\"points\":[[1]]}"}, 0, {"{\"dim\":3,\"matrix\":[[1,0],[0,1]],\"points\":[[1]]}"}, 0));
  EXPECT_FALSE(lines_match({"{\"dim\":3,\"matrix\":[...],\"points\":[[1]]}"}, 0, {"{\"dim\":3,\"matrix\":[[1]],\"points\":[[2]]}"}, 0));
  EXPECT_TRUE(lines_match({"a", "...", "d"}, 0, {"a", "b", "c", "d"}, 0));
  EXPECT_TRUE(lines_match({"a", "...", "d"}, 0, {"a", "d"}, 0));
  EXPECT_FALSE(lines_match({"a", "...", "d"}, 0, {"a", "b", "c"}, 0));
  EXPECT_FALSE(lines_match({"a (1+1)"}, 0, {"a 11"}, 0));  // no other character is special
  EXPECT_EQ(testing::without_timings("load 0.173 ms, render 12 ms"), "load # ms, render # ms");
}

}  // namespace
}  // namespace softgfx::cli
