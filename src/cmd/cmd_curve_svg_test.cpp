// The curve and surface pictures as SVG (`curve ... --svg FILE`, `--png FILE.svg`, `surface bezier
// --svg`): the elements read back with pugixml and counted against the construction (one <circle>
// per control point, the curve's samples joined by segments, de Casteljau's levels), the files and
// errors handled as draw's, and the project's own SVG renderer (render2d) putting pixels where the
// PNG has them.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <softgfx/geometry/curve_picture.h>

#include "cmd/cli_test_util.h"
#include "cmd/image_files.h"

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

class CurveSvg : public testing::ScratchDirTest {};

pugi::xml_document load_svg_doc(const std::string& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(file.c_str());
  EXPECT_TRUE(r) << file << ": " << r.description();
  return doc;
}

// The elements `element` of class `cls` directly under <svg>.
int count(const pugi::xml_document& doc, const char* element, const char* cls) {
  int n = 0;
  for (pugi::xml_node e : doc.child("svg").children(element)) n += std::string(e.attribute("class").value()) == cls;
  return n;
}

std::string read_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(CurveSvg, BezierElementsAreTheConstruction) {
  // A cubic (4 control points) at t = 0.5: de Casteljau's levels r = 1 and 2 have 3 and 2 points,
  // the curve is kCurvePictureSamples points joined by kCurvePictureSamples − 1 segments.
  const std::string svg = path("bezier.svg");
  const auto j = run_json({"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.5", "--png", svg});
  EXPECT_EQ(j["png"], svg);
  const pugi::xml_document doc = load_svg_doc(svg);
  ASSERT_TRUE(doc.child("svg"));
  EXPECT_EQ(count(doc, "circle", "control-point"), 4);
  EXPECT_EQ(count(doc, "line", "control-polygon"), 3);
  EXPECT_EQ(count(doc, "line", "curve"), kCurvePictureSamples - 1);
  EXPECT_EQ(count(doc, "circle", "level-1"), 3);
  EXPECT_EQ(count(doc, "line", "level-1"), 2);
  EXPECT_EQ(count(doc, "circle", "level-2"), 2);
  EXPECT_EQ(count(doc, "line", "level-2"), 1);
  EXPECT_EQ(count(doc, "circle", "point"), 1);
  // P(0.5) of this cubic is (0.5, 0.75): the point sits on the curve's axis of symmetry, halfway
  // between the first and last control points' circles.
  double cx[4] = {}, k = 0;
  for (pugi::xml_node e : doc.child("svg").children("circle"))
    if (std::string(e.attribute("class").value()) == "control-point") cx[static_cast<int>(k++)] = e.attribute("cx").as_double();
  const double px = doc.child("svg").find_child_by_attribute("circle", "class", "point").attribute("cx").as_double();
  EXPECT_NEAR(px, (cx[0] + cx[3]) / 2, 1e-6);
  // Without --at: no construction and no point.
  run_json({"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--samples", "3", "--svg", path("plain.svg")});
  const pugi::xml_document plain = load_svg_doc(path("plain.svg"));
  EXPECT_EQ(count(plain, "circle", "control-point"), 4);
  EXPECT_EQ(count(plain, "circle", "point"), 0);
  EXPECT_EQ(count(plain, "circle", "level-1"), 0);
}

