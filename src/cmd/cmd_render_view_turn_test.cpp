// render --view-turn: the camera turned about its target equals the scene written with that
// camera by hand (zoom and pan chosen so that the hand-written eye is exact), the identity turn
// changes nothing, and bad input is a contract error.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "cmd/cli.h"
#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

struct ViewTurnDir {
  fs::path path;
  ViewTurnDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("softgfx_view_turn_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~ViewTurnDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string scene(const std::string& name, const std::string& eye, const std::string& target) const {
    const std::string p = (path / name).string();
    std::ofstream(p) << R"({"camera": {"eye": [)" << eye << R"(], "target": [)" << target << R"(], "fov_y": 40},
 "image": {"width": 40, "height": 30},
 "lights": [{"type": "point", "position": [2, 3, 3], "color": [1, 1, 1]}],
 "materials": {"m": {"color": [0.8, 0.3, 0.2]}},
 "objects": [{"type": "sphere", "center": [0.3, 0, 0], "radius": 1, "material": "m"},
             {"type": "box", "min": [-2, -1.5, -1], "max": [-1, -0.5, 0], "material": "m"}]})";
    return p;
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string view_turn_file_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(RenderViewTurn, ZoomAndPanEqualTheCameraWrittenByHand) {
  const ViewTurnDir d;
  // eye (0, 0, 4), target 0: zoom 2 gives r = 8; pan_x 1 moves both along right = (1, 0, 0) by
  // 0.1 · 8 = 0.8: target (0.8, 0, 0), eye (0.8, 0, 8).
  const std::string a = d.scene("a.json", "0, 0, 4", "0, 0, 0"), b = d.scene("b.json", "0.8, 0, 8", "0.8, 0, 0");
  ASSERT_EQ(run_cli({"render", a, "-o", d.file("a.png"), "--view-turn", "0,0,2,1,0"}).status, 0);
  ASSERT_EQ(run_cli({"render", b, "-o", d.file("b.png")}).status, 0);
  ASSERT_EQ(run_cli({"render", a, "-o", d.file("plain.png")}).status, 0);
  EXPECT_EQ(view_turn_file_bytes(d.file("a.png")), view_turn_file_bytes(d.file("b.png")));
  EXPECT_NE(view_turn_file_bytes(d.file("a.png")), view_turn_file_bytes(d.file("plain.png")));
}

TEST(RenderViewTurn, BuiltInScenesTurnAndTheIdentityKeepsThem) {
  const ViewTurnDir d;
  ASSERT_EQ(run_cli({"render", "--scene", "teapot", "-o", d.file("plain.png"), "--width", "48", "--height", "36"}).status, 0);
  ASSERT_EQ(run_cli({"render", "--scene", "teapot", "-o", d.file("same.png"), "--width", "48", "--height", "36", "--view-turn",
                     "0,0,1,0,0"}).status, 0);
  ASSERT_EQ(run_cli({"render", "--scene", "teapot", "-o", d.file("turned.png"), "--width", "48", "--height", "36", "--view-turn",
                     "40,10,1,0,0"}).status, 0);
  EXPECT_EQ(view_turn_file_bytes(d.file("plain.png")), view_turn_file_bytes(d.file("same.png")));
  EXPECT_NE(view_turn_file_bytes(d.file("plain.png")), view_turn_file_bytes(d.file("turned.png")));
}

TEST(RenderViewTurn, BadInputIsAContractError) {
  const ViewTurnDir d;
  for (const char* bad : {"1,2", "0,0,0,0,0", "0,0,-1,0,0", "0,0,1,0,x", "1e9,0,1,0,0", "0,0,1,0,0,0"}) {
    const auto r = run_cli({"render", "--scene", "cornell", "-o", d.file("x.png"), "--view-turn", bad});
    EXPECT_TRUE(testing::is_contract_error(r)) << bad << " -> " << r.err;
    EXPECT_FALSE(fs::exists(d.file("x.png"))) << bad;
  }
}

}  // namespace
}  // namespace softgfx::cli
