// The README's examples are run: every `$ build/softgfx ...` line of a fenced block must succeed
// and print the lines that follow it (cmd/console_examples.h: "..." elides, timings are not
// compared).  Input files are taken from the repository; files the examples write go to a scratch
// folder.
// GCC 12 reports std::function inside <regex> as maybe uninitialized when the sanitizer build
// inlines it (a false positive in the library header); the pragma must precede every include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include "cmd/console_examples.h"
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::cli {
namespace {

TEST(Readme, ConsoleExamplesRunAndPrintWhatTheReadmeShows) {
  testing::check_console_examples(std::filesystem::path(SOFTGFX_SOURCE_DIR) / "README.md", /*must_have_examples=*/true);
}

}  // namespace
}  // namespace softgfx::cli
