// softgfx compare, in-process, on hand-made images and on images made by commands.
#include <fstream>

#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

#include <softgfx/image/image_io.h>

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;

class CompareCli : public testing::ScratchDirTest {
 protected:
  // A binary PPM (P6) of w × h pixels, every pixel `rgb` except the ones listed.
  std::string ppm(const std::string& name, int w, int h, std::array<unsigned char, 3> rgb,
                  std::vector<std::pair<int, std::array<unsigned char, 3>>> changed = {}) {
    std::vector<unsigned char> px;
    for (int k = 0; k < w * h; ++k) px.insert(px.end(), rgb.begin(), rgb.end());
    for (auto& [k, c] : changed) std::copy(c.begin(), c.end(), px.begin() + 3 * k);
    std::ofstream out(path(name), std::ios::binary);
    out << "P6\n" << w << " " << h << "\n255\n";
    out.write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size()));
    return path(name);
  }
};

TEST_F(CompareCli, CountsTheDifferingPixelsAndWritesThreePanels) {
  // 3 × 2 grey images; B differs at pixel 4 = (1, 1) by 255 in red and at pixel 2 = (2, 0) by 51 in blue.
  const std::string a = ppm("a.ppm", 3, 2, {0, 100, 200});
  const std::string b = ppm("b.ppm", 3, 2, {0, 100, 200}, {{4, {255, 100, 200}}, {2, {0, 100, 251}}});
  auto r = run_cli({"compare", a, b, "-o", path("d.png"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["width"], 3);
  EXPECT_EQ(j["height"], 2);
  EXPECT_EQ(j["pixels"], 6);
  EXPECT_EQ(j["differing_pixels"], 2);
  EXPECT_DOUBLE_EQ(j["max_difference"].get<double>(), 1.0);
  EXPECT_NEAR(j["mean_difference"].get<double>(), (255.0 + 51.0) / 255.0 / 18.0, 1e-7);
  EXPECT_EQ(j["first_difference"].dump(), "[2,0]");
  const Image d = read_image(path("d.png"));
  ASSERT_EQ(d.width(), 3 * 3 + 8);
  EXPECT_EQ(d.at(2 * 7 + 1, 1), (Rgba{1, 0, 0, 1}));
  EXPECT_EQ(d.at(2 * 7 + 2, 0), (Rgba{1, 0, 0, 1}));
  EXPECT_NE(d.at(2 * 7 + 0, 0), (Rgba{1, 0, 0, 1}));
  // A tolerance above 51/255 leaves only the red pixel.
  r = run_cli({"compare", a, b, "--tolerance", "0.25", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["differing_pixels"], 1);
  EXPECT_TRUE(r.json()["output"].is_null());
  // Text form.
  r = run_cli({"compare", a, a});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "3x2: 0 of 6 pixels differ\n");
}

TEST_F(CompareCli, SizeMismatchIsExitTwo) {
  auto r = run_cli({"compare", ppm("a.ppm", 3, 2, {0, 0, 0}), ppm("b.ppm", 2, 3, {0, 0, 0}), "-o", path("d.png")});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: the images differ in size: 3x2 and 2x3 (only images of one size compare)\n");
  EXPECT_FALSE(std::filesystem::exists(path("d.png")));
}

TEST_F(CompareCli, MissingFileIsExitOneNamingIt) {
  auto r = run_cli({"compare", path("none.png"), path("none.png")});
  ASSERT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find(path("none.png")), std::string::npos) << r.err;
}

TEST_F(CompareCli, QuotedCommandsAreRunInProcess) {
  // The same comparison, once through the commands and once from the files they write.
  ASSERT_EQ(run_cli({"draw", "line", "0", "0", "4", "2", "--png", path("b.png")}).status, 0);
  ASSERT_EQ(run_cli({"draw", "line", "0", "0", "4", "2", "--algo", "dda", "--png", path("d.png")}).status, 0);
  const Image bres = read_image(path("b.png")), dda = read_image(path("d.png"));
  ASSERT_EQ(bres.width(), dda.width());
  int differing = 0;
  for (std::size_t k = 0; k < bres.pixels().size(); ++k) differing += bres.pixels()[k] != dda.pixels()[k];
  auto r = run_cli({"compare", "draw line 0 0 4 2 --png {}", "softgfx draw line 0 0 4 2 --algo dda --png {}", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["differing_pixels"], differing);
  // A failing command is the command's error, under A or B.
  r = run_cli({"compare", "draw line 0 0 4 --png {}", "draw line 0 0 4 2 --png {}"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err.rfind("softgfx: error: A: the command \"draw line 0 0 4 --png {}\" failed: ", 0), 0u) << r.err;
  r = run_cli({"compare", "draw line 0 0 4 2 --png {}", "compare {} {}"});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
}

}  // namespace
}  // namespace softgfx::cli