TEST_F(CurveSvg, EveryKindWritesItsElements) {
  // B-spline of degree 2 on 5 points with clamped uniform knots 0,0,0,1/3,2/3,1,1,1: 4 distinct
  // knots in the domain (C(t) marked), 3 non-empty spans (one polyline each), de Boor's level 1 at
  // --at has K = 2 points.
  run_json({"curve", "bspline", "--points", "0,0 1,2 3,2 4,0 6,1", "--degree", "2", "--at", "0.3", "--svg", path("b.svg")});
  const pugi::xml_document b = load_svg_doc(path("b.svg"));
  EXPECT_EQ(count(b, "circle", "control-point"), 5);
  EXPECT_EQ(count(b, "circle", "knot"), 4);
  EXPECT_EQ(count(b, "circle", "level-1"), 2);
  EXPECT_EQ(count(b, "circle", "point"), 1);
  EXPECT_GE(count(b, "line", "curve"), kCurvePictureSamples - 1);
  // Hermite: 2 end points, 2 handles (a segment and a dot each).
  run_json({"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1 0,-1", "--samples", "5", "--svg", path("h.svg")});
  const pugi::xml_document h = load_svg_doc(path("h.svg"));
  EXPECT_EQ(count(h, "circle", "control-point"), 2);
  EXPECT_EQ(count(h, "circle", "handle"), 2);
  EXPECT_EQ(count(h, "line", "handle"), 2);
  EXPECT_EQ(count(h, "line", "curve"), kCurvePictureSamples - 1);
  // Lagrange: one circle per node, and the point at --at.
  const auto l = run_json({"curve", "lagrange", "--points", "0,1 1,3 2,7", "--at", "1.5", "--svg", path("l.svg")});
  EXPECT_EQ(l["svg"], path("l.svg"));
  const pugi::xml_document ld = load_svg_doc(path("l.svg"));
  EXPECT_EQ(count(ld, "circle", "control-point"), 3);
  EXPECT_EQ(count(ld, "circle", "point"), 1);
  // A bilinear patch (M = N = 1): 4 control points, a net of 2 + 2 edges, 2·9 iso-lines of 49
  // points (48 segments each).
  const auto s = run_json({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--at", "0.5,0.5",
                           "--svg", path("s.svg")});
  EXPECT_EQ(s["svg"], path("s.svg"));
  const pugi::xml_document sd = load_svg_doc(path("s.svg"));
  EXPECT_EQ(count(sd, "circle", "control-point"), 4);
  EXPECT_EQ(count(sd, "line", "control-net"), 4);
  EXPECT_EQ(count(sd, "line", "iso-line"), 2 * kPatchPictureLines * (kPatchPictureSamples - 1));
  EXPECT_EQ(count(sd, "circle", "point"), 1);
}

TEST_F(CurveSvg, SvgBesidePngLeavesThePngUnchanged) {
  const std::vector<std::string> base = {"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_json(a);
  };
  with({"--png", path("alone.png")});
  const auto j = with({"--png", path("both.png"), "--svg", path("both.svg")});
  EXPECT_EQ(j["png"], path("both.png"));
  EXPECT_EQ(j["svg"], path("both.svg"));
  EXPECT_EQ(read_bytes(path("alone.png")), read_bytes(path("both.png")));
  EXPECT_TRUE(load_svg_doc(path("both.svg")).child("svg"));
  // The same for the patch.
  const std::vector<std::string> patch = {"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1",
                                          "--samples", "2"};
  std::vector<std::string> a = patch, b = patch;
  a.insert(a.end(), {"--png", path("pa.png")});
  b.insert(b.end(), {"--png", path("pb.png"), "--svg", path("pb.svg")});
  run_json(a);
  run_json(b);
  EXPECT_EQ(read_bytes(path("pa.png")), read_bytes(path("pb.png")));
}

