// The pictures of draw, fill and clip: framing of the teaching view, --view, labels, --steps and
// --midpoints, the clip diagrams' legend and outcode regions, and SVG output read back by pugixml.
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "cmd/cli_test_util.h"
#include "cmd/image_files.h"

namespace softgfx::cli {
namespace {

using testing::run_cli;
using testing::run_json;

class Pictures : public testing::ScratchDirTest {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
};

pugi::xml_document load_svg_doc(const std::string& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(file.c_str());
  EXPECT_TRUE(r) << file << ": " << r.description();
  return doc;
}

std::vector<pugi::xml_node> with_class(const pugi::xml_node& svg, const char* element, const char* cls) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node n : svg.children(element))
    if (std::string(n.attribute("class").value()) == cls) out.push_back(n);
  return out;
}

bool is(const Rgba& px, Rgba8 c) { return to_rgba8(px) == c; }

TEST_F(Pictures, TeachingViewFramesTheWholeIdealCircle) {
  // Midpoint circle R = 7 at K = 20: the ideal circle's top and bottom (lattice y = ±7) lie in
  // the picture with room to spare, so the red curve spans its whole diameter, 14·20 = 280 rows.
  const std::string png = path("circle.png");
  const auto j = run_json({"draw", "circle", "0", "0", "7", "--png", png, "--zoom", "20"});
  const Image img = load_image_file(png);
  EXPECT_EQ(j["width"], img.width());
  EXPECT_EQ(j["height"], img.height());
  int top = img.height(), bottom = -1, left = img.width(), right = -1;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (is(img.at(x, y), rgba8(220, 30, 30))) {
        top = std::min(top, y), bottom = std::max(bottom, y);
        left = std::min(left, x), right = std::max(right, x);
      }
  ASSERT_GE(bottom, 0);
  EXPECT_GE(bottom - top, 280);
  EXPECT_GE(right - left, 280);
  EXPECT_GE(top, 20) << "a lattice point of margin above the circle's top";
  EXPECT_GE(left, 20) << "and left of it";
  EXPECT_LE(right, img.width() - 20);
}

