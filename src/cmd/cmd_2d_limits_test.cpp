// The 2D commands at the edges of their input: SVG numbers too large for the raster code are
// refused with one line, and pictures go through 8-bit canvases (exact codes in, exact codes
// out, alpha only where a pixel is translucent).
#include <filesystem>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"
#include "cmd/image_files.h"

namespace softgfx::cli::testing {
namespace {

class TwoDLimits : public ScratchDirTest {};

TEST_F(TwoDLimits, Render2dRefusesTheIssuesLine) {
  const std::string svg = write("huge.svg",
                                "<svg xmlns='http://www.w3.org/2000/svg' width='64' height='64'>\n"
                                "<line x1='-1e308' y1='0' x2='1e308' y2='1' stroke='black'/>\n</svg>\n");
  const CliResult r = run_cli({"render2d", svg, "-o", path("out.png")});
  EXPECT_TRUE(is_contract_error(r)) << r.status << " " << r.err;
  EXPECT_NE(r.err.find("huge.svg:2: <line> attribute x1: '-1e308' is out of range"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("out.png")));
  // Composed transforms that overflow name the element.
  const std::string nested = write("nested.svg",
                                   "<svg xmlns='http://www.w3.org/2000/svg' width='64' height='64'>\n"
                                   "<g transform='scale(1e15)'>\n<g transform='scale(1e15)'>\n"
                                   "<polygon points='0,0 1e15,0 0,1e15'/>\n</g>\n</g>\n</svg>\n");
  const CliResult n = run_cli({"render2d", nested, "-o", path("out.png")});
  EXPECT_TRUE(is_contract_error(n)) << n.err;
  EXPECT_NE(n.err.find("nested.svg:4: <polygon>: the geometry lies beyond 1e18 pixels"), std::string::npos) << n.err;
}

TEST_F(TwoDLimits, CanvasFilesKeepCodesAndOrientation) {
  // Lattice row 0 is the image's bottom row; an opaque canvas is written as RGB, a translucent
  // one as RGBA.
  Canvas c(3, 2, kWhite8);
  c.plot(0, 0, rgba8(10, 20, 30));
  save_canvas_file(c, path("c.png"));
  const Image img = load_image_file(path("c.png"));
  EXPECT_EQ(to_8bit(img.at(0, 1).r), 10);
  EXPECT_EQ(to_8bit(img.at(0, 1).b), 30);
  EXPECT_EQ(to_8bit(img.at(0, 0).r), 255);
  EXPECT_EQ(load_canvas_file(path("c.png")), c);
  c.plot(2, 1, rgba8(1, 2, 3, 128));
  for (const char* name : {"t.png", "t.ppm"}) save_canvas_file(c, path(name));
  EXPECT_EQ(load_canvas_file(path("t.png")), c);
  const Canvas opaque = load_canvas_file(path("t.ppm"));  // PPM has no alpha channel
  EXPECT_EQ(opaque.at(2, 1), rgba8(1, 2, 3));
  // The pixels the old float path gave.
  EXPECT_EQ(load_canvas_file(path("t.png")), Canvas::from_image(load_image_file(path("t.png"))));
}

TEST_F(TwoDLimits, FloodFillOfLargestImageNeedsOnlyItsCanvas) {
  // A fill of a wide image reads and writes it as 8-bit rows; the result is exact.
  Canvas c(4096, 3, kWhite8);
  for (int x = 0; x < 4096; ++x) c.plot(x, 1, kBlack8);
  save_canvas_file(c, path("wide.png"));
  const CliResult r = run_cli({"fill", "flood", path("wide.png"), "7", "0", "--color", "255,0,0", "-o", path("f.png"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["pixels"], 4096);
  const Canvas f = load_canvas_file(path("f.png"));
  EXPECT_EQ(f.at(4095, 2), rgba8(255, 0, 0));
  EXPECT_EQ(f.at(0, 1), kBlack8);
  EXPECT_EQ(f.at(0, 0), kWhite8);
}

TEST_F(TwoDLimits, DrawJsonStreamsTraceBesideThePicture) {
  // The trace rows are written one by one; the object is still one valid JSON value with every
  // key.
  const CliResult r = run_cli({"draw", "line", "0", "0", "3", "1", "--trace", "--png", path("l.png"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = r.json();
  EXPECT_EQ(j["count"], 4);
  EXPECT_EQ(j["pixels"], nlohmann::json::parse("[[0,0],[1,0],[2,1],[3,1]]"));
  EXPECT_EQ(j["png"], path("l.png"));
  EXPECT_EQ(j["width"], 4);
  EXPECT_EQ(j["height"], 2);
  ASSERT_EQ(j["trace"].size(), 3u);
  EXPECT_EQ(j["trace"][1]["x"], 2);
  EXPECT_EQ(j["trace"][1]["step"], "NE");
  const CliResult t = run_cli({"draw", "circle", "0", "0", "2", "--trace", "--json"});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_FALSE(t.json()["trace"].empty());
  EXPECT_FALSE(t.json().contains("width"));
}

}  // namespace
}  // namespace softgfx::cli::testing
