#include <filesystem>

#include <gtest/gtest.h>

#include <softgfx/image/image_io.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

class RadiosityCli : public testing::ScratchDirTest {};

TEST_F(RadiosityCli, CornellShowsTheWallsColoursAndBleeding) {
  const std::string out = path("cornell.png");
  const auto j = run_json({"render", "--method", "radiosity", "--width", "96", "--height", "96", "--patch-size", "60",
                           "--hemicube-resolution", "64", "-o", out});
  ASSERT_TRUE(j.contains("radiosity")) << j.dump();
  EXPECT_EQ(j["method"], "radiosity");
  EXPECT_EQ(j["radiosity"]["solver"], "full");
  EXPECT_EQ(j["radiosity"]["converged"], true);
  EXPECT_GT(j["radiosity"]["patches"].get<int>(), 100);
  const Image img = read_image(out);
  ASSERT_EQ(img.width(), 96);
  // The camera looks down +z from the front: the red wall (x ≈ 550) is on the left of the picture,
  // the green one (x ≈ 0) on the right.
  const Rgba left = img.at(6, 48), right = img.at(89, 48);
  EXPECT_GT(left.r, 2 * left.g) << "left wall";
  EXPECT_GT(right.g, 2 * right.r) << "right wall";
  // The light in the ceiling is white (clamped), the floor in front lit.
  const Rgba light = img.at(48, 12);
  EXPECT_GT(light.r + light.g + light.b, 2.5f);
}

TEST_F(RadiosityCli, ProgressiveWithAmbientAndOptions) {
  const std::string out = path("p.png");
  const auto j = run_json({"render", "--method", "radiosity", "--solver", "progressive", "--iterations", "30",
                           "--ambient", "--patch-size", "100", "--width", "32", "--height", "32", "--exposure", "1e6",
                           "-o", out});
  EXPECT_EQ(j["radiosity"]["solver"], "progressive");
  EXPECT_EQ(j["radiosity"]["iterations"], 30);
  EXPECT_EQ(j["radiosity"]["exposure"], 1e6);
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST_F(RadiosityCli, JsonShowsTheFiguresOfTheRendererThatDisplayedIt) {
  // --display raytrace: the ray tracer's figures (one primary ray per pixel sample, no shadow
  // rays: the display scene is unlit and has no lights), not the raster pass's that never ran.
  const auto rt = run_json({"render", "--method", "radiosity", "--display", "raytrace", "--patch-size", "100",
                            "--width", "24", "--height", "16", "--samples", "2", "-o", path("rt.png")});
  ASSERT_TRUE(rt.contains("radiosity")) << rt.dump();
  EXPECT_FALSE(rt.contains("visibility")) << rt.dump();
  EXPECT_FALSE(rt.contains("shadow_maps")) << rt.dump();
  EXPECT_FALSE(rt.contains("geometry")) << rt.dump();
  ASSERT_TRUE(rt.contains("rays") && rt.contains("bvh") && rt.contains("threads")) << rt.dump();
  EXPECT_EQ(rt["rays"]["primary"], 24 * 16 * 2);
  EXPECT_EQ(rt["rays"]["shadow"], 0);
  // The BVH holds the display mesh's triangles, the summary's count.
  EXPECT_EQ(rt["bvh"]["primitives"], rt["triangles"]) << rt.dump();
  EXPECT_GT(rt["bvh"]["nodes"].get<int>(), 0);
  // The raster display keeps the raster pipeline's figures.
  const auto ra = run_json({"render", "--method", "radiosity", "--patch-size", "100", "--width", "24", "--height", "16",
                            "-o", path("ra.png")});
  ASSERT_TRUE(ra.contains("visibility") && ra.contains("shadow_maps")) << ra.dump();
  EXPECT_EQ(ra["visibility"]["method"], "zbuffer");
  EXPECT_FALSE(ra.contains("rays")) << ra.dump();
  EXPECT_EQ(ra["geometry"]["triangles"], ra["triangles"]) << ra.dump();
}

TEST_F(RadiosityCli, BadOptionsAreExitTwo) {
  const std::string out = path("never.png");
  const std::vector<std::vector<std::string>> cases = {
      {"--solver", "jacobi"},           {"--patch-size", "-1"},         {"--patch-size", "abc"},
      {"--iterations", "-2"},           {"--hemicube-resolution", "1"}, {"--hemicube-resolution", "5000"},
      {"--exposure", "0"},              {"--exposure", "nan"},          {"--ambient"},
      {"--depth-out", path("d.pfm")},   {"--patch-size", "0.001"},
  };
  for (const auto& extra : cases) {
    std::vector<std::string> argv = {"render", "--method", "radiosity", "-o", out};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = run_cli(argv);
    EXPECT_TRUE(is_contract_error(r)) << extra[0] << ": status " << r.status << " " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << extra[0];
  }
  // Radiosity options with another method are accepted with a warning.
  const auto r = run_cli({"render", "--method", "wireframe", "--patch-size", "10", "--width", "16", "--height", "16",
                          "-o", path("w.png")});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("--patch-size applies to --method radiosity only"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace softgfx::cli
