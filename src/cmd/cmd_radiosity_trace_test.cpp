// render --method radiosity --radiosity-trace: the solution's iterations in the text and JSON
// output, the same image as without it, and a warning with other methods.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::run_cli;
using testing::run_json;

class RadiosityTraceCli : public testing::ScratchDirTest {};

std::string bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(RadiosityTraceCli, ProgressiveRowsAndTheSameImage) {
  const std::vector<std::string> base = {"render", "--method", "radiosity", "--solver", "progressive", "--iterations", "12",
                                         "--patch-size", "150", "--hemicube-resolution", "32", "--width", "24",
                                         "--height", "24", "--quiet"};
  auto traced = base, plain = base;
  traced.insert(traced.end(), {"--radiosity-trace", "-o", path("t.png")});
  plain.insert(plain.end(), {"-o", path("p.png")});
  const auto j = run_json(traced);
  ASSERT_TRUE(j.contains("radiosity_trace")) << j.dump();
  const auto& rows = j["radiosity_trace"];
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k]["iteration"], k + 1);
    EXPECT_GE(rows[k]["patch"].get<long long>(), 0);
    if (k > 0) {
      EXPECT_LT(rows[k]["unshot"].get<double>(), rows[k - 1]["unshot"].get<double>()) << "step " << k + 1;
    }
  }
  const auto p = run_json(plain);
  EXPECT_FALSE(p.contains("radiosity_trace"));
  EXPECT_EQ(bytes(path("t.png")), bytes(path("p.png"))) << "the trace changes the image";
}

TEST_F(RadiosityTraceCli, FullSolutionTextEndsUnderTheTolerance) {
  const auto r = run_cli({"render", "--method", "radiosity", "--patch-size", "150", "--hemicube-resolution", "32",
                          "--width", "24", "--height", "24", "--quiet", "--radiosity-trace", "-o", path("f.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto at = r.out.find("radiosity trace (gauss-seidel, tolerance 1e-04):\n  iteration  ");
  ASSERT_NE(at, std::string::npos) << r.out;
  // The last row's residual (its last number) is at most the tolerance, the one before it above.
  std::vector<double> residuals;
  std::size_t line = r.out.find('\n', r.out.find('\n', at) + 1);
  while (line != std::string::npos && line + 1 < r.out.size()) {
    const std::size_t end = r.out.find('\n', line + 1);
    const std::string text = r.out.substr(line + 1, end - line - 1);
    residuals.push_back(std::stod(text.substr(text.find_last_of(' ') + 1)));
    line = end;
  }
  ASSERT_GE(residuals.size(), 2u) << r.out;
  EXPECT_LE(residuals.back(), 1e-4) << r.out;
  EXPECT_GT(residuals[residuals.size() - 2], 1e-4) << r.out;

  const auto w = run_cli({"render", "--method", "wireframe", "--radiosity-trace", "--width", "16", "--height", "16",
                          "-o", path("w.png")});
  EXPECT_EQ(w.status, 0) << w.err;
  EXPECT_NE(w.err.find("--radiosity-trace applies to --method radiosity only"), std::string::npos) << w.err;
  EXPECT_EQ(w.out.find("radiosity trace"), std::string::npos);
}

}  // namespace
}  // namespace softgfx::cli
