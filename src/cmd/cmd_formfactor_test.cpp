#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

// Unit squares one apart, facing each other, and a unit wall along the floor's edge x = 0.
const std::string kFloor = "0,0,0 1,0,0 1,1,0 0,1,0";
const std::string kCeiling = "0,0,1 0,1,1 1,1,1 1,0,1";
const std::string kWall = "0,0,0 0,1,0 0,1,1 0,0,1";
// Hottel's values for these (Howell's catalog C-11 and C-14), from their closed forms.
double parallel_unit_squares() {
  const double s2 = std::sqrt(2.0);
  return 2 / std::numbers::pi * (std::log(std::sqrt(4.0 / 3.0)) + 2 * s2 * std::atan(1 / s2) - 2 * std::atan(1.0));
}
double perpendicular_unit_squares() {
  const double s2 = std::sqrt(2.0);
  // W = H = 1: ¼ ln[(1+W²)(1+H²)/(1+W²+H²) · (W²(1+W²+H²)/((1+W²)(W²+H²)))^{W²} · (same in H)^{H²}]
  //           = ¼ ln(4/3 · 3/4 · 3/4).
  return (2 * std::atan(1.0) - s2 * std::atan(1 / s2) + 0.25 * std::log(4.0 / 3.0 * (3.0 / 4.0) * (3.0 / 4.0))) /
         std::numbers::pi;
}

TEST(CmdFormFactor, AnalyticMatchesHottelInJson) {
  const auto j = run_json({"formfactor", "--from", kFloor, "--to", kCeiling});
  ASSERT_TRUE(j.contains("F"));
  EXPECT_NEAR(j["F"].get<double>(), parallel_unit_squares(), 1e-12);
  EXPECT_EQ(j["method"], "analytic");
  EXPECT_EQ(j["point"], false);
  EXPECT_DOUBLE_EQ(j["area_from"].get<double>(), 1.0);
  const auto k = run_json({"formfactor", "--from", kFloor, "--to", kWall, "--method", "analytic"});
  EXPECT_NEAR(k["F"].get<double>(), perpendicular_unit_squares(), 1e-11);
  EXPECT_NEAR(perpendicular_unit_squares(), 0.20004, 5e-6);
}

TEST(CmdFormFactor, PointFromTheCentreOfFrom) {
  // The centre (0.5, 0.5, 0) under a unit square at height 1, centred: 4 × Howell's B-3 with
  // a = b = 0.5, c = 1.
  const double a = 0.5, a1 = std::sqrt(1 + a * a);
  const double expected = 4 * (2 * a / a1 * std::atan(a / a1)) / (2 * std::numbers::pi);
  const auto j = run_json({"formfactor", "--from", kFloor, "--to", kCeiling, "--point"});
  EXPECT_NEAR(j["F"].get<double>(), expected, 1e-13);
  EXPECT_EQ(j["point"], true);
  const auto h = run_json({"formfactor", "--from", kFloor, "--to", kCeiling, "--point", "--method", "hemicube"});
  EXPECT_NEAR(h["F"].get<double>(), expected, 2e-3);
  EXPECT_EQ(h["resolution"], 256);
  const auto r = run_json({"formfactor", "--from", kFloor, "--to", kCeiling, "--point", "--method", "raycast",
                           "--resolution", "200"});
  EXPECT_NEAR(r["F"].get<double>(), expected, 3e-3);
}

TEST(CmdFormFactor, SampledMethodsAgreeWithAnalytic) {
  const double exact = perpendicular_unit_squares();
  const auto h = run_json({"formfactor", "--from", kFloor, "--to", kWall, "--method", "hemicube"});
  EXPECT_NEAR(h["F"].get<double>(), exact, 2e-3);
  EXPECT_EQ(h["samples"], 16);
  const auto r = run_json({"formfactor", "--from", kFloor, "--to", kWall, "--method", "raycast"});
  EXPECT_NEAR(r["F"].get<double>(), exact, 3e-3);
  EXPECT_EQ(r["resolution"], 64);
  // Deterministic.
  EXPECT_EQ(run_json({"formfactor", "--from", kFloor, "--to", kWall, "--method", "raycast"})["F"], r["F"]);
}

