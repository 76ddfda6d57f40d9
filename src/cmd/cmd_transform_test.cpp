#include <cmath>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;

TEST(CmdTransform, JsonHasDimMatrixAndDividedPoints) {
  auto r = run_cli({"transform", "rotate(90)", "--apply", "1,0 0,2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = r.json();
  EXPECT_EQ(j["dim"], 2);
  ASSERT_EQ(j["matrix"].size(), 3u);
  EXPECT_NEAR(j["matrix"][0][1].get<double>(), -1, 1e-15);
  EXPECT_NEAR(j["points"][0][0].get<double>(), 0, 1e-15);
  EXPECT_NEAR(j["points"][0][1].get<double>(), 1, 1e-15);
  EXPECT_NEAR(j["points"][1][0].get<double>(), -2, 1e-15);
}

TEST(CmdTransform, PerspectivePointsAreDividedByW) {
  // perspective(d): x' = x·d/(z + d).  d = 2, P = (4, 2, 6): x' = 8/8 = 1, y' = 0.5.
  auto r = run_cli({"transform", "perspective(2)", "--apply", "4,2,6", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto p = r.json()["points"][0];
  EXPECT_NEAR(p[0].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(p[1].get<double>(), 0.5, 1e-15);
  EXPECT_EQ(r.json()["matrix"][3][2].get<double>(), 0.5);
}

TEST(CmdTransform, NegativeNumbersArePlainArguments) {
  auto r = run_cli({"transform", "translate(-1,-2)", "--apply", "-1,2 3,4", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["points"][0][0].get<double>(), -2);
  EXPECT_EQ(r.json()["points"][1][1].get<double>(), 2);
}

TEST(CmdTransform, NumbersPrintInShortestRoundTripForm) {
  auto r = run_cli({"transform", "translate(0.1,0.2)"});
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("0.1"), std::string::npos);
  EXPECT_EQ(r.out.find("0.1000000"), std::string::npos);
  auto j = run_cli({"transform", "translate(0.1,0.2)", "--json"});
  EXPECT_NE(j.out.find("0.1]"), std::string::npos) << j.out;
  EXPECT_EQ(j.out.find("0.1000"), std::string::npos) << j.out;
}

TEST(CmdTransform, BadInputIsExitTwoWithOneLine) {
  const std::vector<std::vector<std::string>> bad = {
      {"transform", "spin(3)"},
      {"transform", "rotate_axis(0,0,0,1,1,1)"},
      {"transform", "rotate(nan)"},
      {"transform", "rotate(30) garbage("},
      {"transform", ""},
      {"transform", "rotate(3) rotate_x(3)"},
      {"transform", "rotate(3)", "--apply", "1,2,3"},
      {"transform", "rotate(3)", "--apply", "1,x"},
      {"transform", "rotate(3)", "--apply", ""},
      {"transform", "rotate(3)", "--json", "--bogus"},
      {"transform"},
      {"transform", "perspective(2)", "--apply", "0,0,-2"},  // w = 0: a point at infinity
      {"nosuchcommand"},
      {},
  };
  for (const auto& args : bad) {
    auto r = run_cli(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_TRUE(is_contract_error(r)) << joined << " -> status " << r.status << " err " << r.err << " out " << r.out;
  }
  auto r = run_cli({"transform", "translate(1,2,3) rotate_axis(0,0,0,1,1,1)"});
  EXPECT_EQ(r.err, "softgfx: error: transform: column 18: rotate_axis takes 7 arguments, got 6\n");
}

TEST(CmdTransform, HelpAndVersionExitZero) {
  auto h = run_cli({"--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("transform"), std::string::npos);
  auto th = run_cli({"transform", "--help"});
  EXPECT_EQ(th.status, 0);
  EXPECT_NE(th.out.find("Usage: softgfx transform"), std::string::npos);
  auto v = run_cli({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("softgfx ", 0), 0u);
}

}  // namespace
}  // namespace softgfx::cli

namespace softgfx::cli {
namespace {

TEST(CmdTransformDigits, RoundsTheDisplayedNumbers) {
  // rotate(90): cos 90° is 6.123233995736766e-17 in doubles; at 6 places it is 0.
  auto plain = testing::run_cli({"transform", "rotate(90)"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_NE(plain.out.find("6.123233995736766e-17"), std::string::npos) << plain.out;
  auto r = testing::run_cli({"transform", "rotate(90)", "--digits", "6"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "2D transform (3x3, p' = M p):\n  [0, -1, 0]\n  [1, 0, 0]\n  [0, 0, 1]\n");
}

TEST(CmdTransformDigits, JsonPointsOfTheAxisRotation) {
  // 120° about (1,1,1) permutes the axes: x → y, exactly in reals; the doubles leave ~1e-16.
  auto r = testing::run_cli({"transform", "rotate_axis(0,0,0,1,1,1,120)", "--apply", "1,0,0", "--json", "--digits", "6"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["points"].dump(), "[[0.0,1.0,0.0]]");
  EXPECT_EQ(j["matrix"][0].dump(), "[0.0,0.0,1.0,0.0]");
  // 0.1 survives 6 places, 1/3 is cut to 6.
  r = testing::run_cli({"transform", "scale(0.1,0.333333333333)", "--json", "--digits", "6"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["matrix"][0][0].get<double>(), 0.1);
  EXPECT_EQ(r.json()["matrix"][1][1].get<double>(), 0.333333);
}

TEST(CmdTransformDigits, OutOfRangeIsAUsageError) {
  for (const char* d : {"-1", "16", "x"}) {
    auto r = testing::run_cli({"transform", "rotate(90)", "--digits", d});
    EXPECT_TRUE(testing::is_contract_error(r)) << d << ": " << r.err;
    EXPECT_NE(r.err.find("--digits"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace softgfx::cli
