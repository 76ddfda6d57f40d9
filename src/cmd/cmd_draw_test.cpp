// In-process tests of `softgfx draw`: outputs against hand-worked cases, and every malformed
// argument rejected with the contract's one-line error and exit status 2.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::Result;
using testing::run_cli;
using testing::run_json;

TEST(DrawCommand, LineJsonHandWorked) {
  // (−5,−3)→(4,2): dx = 9, dy = 5, d = 2·5 − 9 = 1, E adds 10, NE adds −8:
  // 1 NE, −7 E, 3 NE, −5 E, 5 NE, −3 E, 7 NE, −1 E, 9 NE.
  const auto j = run_json({"draw", "line", "-5", "-3", "4", "2", "--trace"});
  const nlohmann::json expected = {{-5, -3}, {-4, -2}, {-3, -2}, {-2, -1}, {-1, -1}, {0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}};
  EXPECT_EQ(j["pixels"], expected);
  ASSERT_EQ(j["trace"].size(), 9u);
  const int d[] = {1, -7, 3, -5, 5, -3, 7, -1, 9};
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(j["trace"][i]["d"], d[i]) << "step " << i;
    EXPECT_EQ(j["trace"][i]["step"], d[i] > 0 ? "NE" : "E") << "step " << i;
    EXPECT_EQ(j["trace"][i]["x"], expected[i + 1][0]);
    EXPECT_EQ(j["trace"][i]["y"], expected[i + 1][1]);
  }
  // The DDA on the same line: y = −3 + 5i/9 rounded: −2.44, −1.89, −1.33, −0.78, −0.22, 0.33, ...
  const auto k = run_json({"draw", "line", "-5", "-3", "4", "2", "--algo", "dda"});
  EXPECT_EQ(k["pixels"], (nlohmann::json{{-5, -3}, {-4, -2}, {-3, -2}, {-2, -1}, {-1, -1}, {0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
}

TEST(DrawCommand, CircleAndEllipseSets) {
  // R = 1: (0,±1), (±1,0).
  auto j = run_json({"draw", "circle", "2", "-3", "1"});
  std::set<std::pair<int, int>> got;
  for (const auto& p : j["pixels"]) got.insert({p[0].get<int>(), p[1].get<int>()});
  EXPECT_EQ(got, (std::set<std::pair<int, int>>{{2, -2}, {2, -4}, {1, -3}, {3, -3}}));
  EXPECT_EQ(j["count"], 4);
  // Ellipse A = 3, B = 2: d1 = −11.75 E, 0.25 SE; d2 = −11 SE.
  j = run_json({"draw", "ellipse", "0", "0", "3", "2", "--trace"});
  EXPECT_EQ(j["pixels"].size(), 12u);
  EXPECT_EQ(j["trace"][0]["d"], -11.75);
  EXPECT_EQ(j["trace"][1]["d"], 0.25);
  EXPECT_EQ(j["trace"][2]["d"], -11);
  EXPECT_EQ(j["trace"][2]["region"], 2);
  EXPECT_EQ(j["trace"][2]["step"], "SE");
  EXPECT_EQ(j["trace"][0]["d1"], -11.75);  // the notes' names: d1 in region 1, d2 in region 2
  EXPECT_EQ(j["trace"][2]["d2"], -11);
  // Midpoint circle R = 3: h = 1 − 3 = −2 → E (h += 3), then h = 1 → SE.
  j = run_json({"draw", "circle", "0", "0", "3", "--trace"});
  ASSERT_EQ(j["trace"].size(), 2u);
  EXPECT_EQ(j["trace"][0]["h"], -2);
  EXPECT_EQ(j["trace"][1]["h"], 1);
  EXPECT_EQ(j["trace"][1]["step"], "SE");
  // Flat ellipse finish: no decision for (10,0).
  j = run_json({"draw", "ellipse", "0", "0", "10", "1", "--trace"});
  EXPECT_TRUE(j["trace"].back()["d"].is_null());
  // Explicit and polygon.
  j = run_json({"draw", "circle", "0", "0", "3", "--algo", "polygon", "--segments", "4"});
  EXPECT_EQ(j["count"], 12);
  j = run_json({"draw", "circle", "0", "0", "0", "--algo", "explicit"});
  EXPECT_EQ(j["pixels"], (nlohmann::json{{0, 0}}));
}

TEST(DrawCommand, PolygonCircleTraceHasAnAngleColumn) {
  // R = 3, N = 4: the vertices (3,0), (0,3), (−3,0), (0,−3) at 0, 90, 180, 270 degrees; d keeps
  // the key every trace row has and holds the same angle.
  const auto j = run_json({"draw", "circle", "0", "0", "3", "--algo", "polygon", "--segments", "4", "--trace"});
  ASSERT_EQ(j["trace"].size(), 4u);
  const int xs[4] = {3, 0, -3, 0}, ys[4] = {0, 3, 0, -3};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& row = j["trace"][k];
    EXPECT_EQ(row["x"], xs[k]) << k;
    EXPECT_EQ(row["y"], ys[k]) << k;
    EXPECT_EQ(row["angle"], 90 * static_cast<int>(k)) << k;
    EXPECT_EQ(row["d"], row["angle"]) << k;
    EXPECT_EQ(row["step"], "vertex") << k;
  }
  // The text table's legend says what d is here, and the table shows the angle column.
  const Result r = run_cli({"draw", "circle", "0", "0", "3", "--algo", "polygon", "--segments", "4", "--trace"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("d = angle = 360k/N"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("decision variable tested"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("angle"), r.out.rfind("angle")) << "legend and column header: " << r.out;
  // The other circles keep their legends.
  EXPECT_NE(run_cli({"draw", "circle", "0", "0", "3", "--trace"}).out.find("h = the decision variable tested"), std::string::npos);
}

TEST(DrawCommand, TextOutput) {
  const Result r = run_cli({"draw", "line", "0", "0", "4", "2", "--trace"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("bresenham line (0,0) -> (4,2): 5 pixels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(0,0) (1,0) (2,1) (3,1) (4,2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("trace"), std::string::npos);
}

TEST(DrawCommand, MalformedArgumentsAreExit2WithOneLine) {
  const std::vector<std::vector<std::string>> bad = {
      {"draw"},
      {"draw", "square", "0", "0", "1"},
      {"draw", "line", "0", "0", "5"},
      {"draw", "line", "0", "0", "5", "2", "7"},
      {"draw", "line", "0", "0", "5", "2.5"},
      {"draw", "line", "0", "0", "5", "nan"},
      {"draw", "line", "0", "0", "inf", "1"},
      {"draw", "line", "0", "0", "", "1"},
      {"draw", "line", "0x", "0", "1", "1"},
      {"draw", "line", "0", "0", "1e3", "1"},
      {"draw", "line", "0", "0", "1000001", "1"},
      {"draw", "line", "-1000001", "0", "1", "1"},
      {"draw", "line", "0", "0", "99999999999", "1"},
      {"draw", "line", "0", "0", "1", "1", "--algo", "wu"},
      {"draw", "line", "0", "0", "1", "1", "--bogus"},
      {"draw", "circle", "0", "0"},
      {"draw", "circle", "0", "0", "-1"},
      {"draw", "circle", "0", "0", "1000001"},
      {"draw", "circle", "0", "0", "5", "--algo", "bresenham"},
      {"draw", "circle", "0", "0", "5", "--algo", "polygon", "--segments", "2"},
      {"draw", "circle", "0", "0", "5", "--algo", "polygon", "--segments", "100001"},
      {"draw", "circle", "0", "0", "5", "--algo", "polygon", "--segments", "six"},
      {"draw", "circle", "0", "0", "5", "--segments", "0"},
      {"draw", "ellipse", "0", "0", "5"},
      {"draw", "ellipse", "0", "0", "-5", "2"},
      {"draw", "ellipse", "0", "0", "5", "-2"},
      {"draw", "ellipse", "0", "0", "32768", "2"},
      {"draw", "ellipse", "0", "0", "2", "40000"},
      {"draw", "ellipse", "1000001", "0", "2", "2"},
      {"draw", "ellipse", "0", "0", "2", "2", "--algo", "bresenham"},
      {"draw", "line", "0", "0", "3", "3", "--zoom", "4"},
      {"draw", "line", "0", "0", "3", "3", "--size", "4x4"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--size", "4"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--size", "0x4"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--size", "16385x4"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--size", "ax4"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--zoom", "0"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--zoom", "1025"},
      {"draw", "line", "0", "0", "3", "3", "--png", "out.png", "--zoom", "x"},
      // Images beyond 16384 × 16384 are rejected before anything is written.
      {"draw", "line", "0", "0", "20000", "0", "--png", "out.png"},
      {"draw", "circle", "0", "0", "600", "--png", "out.png", "--zoom", "16"},
  };
  for (const auto& args : bad) {
    std::string cmd;
    for (const auto& a : args) cmd += a + " ";
    for (const bool json : {false, true}) {
      auto a = args;
      if (json) a.push_back("--json");
      const Result r = run_cli(a);
      EXPECT_EQ(r.status, 2) << cmd << " -> " << r.err;
      EXPECT_EQ(r.out, "") << cmd;
      EXPECT_EQ(r.err.rfind("softgfx: error: ", 0), 0u) << cmd << " -> " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << cmd << " -> " << r.err;
    }
  }
}

TEST(DrawCommand, ErrorsNameTheArgument) {
  EXPECT_NE(run_cli({"draw", "line", "0", "0", "5", "x"}).err.find("Y1"), std::string::npos);
  EXPECT_NE(run_cli({"draw", "ellipse", "0", "0", "5", "40000"}).err.find("argument B"), std::string::npos);
  EXPECT_NE(run_cli({"draw", "circle", "0", "0", "5", "--algo", "polygon", "--segments", "1"}).err.find("--segments"),
            std::string::npos);
}

TEST(DrawCommand, ContractLimitsAreAccepted) {
  auto j = run_json({"draw", "line", "1000000", "-1000000", "999995", "-999998"});
  EXPECT_EQ(j["pixels"][0], (nlohmann::json{1000000, -1000000}));
  EXPECT_EQ(j["count"], 6);
  j = run_json({"draw", "circle", "-1000000", "1000000", "2", "--algo", "polygon", "--segments", "3"});
  EXPECT_EQ(j["pixels"][0], (nlohmann::json{-999998, 1000000}));  // vertex k = 0 at (xc + R, yc)
  // A flat ellipse at the semi-axis limit: rows y = ±1 out to x_s, then the shared axis row.
  j = run_json({"draw", "ellipse", "0", "0", "32767", "1"});
  std::set<std::pair<int, int>> got;
  for (const auto& p : j["pixels"]) got.insert({p[0].get<int>(), p[1].get<int>()});
  for (auto v : {std::pair{32767, 0}, {-32767, 0}, {0, 1}, {0, -1}}) EXPECT_TRUE(got.count(v)) << v.first << "," << v.second;
}

}  // namespace
}  // namespace softgfx::cli
