// softgfx scenes and softgfx render, in process: option checking (exit 2, one line, no output
// file), missing files (exit 1), the JSON summary, the images and depth files it writes.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"
#include <softgfx/image/image_io.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::cli {
namespace {

using testing::CliResult;
using testing::is_contract_error;
using testing::run_cli;

using RenderCli = testing::ScratchDirTest;

TEST(ScenesCli, ListsTheBuiltInScenes) {
  const CliResult r = run_cli({"scenes", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = r.json();
  ASSERT_TRUE(j["scenes"].is_array());
  std::vector<std::string> names;
  for (const auto& s : j["scenes"]) names.push_back(s["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"cornell", "teapot", "glass", "cornell-spectral"}));
  EXPECT_EQ(j["scenes"][0]["default"], true);
  EXPECT_EQ(j["scenes"][1]["default"], false);
  const CliResult text = run_cli({"scenes"});
  ASSERT_EQ(text.status, 0);
  EXPECT_EQ(text.out.rfind("cornell", 0), 0u) << text.out;
  EXPECT_NE(text.out.find("[default]"), std::string::npos);
}

TEST(ScenesCli, DocsShowWhatItPrints) {
  // The console block of docs/scenes.md after "$ softgfx scenes".
  std::ifstream doc(std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes.md");
  std::string line, shown;
  bool inside = false;
  while (std::getline(doc, line)) {
    if (line == "$ softgfx scenes") inside = true;
    else if (inside && line == "```") break;
    else if (inside) shown += line + "\n";
  }
  EXPECT_EQ(run_cli({"scenes"}).out, shown);
}

TEST_F(RenderCli, BadOptionsAreExitTwoAndWriteNothing) {
  const std::string out = path("never.png");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--method", "photon"}, "softgfx: error: --method: 'photon' is not one of raster, raytrace, radiosity, wireframe\n"},
      {{"--width", "0"}, "softgfx: error: --width: '0' is not a whole number from 1 to 16384\n"},
      {{"--height", "abc"}, "softgfx: error: --height: 'abc' is not a whole number from 1 to 16384\n"},
      {{"--width", "20000"}, "softgfx: error: --width: '20000' is not a whole number from 1 to 16384\n"},
      {{"--repeat", "0"}, "softgfx: error: --repeat: '0' is not a whole number from 1 to 10000\n"},
      {{"--max-depth", "-1"}, "softgfx: error: --max-depth: '-1' is not a whole number from 0 to 64\n"},
      {{"--samples", "nan"}, "softgfx: error: --samples: 'nan' is not a whole number from 1 to 4096\n"},
      {{"--shadows", "maybe"}, "softgfx: error: --shadows: 'maybe' is not one of on, off\n"},
      {{"--visibility", "zbufer"},
       "softgfx: error: --visibility: 'zbufer' is not one of zbuffer, abuffer, painter, bsp, scanline, warnock, weiler-atherton\n"},
      {{"--projection", "fisheye"},
       "softgfx: error: --projection: 'fisheye' is not one of perspective, parallel, front, top, side, isometric, "
       "cavalier, cabinet\n"},
      {{"--scene", "nope"}, "softgfx: error: unknown scene 'nope' (built-in scenes: cornell, teapot, glass, cornell-spectral)\n"},
      {{"--progress", "--quiet"}, "softgfx: error: --progress and --quiet exclude each other\n"},
      {{"cornell", "--scene", "teapot"}, "softgfx: error: give the scene either as SCENE or with --scene, not both\n"},
      {{"--method", "radiosity", "--solver", "jacobi"}, "softgfx: error: --solver: 'jacobi' is not one of full, progressive\n"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> argv = {"render", "-o", out};
    argv.insert(argv.end(), args.begin(), args.end());
    const CliResult r = run_cli(argv);
    EXPECT_TRUE(is_contract_error(r)) << args[0] << ": status " << r.status << " " << r.err;
    EXPECT_EQ(r.err, message) << args[0];
    EXPECT_FALSE(std::filesystem::exists(out)) << args[0];
  }
  // An output whose format is unknown, and a depth file that is not a PFM.
  EXPECT_TRUE(is_contract_error(run_cli({"render", "-o", path("x.bmp")})));
  EXPECT_TRUE(is_contract_error(run_cli({"render", "-o", out, "--depth-out", path("d.png")})));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(RenderCli, MissingFilesAreExitOne) {
  const CliResult r = run_cli({"render", path("missing.json"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find("missing.json"), std::string::npos);
  const std::string scene = write("s.json", R"({"objects": [{"type": "mesh", "file": "no/such.obj"}]})");
  const CliResult m = run_cli({"render", scene, "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(m, 1)) << m.err;
  EXPECT_NE(m.err.find("objects[0].file"), std::string::npos) << m.err;
  EXPECT_FALSE(std::filesystem::exists(path("o.png")));
}

TEST_F(RenderCli, MalformedSceneIsExitTwoWithItsJsonPath) {
  const std::string scene = write("bad.json", R"({"objects": [{"type": "sphere", "radius": -2}]})");
  const CliResult r = run_cli({"render", scene, "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: " + scene + ": objects[0].radius: must be a positive number\n");
}

TEST_F(RenderCli, CornellByDefaultWithTheJsonSummary) {
  const std::string out = path("cornell.png");
  const CliResult r = run_cli({"render", "-o", out, "--width", "64", "--height", "64", "--json", "--repeat", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["output"], out);
  EXPECT_EQ(j["width"], 64);
  EXPECT_EQ(j["height"], 64);
  EXPECT_EQ(j["scene"], "cornell");
  EXPECT_GT(j["triangles"].get<int>(), 20);
  for (const char* k : {"load", "build", "render"}) EXPECT_GE(j["time_ms"][k].get<double>(), 0) << k;
  const Image img = read_image(out);
  ASSERT_EQ(img.width(), 64);
  // The red wall fills the left edge, the green wall the right edge (at mid height).
  const Rgba left = img.at(2, 32), right = img.at(61, 32);
  EXPECT_GT(left.r, 2 * left.g) << "left wall is red";
  EXPECT_GT(right.g, 2 * right.r) << "right wall is green";
}

TEST_F(RenderCli, UnknownKeysWarnOnStderrAndJsonStaysClean) {
  // (Lit by an ambient term: an unlit scene would add the warning that it renders black.)
  const std::string scene = write("w.json", R"({"image": {"width": 8, "height": 8}, "colour": 1, "ambient": [0.2, 0.2, 0.2],
      "objects": [{"type": "quad", "corner": [-1,-1,0], "edge1": [2,0,0], "edge2": [0,2,0], "colr": 1}]})");
  const CliResult r = run_cli({"render", scene, "-o", path("w.ppm"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err,
            "softgfx: warning: " + scene + ": colour: unknown key, ignored\n"
            "softgfx: warning: " + scene + ": objects[0].colr: unknown key, ignored\n");
  EXPECT_EQ(r.json()["warnings"].size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(path("w.ppm")));
}

TEST_F(RenderCli, DepthOutIsTheViewZOfTheNearestSurface) {
  // A quad at z = 0 covering the left half of the view from (0,0,3): z_v = 3 there (the depth
  // along the viewing axis, the same at every pixel of a plane facing the eye), inf elsewhere.
  const std::string scene = write("d.json", R"({"camera": {"eye": [0,0,3], "target": [0,0,0]},
      "image": {"width": 16, "height": 8},
      "objects": [{"type": "quad", "corner": [-10,-10,0], "edge1": [10,0,0], "edge2": [0,20,0]}]})");
  for (const char* method : {"raster", "raytrace"}) {
    const std::string depth = path(std::string(method) + ".pfm");
    const CliResult r = run_cli({"render", scene, "-o", path("d.png"), "--depth-out", depth, "--method", method});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    int w = 0, h = 0;
    const std::vector<float> z = read_pfm_gray(depth, w, h);
    ASSERT_EQ(w, 16);
    ASSERT_EQ(h, 8);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const float d = z[static_cast<std::size_t>(j * w + i)];
        if (i < 8) EXPECT_NEAR(d, 3, 1e-5) << method << " pixel " << i << "," << j;
        else EXPECT_TRUE(std::isinf(d)) << method << " pixel " << i << "," << j << ": " << d;
      }
  }
  EXPECT_TRUE(is_contract_error(run_cli({"render", scene, "--method", "wireframe", "-o", path("w.png"), "--depth-out",
                                         path("w.pfm")})));
}

TEST_F(RenderCli, QuadFacingALightGetsTheFormulasColour) {
  // A quad in z = 0 facing the eye and a point light, both at (0, 0, 10); the centre pixel of a
  // 5 × 5 image looks along the axis: n = l = v, n·l = 1, (r·v)^n = 1, d = 10,
  // f_at = 1/(1 + 0.05·10 + 0.005·100) = 1/2, so
  //   I = ka·I_a·O_d + f_at·(kd·O_d + ks) = 0.1·0.6 + 0.5·(0.9·0.6 + 0.2) = 0.43.
  const std::string scene = write("q.json", R"({"camera": {"eye": [0,0,10], "target": [0,0,0], "fov_y": 20},
      "image": {"width": 5, "height": 5}, "ambient": 0.1,
      "lights": [{"type": "point", "position": [0,0,10], "attenuation": [1, 0.05, 0.005]}],
      "materials": {"m": {"color": 0.6, "kd": 0.9, "ks": 0.2, "shininess": 17}},
      "objects": [{"type": "quad", "corner": [-5,-5,0], "edge1": [10,0,0], "edge2": [0,10,0], "material": "m"}]})");
  for (const char* method : {"raster", "raytrace"}) {
    const std::string out = path(std::string(method) + ".pfm");
    const CliResult r = run_cli({"render", scene, "-o", out, "--method", method});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    const Image img = read_image(out);
    EXPECT_NEAR(img.at(2, 2).r, 0.43, 1e-5) << method;
    EXPECT_NEAR(img.at(2, 2).g, 0.43, 1e-5) << method;
    EXPECT_NEAR(img.at(2, 2).b, 0.43, 1e-5) << method;
  }
}

TEST_F(RenderCli, EveryAvailableMethodRendersTheCornellBox) {
  for (const char* method : {"raster", "raytrace"}) {
    const std::string out = path(std::string(method) + ".png");
    const CliResult r = run_cli({"render", "-o", out, "--width", "48", "--height", "48", "--method", method, "--json"});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    EXPECT_EQ(r.json()["method"], method);
    const Image img = read_image(out);
    const Rgba left = img.at(2, 24), right = img.at(45, 24);
    EXPECT_GT(left.r, 2 * left.g) << method << ": left wall is red";
    EXPECT_GT(right.g, 2 * right.r) << method << ": right wall is green";
  }
  // The wireframe: dark edges on a white background.
  const std::string out = path("wire.png");
  const CliResult r = run_cli({"render", "-o", out, "--width", "64", "--height", "64", "--method", "wireframe"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Image img = read_image(out);
  int dark = 0, white = 0;
  for (const Rgba& p : img.pixels()) (p.r < 0.5f ? dark : white) += (p.r < 0.5f || p.r > 0.99f) ? 1 : 0;
  EXPECT_GT(dark, 64) << "edges drawn";
  EXPECT_GT(white, 64 * 64 / 2) << "mostly background";
}

TEST_F(RenderCli, ProgressBarOnlyWhenAsked) {
  // stderr here is no terminal: nothing by default or with --quiet, the bar with --progress.
  const std::vector<std::string> base = {"render", "-o", path("p.png"), "--width", "8", "--height", "8"};
  EXPECT_EQ(run_cli(base).err, "");
  std::vector<std::string> quiet = base, forced = base;
  quiet.push_back("--quiet");
  forced.push_back("--progress");
  EXPECT_EQ(run_cli(quiet).err, "");
  const CliResult r = run_cli(forced);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.rfind("\rrender [", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("100%"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  // The ray tracer reports as its tiles finish.
  forced.insert(forced.end(), {"--method", "raytrace"});
  EXPECT_NE(run_cli(forced).err.find("100%"), std::string::npos);
}

// Emissive quads give exact colours: with no lights and no ambient light I = emission.
std::string emissive_quads(double z_red, double z_green) {
  return R"({"camera": {"eye": [0,0,3], "target": [0,0,0], "near": 0.5, "far": 10},
      "image": {"width": 16, "height": 8, "background": [0,0,1]},
      "materials": {"red": {"color": 0, "emission": [1,0,0]}, "green": {"color": 0, "emission": [0,1,0]}},
      "objects": [
        {"type": "quad", "corner": [-10,-10,)" + std::to_string(z_red) + R"(], "edge1": [10,0,0], "edge2": [0,20,0], "material": "red"},
        {"type": "quad", "corner": [-10,0,)" + std::to_string(z_green) + R"(], "edge1": [20,0,0], "edge2": [0,10,0], "material": "green"}]})";
}

TEST_F(RenderCli, DepthInAndColorInDrawIntoAnEarlierResult) {
  // First pass: a red quad over the left half at z = 0 (z_v = 3), on a blue background.
  const std::string first = write("first.json", R"({"camera": {"eye": [0,0,3], "target": [0,0,0], "near": 0.5, "far": 10},
      "image": {"width": 16, "height": 8, "background": [0,0,1]},
      "materials": {"red": {"color": 0, "emission": [1,0,0]}},
      "objects": [{"type": "quad", "corner": [-10,-10,0], "edge1": [10,0,0], "edge2": [0,20,0], "material": "red"}]})");
  ASSERT_EQ(run_cli({"render", first, "-o", path("a.pfm"), "--depth-out", path("a_depth.pfm")}).status, 0);
  // Second pass, default size 640x480 in its scene but taking the 16x8 of the inputs: a green
  // quad over the top half, behind the red one (z = −1, z_v = 4) and on a black background.
  const std::string second = write("second.json", R"({"camera": {"eye": [0,0,3], "target": [0,0,0], "near": 0.5, "far": 10},
      "materials": {"green": {"color": 0, "emission": [0,1,0]}},
      "objects": [{"type": "quad", "corner": [-10,0,-1], "edge1": [20,0,0], "edge2": [0,10,0], "material": "green"}]})");
  const CliResult r = run_cli({"render", second, "--depth-in", path("a_depth.pfm"), "--color-in", path("a.pfm"), "-o",
                               path("b.pfm"), "--depth-out", path("b_depth.pfm"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["width"], 16);
  EXPECT_EQ(r.json()["height"], 8);
  const Image img = read_image(path("b.pfm"));
  int w = 0, h = 0;
  const std::vector<float> z = read_pfm_gray(path("b_depth.pfm"), w, h);
  ASSERT_EQ(img.width(), 16);
  ASSERT_EQ(w, 16);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 16; ++i) {
      const bool left = i < 8, top = j < 4;
      const Rgba c = img.at(i, j);
      const float d = z[static_cast<std::size_t>(j * 16 + i)];
      SCOPED_TRACE("pixel " + std::to_string(i) + "," + std::to_string(j));
      if (left) {  // the nearer red of the first pass hides the green
        EXPECT_EQ(c.r, 1.0f);
        EXPECT_EQ(c.g, 0.0f);
        EXPECT_NEAR(d, 3, 1e-5);
      } else if (top) {  // green, drawn where the first pass had nothing
        EXPECT_EQ(c.g, 1.0f);
        EXPECT_EQ(c.b, 0.0f);
        EXPECT_NEAR(d, 4, 1e-5);
      } else {  // the first pass's blue background, not this scene's black
        EXPECT_EQ(c.b, 1.0f);
        EXPECT_TRUE(std::isinf(d));
      }
    }
  // Without --color-in the background is this scene's and the saved depths still hide: a matte.
  ASSERT_EQ(run_cli({"render", second, "--depth-in", path("a_depth.pfm"), "-o", path("c.pfm")}).status, 0);
  const Image matte = read_image(path("c.pfm"));
  EXPECT_EQ(matte.at(2, 1).g, 0.0f) << "hidden behind the saved red";
  EXPECT_EQ(matte.at(12, 1).g, 1.0f);
  // Sizes must agree; a depth file must be a PFM; a missing one is exit 1.
  EXPECT_TRUE(is_contract_error(run_cli({"render", second, "--depth-in", path("a_depth.pfm"), "--width", "10", "-o", path("x.png")})));
  write_pfm_gray(std::vector<float>(4, 1.0f), 2, 2, path("small.pfm"));
  EXPECT_TRUE(is_contract_error(run_cli({"render", second, "--depth-in", path("a_depth.pfm"), "--color-in", path("small.pfm"),
                                         "-o", path("x.png")})));
  EXPECT_TRUE(is_contract_error(run_cli({"render", second, "--depth-in", path("a.png"), "-o", path("x.png")})));
  EXPECT_TRUE(is_contract_error(run_cli({"render", second, "--depth-in", path("missing.pfm"), "-o", path("x.png")}), 1));
  EXPECT_FALSE(std::filesystem::exists(path("x.png")));
}

TEST_F(RenderCli, DepthTestPicksWhichFragmentWins) {
  // Two quads: red at z = 0 drawn first, green over the top half at z = −1 (farther) drawn second.
  const std::string scene = write("q.json", emissive_quads(0, -1));
  auto top_left = [&](const char* test) {
    const CliResult r = run_cli({"render", scene, "-o", path("t.pfm"), "--depth-test", test});
    EXPECT_EQ(r.status, 0) << r.err;
    return read_image(path("t.pfm")).at(2, 1);
  };
  EXPECT_EQ(top_left("less").r, 1.0f);    // the nearer red stays
  EXPECT_EQ(top_left("always").g, 1.0f);  // the later green overwrites
  EXPECT_EQ(top_left("never").b, 1.0f);   // nothing passes: the background
  EXPECT_EQ(top_left("greater").b, 1.0f); // nothing is farther than the cleared far plane
  // Coplanar quads (both at z = 0): less keeps the first, lequal lets the second replace it.
  const std::string coplanar = write("c.json", emissive_quads(0, 0));
  const CliResult less = run_cli({"render", coplanar, "-o", path("l.pfm"), "--depth-test", "less"});
  const CliResult lequal = run_cli({"render", coplanar, "-o", path("e.pfm"), "--depth-test", "lequal"});
  ASSERT_EQ(less.status, 0);
  ASSERT_EQ(lequal.status, 0);
  EXPECT_EQ(read_image(path("l.pfm")).at(6, 1).r, 1.0f);
  EXPECT_EQ(read_image(path("e.pfm")).at(6, 1).g, 1.0f);
  EXPECT_TRUE(is_contract_error(run_cli({"render", scene, "-o", path("x.png"), "--depth-test", "nearer"})));
}

TEST_F(RenderCli, BandsShadowMapsAndCreaseAngleReachTheRenderer) {
  const std::vector<std::string> base = {"render", "--scene", "cornell", "--width", "64", "--height", "64"};
  auto render = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> args = base;
    args.insert(args.end(), {"-o", path(out)});
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return read_image(path(out));
  };
  auto same = [](const Image& a, const Image& b) {
    if (a.width() != b.width() || a.height() != b.height()) return false;
    for (int j = 0; j < a.height(); ++j)
      for (int i = 0; i < a.width(); ++i)
        if (!(a.at(i, j) == b.at(i, j))) return false;
    return true;
  };
  const Image whole = render({}, "whole.pfm");
  // Bands of 5 rows (rounded up to whole tiles) give the identical image.
  EXPECT_TRUE(same(render({"--band-height", "5"}, "bands.pfm"), whole));
  // A 16-texel shadow map blurs the blocks' shadows differently from the default 2048.
  EXPECT_FALSE(same(render({"--shadow-resolution", "16"}, "coarse.pfm"), whole));
  // A huge bias lifts every shadow off the floor (peter-panning): other pixels than the default.
  EXPECT_FALSE(same(render({"--shadow-bias", "500"}, "bias.pfm"), whole));
  // Hybrid shading with a crease angle of 180° treats every triangle as flat: Gouraud exactly;
  // with 0° every triangle of a sphere (whose vertex normals all differ from the face normals)
  // is curved: Phong exactly.
  const std::string sphere = write("s.json", R"({"camera": {"eye": [0,0,4], "target": [0,0,0]},
      "image": {"width": 48, "height": 48}, "ambient": 0.1,
      "lights": [{"type": "point", "position": [2,3,4]}],
      "materials": {"shiny": {"color": [0.8,0.3,0.2], "ks": 0.6, "shininess": 40}},
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "shiny", "tessellation": 12}]})");
  auto sphere_render = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> args = {"render", sphere, "-o", path(out)};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return read_image(path(out));
  };
  const Image gouraud = sphere_render({"--shading", "gouraud"}, "g.pfm");
  const Image phong = sphere_render({"--shading", "phong"}, "p.pfm");
  EXPECT_FALSE(same(gouraud, phong));
  EXPECT_TRUE(same(sphere_render({"--shading", "hybrid", "--crease-angle", "180"}, "h180.pfm"), gouraud));
  EXPECT_TRUE(same(sphere_render({"--shading", "hybrid", "--crease-angle", "0"}, "h0.pfm"), phong));
  // Out-of-range values are the contract's error.
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--band-height", "-1"}, {"--shadow-resolution", "8"}, {"--shadow-bias", "x"},
        {"--crease-angle", "181"}}) {
    std::vector<std::string> args = base;
    args.insert(args.end(), {"-o", path("bad.png")});
    args.insert(args.end(), bad.begin(), bad.end());
    EXPECT_TRUE(is_contract_error(run_cli(args))) << bad[0];
  }
  // A crease angle without hybrid shading is accepted with a warning.
  std::vector<std::string> args = base;
  args.insert(args.end(), {"-o", path("w.png"), "--crease-angle", "10"});
  EXPECT_EQ(run_cli(args).err, "softgfx: warning: --crease-angle applies to --shading hybrid only; ignored\n");
}

TEST_F(RenderCli, ObjMapKdTexturesTheMesh) {
  // A 4 × 4 texture of four 2 × 2 blocks (red, green / blue, white from the top) on an OBJ square
  // seen face-on through an orthographic window that it fills; with ambient 1, ka = 1 and no
  // lights, I = ambient · Kd · texel = the texel.  Pixels 1, 2 (and 5, 6) of 8 per side sample a
  // block's interior, where bilinear filtering mixes only texels of that block.
  Image tex(4, 4, Rgba{0, 0, 0, 1});
  const Rgba blocks[2][2] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 1, 1}}};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) tex.at(i, j) = blocks[j / 2][i / 2];
  write_image(tex, path("blocks.png"));
  write("sq.mtl", "newmtl blocks\nKd 1 1 1\nmap_Kd blocks.png\n");
  write("sq.obj", "mtllib sq.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                  "usemtl blocks\nf 1/1 2/2 3/3 4/4\n");
  const std::string scene = write("sq.json", R"({"camera": {"eye": [0,0,5], "target": [0,0,0], "projection": "orthographic", "height": 2},
      "image": {"width": 8, "height": 8}, "ambient": 1,
      "objects": [{"type": "mesh", "file": "sq.obj"}]})");
  for (const char* method : {"raster", "raytrace"}) {
    const std::string out = path(std::string(method) + ".pfm");
    const CliResult r = run_cli({"render", scene, "-o", out, "--method", method});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    const Image img = read_image(out);
    for (int j : {1, 2, 5, 6})
      for (int i : {1, 2, 5, 6}) {
        const Rgba want = blocks[j / 4][i / 4], got = img.at(i, j);
        EXPECT_NEAR(got.r, want.r, 1e-5) << method << " pixel " << i << "," << j;
        EXPECT_NEAR(got.g, want.g, 1e-5) << method << " pixel " << i << "," << j;
        EXPECT_NEAR(got.b, want.b, 1e-5) << method << " pixel " << i << "," << j;
      }
  }
}

TEST_F(RenderCli, OptionsTheMethodDoesNotUseAreWarnings) {
  const CliResult r = run_cli({"render", "-o", path("x.png"), "--width", "8", "--height", "8", "--samples", "2",
                               "--projection", "top"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err,
            "softgfx: warning: --samples applies to --method raytrace only; ignored\n"
            "softgfx: warning: --projection applies to --method wireframe only; ignored\n");
  // The options table's order and method sets, as the hand-kept checks printed them.
  const CliResult w = run_cli({"render", "--method", "wireframe", "--cull", "on", "--shadows", "off", "--visibility",
                               "bsp", "--hemicube-resolution", "8", "--crease-angle", "3", "--width", "8", "--height",
                               "8", "-o", path("w.png")});
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_EQ(w.err,
            "softgfx: warning: --visibility applies to --method raster only; ignored\n"
            "softgfx: warning: --crease-angle applies to --method raster only; ignored\n"
            "softgfx: warning: --cull applies to --method raster and raytrace only; ignored\n"
            "softgfx: warning: --shadows applies to --method raster and raytrace only; ignored\n"
            "softgfx: warning: --hemicube-resolution applies to --method radiosity only; ignored\n");
}

}  // namespace
}  // namespace softgfx::cli
