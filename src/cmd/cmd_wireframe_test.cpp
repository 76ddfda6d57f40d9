// softgfx wireframe in-process: files written, JSON fields, vanishing-point report, errors.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cmd/cli.h"
#include "cmd/cli_test_util.h"

#include <softgfx/image/image_io.h>

namespace softgfx::cli {
namespace {

namespace fs = std::filesystem;

using testing::Result;
using testing::run_cli;

class WireframeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("softgfx_wireframe_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream cube(dir_ / "cube.obj");
    cube << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The PNG signature and the IHDR size.
  static std::pair<int, int> png_size(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes(24, '\0');
    in.read(bytes.data(), 24);
    if (in.gcount() != 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {-1, -1};
    auto be32 = [&](std::size_t at) {
      return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
             (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
    };
    return {be32(16), be32(20)};
  }

  fs::path dir_;
};

TEST_F(WireframeCli, TeapotInEveryProjection) {
  for (const char* p : {"perspective", "parallel", "front", "top", "side", "isometric", "cavalier", "cabinet"}) {
    const std::string out = path(std::string("teapot_") + p + ".png");
    const Result r = run_cli({"wireframe", "teapot", "-o", out, "--projection", p, "--width", "120", "--height", "90",
                              "--segments", "3", "--json"});
    ASSERT_EQ(r.status, 0) << p << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["output"], out);
    EXPECT_EQ(j["projection"], p);
    EXPECT_EQ(j["width"], 120);
    EXPECT_EQ(j["segments_rejected"], 0);
    EXPECT_EQ(png_size(out), std::make_pair(120, 90)) << p;
    // Only a perspective view reports vanishing points.
    EXPECT_EQ(j.contains("vanishing_points"), std::string(p) == "perspective") << p;
  }
}

TEST_F(WireframeCli, PerspectiveReportsItsClass) {
  // Looking straight along −z: only lines parallel to z converge (1-point), at the picture's centre.
  Result r = run_cli({"wireframe", path("cube.obj"), "-o", path("a.png"), "--view-from", "0,0,1", "--width", "100",
                      "--height", "100", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["perspective_points"], 1);
  EXPECT_TRUE(j["vanishing_points"]["x"].is_null());
  EXPECT_NEAR(j["vanishing_points"]["z"][0].get<double>(), 50, 1e-9);
  EXPECT_NEAR(j["vanishing_points"]["z"][1].get<double>(), 50, 1e-9);
  r = run_cli({"wireframe", path("cube.obj"), "-o", path("b.png"), "--view-from", "1,0,1", "--json"});
  EXPECT_EQ(nlohmann::json::parse(r.out)["perspective_points"], 2);
  r = run_cli({"wireframe", path("cube.obj"), "-o", path("c.png"), "--vanishing-points"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3-point perspective"), std::string::npos) << r.out;
  EXPECT_EQ(png_size(path("c.png")), std::make_pair(640, 480));
}

TEST_F(WireframeCli, ControlPolygonAndWarnings) {
  Result r = run_cli({"wireframe", "teapot", "-o", path("cp.png"), "--control-polygon", "--width", "80", "--height", "60"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  r = run_cli({"wireframe", path("cube.obj"), "-o", path("w.png"), "--control-polygon", "--projection", "top",
               "--vanishing-points"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("softgfx: warning: --control-polygon"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("softgfx: warning: --vanishing-points"), std::string::npos) << r.err;
}

TEST_F(WireframeCli, ErrorsAndExitStatus) {
  auto expect = [&](std::vector<std::string> args, int status) {
    const Result r = run_cli(args);
    EXPECT_EQ(r.status, status) << args[1] << " ... -> " << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err.rfind("softgfx: error: ", 0), 0u) << r.err;
  };
  expect({"wireframe", "teapot", "-o", path("x.png"), "--projection", "fisheye"}, 2);
  expect({"wireframe", "teapot", "-o", path("x.png"), "--width", "0"}, 2);
  expect({"wireframe", "teapot", "-o", path("x.png"), "--width", "20000"}, 2);
  expect({"wireframe", "teapot", "-o", path("x.png"), "--segments", "0"}, 2);
  expect({"wireframe", "teapot", "-o", path("x.png"), "--fov", "180"}, 2);
  expect({"wireframe", "teapot", "-o", path("x.png"), "--view-from", "0,0"}, 2);
  expect({"wireframe", "teapot", "-o", path("x.jpg")}, 2);
  expect({"wireframe", "teapot"}, 2);
  expect({"wireframe", path("missing.obj"), "-o", path("x.png")}, 1);
  expect({"wireframe", "teapot", "-o", path("no/such/dir/x.png")}, 1);
  EXPECT_FALSE(fs::exists(path("x.png")));  // no partial output on any failure
}

}  // namespace
}  // namespace softgfx::cli

namespace softgfx::cli {
namespace {

// Pixels of the picture within 0.02 of a colour (PFM keeps the drawn values exactly).
int wireframe_pixels_of_colour(const Image& img, Rgba want) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const Rgba p = img.at(x, y);
      n += std::abs(p.r - want.r) < 0.02f && std::abs(p.g - want.g) < 0.02f && std::abs(p.b - want.b) < 0.02f ? 1 : 0;
    }
  return n;
}

TEST_F(WireframeCli, FramesOnlyThePositionsTheFacesUse) {
  // The cube with a ninth vertex far away that no face names: the same picture as the cube alone
  // (the same PNG bytes, the same vanishing points), in perspective and in a parallel view.
  {
    std::ofstream out(path("cube_stray.obj"));
    out << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nv 40 -30 25\n"
           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  }
  for (const char* p : {"perspective", "isometric"}) {
    const std::string a = path(std::string("plain_") + p + ".png"), b = path(std::string("stray_") + p + ".png");
    const Result ra = run_cli({"wireframe", path("cube.obj"), "-o", a, "--projection", p, "--width", "80", "--height", "60"});
    const Result rb = run_cli({"wireframe", path("cube_stray.obj"), "-o", b, "--projection", p, "--width", "80", "--height", "60"});
    ASSERT_EQ(ra.status, 0) << ra.err;
    ASSERT_EQ(rb.status, 0) << rb.err;
    EXPECT_EQ(ra.out.substr(ra.out.find('\n')), rb.out.substr(rb.out.find('\n'))) << p;  // after the "wrote" line
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    std::ostringstream ba, bb;
    ba << fa.rdbuf();
    bb << fb.rdbuf();
    EXPECT_FALSE(ba.str().empty());
    EXPECT_EQ(ba.str(), bb.str()) << p;
  }
}

TEST_F(WireframeCli, TopologyDrawsTheBoundaryAndTheNonManifoldEdges) {
  const Rgba orange{1, 0.55f, 0, 1}, red{0.9f, 0, 0, 1};
  // The closed cube: no boundary, nothing marked.
  ASSERT_EQ(run_cli({"wireframe", path("cube.obj"), "-o", path("cube.pfm"), "--topology"}).status, 0);
  const Image cube = read_image(path("cube.pfm"));
  EXPECT_EQ(wireframe_pixels_of_colour(cube, orange), 0);
  EXPECT_EQ(wireframe_pixels_of_colour(cube, red), 0);
  // Three triangles on one edge: that edge red, the six others (one face each) orange.
  {
    std::ofstream fin(dir_ / "fin.obj");
    fin << "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
  }
  ASSERT_EQ(run_cli({"wireframe", path("fin.obj"), "-o", path("fin.pfm"), "--topology"}).status, 0);
  const Image fin = read_image(path("fin.pfm"));
  EXPECT_GT(wireframe_pixels_of_colour(fin, red), 50);
  EXPECT_GT(wireframe_pixels_of_colour(fin, orange), 6 * 50);
  // Without the flag the same mesh has neither colour.
  ASSERT_EQ(run_cli({"wireframe", path("fin.obj"), "-o", path("plain.pfm")}).status, 0);
  EXPECT_EQ(wireframe_pixels_of_colour(read_image(path("plain.pfm")), red), 0);
}

TEST_F(WireframeCli, NormalsFromTheFaceCentroids) {
  // A unit square in z = 0, counterclockwise from +z, and a triangle in x = 2 whose winding makes
  // (b − a) × (c − a) = (0, 0, 3) × (0, 3, 0) = (−9, 0, 0): normals +z and −x by hand, from the
  // centroids (0.5, 0.5, 0) and (2, 1, 1); the degenerate third face (collinear) has none.
  {
    std::ofstream obj(dir_ / "two.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 0 3\nv 2 3 0\nv 3 0 0\nv 4 0 0\n"
           "f 1 2 3 4\nf 5 6 7\nf 5 8 9\n";
  }
  const Result r = run_cli({"wireframe", path("two.obj"), "-o", path("n.pfm"), "--normals", "0.25", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["normals"].size(), 2u);
  const double want[2][2][3] = {{{0.5, 0.5, 0}, {0.5, 0.5, 0.25}}, {{2, 1, 1}, {1.75, 1, 1}}};
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(j["normals"][k]["face"], k);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(j["normals"][k]["from"][c].get<double>(), want[k][0][c], 1e-15) << k << " " << c;
      EXPECT_NEAR(j["normals"][k]["to"][c].get<double>(), want[k][1][c], 1e-15) << k << " " << c;
    }
  }
  // Two world segments more than the plain picture's edges, drawn in green, which it lacks.
  const Result plain = run_cli({"wireframe", path("two.obj"), "-o", path("p.pfm"), "--json"});
  const auto jp = nlohmann::json::parse(plain.out);
  EXPECT_FALSE(jp.contains("normals"));
  EXPECT_EQ(j["segments"], jp["segments"].get<int>() + 2);
  const Rgba green{0, 0.6f, 0.2f, 1};
  EXPECT_GT(wireframe_pixels_of_colour(read_image(path("n.pfm")), green), 10);
  EXPECT_EQ(wireframe_pixels_of_colour(read_image(path("p.pfm")), green), 0);
  const Result text = run_cli({"wireframe", path("two.obj"), "-o", path("t.pfm"), "--normals", "0.25"});
  EXPECT_NE(text.out.find("\n2 face normals drawn (green, length 0.25)\n"), std::string::npos) << text.out;
  for (const char* bad : {"0", "-1", "nan", "2e6", "x"}) {
    const Result e = run_cli({"wireframe", path("two.obj"), "-o", path("e.png"), "--normals", bad});
    EXPECT_EQ(e.status, 2) << bad;
    EXPECT_EQ(e.err.rfind("softgfx: error: --normals", 0), 0u) << e.err;
  }
  EXPECT_FALSE(fs::exists(path("e.png")));
}

}  // namespace
}  // namespace softgfx::cli
