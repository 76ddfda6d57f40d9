// render --frames / --orbit in one process, the checks of --distribute's options, and the build
// without MPI (its message in every build; its exit status where the build has no MPI).  The runs
// under mpirun are ctest's distributed_* tests (cmake/distributed_tests.cmake).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"
#include "mpi/process_world.h"

#include <softgfx/image/image_io.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;

const std::string kScene = std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes/depth-ties.json";

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(RenderDistributeCli, OptionsThatDoNotFitAreOneLineErrors) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
      {{"--orbit", "90"}, "--orbit: needs --frames N (the frames of the turn)"},
      {{"--distribute", "frames"}, "--distribute frames: needs --frames N"},
      {{"--distribute", "tiles", "--frames", "2", "-o", "f%d.png"}, "--frames: deals whole frames (--distribute frames), not with --distribute tiles"},
      {{"--distribute", "sideways"}, "--distribute: 'sideways' is not one of tiles, depth, frames"},
      {{"--frames", "0"}, "--frames: '0' is not a whole number from 1 to 1000000"},
      {{"--frames", "2", "--orbit", "x"}, "--orbit: 'x' is not a number of degrees"},
      {{"--frames", "2", "-o", "out.png"}, "-o: 'out.png' must hold one frame number as %d or %04d (and %% for a percent sign)"},
      {{"--frames", "2", "--stage", "depth", "-o", "f%d.png"}, "--stage: not with --distribute, --frames or --orbit"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"render", kScene};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const testing::CliResult r = run_cli(args);
    EXPECT_TRUE(is_contract_error(r)) << r.err;
    EXPECT_EQ(r.err, "softgfx: error: " + c.message + "\n");
  }
}

class RenderFramesCli : public testing::ScratchDirTest {};

TEST_F(RenderFramesCli, AnAnimationInOneProcessWritesEachFrameOfTheTurn) {
  if (!testing::image_files_available()) GTEST_SKIP() << "no PNG support";
  const nlohmann::json j = testing::run_json(
      {"render", kScene, "--frames", "4", "--orbit", "360", "-o", path("f_%02d.png"), "--depth-out", path("z_%d.pfm")});
  EXPECT_EQ(j.at("frames"), 4);
  EXPECT_EQ(j.at("ranks"), 1);
  EXPECT_EQ(j.at("outputs").size(), 4u);
  EXPECT_EQ(j.at("per_rank").at(0).at("items"), 4);
  for (const char* f : {"f_00.png", "f_01.png", "f_02.png", "f_03.png", "z_0.pfm", "z_3.pfm"})
    EXPECT_TRUE(std::filesystem::exists(path(f))) << f;
  // Frame 0 is the scene's own view (the target is the origin, so the turn by 0° is exact).
  ASSERT_EQ(run_cli({"render", kScene, "-o", path("still.png"), "--quiet"}).status, 0);
  EXPECT_EQ(file_bytes(path("f_00.png")), file_bytes(path("still.png")));
  // Frame 2, 180° on: the eye (0, 0.2, 4) seen from (0, 0.2, −4) — the same as a scene whose
  // camera says so, up to the rounding of sin 180° (≈ 1.2e-16) in the eye's x, which may move the
  // pixels whose centres lie exactly on an edge (here a horizontal one): at most one row of them.
  std::string text = file_bytes(kScene);
  const std::string eye = "\"eye\": [0, 0.2, 4]";
  ASSERT_NE(text.find(eye), std::string::npos);
  text.replace(text.find(eye), eye.size(), "\"eye\": [0, 0.2, -4]");
  ASSERT_EQ(run_cli({"render", write("behind.json", text), "-o", path("behind.png"), "--quiet"}).status, 0);
  const Image a = read_image(path("f_02.png")), b = read_image(path("behind.png"));
  ASSERT_EQ(a.width(), b.width());
  int differ = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba p = a.at(x, y), q = b.at(x, y);
      differ += std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)}) > 2.5f / 255;
    }
  EXPECT_LE(differ, a.width());
  EXPECT_NE(file_bytes(path("f_00.png")), file_bytes(path("f_02.png")));
}

TEST_F(RenderFramesCli, TheSummaryNamesTheFramesAndNothingIsWrittenOnBadInput) {
  const testing::CliResult r = run_cli({"render", kScene, "--frames", "2", "--orbit", "30", "-o", path("a_%d.png"), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            path("a_%d.png") + ": 2 frames (" + path("a_0.png") + " … " + path("a_1.png") +
                "), 48x40, scene " + kScene + ", raster, " + std::to_string(testing::run_json({"render", kScene, "-o", path("t.png")}).at("triangles").get<int>()) +
                " triangles, orbit 30°");
  const testing::CliResult bad = run_cli({"render", kScene, "--frames", "2", "--method", "wireframe", "--depth-out", path("d_%d.pfm"), "-o", path("b_%d.png")});
  EXPECT_TRUE(is_contract_error(bad)) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(path("b_0.png")));
}

TEST(RenderDistributeCli, WithoutMpiDistributeSaysSo) {
  try {
    fail_without_mpi();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
    EXPECT_NE(std::string(e.what()).find("built without MPI"), std::string::npos) << e.what();
  }
  if (built_with_mpi()) GTEST_SKIP() << "this build has MPI: the distributed_* ctest tests run --distribute under mpirun";
  const testing::CliResult r = run_cli({"render", kScene, "--distribute", "tiles", "-o", "never.png"});
  EXPECT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_NE(r.err.find("built without MPI"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists("never.png"));
}

}  // namespace
}  // namespace softgfx::cli