TEST(CmdFormFactor, ReciprocityAndBackSide) {
  // A 2 × 1 floor and a 1 × 0.5 wall on its edge: A_i F_ij = A_j F_ji.
  const std::string floor = "0,0,0 2,0,0 2,1,0 0,1,0", wall = "0,0,0 0,1,0 0,1,0.5 0,0,0.5";
  const double fij = run_json({"formfactor", "--from", floor, "--to", wall})["F"].get<double>();
  const double fji = run_json({"formfactor", "--from", wall, "--to", floor})["F"].get<double>();
  EXPECT_NEAR(2 * fij, 0.5 * fji, 1e-11);
  // The ceiling listed clockwise seen from below faces up, away from the floor.
  for (const char* method : {"analytic", "hemicube", "raycast"})
    EXPECT_EQ(run_json({"formfactor", "--from", kFloor, "--to", "0,0,1 1,0,1 1,1,1 0,1,1", "--method", method})["F"], 0.0)
        << method;
}

TEST(CmdFormFactor, TextOutput) {
  const auto r = run_cli({"formfactor", "--from", kFloor, "--to", kCeiling});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("F = 0.1998", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("area to area"), std::string::npos) << r.out;
  const auto h = run_cli({"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "hemicube", "--resolution", "32",
                          "--samples", "2"});
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_NE(h.out.find("32x32 cells at 2x2 points"), std::string::npos) << h.out;
}

TEST(CmdFormFactor, HemicubeTraceFacesAddUpToF) {
  // The floor to the wall along its edge x = 0: the five faces' shares sum to F; the wall is never
  // on the side toward +x (a = +x, along the floor's first edge), and the two sides along the wall
  // see it alike (the set-up is symmetric about y = 1/2).
  const auto j = run_json({"formfactor", "--from", kFloor, "--to", kWall, "--method", "hemicube", "--resolution", "32",
                           "--samples", "2", "--trace"});
  ASSERT_EQ(j["trace"].size(), 5u);
  double sum = 0;
  for (const auto& row : j["trace"]) sum += row["F"].get<double>();
  EXPECT_NEAR(sum, j["F"].get<double>(), 1e-15);
  EXPECT_EQ(j["trace"][0]["face"], "top");
  EXPECT_EQ(j["trace"][0]["cells"], 32 * 32);
  EXPECT_EQ(j["trace"][1]["cells"], 32 * 16);
  EXPECT_EQ(j["trace"][1]["covered"], 0);
  EXPECT_GT(j["trace"][2]["covered"].get<long long>(), 0);
  EXPECT_EQ(j["trace"][3]["covered"], j["trace"][4]["covered"]);
  EXPECT_NEAR(j["trace"][3]["F"].get<double>(), j["trace"][4]["F"].get<double>(), 1e-15);
  // Without --trace the same F and no trace.
  const auto plain = run_json({"formfactor", "--from", kFloor, "--to", kWall, "--method", "hemicube", "--resolution",
                               "32", "--samples", "2"});
  EXPECT_EQ(plain["F"], j["F"]);
  EXPECT_FALSE(plain.contains("trace"));
  // Text: the table and the total.
  const auto r = run_cli({"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "hemicube", "--resolution", "16",
                          "--point", "--trace"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\n  face  cells  covered"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  top     256       64"), std::string::npos) << r.out;  // the middle 8 x 8 cells
  EXPECT_NE(r.out.find("summed over the 1 point;"), std::string::npos) << r.out;
  // Only the hemicube has faces.
  EXPECT_TRUE(is_contract_error(run_cli({"formfactor", "--from", kFloor, "--to", kWall, "--trace"})));
  EXPECT_TRUE(is_contract_error(run_cli({"formfactor", "--from", kFloor, "--to", kWall, "--method", "raycast", "--trace"})));
}

