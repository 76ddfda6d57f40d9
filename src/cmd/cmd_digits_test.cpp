// --digits N on curve (every kind) and clip (line and polygon), as transform --digits: the default
// output unchanged (every digit, reading back exactly), --digits N the results rounded to N decimal
// places for display, values outside 0..15 an error.  Expected values are worked by hand.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& extra) {
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(Digits, CurveBezierRoundsThePoints) {
  // The cubic 0,0 0,1 1,1 1,0 at t = 1/3: x = 3t²(1 − t) + t³ = 7/27 = 0.259259259..., y = 3t(1 − t) =
  // 2/3.
  const std::vector<std::string> a = {"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.3333333333333333"};
  const auto exact = run_json(a);
  EXPECT_NEAR(exact["points"][0][0].get<double>(), 7.0 / 27, 1e-15);
  EXPECT_NEAR(exact["points"][0][1].get<double>(), 2.0 / 3, 1e-15);
  const auto six = run_json(with(a, {"--digits", "6"}));
  EXPECT_EQ(six["points"][0][0].get<double>(), 0.259259);
  EXPECT_EQ(six["points"][0][1].get<double>(), 0.666667);
  const auto zero = run_json(with(a, {"--digits", "0"}));
  EXPECT_EQ(zero["points"], nlohmann::json::parse("[[0, 1]]"));
  // Text output: the same values, as format_number writes them.
  const auto text = run_cli(with(a, {"--digits", "6"}));
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_EQ(text.out, "(0.259259, 0.666667)\n");
  // Without --digits the output is what it always was: every digit.
  const auto plain = run_cli(a);
  EXPECT_NE(plain.out, text.out);
  EXPECT_EQ(plain.out.find("(0.25925925925925"), 0u) << plain.out;
}

TEST(Digits, EveryCurveKindTakesIt) {
  // B-spline of degree 1 through 0,0 3,1 (clamped knots 0,0,1,1): C(T) = T·(3, 1); T = 0.1 →
  // (0.3, 0.1) rounded to 2 places.
  const auto b = run_json({"curve", "bspline", "--points", "0,0 3,1", "--degree", "1", "--samples", "3", "--digits", "2"});
  EXPECT_EQ(b["points"], nlohmann::json::parse("[[0, 0], [1.5, 0.5], [3, 1]]"));
  // Hermite from (0,0) to (1,0) with tangents (1,0), (1,0) is the line x = t: at t = 1/3, x = 1/3.
  const auto h = run_json({"curve", "hermite", "--points", "0,0 1,0", "--tangents", "1,0 1,0", "--at",
                           "0.3333333333333333", "--digits", "3"});
  EXPECT_EQ(h["points"][0][0].get<double>(), 0.333);
  EXPECT_EQ(h["points"][0][1].get<double>(), 0);
  // Lagrange through y = x² at x = 0.1: 0.01 (computed as a sum of basis terms, so the exact output
  // need not be 0.01; rounded it is).
  const auto l = run_json({"curve", "lagrange", "--points", "0,0 1,1 3,9", "--at", "0.1", "--digits", "6"});
  EXPECT_EQ(l["y"].get<double>(), 0.01);
  const auto lt = run_cli({"curve", "lagrange", "--points", "0,0 1,1 3,9", "--at", "0.1", "--digits", "6"});
  EXPECT_EQ(lt.out, "y = 0.01\n");
  const auto ls = run_json({"curve", "lagrange", "--points", "0,0 1,1 3,9", "--samples", "4", "--digits", "4"});
  // x = 0, 1, 2, 3 → y = x².
  EXPECT_EQ(ls["points"], nlohmann::json::parse("[[0, 0], [1, 1], [2, 4], [3, 9]]"));
  // 3D points round every coordinate.
  const auto p3 = run_json({"curve", "bezier", "--points", "0,0,0 1,1,1", "--at", "0.3333333333333333", "--digits", "1"});
  EXPECT_EQ(p3["points"], nlohmann::json::parse("[[0.3, 0.3, 0.3]]"));
}