TEST_F(Pictures, FillTeachingViewKeepsThePolygonsApex) {
  // The triangle 0,0 14,3 6,11: its apex (6, 11) is no pixel centre inside, yet the view shows it.
  const std::string svg = path("fill.svg");
  run_json({"fill", "polygon", "0,0 14,3 6,11", "--png", svg, "--zoom", "24"});
  const pugi::xml_document doc = load_svg_doc(svg);
  const pugi::xml_node root = doc.child("svg");
  const auto ideal = with_class(root, "polygon", "ideal");
  ASSERT_EQ(ideal.size(), 1u);
  std::istringstream pts(ideal[0].attribute("points").value());
  const double h = root.attribute("height").as_double(), w = root.attribute("width").as_double();
  std::string xy;
  int n = 0;
  while (pts >> xy) {
    const double x = std::stod(xy.substr(0, xy.find(','))), y = std::stod(xy.substr(xy.find(',') + 1));
    EXPECT_GE(x, 24) << xy;
    EXPECT_LE(x, w - 24) << xy;
    EXPECT_GE(y, 24) << xy << ": at least a cell below the top";
    EXPECT_LE(y, h) << xy;
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST_F(Pictures, ViewShowsAnyLatticeRegion) {
  // --view -1,-1,6,3: an 8×5 image; lattice (x, y) is column x + 1, row 3 − y.
  const std::string png = path("view.png");
  const auto j = run_json({"draw", "line", "0", "0", "5", "2", "--png", png, "--view", "-1,-1,6,3"});
  EXPECT_EQ(j["width"], 8);
  EXPECT_EQ(j["height"], 5);
  const Image img = load_image_file(png);
  const std::set<std::pair<int, int>> on{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  for (int y = -1; y <= 3; ++y)
    for (int x = -1; x <= 6; ++x)
      EXPECT_EQ(is(img.at(x + 1, 3 - y), kWhite8), on.count({x, y}) == 1) << x << "," << y;
  // fill takes --view too.
  run_json({"fill", "polygon", "0,0 4,0 0,4", "--png", png, "--view", "-2,-2,1,1"});
  EXPECT_EQ(load_image_file(png).width(), 4);
  EXPECT_EQ(load_image_file(png).height(), 4);
}

TEST_F(Pictures, PlainSvgHasOneRectPerRun) {
  const std::string svg = path("plain.svg");
  const auto j = run_json({"draw", "line", "0", "0", "3", "0", "--png", svg});
  EXPECT_EQ(j["png"], svg);
  const pugi::xml_document doc = load_svg_doc(svg);
  const pugi::xml_node root = doc.child("svg");
  EXPECT_STREQ(root.attribute("viewBox").value(), "0 0 4 1");
  const auto px = with_class(root, "rect", "pixel");
  ASSERT_EQ(px.size(), 1u);
  EXPECT_EQ(px[0].attribute("width").as_int(), 4);
  EXPECT_STREQ(px[0].attribute("fill").value(), "#ffffff");
  // --svg beside --png: the PNG is the plain image, unchanged.
  const std::string png = path("plain.png");
  const auto k = run_json({"draw", "line", "0", "0", "3", "0", "--png", png, "--svg", path("also.svg")});
  EXPECT_EQ(k["svg"], path("also.svg"));
  EXPECT_EQ(load_image_file(png).width(), 4);
  EXPECT_TRUE(load_svg_doc(path("also.svg")).child("svg"));
}

TEST_F(Pictures, StepsAndMidpoints) {
  // Bresenham (0,0)→(5,2): pixels (0,0) (1,0) (2,1) (3,1) (4,2) (5,2); the midpoints tested
  // from the pixel before: (1,½) (2,½) (3,1½) (4,1½) (5,2½).
  const std::string svg = path("steps.svg");
  run_json({"draw", "line", "0", "0", "5", "2", "--png", svg, "--zoom", "20", "--steps", "--midpoints"});
  const pugi::xml_document doc = load_svg_doc(svg);
  const pugi::xml_node root = doc.child("svg");
  const auto mids = with_class(root, "circle", "midpoint");
  ASSERT_EQ(mids.size(), 5u);
  std::vector<double> cx, cy;
  for (const auto& m : mids) {
    cx.push_back(m.attribute("cx").as_double());
    cy.push_back(m.attribute("cy").as_double());
  }
  for (int i = 1; i < 5; ++i) EXPECT_DOUBLE_EQ(cx[i] - cx[i - 1], 20) << i;
  EXPECT_DOUBLE_EQ(cy[0], cy[1]);
  EXPECT_DOUBLE_EQ(cy[0] - cy[2], 20);  // SVG y grows downward
  EXPECT_DOUBLE_EQ(cy[2], cy[3]);
  EXPECT_DOUBLE_EQ(cy[0] - cy[4], 40);
  std::set<std::string> numbers;
  for (const auto& t : with_class(root, "text", "step")) numbers.insert(t.child_value());
  EXPECT_EQ(numbers, (std::set<std::string>{"0", "1", "2", "3", "4", "5"}));
  // The legend says what the marks mean.
  std::set<std::string> words;
  for (const auto& t : with_class(root, "text", "legend")) words.insert(t.child_value());
  for (const char* w : {"chosen pixel", "ideal line", "lattice point", "midpoint the decision tested", "step (trace row)"})
    EXPECT_EQ(words.count(w), 1u) << w;
  // The PNG of the same view: green midpoint dots.
  const std::string png = path("steps.png");
  run_json({"draw", "circle", "0", "0", "5", "--png", png, "--zoom", "16", "--midpoints"});
  const Image img = load_image_file(png);
  int green = 0;
  for (const Rgba& p : img.pixels()) green += is(p, rgba8(0, 150, 60));
  EXPECT_GT(green, 0);
}

TEST_F(Pictures, AxisLabelsNameTheCoordinates) {
  const std::string svg = path("labels.svg");
  run_json({"draw", "line", "-3", "-2", "9", "3", "--png", svg, "--zoom", "24"});
  const pugi::xml_document doc = load_svg_doc(svg);
  // x labels are centred under their columns, y labels end left of their rows.
  std::set<std::string> xs, ys;
  for (const auto& t : with_class(doc.child("svg"), "text", "label"))
    (std::string(t.attribute("text-anchor").value()) == "middle" ? xs : ys).insert(t.child_value());
  // Framed x −4..10, y −3..4.  At K = 24 the text is twice the 5×7 font: "10" and "-4" are
  // 2·11 = 22 pixels wide, which with 6 pixels of room exceeds a 24-pixel cell, so x is labelled
  // every 2nd coordinate; the 14-pixel-high labels fit every row.
  for (int x = -4; x <= 10; ++x) EXPECT_EQ(xs.count(std::to_string(x)), x % 2 == 0 ? 1u : 0u) << x;
  for (int y = -3; y <= 4; ++y) EXPECT_EQ(ys.count(std::to_string(y)), 1u) << y;
  EXPECT_EQ(xs.size(), 8u);
  EXPECT_EQ(ys.size(), 8u);
}

TEST_F(Pictures, CohenSutherlandShowsTheNineOutcodeRegions) {
  const std::string svg = path("cs.svg");
  const auto j = run_json({"clip", "line", "5", "-2", "-1", "4", "--window", "0", "0", "4", "4", "--svg", svg});
  EXPECT_EQ(j["svg"], svg);
  const pugi::xml_document doc = load_svg_doc(svg);
  const pugi::xml_node root = doc.child("svg");
  std::map<std::string, std::pair<double, double>> codes;
  for (const auto& t : with_class(root, "text", "outcode"))
    codes[t.child_value()] = {t.attribute("x").as_double(), t.attribute("y").as_double()};
  EXPECT_EQ(codes.size(), 9u);
  for (const char* c : {"1001", "1000", "1100", "0001", "0000", "0100", "0011", "0010", "0110"}) EXPECT_EQ(codes.count(c), 1u) << c;
  // The window's outline (segments of class window) bounds the 0000 label; 1000 (above) is
  // higher on the page, 0100 (right) further right, 0011 (below left) lower and further left.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& l : with_class(root, "line", "window"))
    for (const char* a : {"1", "2"}) {
      x0 = std::min(x0, l.attribute((std::string("x") + a).c_str()).as_double());
      x1 = std::max(x1, l.attribute((std::string("x") + a).c_str()).as_double());
      y0 = std::min(y0, l.attribute((std::string("y") + a).c_str()).as_double());
      y1 = std::max(y1, l.attribute((std::string("y") + a).c_str()).as_double());
    }
  EXPECT_EQ(with_class(root, "line", "window").size(), 4u);
  const auto [cx, cy] = codes["0000"];
  EXPECT_TRUE(cx > x0 && cx < x1 && cy > y0 && cy < y1);
  EXPECT_LT(codes["1000"].second, y0);
  EXPECT_GT(codes["0100"].first, x1);
  EXPECT_GT(codes["0011"].second, y1);
  EXPECT_LT(codes["0011"].first, x0);
  std::set<std::string> labels;
  for (const auto& t : with_class(root, "text", "label")) labels.insert(t.child_value());
  EXPECT_EQ(labels, (std::set<std::string>{"P0", "P1"}));
  std::set<std::string> points;
  for (const auto& t : with_class(root, "text", "intersection")) points.insert(t.child_value());
  // The trace's intersections: (4, −1) then (3, 0) for P0 and (0, 3) for P1.
  EXPECT_EQ(points, (std::set<std::string>{"(4, -1)", "(3, 0)", "(0, 3)"}));
  std::set<std::string> legend;
  for (const auto& t : with_class(root, "text", "legend")) legend.insert(t.child_value());
  for (const char* w : {"window", "segment P0P1", "visible part", "start of visible part", "end of visible part", "intersection"})
    EXPECT_EQ(legend.count(w), 1u) << w;
  // The PNG of the same picture has the same size.
  const std::string png = path("cs.png");
  run_json({"clip", "line", "5", "-2", "-1", "4", "--window", "0", "0", "4", "4", "--png", png});
  EXPECT_EQ(load_image_file(png).width(), root.attribute("width").as_int());
  EXPECT_EQ(load_image_file(png).height(), root.attribute("height").as_int());
}

TEST_F(Pictures, ClipPolygonSvgAndLegend) {
  const std::string svg = path("wa.svg");
  run_json({"clip", "polygon", "0,0 4,0 4,4 3,4 3,1 1,1 1,4 0,4", "--clip", "-1,2 5,2 5,3 -1,3", "--png", svg});
  const pugi::xml_document doc = load_svg_doc(svg);
  const pugi::xml_node root = doc.child("svg");
  EXPECT_EQ(with_class(root, "polygon", "result").size(), 2u);
  EXPECT_EQ(with_class(root, "line", "subject").size(), 8u);
  std::set<std::string> legend;
  for (const auto& t : with_class(root, "text", "legend")) legend.insert(t.child_value());
  EXPECT_EQ(legend, (std::set<std::string>{"clip polygon", "subject polygon", "clipped polygons"}));
}

TEST_F(Pictures, BadPictureOptions) {
  const std::string png = path("x.png");
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--steps"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--zoom", "8", "--midpoints", "--algo", "dda"},
           {"draw", "circle", "0", "0", "3", "--png", png, "--zoom", "8", "--midpoints", "--algo", "explicit"},
           {"draw", "line", "0", "0", "3", "1", "--view", "0,0,3,1"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--view", "0,0,3"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--view", "4,0,3,1"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--view", "0,0,3.5,1"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--view", "0,0,3000000,1"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--view", "0,0,3,1", "--size", "4x4"},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--view", "0,0,20000,1"},
           {"fill", "polygon", "0,0 4,0 0,4", "--view", "0,0,3,3"},
           {"draw", "line", "0", "0", "3", "1", "--png", path("a.svg"), "--svg", path("a.svg")},
           {"draw", "line", "0", "0", "3", "1", "--png", png, "--svg", (dir_ / "." / "x.png").string()},
       }) {
    const auto r = run_cli(args);
    EXPECT_TRUE(testing::is_contract_error(r)) << args.back() << ": " << r.status << " " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(png));
  // --svg writes SVG whatever the file is called.
  run_json({"draw", "line", "0", "0", "3", "1", "--svg", path("drawing.txt")});
  EXPECT_TRUE(load_svg_doc(path("drawing.txt")).child("svg"));
  const auto r = run_cli({"draw", "line", "0", "0", "3", "1", "--svg", "/nonexistent/dir/x.svg"});
  EXPECT_TRUE(testing::is_contract_error(r, 1)) << r.err;
}

}  // namespace
}  // namespace softgfx::cli