TEST(CmdFormFactor, BadInputIsAOneLineErrorWithStatus2) {
  const std::vector<std::vector<std::string>> bad = {
      {"formfactor", "--to", kCeiling},                                              // --from missing
      {"formfactor", "--from", "0,0,0 1,0,0 1,1,0", "--to", kCeiling},                // three points
      {"formfactor", "--from", kFloor + " 2,2,2", "--to", kCeiling},                  // five points
      {"formfactor", "--from", "0,0 1,0 1,1 0,1", "--to", kCeiling},                  // 2D points
      {"formfactor", "--from", "0,0,0 1,0,0 1,1,0.5 0,1,0", "--to", kCeiling},        // not planar
      {"formfactor", "--from", "0,0,0 1,1,0 1,0,0 0,1,0", "--to", kCeiling},          // bow-tie
      {"formfactor", "--from", "0,0,0 1,0,0 0.2,0.2,0 0,1,0", "--to", kCeiling},      // concave
      {"formfactor", "--from", "0,0,0 1,0,0 2,0,0 3,0,0", "--to", kCeiling},          // no area
      {"formfactor", "--from", "0,0,0 0,0,0 1,1,0 0,1,0", "--to", kCeiling},          // repeated point
      {"formfactor", "--from", "0,0,0 1,0,0 1,nan,0 0,1,0", "--to", kCeiling},        // NaN
      {"formfactor", "--from", "0,0,0 1e7,0,0 1,1,0 0,1,0", "--to", kCeiling},        // beyond 10^6
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "montecarlo"},
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "hemicube", "--resolution", "1"},
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "hemicube", "--resolution", "5000"},
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "raycast", "--resolution", "0"},
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "hemicube", "--resolution", "2.5"},
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "raycast", "--samples", "-3"},
      {"formfactor", "--from", kFloor, "--to", kCeiling, "--bogus"},
  };
  for (const auto& args : bad) {
    const auto r = run_cli(args);
    EXPECT_TRUE(is_contract_error(r)) << args[2] << " " << (args.size() > 3 ? args[3] : "") << ": status "
                                      << r.status << ", err " << r.err;
  }
  const auto r = run_cli({"formfactor", "--from", "0,0,0 1,1,0 1,0,0 0,1,0", "--to", kCeiling});
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
}

TEST(CmdFormFactor, WorkBeyondTheBudgetIsRefused) {
  // 1024² rays at 64² points would be 4.3·10⁹ rays (minutes): over the 2^26-ray budget.
  const auto r = run_cli({"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "raycast", "--resolution", "1024",
                          "--samples", "64"});
  EXPECT_TRUE(is_contract_error(r)) << r.status << " " << r.err;
  EXPECT_NE(r.err.find("--resolution 1024 at --samples 64 is 4294967296 rays, over the budget of 67108864"),
            std::string::npos)
      << r.err;
  // 2048² top-face cells at 64² points: 1.7·10¹⁰, over the 2^29-cell budget.
  const auto h = run_cli({"formfactor", "--from", kFloor, "--to", kCeiling, "--method", "hemicube", "--resolution",
                          "2048", "--samples", "64"});
  EXPECT_TRUE(is_contract_error(h)) << h.status << " " << h.err;
  EXPECT_NE(h.err.find("over the budget of 536870912"), std::string::npos) << h.err;
}

TEST(CmdFormFactor, GarbageQuadsNeverCrash) {
  std::mt19937 rng(2024);
  const std::string alphabet = "0123456789,. -e+naif";
  for (int trial = 0; trial < 300; ++trial) {
    std::string text = kFloor;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0: text.erase(at, 1); break;
        case 1: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        default: text[at] = alphabet[rng() % alphabet.size()]; break;
      }
    }
    const auto r = run_cli({"formfactor", "--from", text, "--to", kCeiling, "--json"});
    if (r.status == 0) {
      const double f = r.json()["F"].get<double>();
      EXPECT_TRUE(f >= 0 && f <= 1) << text;
    } else {
      EXPECT_TRUE(is_contract_error(r)) << "'" << text << "': " << r.err;
    }
  }
}

}  // namespace
}  // namespace softgfx::cli