TEST(Digits, TracesKeepEveryDigit) {
  const std::vector<std::string> a = {"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.3333333333333333", "--trace"};
  const auto exact = run_json(a), six = run_json(with(a, {"--digits", "6"}));
  EXPECT_EQ(exact["trace"], six["trace"]);
  EXPECT_NE(exact["points"], six["points"]);
}

TEST(Digits, ClipLineRoundsTheSegment) {
  // 0,0 → 3,1 against the unit window leaves at x = 1, y = 1/3.
  const std::vector<std::string> a = {"clip", "line", "0", "0", "3", "1", "--window", "0", "0", "1", "1"};
  for (const char* algo : {"cohen-sutherland", "liang-barsky"}) {
    const auto exact = run_json(with(a, {"--algo", algo}));
    EXPECT_NEAR(exact["segment"][3].get<double>(), 1.0 / 3, 1e-15) << algo;
    const auto six = run_json(with(a, {"--algo", algo, "--digits", "6"}));
    EXPECT_EQ(six["segment"], nlohmann::json::parse("[0, 0, 1, 0.333333]")) << algo;
  }
  const auto cb = run_json({"clip", "line", "0", "0", "3", "1", "--polygon", "0,0 1,0 1,1 0,1", "--digits", "2"});
  EXPECT_EQ(cb["segment"], nlohmann::json::parse("[0, 0, 1, 0.33]"));
  const auto text = run_cli(with(a, {"--digits", "4"}));
  EXPECT_EQ(text.out, "cohen-sutherland: visible (0, 0) -> (1, 0.3333)\n");
  // A trace is the same with and without it.
  EXPECT_EQ(run_json(with(a, {"--trace"}))["trace"], run_json(with(a, {"--trace", "--digits", "3"}))["trace"]);
}

TEST(Digits, ClipPolygonRoundsTheVertices) {
  // The triangle 0,0 3,1 0,1 in the unit window: its edge 0,0 → 3,1 leaves at (1, 1/3), so the
  // clipped polygon is 0,0 1,1/3 1,1 0,1 (area 1 − 1/6 = 5/6).
  const std::vector<std::string> a = {"clip", "polygon", "0,0 3,1 0,1", "--window", "0", "0", "1", "1"};
  const auto six = run_json(with(a, {"--digits", "6"}));
  bool third = false;
  for (const auto& v : six["polygon"]) {
    for (const auto& c : v) {
      const double x = c.get<double>();
      EXPECT_EQ(x, std::round(x * 1e6) / 1e6) << v.dump();
    }
    third = third || v == nlohmann::json::parse("[1, 0.333333]");
  }
  EXPECT_TRUE(third) << six.dump();
  const auto text = run_cli(with(a, {"--digits", "3"}));
  EXPECT_NE(text.out.find("1,0.333"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("(area 0.833)"), std::string::npos) << text.out;
  // Weiler–Atherton's polygons too.
  const auto wa = run_json({"clip", "polygon", "0,0 3,1 0,1", "--clip", "0,0 1,0 1,1 0,1", "--digits", "2"});
  bool found = false;
  for (const auto& p : wa["polygons"])
    for (const auto& v : p) found = found || v == nlohmann::json::parse("[1, 0.33]");
  EXPECT_TRUE(found) << wa.dump();
}

TEST(Digits, OutOfRangeIsAnError) {
  for (const char* d : {"-1", "16", "x", "1.5"}) {
    for (const std::vector<std::string>& a :
         {std::vector<std::string>{"curve", "bezier", "--points", "0,0 1,1", "--at", "0.5", "--digits", d},
          std::vector<std::string>{"curve", "lagrange", "--points", "0,0 1,1", "--at", "0.5", "--digits", d},
          std::vector<std::string>{"clip", "line", "0", "0", "3", "1", "--window", "0", "0", "1", "1", "--digits", d},
          std::vector<std::string>{"clip", "polygon", "0,0 3,1 0,1", "--window", "0", "0", "1", "1", "--digits", d}}) {
      const auto r = run_cli(a);
      EXPECT_TRUE(is_contract_error(r)) << a[0] << " " << a[1] << " --digits " << d << ": " << r.err;
      EXPECT_NE(r.err.find("--digits"), std::string::npos) << r.err;
    }
  }
}

}  // namespace
}  // namespace softgfx::cli
