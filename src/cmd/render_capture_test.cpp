// The in-process render of a binding (render_capture.h): the image the command would write, kept
// in memory, no file written, errors as the command's; the 2D commands' pixel and span lists handed
// over; the options list of a command.
// GCC 12 warns that the std::optional<std::string> it assigns may be used uninitialized once it
// inlines the string's assignment (a false positive in the library header); the pragma must
// precede every include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "cmd/render_capture.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

#include <softgfx/image/image_io.h>
#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/polygon_fill.h>

namespace softgfx::cli {
namespace {

using testing::ScratchDirTest;

struct Captured {
  int status = -1;
  std::string out, err;
};
// One CLI run under a capture (RenderCapture or PixelCapture).
template <typename Capture>
Captured capture_run(const std::vector<std::string>& args, Capture& capture) {
  std::ostringstream out, err;
  Captured c;
  c.status = run_capturing(args, out, err, capture);
  c.out = out.str();
  c.err = err.str();
  return c;
}

constexpr const char* kScene = R"({
  "camera": {"eye": [0, 1, 4], "target": [0, 0.5, 0]},
  "image": {"width": 12, "height": 8, "background": [0.25, 0.5, 0.75]},
  "lights": [{"type": "point", "position": [2, 4, 3]}],
  "objects": [{"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5}]
})";

class RenderCaptureTest : public ScratchDirTest {};

TEST_F(RenderCaptureTest, KeepsTheImageAndDepthsTheCommandWritesAndWritesNoFile) {
  const std::string scene = write("s.json", kScene), out = path("out.pfm"), depth = path("depth.pfm");
  ASSERT_EQ(testing::run_cli({"render", scene, "-o", out, "--depth-out", depth}).status, 0);
  RenderCapture capture;
  const std::string kept = path("not_written.pfm");
  const Captured c = capture_run({"render", scene, "-o", kept, "--json"}, capture);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_FALSE(std::filesystem::exists(kept));
  EXPECT_EQ(nlohmann::json::parse(c.out)["width"], 12);
  const Image written = read_image(out);
  ASSERT_EQ(capture.result.color.width(), 12);
  ASSERT_EQ(capture.result.color.height(), 8);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 12; ++i) {
      const Rgba& a = capture.result.color.at(i, j);
      const Rgba& b = written.at(i, j);
      EXPECT_EQ(a.r, b.r);
      EXPECT_EQ(a.g, b.g);
      EXPECT_EQ(a.b, b.b);
    }
  ASSERT_TRUE(capture.has_depth);
  int w = 0, h = 0;
  EXPECT_EQ(capture.result.depth, read_pfm_gray(depth, w, h));
  // The corner sees the background: no depth there.
  EXPECT_TRUE(std::isinf(capture.result.depth[0]));
  EXPECT_EQ(capture.result.color.at(0, 0).b, 0.75f);
}

TEST_F(RenderCaptureTest, TakesTheSceneAsTextAndFailsAsTheCommand) {
  RenderCapture capture;
  capture.scene_text = kScene;
  ASSERT_EQ(capture_run({"render"}, capture).status, 0);
  EXPECT_EQ(capture.result.color.width(), 12);

  RenderCapture bad;
  bad.scene_text = R"({"camera": {"eye": [0, 1]}})";
  bad.scene_name = "dict";
  const Captured c = capture_run({"render"}, bad);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("softgfx: error: dict"), std::string::npos) << c.err;

  RenderCapture unknown;
  const Captured u = capture_run({"render", "--sampels", "2"}, unknown);
  EXPECT_EQ(u.status, 2);
  EXPECT_EQ(u.err, testing::run_cli({"render", "--sampels", "2"}).err);
  EXPECT_NE(u.err.find("did you mean --samples?"), std::string::npos);
}


TEST(PixelCapture, HandsOverTheLibrarysListAndPrintsOnlyTheJsonAnswer) {
  PixelCapture line;
  const Captured l = capture_run({"draw", "line", "-3", "1", "9", "5"}, line);
  ASSERT_EQ(l.status, 0) << l.err;
  EXPECT_EQ(l.out, "");  // (the text listing is not wanted: the binding has the list)
  ASSERT_TRUE(line.pixels && !line.spans);
  EXPECT_EQ(*line.pixels, bresenham_line({-3, 1}, {9, 5}));

  PixelCapture circle;
  const std::vector<std::string> words{"draw", "circle", "2", "-1", "6", "--algo", "polygon", "--segments", "9", "--json"};
  const Captured c = capture_run(words, circle);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(c.out, testing::run_cli(words).out);  // --json: the command's answer, byte for byte
  ASSERT_TRUE(circle.pixels);
  EXPECT_EQ(*circle.pixels, polygon_circle({2, -1}, 6, 9));

  PixelCapture fill;
  ASSERT_EQ(capture_run({"fill", "polygon", "0,0 7.5,0 3,4.25", "--rule", "nonzero"}, fill).status, 0);
  ASSERT_TRUE(fill.spans && !fill.pixels);
  const std::vector<Vec2> triangle{{0, 0}, {7.5, 0}, {3, 4.25}};
  EXPECT_EQ(*fill.spans, fill_polygon_spans(triangle, FillRule::NonZero));
  ASSERT_FALSE(fill.spans->empty());
  EXPECT_EQ(fill.spans->front(), (Span{0, 0, 7}));  // row 0: centres 0..7 lie in [0, 7.5)
}

TEST(PixelCapture, FailsAsTheCommandAndCapturesNothing) {
  PixelCapture bad;
  const std::vector<std::string> words{"draw", "line", "0", "0", "2000000", "0"};
  const Captured c = capture_run(words, bad);
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err, testing::run_cli(words).err);
  EXPECT_EQ(c.out, "");
  EXPECT_FALSE(bad.pixels || bad.spans);
}

TEST(CommandOptions, ListsTheLongOptionsOfACommandAndWhichAreFlags) {
  const std::vector<CommandOption> options = command_options({"render"});
  auto find = [&](const std::string& name) {
    return std::find_if(options.begin(), options.end(), [&](const CommandOption& o) { return o.name == name; });
  };
  ASSERT_NE(find("--max-depth"), options.end());
  EXPECT_FALSE(find("--max-depth")->flag);
  EXPECT_FALSE(find("--max-depth")->help.empty());
  ASSERT_NE(find("--ambient"), options.end());
  EXPECT_TRUE(find("--ambient")->flag);
  EXPECT_EQ(find("--help"), options.end());
  EXPECT_FALSE(command_options({"draw", "line"}).empty());
  EXPECT_TRUE(command_options({"no-such-command"}).empty());
}

}  // namespace
}  // namespace softgfx::cli
