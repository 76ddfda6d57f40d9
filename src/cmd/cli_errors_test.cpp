// Usage errors in the CLI's own words: a misspelt command or option at any level gets "did you
// mean" and the choices, a point list split by the shell gets the hint to quote it, and no message
// of the option parser's (CLI11's) wording reaches the user.  All are exit status 2 with one line.
#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(CliErrors, MisspeltTopLevelCommandSuggestsTheNearest) {
  auto r = run_cli({"trnsform", "rotate(90)"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "unknown command 'trnsform' (did you mean transform?)")) << r.err;
  EXPECT_TRUE(has(r.err, "compare")) << r.err;  // the list of commands
}

TEST(CliErrors, MisspeltSubcommandSuggestsTheNearestAndListsTheChoices) {
  auto r = run_cli({"draw", "lien", "0", "0", "3", "3"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: draw: unknown command 'lien' (did you mean line?); choose line, circle or ellipse\n");
  r = run_cli({"fill", "polygn", "0,0 4,0 2,3"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "(did you mean polygon?)")) << r.err;
  // Far from every name: no guess, but the choices.
  r = run_cli({"curve", "zzzzzz"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_FALSE(has(r.err, "did you mean")) << r.err;
  EXPECT_TRUE(has(r.err, "bezier")) << r.err;
}

TEST(CliErrors, MissingSubcommandNamesTheChoices) {
  auto r = run_cli({"draw"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: draw: a command is required: line, circle or ellipse\n");
  r = run_cli({});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "a command is required")) << r.err;
}

TEST(CliErrors, MisspeltOptionSuggestsTheNearestAndListsTheOptions) {
  auto r = run_cli({"draw", "line", "0", "0", "3", "3", "--tarce"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "draw line: unknown option --tarce (did you mean --trace?); its options are ")) << r.err;
  EXPECT_TRUE(has(r.err, "--algo")) << r.err;
  r = run_cli({"render", "--sampels", "4"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "(did you mean --samples?)")) << r.err;
  r = run_cli({"transform", "rotate(90)", "--jsn"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "(did you mean --json?)")) << r.err;
}

TEST(CliErrors, OptionBeforeTheCommandIsNamed) {
  auto r = run_cli({"--verison"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "unknown option --verison (did you mean --version?)")) << r.err;
  r = run_cli({"draw", "--foo"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: draw: unknown option --foo (a command comes first: line, circle or ellipse)\n");
  EXPECT_EQ(run_cli({"--version"}).status, 0);
}

TEST(CliErrors, UnquotedPointListGetsTheHintToQuoteIt) {
  auto r = run_cli({"fill", "polygon", "0,0", "4,0", "2,3"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: fill polygon: a list of points is one argument; quote it: \"0,0 4,0 2,3\"\n");
  // Negative coordinates are points too, and an option's list is found the same way.
  r = run_cli({"transform", "translate(1,1)", "--apply", "-1,0", "0,-2"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: transform: a list of points is one argument; quote it: \"-1,0 0,-2\"\n");
}

TEST(CliErrors, WrongArgumentCountsAreInOurWords) {
  auto r = run_cli({"draw", "line", "0", "0", "3"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  for (const char* cli11 : {"At least", "At Most", "required but received", "Expected", "Could not convert"})
    EXPECT_FALSE(has(r.err, cli11)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: draw line: Y1 is required (usage: softgfx draw line X0 Y0 X1 Y1 [options])\n");
  r = run_cli({"clip", "line", "0", "0", "1", "1", "--window", "0", "0", "1"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "clip line: --window: takes 4 values, got 3 (usage: softgfx clip line X0 Y0 X1 Y1 [options])"))
      << r.err;
  r = run_cli({"draw", "line", "0", "0", "3", "3", "--algo"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "draw line: --algo: needs a value")) << r.err;
}

TEST(CliErrors, ExtraPositionalShowsTheUsage) {
  auto r = run_cli({"color", "rgb:1,0,0", "rgb:0,1,0", "--to", "hex"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "unexpected argument 'rgb:0,1,0' (usage: softgfx color")) << r.err;
}

TEST(CliErrors, ValuesThatDoNotConvertNameTheOptionAndTheKind) {
  auto r = run_cli({"render", "--samples", "many"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_FALSE(has(r.err, "Could not convert")) << r.err;
  EXPECT_TRUE(has(r.err, "--samples")) << r.err;
  EXPECT_TRUE(has(r.err, "'many'")) << r.err;
}

TEST(CliErrors, MissingRequiredOptionShowsTheUsage) {
  auto r = run_cli({"fill", "flood"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_TRUE(has(r.err, "usage: softgfx fill flood")) << r.err;
  EXPECT_FALSE(has(r.err, "RequiredError")) << r.err;
}

TEST(CliErrors, NegativeNumbersAreNotTakenForOptions) {
  auto r = run_cli({"draw", "line", "-5", "-3", "4", "2", "--json"});
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(CliErrors, HelpStillWorksAtEveryLevel) {
  EXPECT_EQ(run_cli({"--help"}).status, 0);
  EXPECT_EQ(run_cli({"draw", "--help"}).status, 0);
  EXPECT_EQ(run_cli({"draw", "line", "--help"}).status, 0);
}

}  // namespace
}  // namespace softgfx::cli
