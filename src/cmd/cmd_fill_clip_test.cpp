// In-process tests of `softgfx fill` and `softgfx clip`: outputs against hand-worked cases, and
// malformed arguments rejected with the contract's one-line error and exit status 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cmd/cli_test_util.h"
#include "cmd/image_files.h"
#include <softgfx/util/error.h>

namespace softgfx::cli {
namespace {

using testing::Result;
using testing::image_files_available;
using testing::run_cli;
using testing::run_json;

void expect_bad(const std::vector<std::string>& args, const std::string& needle) {
  const Result r = run_cli(args);
  std::string joined;
  for (const auto& a : args) joined += a + " ";
  EXPECT_EQ(r.status, 2) << joined;
  EXPECT_TRUE(r.out.empty()) << joined;
  EXPECT_EQ(r.err.rfind("softgfx: error: ", 0), 0u) << joined << " -> " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << " -> " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << joined << " -> " << r.err;
}

TEST(FillCommand, PolygonSpansHandWorked) {
  // Triangle (0,0),(4,0),(0,4): rows 0..3 hold x = 0..3−y (hypotenuse and top vertex excluded).
  const auto j = run_json({"fill", "polygon", "0,0 4,0 0,4"});
  EXPECT_EQ(j["spans"], (nlohmann::json{{0, 0, 3}, {1, 0, 2}, {2, 0, 1}, {3, 0, 0}}));
  EXPECT_EQ(j["count"], 10);
  // Negative, half-integer vertices: the square [−1.5, 0.5]² holds the centres −1, 0 per axis.
  const auto k = run_json({"fill", "polygon", "-1.5,-1.5 0.5,-1.5 0.5,0.5 -1.5,0.5", "--rule", "nonzero"});
  EXPECT_EQ(k["spans"], (nlohmann::json{{-1, -1, 0}, {0, -1, 0}}));
  EXPECT_EQ(k["count"], 4);
  EXPECT_EQ(run_json({"fill", "polygon", "0,0 1,1 2,2"})["count"], 0);
  const Result text = run_cli({"fill", "polygon", "0,0 4,0 0,4"});
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("10 pixels in 4 spans"), std::string::npos) << text.out;
}

TEST(FillCommand, RulesDiffer) {
  // A pentagram with integer vertices: its centre pixel (0,0) is outside under even-odd only.
  const std::string star = "0,10 6,-8 -10,3 10,3 -6,-8";
  auto has_origin = [](const nlohmann::json& j) {
    for (const auto& s : j["spans"])
      if (s[0] == 0 && s[1].get<int>() <= 0 && s[2].get<int>() >= 0) return true;
    return false;
  };
  EXPECT_FALSE(has_origin(run_json({"fill", "polygon", star})));
  EXPECT_TRUE(has_origin(run_json({"fill", "polygon", star, "--rule", "nonzero"})));
}

TEST(FillCommand, BadInput) {
  expect_bad({"fill", "polygon", "0,0 1,x 2,2"}, "POINTS");
  expect_bad({"fill", "polygon", "0,0 1,1 2,2", "--rule", "winding"}, "--rule");
  expect_bad({"fill", "polygon", "0,0 2e6,0 0,1"}, "out of range");
  expect_bad({"fill", "polygon", "0,0 4000,0 4000,4000 0,4000"}, "pixels");
  expect_bad({"fill", "polygon", "0,0 1,nan 2,2"}, "POINTS");
  expect_bad({"fill", "polygon", "0,0 1,1 2,2", "--zoom", "4"}, "--png");
  expect_bad({"fill", "flood", "in.png", "1", "2", "--color", "1,2,3", "--connectivity", "6", "-o", "o.png"}, "--connectivity");
  expect_bad({"fill", "flood", "in.png", "1", "2", "--color", "1,2,300", "-o", "o.png"}, "--color");
  expect_bad({"fill", "flood", "in.png", "1", "y", "--color", "1,2,3", "-o", "o.png"}, "Y");
  expect_bad({"fill", "flood", "in.png", "1", "2", "-o", "o.png"}, "--color");
}

TEST(ClipCommand, LineAlgorithmsAgree) {
  // (−2,1)→(6,3) against [0,4]²: enters at x = 0 (y = 1.5), leaves at x = 4 (y = 2.5).
  for (const char* algo : {"cohen-sutherland", "liang-barsky"}) {
    const auto j = run_json({"clip", "line", "-2", "1", "6", "3", "--window", "0", "0", "4", "4", "--algo", algo});
    EXPECT_EQ(j["visible"], true) << algo;
    EXPECT_EQ(j["segment"], (nlohmann::json{0, 1.5, 4, 2.5})) << algo;
  }
  const auto cb = run_json({"clip", "line", "-2", "1", "6", "3", "--polygon", "0,0 0,4 4,4 4,0", "--algo", "cyrus-beck"});
  EXPECT_EQ(cb["segment"], (nlohmann::json{0, 1.5, 4, 2.5}));
  // Direction kept: the reversed segment comes back reversed.
  const auto rev = run_json({"clip", "line", "6", "3", "-2", "1", "--window", "0", "0", "4", "4"});
  EXPECT_EQ(rev["segment"], (nlohmann::json{4, 2.5, 0, 1.5}));
  // Closed window: a segment along its top edge is visible; one just above it is not.
  EXPECT_EQ(run_json({"clip", "line", "-1", "4", "5", "4", "--window", "0", "0", "4", "4"})["segment"],
            (nlohmann::json{0, 4, 4, 4}));
  const auto miss = run_json({"clip", "line", "-1", "4.5", "5", "4.5", "--window", "0", "0", "4", "4"});
  EXPECT_EQ(miss, (nlohmann::json{{"visible", false}}));
}

TEST(ClipCommand, Traces) {
  const auto cs = run_json({"clip", "line", "-2", "1", "6", "3", "--window", "0", "0", "4", "4", "--trace"});
  ASSERT_EQ(cs["trace"].size(), 3u);
  EXPECT_EQ(cs["trace"][0]["code0"], "0001");
  EXPECT_EQ(cs["trace"][0]["code1"], "0100");
  EXPECT_EQ(cs["trace"][0]["boundary"], "left");
  EXPECT_EQ(cs["trace"][2]["action"], "accept");
  // Triangle (0,0),(4,0),(0,4), segment (−1,1)→(5,1): edge 1 PL at t = 2/3, edge 2 PE at t = 1/6.
  const auto cb = run_json({"clip", "line", "-1", "1", "5", "1", "--polygon", "0,0 4,0 0,4", "--trace"});
  ASSERT_EQ(cb["trace"].size(), 3u);
  EXPECT_EQ(cb["trace"][0]["kind"], "parallel-inside");
  EXPECT_EQ(cb["trace"][1]["kind"], "PL");
  EXPECT_DOUBLE_EQ(cb["trace"][1]["t"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(cb["trace"][2]["kind"], "PE");
  EXPECT_DOUBLE_EQ(cb["t_enter"].get<double>(), 1.0 / 6.0);
  EXPECT_EQ(cb["segment"], (nlohmann::json{0, 1, 3, 1}));
  const Result text = run_cli({"clip", "line", "-2", "1", "6", "3", "--window", "0", "0", "4", "4", "--trace"});
  EXPECT_NE(text.out.find("code 0001"), std::string::npos) << text.out;
}

TEST(ClipCommand, Polygons) {
  const auto sh = run_json({"clip", "polygon", "-2,0 6,0 2,4", "--window", "0", "0", "4", "4"});
  EXPECT_EQ(sh["polygon"].size(), 5u);  // (0,0),(4,0),(4,2),(2,4),(0,2) in some rotation
  const auto wa = run_json({"clip", "polygon", "0,0 4,0 4,4 3,4 3,1 1,1 1,4 0,4", "--clip", "-1,2 5,2 5,3 -1,3",
                            "--algo", "weiler-atherton"});
  EXPECT_EQ(wa["polygons"].size(), 2u);
  EXPECT_EQ(run_json({"clip", "polygon", "10,10 11,10 11,11", "--window", "0", "0", "4", "4"})["polygon"],
            nlohmann::json::array());
}

TEST(ClipCommand, BadInput) {
  expect_bad({"clip", "line", "0", "0", "1", "1", "--window", "0", "0", "0", "4"}, "degenerate");
  expect_bad({"clip", "line", "0", "0", "1", "1", "--window", "4", "0", "0", "4"}, "degenerate");
  expect_bad({"clip", "line", "0", "0", "1", "1"}, "--window");
  expect_bad({"clip", "line", "0", "0", "1", "inf", "--window", "0", "0", "1", "1"}, "Y1");
  expect_bad({"clip", "line", "0", "0", "1", "1", "--polygon", "0,0 4,0 4,4 2,1 0,4"}, "not convex");
  expect_bad({"clip", "line", "0", "0", "1", "1", "--polygon", "0,0 1,1 2,2"}, "degenerate");
  expect_bad({"clip", "line", "0", "0", "1", "1", "--polygon", "0,0 4,0 0,4", "--algo", "liang-barsky"}, "--algo");
  expect_bad({"clip", "line", "0", "0", "1", "1", "--window", "0", "0", "1", "1", "--algo", "bogus"}, "--algo");
  expect_bad({"clip", "polygon", "0,0 1,0", "--window", "0", "0", "1", "1"}, "3 distinct");
  expect_bad({"clip", "polygon", "0,0 4,4 4,0 0,4", "--clip", "0,0 1,0 0,1"}, "not simple");
  expect_bad({"clip", "polygon", "0,0 4,0 0,4", "--clip", "0,0 1,0 0,1", "--algo", "sutherland-hodgman", "--window", "0", "0", "1", "1"},
             "exactly one");
  expect_bad({"clip", "polygon", "0,0 4,0 0,4", "--clip", "0,0 4,0 4,4 2,1 0,4", "--algo", "sutherland-hodgman"}, "not convex");
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Render2dCommand, BadInput) {
  const Result missing = run_cli({"render2d", "/nonexistent/drawing.svg", "-o", "out.png"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("/nonexistent/drawing.svg"), std::string::npos) << missing.err;
  const std::string bad = temp_file("render2d_bad.svg", "<svg width='10' height='10'>\n<path d='M 0 0 Q 1'/>\n</svg>");
  expect_bad({"render2d", bad, "-o", "out.png"}, "render2d_bad.svg:2: path data");
  const std::string good = temp_file("render2d_good.svg", "<svg width='10' height='10'><rect width='5' height='5'/></svg>");
  expect_bad({"render2d", good, "-o", "out.png", "--width", "0"}, "--width");
  expect_bad({"render2d", good, "-o", "out.png", "--height", "20000"}, "--height");
  expect_bad({"render2d", good, "-o", "out.png", "--width", "1.5"}, "--width");
  expect_bad({"render2d", good, "-o", "out.png", "--background", "#12"}, "--background");
  expect_bad({"render2d", good}, "-o");
  std::remove(bad.c_str());
  std::remove(good.c_str());
}


TEST(Render2dCommand, DrawsKnownPixels) {
  if (!image_files_available()) GTEST_SKIP() << "no image file support in this build";
  const std::string svg = temp_file("render2d_rect.svg",
                                    "<svg width='8' height='6'><rect x='1' y='2' width='3' height='2' fill='#ff0000'/>"
                                    "<text>x</text></svg>");
  const std::string png = ::testing::TempDir() + "render2d_rect.png";
  const auto j = run_json({"render2d", svg, "-o", png});
  EXPECT_EQ(j["width"], 8);
  EXPECT_EQ(j["height"], 6);
  EXPECT_EQ(j["elements"], 1);
  EXPECT_EQ(j["output"], png);
  ASSERT_TRUE(j["time_ms"].contains("load") && j["time_ms"].contains("render"));
  const Image img = load_image_file(png);
  ASSERT_EQ(img.width(), 8);
  ASSERT_EQ(img.height(), 6);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 8; ++c) {
      const bool in = c >= 1 && c <= 3 && r >= 2 && r <= 3;
      const Rgba& p = img.at(c, r);
      EXPECT_EQ(p.a, in ? 1.0f : 0.0f) << "pixel " << c << "," << r;
      if (in) {
        EXPECT_EQ(p.r, 1.0f) << "pixel " << c << "," << r;
      }
    }
  // --width alone scales the drawing and keeps its aspect ratio.
  const auto k = run_json({"render2d", svg, "-o", png, "--width", "16", "--background", "white"});
  EXPECT_EQ(k["height"], 12);
  std::remove(svg.c_str());
  std::remove(png.c_str());
}

TEST(FillCommand, FloodFillsImageFiles) {
  if (!image_files_available()) GTEST_SKIP() << "no image file support in this build";
  // A white 12×8 image with a blue vertical wall at column 5: the seed fill from the left stops
  // at the wall; the boundary fill from the right does the same from the other side.
  Image img(12, 8, {1, 1, 1, 1});
  for (int r = 0; r < 8; ++r) img.at(5, r) = {0, 0, 1, 1};
  const std::string in = ::testing::TempDir() + "flood_in.png", out = ::testing::TempDir() + "flood_out.png";
  save_image_file(img, in);
  auto j = run_json({"fill", "flood", in, "1", "7", "--color", "255,0,0", "-o", out});
  EXPECT_EQ(j["pixels"], 5 * 8);
  Image res = load_image_file(out);
  EXPECT_EQ(res.at(0, 0).g, 0.0f);
  EXPECT_EQ(res.at(4, 7).r, 1.0f);
  EXPECT_EQ(res.at(6, 0).g, 1.0f);  // beyond the wall: untouched
  j = run_json({"fill", "flood", in, "9", "0", "--color", "0,255,0", "--boundary", "0,0,255", "--connectivity", "8", "-o", out});
  EXPECT_EQ(j["pixels"], 6 * 8);
  EXPECT_EQ(j["mode"], "boundary");
  res = load_image_file(out);
  EXPECT_EQ(res.at(11, 7).r, 0.0f);
  EXPECT_EQ(res.at(5, 3).b, 1.0f);
  expect_bad({"fill", "flood", in, "12", "0", "--color", "1,2,3", "-o", out}, "outside");
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST(ClipCommand, PicturesAreWritten) {
  if (!image_files_available()) GTEST_SKIP() << "no image file support in this build";
  const std::string png = ::testing::TempDir() + "clip_picture.png";
  const auto j = run_json({"clip", "line", "-2", "1", "6", "3", "--window", "0", "0", "4", "4", "--png", png});
  EXPECT_EQ(j["png"], png);
  EXPECT_GT(load_image_file(png).width(), 100);
  run_json({"clip", "polygon", "0,0 4,0 0,4", "--clip", "1,1 5,1 1,5", "--png", png});
  run_json({"fill", "polygon", "0,0 4,0 0,4", "--png", png, "--zoom", "8"});
  std::remove(png.c_str());
}

}  // namespace
}  // namespace softgfx::cli
