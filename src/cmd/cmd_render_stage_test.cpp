// softgfx render --stage NAME, in process: every stage of the cornell box writes its picture, the
// depth picture's greys follow from the view depths, the visibility method is chosen for a stage
// that needs one (and a contradicting --visibility is exit 2), the BSP tree is an SVG, and --json
// has the geometry stage's triangle counts.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"
#include <softgfx/image/image_io.h>

namespace softgfx::cli {
namespace {

using testing::CliResult;
using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

using StageCli = testing::ScratchDirTest;

TEST_F(StageCli, EveryStageOfTheCornellBoxWritesItsPicture) {
  const char* const stages[] = {"depth", "normals", "shadow-map", "clip", "overdraw", "warnock", "painter", "bsp", "abuffer-count"};
  for (const char* stage : stages) {
    const std::string out = path(std::string(stage) + ".png");
    const auto j = run_json({"render", "--width", "64", "--height", "48", "--shadow-resolution", "128", "--stage", stage, "-o", out});
    ASSERT_TRUE(j.contains("stage")) << stage;
    EXPECT_EQ(j["stage"]["name"], stage);
    EXPECT_EQ(j["output"], out);
    const Image img = read_image(out);
    if (std::string(stage) != "shadow-map") {
      EXPECT_EQ(img.width(), 64) << stage;
      EXPECT_EQ(img.height(), 48) << stage;
    }
  }
  // The visibility method a stage belongs to is chosen for it.
  const auto w = run_json({"render", "--width", "64", "--height", "48", "--stage", "warnock", "-o", path("w.png")});
  EXPECT_EQ(w["visibility"]["method"], "warnock");
  EXPECT_EQ(w["stage"]["windows"], w["visibility"]["windows"]);
  const CliResult text = run_cli({"render", "--width", "64", "--height", "48", "--stage", "overdraw", "-o", path("o.png")});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_EQ(text.out.rfind(path("o.png") + ": overdraw stage of scene cornell, 64x48, raster zbuffer: fragments written", 0), 0u)
      << text.out;
}

// Quads facing the eye at view depths 4, 5 and 6: greys 1, 0.625 and 0.25 → 8-bit 255, 159, 64.
TEST_F(StageCli, DepthPictureGreysOfFacingQuads) {
  const std::string scene = write("q.json", R"({"camera": {"eye": [0,0,5], "target": [0,0,0], "near": 1, "far": 20},
      "image": {"width": 64, "height": 64},
      "objects": [{"type": "quad", "corner": [-0.3,-0.3,1], "edge1": [0.6,0,0], "edge2": [0,0.6,0]},
                  {"type": "quad", "corner": [0.5,-0.25,0], "edge1": [0.5,0,0], "edge2": [0,0.5,0]},
                  {"type": "quad", "corner": [-1.5,-1.5,-1], "edge1": [3,0,0], "edge2": [0,3,0]}]})");
  const CliResult r = run_cli({"render", scene, "--stage", "depth", "-o", path("d.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, path("d.png") + ": depth stage of scene " + scene + ", 64x64, raster zbuffer: view depth z_v from 4 (white) to 6 (grey "
                                   "0.25), linear; black: nothing\n");
  const Image img = read_image(path("d.png"));
  EXPECT_NEAR(img.at(32, 32).r * 255, 255, 1e-3);
  EXPECT_NEAR(img.at(43, 32).r * 255, 159, 1e-3);  // world (0.75, 0) at z_v 5: 32 + 0.15·77.25
  EXPECT_NEAR(img.at(19, 44).r * 255, 64, 1e-3);   // (−1, −1) at z_v 6
  EXPECT_EQ(img.at(1, 1).r, 0.0f);
}

TEST_F(StageCli, BspTreeAsSvg) {
  const auto j = run_json({"render", "--width", "64", "--height", "48", "--stage", "bsp", "-o", path("t.svg")});
  EXPECT_EQ(j["visibility"]["method"], "bsp");
  EXPECT_EQ(j["stage"]["items"], j["visibility"]["nodes"]);
  std::ifstream in(path("t.svg"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(text.str().find(">node 0</text>"), std::string::npos);
}

TEST_F(StageCli, StagesThatDoNotApplyAreExitTwo) {
  const std::string out = path("never.png");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
      {{"--stage", "warnock", "--visibility", "painter"}, "--stage warnock needs --visibility warnock"},
      {{"--stage", "overdraw", "--visibility", "abuffer"}, "--stage overdraw needs --visibility zbuffer"},
      {{"--stage", "depth", "--method", "raytrace"}, "--stage depth needs --method raster"},
      {{"--stage", "shadow-map", "--shadows", "off"},
       "--stage shadow-map: needs a light that casts shadows (shadows on, and the scene's first light)"},
      {{"--stage", "edges"}, "--stage: unknown stage 'edges' (expected depth, normals, shadow-map, clip, overdraw, warnock, "
                             "painter, bsp or abuffer-count)"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render", "--width", "32", "--height", "24", "-o", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliResult r = run_cli(args);
    EXPECT_TRUE(is_contract_error(r)) << r.err;
    EXPECT_EQ(r.err, "softgfx: error: " + c.message + "\n");
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const CliResult big = run_cli({"render", "--width", "5000", "--height", "4000", "--stage", "depth", "-o", out});
  EXPECT_TRUE(is_contract_error(big)) << big.err;
  EXPECT_EQ(big.err, "softgfx: error: --stage depth: a stage picture has at most 4096 x 4096 pixels (the image is 5000x4000)\n");
  const CliResult svg = run_cli({"render", "--stage", "clip", "-o", path("c.svg")});
  EXPECT_TRUE(is_contract_error(svg)) << svg.err;
  EXPECT_FALSE(std::filesystem::exists(path("c.svg")));
}

// A box turned so that three faces face the eye and three away (6 back-face triangles culled) and
// one triangle from z_v = 0.5 (before the near plane at 1) to z_v = 3: clipped once; 13 − 6 = 7
// triangles go on.
TEST_F(StageCli, JsonCountsCulledClippedAndVisibleTriangles) {
  std::ofstream(path("tri.obj")) << "v -0.1 -0.1 4.5\nv 0.3 -0.2 2\nv 0 0.3 2\nf 1 2 3\n";
  const std::string scene = write("b.json", R"J({"camera": {"eye": [0,0,5], "target": [0,0,0], "near": 1, "far": 20},
      "image": {"width": 64, "height": 64},
      "objects": [{"type": "box", "min": [-0.5,-0.5,-0.5], "max": [0.5,0.5,0.5], "transform": "rotate_x(30) rotate_y(40)"},
                  {"type": "mesh", "file": "tri.obj"}]})J");
  const auto j = run_json({"render", scene, "-o", path("b.png")});
  ASSERT_TRUE(j.contains("geometry"));
  const auto& g = j["geometry"];
  EXPECT_EQ(g["triangles"], 13);
  EXPECT_EQ(g["culled"], 6);
  EXPECT_EQ(g["outside"], 0);
  EXPECT_EQ(g["clipped"], 1);
  EXPECT_EQ(g["visible"], 7);
  EXPECT_EQ(j["triangles"], 13) << "the existing field is unchanged";
  const auto c = run_json({"render", scene, "--stage", "clip", "-o", path("c.png")});
  EXPECT_EQ(c["stage"]["items"], 8);
  EXPECT_EQ(c["stage"]["marked"], 2);
  // Not for the methods without a geometry stage of triangles.
  const auto rt = run_json({"render", scene, "--method", "raytrace", "-o", path("r.png")});
  EXPECT_FALSE(rt.contains("geometry"));
}

}  // namespace
}  // namespace softgfx::cli