TEST_F(CurveSvg, FilesAndErrorsAreDraws) {
  // One file for both outputs: exit 2, nothing written or printed.
  const auto same = run_cli({"curve", "bezier", "--points", "0,0 1,1", "--at", "0", "--png", path("a.svg"), "--svg",
                             path("a.svg")});
  EXPECT_TRUE(is_contract_error(same)) << same.err;
  EXPECT_FALSE(std::filesystem::exists(path("a.svg")));
  // An unwritable --svg: status 1 (I/O), and the --png beside it is not written either.
  const auto io = run_cli({"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--at", "0,0",
                           "--png", path("ok.png"), "--svg", path("no/such/dir/x.svg")});
  EXPECT_TRUE(is_contract_error(io, 1)) << io.err;
  EXPECT_NE(io.err.find("--svg"), std::string::npos) << io.err;
  EXPECT_FALSE(std::filesystem::exists(path("ok.png")));
  // --svg writes SVG whatever the file is called.
  run_json({"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1 0,-1", "--at", "0", "--svg", path("h.txt")});
  EXPECT_TRUE(load_svg_doc(path("h.txt")).child("svg"));
  // The work bound names the option given.
  std::string many;
  for (int i = 0; i < 3000; ++i) many += std::to_string(i) + ",0 ";
  const auto big = run_cli({"curve", "bezier", "--points", many, "--at", "0.5", "--svg", path("big.svg")});
  EXPECT_TRUE(is_contract_error(big)) << big.err;
  EXPECT_NE(big.err.find("--svg"), std::string::npos) << big.err;
}

// The project's SVG renderer on the SVG gives pixels where the PNG of the same picture has them:
// every non-white PNG pixel has a non-white rendered pixel within one pixel, and the other way
// round (the SVG strokes and discs are the geometry the raster algorithms draw, up to their
// rounding at the edges).
void expect_same_drawing(const std::string& png, const std::string& rendered) {
  const Canvas a = load_canvas_file(png), b = load_canvas_file(rendered);
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  auto ink = [](const Canvas& c, int x, int y) {
    return x >= 0 && y >= 0 && x < c.width() && y < c.height() && c.at(x, y) != kWhite8;
  };
  auto near = [&](const Canvas& c, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (ink(c, x + dx, y + dy)) return true;
    return false;
  };
  int inked = 0, missing = 0, extra = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (ink(a, x, y)) ++inked, missing += !near(b, x, y);
      if (ink(b, x, y)) extra += !near(a, x, y);
    }
  EXPECT_GT(inked, 500) << png;
  EXPECT_EQ(missing, 0) << png << ": PNG pixels with no SVG pixel near them";
  EXPECT_EQ(extra, 0) << png << ": SVG pixels with no PNG pixel near them";
  // The control points' red discs (radius 4) land on the same place: the PNG's red pixels are red
  // in the rendering too, but for their rims.
  const Rgba8 red = rgba8(220, 30, 30);
  int red_png = 0, red_both = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.at(x, y) == red) ++red_png, red_both += b.at(x, y) == red;
  EXPECT_GT(red_png, 40) << png;
  EXPECT_GE(red_both, red_png * 6 / 10) << png;
}

TEST_F(CurveSvg, Render2dOfTheSvgDrawsWhereThePngDoes) {
  const std::vector<std::vector<std::string>> cases = {
      {"curve", "bezier", "--points", "0,0 0,1 1,1 1,0", "--at", "0.5"},
      {"curve", "bspline", "--points", "0,0 1,2 3,2 4,0 6,1", "--degree", "3", "--at", "0.3"},
      {"curve", "hermite", "--points", "0,0 1,0", "--tangents", "0,1 0,-1", "--at", "0.5"},
      {"curve", "lagrange", "--points", "0,1 1,3 2,7", "--at", "1.5"},
      {"surface", "bezier", "--size", "1,1", "--points", "0,0,0 0,1,0 1,0,0 1,1,1", "--at", "0.5,0.5"},
  };
  int k = 0;
  for (auto args : cases) {
    const std::string png = path("c" + std::to_string(k) + ".png"), svg = path("c" + std::to_string(k) + ".svg");
    const std::string back = path("c" + std::to_string(k++) + "-back.png");
    args.insert(args.end(), {"--png", png, "--svg", svg});
    run_json(args);
    const auto r = run_json({"render2d", svg, "-o", back});
    ASSERT_TRUE(std::filesystem::exists(back)) << args[1];
    expect_same_drawing(png, back);
  }
}

}  // namespace
}  // namespace softgfx::cli
