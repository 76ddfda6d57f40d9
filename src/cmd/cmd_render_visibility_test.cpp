// softgfx render --method raster --visibility …, in process: every method renders the same
// picture and depths of an opaque scene as the z-buffer, reports its own figures under
// "visibility" in --json, composites a translucent quad by the A-buffer's formula, and refuses the
// z-buffer-only options with exit 2.
#include <cmath>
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

using VisibilityCli = testing::ScratchDirTest;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* const kMethods[] = {"abuffer", "painter", "bsp", "scanline", "warnock", "weiler-atherton"};

TEST_F(VisibilityCli, EveryMethodRendersTheCornellBoxLikeTheZBuffer) {
  const std::vector<std::string> common = {"render", "--width", "96", "--height", "72", "--shadow-resolution", "256"};
  auto render = [&](const std::string& method) {
    std::vector<std::string> args = common;
    for (const std::string& a : {std::string("--visibility"), method, std::string("-o"), path(method + ".png"),
                                 std::string("--depth-out"), path(method + ".pfm")})
      args.push_back(a);
    return run_json(args);
  };
  const auto zj = render("zbuffer");
  EXPECT_EQ(zj["visibility"]["method"], "zbuffer");
  const Image ref = read_image(path("zbuffer.png"));
  int w = 0, h = 0;
  const std::vector<float> ref_z = read_pfm_gray(path("zbuffer.pfm"), w, h);
  for (const char* method : kMethods) {
    const auto j = render(method);
    ASSERT_TRUE(j.contains("visibility")) << method;
    const auto& v = j["visibility"];
    EXPECT_EQ(v["method"], method);
    EXPECT_GT(v["polygons"].get<double>(), 10) << method;
    if (std::string(method) != "abuffer") {  // (the A-buffer decides within the tiles)
      EXPECT_GE(v["time_ms"].get<double>(), 0) << method;
    }
    const Image img = read_image(path(std::string(method) + ".png"));
    const std::vector<float> z = read_pfm_gray(path(std::string(method) + ".pfm"), w, h);
    ASSERT_EQ(img.width(), 96);
    std::size_t differ = 0;
    for (int y = 0; y < 72; ++y)
      for (int x = 0; x < 96; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * 96 + x);
        const bool same = img.at(x, y).r == ref.at(x, y).r && img.at(x, y).g == ref.at(x, y).g &&
                          img.at(x, y).b == ref.at(x, y).b && (z[i] == ref_z[i] || (std::isinf(z[i]) && std::isinf(ref_z[i])));
        if (!same) ++differ;
      }
    // Only pixels where two surfaces meet within rounding of each other may differ.
    EXPECT_LE(differ, 20u) << method;
  }
}

TEST_F(VisibilityCli, MethodFiguresInTheJson) {
  const std::vector<std::string> common = {"render", "--width", "64", "--height", "48", "--shadows", "off", "-o", path("x.png")};
  auto run = [&](const char* method) {
    std::vector<std::string> args = common;
    args.push_back("--visibility");
    args.push_back(method);
    return run_json(args)["visibility"];
  };
  const auto a = run("abuffer");
  EXPECT_GE(a["max_fragments_per_pixel"].get<int>(), 1);
  EXPECT_EQ(a["dropped"].get<int>(), 0);
  EXPECT_GE(a["fragments"].get<double>(), 64.0 * 48 / 2) << "the box fills most of the image";
  const auto p = run("painter");
  EXPECT_EQ(p["unresolved"].get<int>(), 0);
  EXPECT_GE(p["painted"].get<double>(), p["polygons"].get<double>());
  const auto b = run("bsp");
  EXPECT_GE(b["nodes"].get<int>(), 1);
  EXPECT_GE(b["depth"].get<int>(), 1);
  EXPECT_LE(b["depth"].get<int>(), b["nodes"].get<int>());
  const auto s = run("scanline");
  EXPECT_GE(s["spans"].get<int>(), 48);
  const auto w = run("warnock");
  // Every window is decided by one case or subdivided into up to four.
  const int decided = w["empty"].get<int>() + w["surrounded"].get<int>() + w["single"].get<int>() + w["pixels"].get<int>();
  EXPECT_LE(decided, w["windows"].get<int>());
  EXPECT_GE(4 * (w["windows"].get<int>() - decided) + 1, w["windows"].get<int>());
  const auto wa = run("weiler-atherton");
  // At least one piece per visible polygon; the front polygon of each round clips the others.
  EXPECT_GE(wa["pieces"].get<int>(), 10);
  EXPECT_GE(wa["clips"].get<int>(), 1);
  EXPECT_GE(wa["depth"].get<int>(), 0);
  EXPECT_LE(wa["edge_pixels"].get<int>(), 64 * 48 / 4) << "only centres on a piece's boundary are decided by depth";
}

