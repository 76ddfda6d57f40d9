// The curve and surface subcommands, in-process, against hand-computed values of the contract.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cmd/cli.h"
#include "cmd/cli_test_util.h"
#include "cmd/image_files.h"

namespace softgfx::cli {
namespace {

using testing::Result;
using testing::run_cli;

nlohmann::json run_curve_json(std::vector<std::string> args) {
  args.push_back("--json");
  const Result r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_error(const std::vector<std::string>& args, int status = 2) {
  const Result r = run_cli(args);
  std::string joined;
  for (const auto& a : args) joined += a + " ";
  EXPECT_EQ(r.status, status) << joined;
  EXPECT_TRUE(r.out.empty()) << joined;
  EXPECT_EQ(r.err.rfind("softgfx: error: ", 0), 0u) << joined << "-> " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "-> " << r.err;
}

void expect_point(const nlohmann::json& p, std::vector<double> want, const std::string& what) {
  ASSERT_EQ(p.size(), want.size()) << what;
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(p[k].get<double>(), want[k], 1e-12) << what << " coordinate " << k;
}

TEST(CurveCli, BezierAtAndSamples) {
  // The cubic (0,0) (0,1) (1,1) (1,0): at 1/2, (0.5, 0.75); at 1/4, (10/64, 36/64).
  auto j = run_curve_json({"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.5"});
  ASSERT_EQ(j["points"].size(), 1u);
  expect_point(j["points"][0], {0.5, 0.75}, "T = 0.5");
  j = run_curve_json({"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--samples", "5"});
  ASSERT_EQ(j["points"].size(), 5u);
  expect_point(j["points"][0], {0, 0}, "T = 0");
  expect_point(j["points"][1], {10.0 / 64, 36.0 / 64}, "T = 1/4");
  expect_point(j["points"][4], {1, 0}, "T = 1");
  // 3D, and negative coordinates as plain arguments.
  j = run_curve_json({"curve", "bezier", "--points", "-1,2,0 3,4,8", "--at", "0.25"});
  expect_point(j["points"][0], {0, 2.5, 2}, "3D line");
}

TEST(CurveCli, BsplineDefaultKnotsAreClampedUniform) {
  // Clamped quadratic over 0,0,0,1/3,2/3,1,1,1: the curve starts and ends at the end points.  At
  // T = 1/6 (t = 1/6, first span) de Boor's first level gives P0/2 + P1/2 (α = 1/2) and
  // 3P1/4 + P2/4 (α = 1/4), the second averages them (α = 1/2): P0/4 + 5P1/8 + P2/8.
  auto j = run_curve_json({"curve", "bspline", "--points", "0,0 8,8 16,0 24,8 32,0", "--degree", "2", "--samples", "7"});
  ASSERT_EQ(j["points"].size(), 7u);
  expect_point(j["points"][0], {0, 0}, "start");
  expect_point(j["points"][6], {32, 0}, "end");
  expect_point(j["points"][1], {0.25 * 0 + 0.625 * 8 + 0.125 * 16, 0.625 * 8}, "T = 1/6");
  // Custom uniform knots 0..7, cubic: at T = 0 (t = 3) the 1-4-1 average of the first three points.
  j = run_curve_json({"curve", "bspline", "--points", "0,0 6,0 6,6 0,6", "--degree", "3", "--knots", "0,1,2,3,4,5,6,7", "--at", "0"});
  expect_point(j["points"][0], {(0 + 24 + 6) / 6.0, 1}, "uniform cubic at t_3");
}

TEST(CurveCli, HermiteAndLagrange) {
  auto j = run_curve_json({"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1 0,-1", "--at", "0.5"});
  expect_point(j["points"][0], {0.5, 0.25}, "hermite at 1/2");
  j = run_curve_json({"curve", "hermite", "--points", "0,0,0 1,0,2", "--tangents", "0,1,0 0,-1,0", "--samples", "2"});
  expect_point(j["points"][1], {1, 0, 2}, "hermite end");
  j = run_curve_json({"curve", "lagrange", "--points", "0,1 1,3 2,7", "--at", "3"});
  EXPECT_NEAR(j["y"].get<double>(), 13, 1e-12);  // x² + x + 1
  j = run_curve_json({"curve", "lagrange", "--points", "0,1 1,3 2,7", "--at", "-0.5"});
  EXPECT_NEAR(j["y"].get<double>(), 0.75, 1e-12);
}

TEST(CurveCli, SurfaceBezierLayoutIsRowMajorWithIAlongU) {
  // Degree 1 in U, 2 in V: P[i*3 + j].  At (U, V) = (1, 0): P[3]; the bilinear centre is the average.
  auto j = run_curve_json({"surface", "bezier", "--size", "1,2", "--points", "0,0,0 1,0,0 2,0,0 0,1,0 1,1,0 2,1,5", "--at", "1,0"});
  expect_point(j["points"][0], {0, 1, 0}, "P10");
  j = run_curve_json({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--at", "0.5,0.5"});
  expect_point(j["points"][0], {0.5, 0.5, 0.25}, "bilinear centre");
}

TEST(CurveCli, TextOutputIsReadable) {
  const Result r = run_cli({"curve", "bezier", "--points", "0,0 2,2", "--samples", "3"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "(0, 0)\n(1, 1)\n(2, 2)\n");
  EXPECT_EQ(run_cli({"curve", "lagrange", "--points", "0,1 1,3", "--at", "2"}).out, "y = 5\n");
}

TEST(CurveCli, BadInputIsExitTwoWithOneLine) {
  expect_error({"curve", "bezier", "--points", "0,0 1,1"});                       // neither --at nor --samples
  expect_error({"curve", "bezier", "--points", "0,0 1,1", "--at", "0.5", "--samples", "3"});
  expect_error({"curve", "bezier", "--points", "0,0 1,1", "--at", "1.5"});
  expect_error({"curve", "bezier", "--points", "0,0 1,1", "--at", "nan"});
  expect_error({"curve", "bezier", "--points", "0,0 1,1", "--samples", "0"});
  expect_error({"curve", "bezier", "--points", "0,0 1,1,1", "--at", "0"});        // mixed dimensions
  expect_error({"curve", "bezier", "--points", "0,0 2e6,0", "--at", "0"});        // beyond 10^6
  expect_error({"curve", "bezier", "--points", "1,2,3,4", "--at", "0"});
  expect_error({"curve", "bspline", "--points", "0,0 1,1 2,0", "--degree", "3", "--at", "0"});
  expect_error({"curve", "bspline", "--points", "0,0 1,1 2,0", "--degree", "1", "--knots", "0,1,2", "--at", "0"});
  expect_error({"curve", "bspline", "--points", "0,0 1,1 2,0", "--degree", "1", "--knots", "0,2,1,3,4", "--at", "0"});
  expect_error({"curve", "bspline", "--points", "0,0 1,1 2,0", "--degree", "x", "--at", "0"});
  expect_error({"curve", "hermite", "--points", "0,0 1,0 2,0", "--tangents", "0,1 0,1", "--at", "0"});
  expect_error({"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1", "--at", "0"});
  expect_error({"curve", "lagrange", "--points", "0,1 1,3 0,7", "--at", "3"});
  expect_error({"curve", "lagrange", "--points", "0,1,2", "--at", "3"});
  expect_error({"curve", "spiral", "--points", "0,0", "--at", "0"});
  expect_error({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 1,1,1", "--at", "0,0"});
  expect_error({"surface", "bezier", "--size", "1.5,1", "--points", "0,0,0 1,1,1", "--at", "0,0"});
  expect_error({"surface", "bezier", "--size", "0,0", "--points", "0,0,0", "--at", "0,2"});
  expect_error({"surface", "bezier", "--size", "0,0", "--points", "0,0,0", "--at", "0"});
}

TEST(CurveCli, BezierTraceIsDeCasteljausTriangle) {
  // The quadratic (0,0) (2,4) (4,0) at t = 1/2: level 1 the legs' midpoints (1,2), (3,2), level 2
  // their midpoint (2,2) = P(1/2).
  auto j = run_curve_json({"curve", "bezier", "--points", "0,0 2,4 4,0", "--at", "0.5", "--trace"});
  expect_point(j["points"][0], {2, 2}, "P(1/2)");
  const auto& rows = j["trace"];
  ASSERT_EQ(rows.size(), 6u);
  const double want[6][4] = {{0, 0, 0, 0}, {0, 1, 2, 4}, {0, 2, 4, 0}, {1, 0, 1, 2}, {1, 1, 3, 2}, {2, 0, 2, 2}};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(rows[k]["r"], want[k][0]) << "row " << k;
    EXPECT_EQ(rows[k]["i"], want[k][1]) << "row " << k;
    EXPECT_EQ(rows[k]["x"].get<double>(), want[k][2]) << "row " << k;
    EXPECT_EQ(rows[k]["y"].get<double>(), want[k][3]) << "row " << k;
    EXPECT_FALSE(rows[k].contains("z")) << "2D";
  }
  EXPECT_EQ(j["t"], 0.5);
  // 3D: a z column.
  j = run_curve_json({"curve", "bezier", "--points", "0,0,0 1,2,0 3,2,1", "--at", "0.5", "--trace"});
  EXPECT_EQ(j["trace"][5]["z"].get<double>(), 0.25);
  // Text: the heading, then the table.
  const Result r = run_cli({"curve", "bezier", "--points", "0,0 2,4 4,0", "--at", "0.5", "--trace"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("(2, 2)\nde Casteljau at t = 0.5: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\n  r  i  x  y\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  2  0  2  2\n"), std::string::npos) << r.out;
}

TEST(CurveCli, BsplineTraceGivesTheSpanAndAlphas) {
  // Clamped knots with n = K + 1 are a Bezier curve: de Boor's α is t at every step and its points
  // are de Casteljau's.
  const auto b = run_curve_json({"curve", "bspline", "--points", "0,0 2,4 4,0", "--degree", "2", "--at", "0.25", "--trace"});
  const auto z = run_curve_json({"curve", "bezier", "--points", "0,0 2,4 4,0", "--at", "0.25", "--trace"});
  EXPECT_EQ(b["span"], 2);
  EXPECT_EQ(b["t"], 0.25);
  ASSERT_EQ(b["trace"].size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& row = b["trace"][k];
    if (row["r"] == 0) {
      EXPECT_FALSE(row.contains("alpha")) << "level 0";
    } else {
      EXPECT_NEAR(row["alpha"].get<double>(), 0.25, 1e-15) << "row " << k;
    }
    // de Boor's d_i^r is de Casteljau's P_{i-r}^r: the same rows in the same order.
    EXPECT_NEAR(row["x"].get<double>(), z["trace"][k]["x"].get<double>(), 1e-12) << "row " << k;
    EXPECT_NEAR(row["y"].get<double>(), z["trace"][k]["y"].get<double>(), 1e-12) << "row " << k;
  }
  // Uniform knots 0..7, K = 3, T = 0.25: t = 3 + 0.25 · 1 = 3.25 in span 3; the last α is
  // (3.25 − 3)/(4 − 3) = 0.25, the first of level 1 (3.25 − 1)/(4 − 1) = 0.75.
  const auto u = run_curve_json({"curve", "bspline", "--points", "0,0 6,0 6,6 0,6", "--degree", "3", "--knots",
                           "0,1,2,3,4,5,6,7", "--at", "0.25", "--trace"});
  EXPECT_EQ(u["span"], 3);
  EXPECT_EQ(u["t"], 3.25);
  ASSERT_EQ(u["trace"].size(), 10u);
  EXPECT_NEAR(u["trace"][4]["alpha"].get<double>(), 0.75, 1e-15);
  EXPECT_EQ(u["trace"][4]["t_i"], 1.0);
  EXPECT_EQ(u["trace"][4]["t_i+K+1-r"], 4.0);
  EXPECT_NEAR(u["trace"][9]["alpha"].get<double>(), 0.25, 1e-15);
  expect_point({u["trace"][9]["x"], u["trace"][9]["y"]}, {u["points"][0][0].get<double>(), u["points"][0][1].get<double>()},
               "the last row is the point");
}

TEST(CurveCli, TraceNeedsOneParameter) {
  expect_error({"curve", "bezier", "--points", "0,0 1,1", "--samples", "3", "--trace"});
  expect_error({"curve", "bspline", "--points", "0,0 1,1 2,0", "--degree", "1", "--samples", "3", "--trace"});
  expect_error({"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1 0,-1", "--at", "0.5", "--trace"});
  std::string many;
  for (int i = 0; i < 500; ++i) many += std::to_string(i) + ",0 ";
  expect_error({"curve", "bezier", "--points", many, "--at", "0.5", "--trace"});  // 125 250 rows
}

TEST(CurveCli, LagrangeSamplesSpanTheNodes) {
  // y = x² + x + 1 through x = 0, 1, 2 sampled at x = -1, 0.5, 2 (nodes given out of order).
  auto j = run_curve_json({"curve", "lagrange", "--points", "2,7 -1,1 0,1", "--samples", "3"});
  ASSERT_EQ(j["points"].size(), 3u);
  expect_point(j["points"][0], {-1, 1}, "x = min");
  expect_point(j["points"][1], {0.5, 1.75}, "x = middle");
  expect_point(j["points"][2], {2, 7}, "x = max");
  j = run_curve_json({"curve", "lagrange", "--points", "0,1 1,3", "--samples", "1"});
  expect_point(j["points"][0], {0, 1}, "N = 1: the smallest x");
  EXPECT_EQ(run_cli({"curve", "lagrange", "--points", "0,1 1,3", "--samples", "2"}).out, "(0, 1)\n(1, 3)\n");
  expect_error({"curve", "lagrange", "--points", "0,1 1,3", "--samples", "2", "--at", "1"});
  expect_error({"curve", "lagrange", "--points", "0,1 1,3"});
  expect_error({"curve", "lagrange", "--points", "0,1 1,3", "--samples", "0"});
}

TEST(CurveCli, SurfaceSamplesAreAnNByNGrid) {
  // The bilinear patch z = u·v over the unit square (P00 (0,0,0), P01 (0,1,0), P10 (1,0,0), P11 (1,1,1)):
  // point i·N + j at (u_i, v_j) = (x, y), z = x·y.
  auto j = run_curve_json({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--samples", "3"});
  ASSERT_EQ(j["points"].size(), 9u);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      expect_point(j["points"][static_cast<std::size_t>(i * 3 + k)], {i / 2.0, k / 2.0, i * k / 4.0},
                   "u " + std::to_string(i) + " v " + std::to_string(k));
  j = run_curve_json({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--samples", "2", "--normal"});
  ASSERT_EQ(j["normals"].size(), 4u);
  // At (0,0): P_u = (1,0,v) = (1,0,0), P_v = (0,1,u) = (0,1,0): normal +z.
  expect_point(j["normals"][0], {0, 0, 1}, "normal at (0,0)");
  expect_error({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--samples", "2", "--at", "0,0"});
  expect_error({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1"});
  expect_error({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--samples", "1001"});
}

class CurvePng : public testing::ScratchDirTest {};

int count_color(const Canvas& c, Rgba8 color) {
  int n = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) n += c.at(x, y) == color;
  return n;
}

TEST_F(CurvePng, EveryKindDrawsAndTheJsonNamesTheFile) {
  const Rgba8 black = rgba8(0, 0, 0), red = rgba8(220, 30, 30);
  const std::vector<std::vector<std::string>> cases = {
      {"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.5"},
      {"curve", "bspline", "--points", "0,0 1,2 3,2 4,0 6,1", "--degree", "3", "--at", "0.3"},
      {"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1 0,-1", "--at", "0.5"},
      {"curve", "lagrange", "--points", "0,1 1,3 2,7", "--at", "1.5"},
      {"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--at", "0.5,0.5"},
      {"curve", "bezier", "--points", "0,0,0 1,2,0 3,2,1", "--samples", "4"},
      {"curve", "lagrange", "--points", "0,1 1,3 2,7", "--samples", "4"},
  };
  int k = 0;
  for (auto args : cases) {
    const std::string file = path("p" + std::to_string(k++) + ".png");
    const bool at = std::find(args.begin(), args.end(), "--at") != args.end();
    args.insert(args.end(), {"--png", file});
    const auto j = run_curve_json(args);
    EXPECT_EQ(j["png"], file) << args[1];
    const Canvas c = load_canvas_file(file);
    EXPECT_GT(count_color(c, red), 40) << file << ": control points or nodes";
    EXPECT_EQ(count_color(c, black) > 0, at) << file << ": the point at --at";
  }
  // Unwritable: status 1, nothing printed.
  const Result r = run_cli({"curve", "bezier", "--points", "0,0 1,1", "--at", "0", "--png", path("no/such/dir/x.png")});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CurveCli, GarbageNeverCrashes) {
  // Random and truncated argument text: always success or a clean exit-2 error.
  std::mt19937 rng(99);
  const std::string alphabet = "0123456789,.- e+x";
  std::uniform_int_distribution<int> len(0, 24), pick(0, static_cast<int>(alphabet.size()) - 1);
  const char* kinds[] = {"bezier", "bspline", "hermite", "lagrange"};
  for (int k = 0; k < 300; ++k) {
    std::string pts, at;
    for (int i = len(rng); i > 0; --i) pts += alphabet[static_cast<std::size_t>(pick(rng))];
    for (int i = len(rng) % 5; i > 0; --i) at += alphabet[static_cast<std::size_t>(pick(rng))];
    std::vector<std::string> args{"curve", kinds[k % 4], "--points", pts, "--at", at.empty() ? "0.5" : at};
    if (k % 4 == 1) args.insert(args.end(), {"--degree", std::to_string(k % 3)});
    if (k % 4 == 2) args.insert(args.end(), {"--tangents", "1,0 0,1"});
    const Result r = run_cli(args);
    EXPECT_TRUE(r.status == 0 || r.status == 2) << pts << " / " << at;
    if (r.status != 0) {
      EXPECT_EQ(r.err.rfind("softgfx: error: ", 0), 0u) << pts << " -> " << r.err;
    }
  }
}

}  // namespace
}  // namespace softgfx::cli

namespace softgfx::cli {
namespace {

// A cubic B-spline with the triple interior knot 1 (knots 0,0,0,0,1,1,1,2,2,2,2) is two Bezier
// segments P0..P3 and P3..P6, each on a parameter interval of length 1, so by hand at t = 1:
// C'(1⁻) = 3(P3 − P2), C'(1⁺) = 3(P4 − P3), C''(1⁻) = 6(P3 − 2P2 + P1), C''(1⁺) = 6(P5 − 2P4 + P3).
nlohmann::json bspline_joint_of(const std::string& points) {
  const auto j = run_curve_json({"curve", "bspline", "--points", points, "--degree", "3", "--knots", "0,0,0,0,1,1,1,2,2,2,2",
                           "--samples", "2", "--joints"});
  EXPECT_EQ(j["joints"].size(), 1u);
  return j["joints"][0];
}

TEST(CurveCli, BsplineJointsGiveTheContinuityWorkedOutByHand) {
  // C0 only: 3(P3 − P2) = (3, −3), 3(P4 − P3) = (3, 3): a 90 degree corner.
  auto j = bspline_joint_of("0,0 1,1 2,1 3,0 4,1 5,1 6,0");
  EXPECT_EQ(j["continuity"], "C0");
  EXPECT_EQ(j["multiplicity"], 3);
  expect_point(j["point"], {3, 0}, "C0 joint");
  EXPECT_TRUE(j["c0"].get<bool>());
  EXPECT_FALSE(j["g1"].get<bool>());
  EXPECT_NEAR(j["tangent_angle"].get<double>(), 90, 1e-9);
  EXPECT_EQ(j["gap"], 0);
  // G1: (3, 0) and (6, 0), the same direction, lengths 3 and 6.
  j = bspline_joint_of("0,0 1,1 2,0 3,0 5,0 6,1 7,0");
  EXPECT_EQ(j["continuity"], "G1");
  EXPECT_TRUE(j["g1"].get<bool>());
  EXPECT_FALSE(j["c1"].get<bool>());
  EXPECT_NEAR(j["tangent_angle"].get<double>(), 0, 1e-9);
  // C1 not C2: both (3, 0); C''(1⁻) = 6((3,0) − (4,0) + (1,1)) = (0, 6), C''(1⁺) = 6((5,0) − (8,0) + (3,0)) = 0.
  j = bspline_joint_of("0,0 1,1 2,0 3,0 4,0 5,0 6,1");
  EXPECT_EQ(j["continuity"], "C1");
  EXPECT_TRUE(j["c1"].get<bool>());
  EXPECT_FALSE(j["c2"].get<bool>());
  // C2 where the second derivatives match too: P1 = (1, 0) gives C''(1⁻) = 0.
  EXPECT_EQ(bspline_joint_of("0,0 1,0 2,0 3,0 4,0 5,0 6,1")["continuity"], "C2");
}

TEST(CurveCli, BsplineJointsAreOnlyAddedWhenAsked) {
  const auto j = run_curve_json({"curve", "bspline", "--points", "0,0 1,1 2,0 3,1", "--degree", "2", "--at", "0.5"});
  EXPECT_FALSE(j.contains("joints"));
  // Text: one line per interior knot (clamped uniform quadratic with 4 points: the knot 1/2).
  const Result r = run_cli({"curve", "bspline", "--points", "0,0 1,1 2,0 3,1", "--degree", "2", "--at", "0.5", "--joints"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("joint at t = 0.5 (multiplicity 1): C1, gap 0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace softgfx::cli
