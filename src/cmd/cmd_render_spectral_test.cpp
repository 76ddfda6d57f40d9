// render --spectral N: the flag, its --json field, its errors and the scene keys it reads.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <softgfx/image/image_io.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::run_json;

class SpectralCli : public testing::ScratchDirTest {};

TEST_F(SpectralCli, TheJsonSaysHowManyWavelengths) {
  const std::string out = path("s.png");
  const auto j = run_json({"render", "--scene", "cornell-spectral", "--spectral", "5", "--width", "24", "--height", "24",
                           "-o", out});
  EXPECT_EQ(j["spectral"], 5);
  EXPECT_EQ(j["scene"], "cornell-spectral");
  const Image img = read_image(out);
  EXPECT_EQ(img.width(), 24);
  // Without the flag: RGB, and no such field.
  const auto rgb = run_json({"render", "--width", "8", "--height", "8", "-o", path("r.png")});
  EXPECT_FALSE(rgb.contains("spectral"));
}

TEST_F(SpectralCli, ErrorsAndWarnings) {
  const CliResult zero = run_cli({"render", "--spectral", "0", "-o", path("z.png")});
  EXPECT_EQ(zero.status, 2);
  EXPECT_EQ(zero.err, "softgfx: error: --spectral: '0' is not a whole number from 1 to 4096\n");
  const CliResult stage = run_cli({"render", "--spectral", "3", "--stage", "depth", "-o", path("d.png")});
  EXPECT_EQ(stage.status, 2);
  EXPECT_EQ(stage.err, "softgfx: error: --spectral: not with --stage or an .svg output\n");
  const CliResult wire =
      run_cli({"render", "--method", "wireframe", "--spectral", "3", "--width", "8", "--height", "8", "-o", path("w.png")});
  EXPECT_EQ(wire.status, 0) << wire.err;
  EXPECT_EQ(wire.err, "softgfx: warning: --spectral applies to --method raster, raytrace and radiosity only; ignored\n");
  EXPECT_FALSE(std::filesystem::exists(path("z.png")));
}

TEST_F(SpectralCli, ASceneFilesSpectraAreUsed) {
  // A grey quad lit head-on by a light whose spectrum is a table peaking at 610 nm: reddish in a
  // spectral render, and in RGB too (the spectrum's own sRGB), both with Y of the light = 1.
  const std::string scene = path("s.json");
  std::ofstream(scene) << R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "image": {"width": 8, "height": 8},
    "lights": [{"type": "directional", "direction": [0, 0, -1], "spectrum": "table:\"560:0 610:1 660:0\""}],
    "materials": {"grey": {"reflectance": [[380, 0.5], [780, 0.5]]}},
    "objects": [{"type": "quad", "corner": [-2, -2, 0], "edge1": [4, 0, 0], "edge2": [0, 4, 0], "material": "grey"}]})";
  for (const char* n : {"", "48"}) {
    std::vector<std::string> args = {"render", scene, "-o", path("q.pfm")};
    if (*n) args.insert(args.end(), {"--spectral", n});
    ASSERT_EQ(run_cli(args).status, 0) << n;
    const Rgba p = read_image(path("q.pfm")).at(4, 4);
    EXPECT_GT(p.r, 2 * p.g) << n;
    EXPECT_NEAR(0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b, 0.5, 0.02) << n;
  }
}

}  // namespace
}  // namespace softgfx::cli