TEST_F(VisibilityCli, ABufferCompositesATranslucentQuad) {
  // Ambient light only, so that a surface's colour is its material colour: a green quad of
  // transmit 0.5 in front of an opaque red one.  Centre pixel: 0.5·(0,1,0) + 0.5·1·(1,0,0) =
  // (0.5, 0.5, 0) → 8 bits round(255·0.5) = 128.
  const std::string scene = write("t.json", R"({"camera": {"eye": [0,0,3], "target": [0,0,0]},
      "image": {"width": 9, "height": 9}, "ambient": [1,1,1],
      "materials": {"red": {"color": [1,0,0], "kd": 0}, "glass": {"color": [0,1,0], "kd": 0, "transmit": 0.5}},
      "objects": [{"type": "quad", "corner": [-5,-5,-1], "edge1": [10,0,0], "edge2": [0,10,0], "material": "red"},
                  {"type": "quad", "corner": [-5,-5,0], "edge1": [10,0,0], "edge2": [0,10,0], "material": "glass"}]})");
  for (const char* method : {"abuffer", "zbuffer"}) {
    const CliResult r = run_cli({"render", scene, "--visibility", method, "-o", path("t.png"), "--shadows", "off"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Image img = read_image(path("t.png"));
    const Rgba c = img.at(4, 4);
    if (std::string(method) == "abuffer") {
      EXPECT_NEAR(c.r, 128 / 255.0, 1e-6);
      EXPECT_NEAR(c.g, 128 / 255.0, 1e-6);
      EXPECT_NEAR(c.b, 0, 1e-6);
    } else {
      // The z-buffer has no transparency: the nearer quad, green.
      EXPECT_NEAR(c.r, 0, 1e-6);
      EXPECT_NEAR(c.g, 1, 1e-6);
    }
  }
}

TEST_F(VisibilityCli, ZBufferOnlyOptionsAreExitTwo) {
  const std::string out = path("never.png");
  const CliResult a = run_cli({"render", "--visibility", "painter", "--depth-test", "greater", "-o", out});
  EXPECT_TRUE(is_contract_error(a)) << a.err;
  EXPECT_EQ(a.err, "softgfx: error: --visibility painter: --depth-test needs the z-buffer\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(VisibilityCli, SvgOutputsAreVectorDrawings) {
  // The raster method: one <polygon> per visible piece (as many as the json's pieces).
  const auto j = run_json({"render", "--width", "64", "--height", "48", "--visibility", "weiler-atherton", "-o", path("c.svg")});
  const std::string svg = read_text(path("c.svg"));
  EXPECT_NE(svg.find("viewBox=\"0 0 64 48\""), std::string::npos);
  std::size_t polygons = 0;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) ++polygons;
  EXPECT_EQ(polygons, j["visibility"]["pieces"].get<std::size_t>());
  // The wireframe: <line>s, fewer with hidden lines removed.
  ASSERT_EQ(run_cli({"render", "--method", "wireframe", "--projection", "isometric", "-o", path("w.svg")}).status, 0);
  ASSERT_EQ(run_cli({"render", "--method", "wireframe", "--projection", "isometric", "--hidden-lines", "remove", "-o",
                     path("h.svg")}).status, 0);
  auto lines = [&](const std::string& file) {
    const std::string t = read_text(path(file));
    std::size_t n = 0;
    for (std::size_t at = t.find("<line"); at != std::string::npos; at = t.find("<line", at + 1)) ++n;
    return n;
  };
  EXPECT_GT(lines("w.svg"), 0u);
  EXPECT_LT(lines("h.svg"), lines("w.svg"));
  // No vector form of a ray-traced image: exit 2, nothing written.
  const CliResult r = run_cli({"render", "--method", "raytrace", "-o", path("r.svg")});
  EXPECT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("r.svg")));
  // --hidden-lines is a wireframe option.
  const CliResult hl = run_cli({"render", "--width", "16", "--height", "16", "--hidden-lines", "remove", "-o", path("x.png")});
  EXPECT_EQ(hl.status, 0);
  EXPECT_NE(hl.err.find("--hidden-lines applies to --method wireframe only"), std::string::npos) << hl.err;
}

}  // namespace
}  // namespace softgfx::cli
