// `softgfx spectrum` in process: the JSON fields and the text form agree with the library, and
// bad SPECs exit 2 with one line.
#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

TEST(CmdSpectrum, JsonOfIlluminantA) {
  const nlohmann::json j = run_json({"spectrum", "illuminant:A"});
  ASSERT_EQ(j.size(), 3u) << j.dump();
  EXPECT_NEAR(j["xy"][0].get<double>(), 0.44757, 5e-5);
  EXPECT_NEAR(j["xy"][1].get<double>(), 0.40745, 5e-5);
  EXPECT_EQ(j["xyz"][1].get<double>(), 1);
  // x = X/(X+Y+Z) relates the two fields.
  const double s = j["xyz"][0].get<double>() + 1 + j["xyz"][2].get<double>();
  EXPECT_NEAR(j["xy"][0].get<double>(), j["xyz"][0].get<double>() / s, 1e-15);
  // Linear sRGB of A: reddish, red > green > blue.
  EXPECT_GT(j["rgb"][0].get<double>(), j["rgb"][1].get<double>());
  EXPECT_GT(j["rgb"][1].get<double>(), j["rgb"][2].get<double>());
}

TEST(CmdSpectrum, D65IsTheSrgbWhite) {
  const nlohmann::json j = run_json({"spectrum", "illuminant:D65"});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(j["rgb"][k].get<double>(), 1, 2e-4) << j.dump();
}

TEST(CmdSpectrum, TextForm) {
  const auto r = run_cli({"spectrum", "table:\"555:1 556:1\""});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("XYZ ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nxy "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nrgb "), std::string::npos) << r.out;
}

TEST(CmdSpectrum, BadSpecsAreOneLineErrors) {
  for (const char* bad : {"blackbody:-1", "illuminant:F2", "mono:1000", "table:\"abc\"", "nothing", "table:900:1"}) {
    const auto r = run_cli({"spectrum", bad, "--json"});
    EXPECT_TRUE(is_contract_error(r)) << bad << ": " << r.status << " " << r.err;
  }
  EXPECT_TRUE(is_contract_error(run_cli({"spectrum"})));
  EXPECT_TRUE(is_contract_error(run_cli({"spectrum", "mono:500", "mono:600"})));
}

}  // namespace
}  // namespace softgfx::cli
