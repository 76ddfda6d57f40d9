#include <softgfx/raster2d/svg.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include <softgfx/math/portable_tan.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/svg_color.h>
#include <softgfx/util/detail/enum_names_test_util.h>
#include <softgfx/util/error.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx {
namespace {

const Rgba8 kRed = rgba8(255, 0, 0);

// Renders with a white background; pixel (i, j) in image orientation (row 0 at the top).
struct SvgRaster {
  Canvas c;
  Rgba8 at(int i, int j) const { return c.at(i, c.height() - 1 - j); }
  std::set<std::pair<int, int>> cells(Rgba8 colour) const {
    std::set<std::pair<int, int>> s;
    for (int j = 0; j < c.height(); ++j)
      for (int i = 0; i < c.width(); ++i)
        if (at(i, j) == colour) s.insert({i, j});
    return s;
  }
};

SvgRaster render(const std::string& svg, int w = 0, int h = 0) {
  SvgRenderOptions o;
  o.background = kWhite8;
  o.width = w;
  o.height = h;
  return {render_svg(parse_svg(svg, "test.svg"), o)};
}

std::set<std::pair<int, int>> box(int i0, int j0, int i1, int j1) {
  std::set<std::pair<int, int>> s;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) s.insert({i, j});
  return s;
}

std::string expect_error(const std::string& svg) {
  try {
    (void)render_svg(parse_svg(svg, "bad.svg"));
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << svg;
  return "";
}

TEST(Svg, RectCoversExactlyItsPixels) {
  // A rect with integer edges covers the pixels whose centres lie inside: columns 2..5, rows 3..7.
  const SvgRaster p = render(R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">
    <rect x="2" y="3" width="4" height="5" fill="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(2, 3, 5, 7));
}

TEST(Svg, HalfPixelEdgesFollowTheFillRule) {
  // Edges through pixel centres: x = 2.5 (left: inside) and 6.5 (right: outside), y = 2.5 (top:
  // inside) and y = 6.5 (bottom: outside), the top-left rule of the picture.
  const SvgRaster p = render(R"svg(<svg width="10" height="10"><rect x="2.5" y="2.5" width="4" height="4" fill="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(2, 2, 5, 5));
}

TEST(Svg, AdjacentRectsShareNoPixelAndLeaveNoGap) {
  const SvgRaster p = render(R"svg(<svg width="20" height="10">
    <rect x="1.5" y="1.25" width="7.3" height="6.5" fill="red"/>
    <rect x="8.8" y="1.25" width="6" height="6.5" fill="blue"/></svg>)svg");
  const auto red = p.cells(kRed), blue = p.cells(rgba8(0, 0, 255));
  for (int j = 0; j < 10; ++j) {
    // Each row is one contiguous run: red then blue, with nothing in between.
    int last_red = -1, first_blue = 100;
    for (int i = 0; i < 20; ++i) {
      if (red.count({i, j})) last_red = i;
      if (blue.count({i, j})) first_blue = std::min(first_blue, i);
    }
    if (last_red >= 0) {
      EXPECT_EQ(first_blue, last_red + 1) << "row " << j;
    }
  }
}

TEST(Svg, CircleMatchesTheDisk) {
  const SvgRaster p = render(R"svg(<svg width="64" height="64"><circle cx="31.3" cy="30.8" r="20" fill="red"/></svg>)svg");
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const double d = std::hypot(i + 0.5 - 31.3, j + 0.5 - 30.8);
      // The flattened outline lies within 0.2 px inside the circle.
      if (d < 19.7) {
        EXPECT_EQ(p.at(i, j), kRed) << "pixel " << i << "," << j;
      } else if (d > 20.0) {
        EXPECT_EQ(p.at(i, j), kWhite8) << "pixel " << i << "," << j;
      }
    }
}

// The pixel set of a canvas routine, drawn alone on a w × h canvas (its rows are the lattice's).
template <typename Draw>
std::set<std::pair<int, int>> canvas_cells(int w, int h, Draw draw) {
  Canvas c(w, h, kWhite8);
  draw(c);
  std::set<std::pair<int, int>> s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (c.at(x, y) == kRed) s.insert({x, y});
  return s;
}

TEST(Svg, LatticeCirclesAndEllipsesAreTheMidpointAlgorithms) {
  // Centre (20.5, 15.5) in user units is lattice point (20, 15): pixel centres sit at half units.
  // The 4- and 8-way symmetric pixel sets do not care that the lattice's rows run downward.
  SvgRaster p = render(R"svg(<svg width="40" height="32"><circle cx="20.5" cy="15.5" r="9" fill="none" stroke="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), canvas_cells(40, 32, [](Canvas& c) { draw_midpoint_circle(c, {20, 15}, 9, kRed); }));
  p = render(R"svg(<svg width="40" height="32"><circle cx="20.5" cy="15.5" r="9" fill="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), canvas_cells(40, 32, [](Canvas& c) { fill_midpoint_circle(c, {20, 15}, 9, kRed); }));
  // An ellipse, and one placed by a transform (translate + uniform scale keep it on the lattice);
  // partly outside the canvas the routines clip exactly.
  p = render(R"svg(<svg width="40" height="32"><ellipse cx="20.5" cy="15.5" rx="13" ry="6" fill="none" stroke="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), canvas_cells(40, 32, [](Canvas& c) { draw_midpoint_ellipse(c, {20, 15}, 13, 6, kRed); }));
  p = render(R"svg(<svg width="40" height="32"><g transform="translate(0.5,0.5) scale(2)"><ellipse cx="17" cy="7" rx="6" ry="4" fill="red"/></g></svg>)svg");
  EXPECT_EQ(p.cells(kRed), canvas_cells(40, 32, [](Canvas& c) { fill_midpoint_ellipse(c, {34, 14}, 12, 8, kRed); }));
}

TEST(Svg, RotatedOrTranslucentCirclesArePaths) {
  // A rotated circle is the same circle, but the matrix rotates: it is filled as a flattened
  // path, so no pixel centre beyond the radius is painted (the midpoint disc reaches ~½ px out).
  auto check_disk = [](const SvgRaster& p, double cx, double cy, double r) {
    int outside = 0, inside = 0;
    for (int j = 0; j < p.c.height(); ++j)
      for (int i = 0; i < p.c.width(); ++i) {
        const double d = std::hypot(i + 0.5 - cx, j + 0.5 - cy);
        if (d > r && p.at(i, j) != kWhite8) ++outside;
        if (d < r - 0.3 && p.at(i, j) == kWhite8) ++inside;
      }
    EXPECT_EQ(outside, 0);
    EXPECT_EQ(inside, 0);
  };
  check_disk(render(R"svg(<svg width="40" height="40"><circle cx="20.5" cy="20.5" r="12" fill="red" transform="rotate(30 20.5 20.5)"/></svg>)svg"),
             20.5, 20.5, 12);
  check_disk(render(R"svg(<svg width="40" height="40"><circle cx="20.5" cy="20.5" r="12" fill="red" fill-opacity="0.5"/></svg>)svg"),
             20.5, 20.5, 12);
  // The lattice circle's disc is the midpoint disc, which does reach past the radius.
  const SvgRaster m = render(R"svg(<svg width="40" height="40"><circle cx="20.5" cy="20.5" r="12" fill="red"/></svg>)svg");
  // Octant point (5, 11) of r = 12: F(5, 10.5) = 25 + 110.25 − 144 < 0 keeps y = 11, yet
  // |(5, 11)| = 12.08 > 12.
  EXPECT_EQ(m.at(20 + 5, 20 + 11), kRed);
  EXPECT_EQ(m.at(20 + 11, 20 + 5), kRed);
}

TEST(Svg, ViewBoxAndPreserveAspectRatio) {
  const std::string body = R"svg(<rect x="0" y="0" width="10" height="10" fill="red"/>)svg";
  // viewBox 10×10 onto 200×100: meet scales by 10 and centres (columns 50..149).
  SvgRaster p = render(R"svg(<svg viewBox="0 0 10 10" width="200" height="100">)svg" + body + "</svg>");
  EXPECT_EQ(p.cells(kRed), box(50, 0, 149, 99));
  p = render(R"svg(<svg viewBox="0 0 10 10" width="200" height="100" preserveAspectRatio="xMinYMin meet">)svg" + body + "</svg>");
  EXPECT_EQ(p.cells(kRed), box(0, 0, 99, 99));
  p = render(R"svg(<svg viewBox="0 0 10 10" width="200" height="100" preserveAspectRatio="xMaxYMax">)svg" + body + "</svg>");
  EXPECT_EQ(p.cells(kRed), box(100, 0, 199, 99));
  p = render(R"svg(<svg viewBox="0 0 10 10" width="200" height="100" preserveAspectRatio="none">)svg" + body + "</svg>");
  EXPECT_EQ(p.cells(kRed), box(0, 0, 199, 99));
  // slice: scale 20, the window's centre kept; a rect of the upper half (y 0..5) covers rows 0..49.
  p = render(R"svg(<svg viewBox="0 0 10 10" width="200" height="100" preserveAspectRatio="xMidYMid slice">
    <rect width="10" height="5" fill="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(0, 0, 199, 49));
  // --width alone keeps the drawing's aspect ratio.
  p = render(R"svg(<svg viewBox="0 0 10 5">)svg" + body + "</svg>", 40);
  EXPECT_EQ(p.c.width(), 40);
  EXPECT_EQ(p.c.height(), 20);
  EXPECT_EQ(p.cells(kRed).size(), 40u * 20u);  // the 10×10 rect covers the whole 10×5 window
}

TEST(Svg, TransformsCompose) {
  // rotate(90, 5, 5) maps the rect [2,4]×[1,3] to x ∈ [2,4] → y, y ∈ [1,3] → x ∈ [7,9]:
  // (x, y) → (5 − (y − 5), 5 + (x − 5)) = (10 − y, x).
  SvgRaster p = render(R"svg(<svg width="12" height="12"><rect x="2" y="1" width="2" height="2" fill="red" transform="rotate(90 5 5)"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(7, 2, 8, 3));
  // Nested groups: translate(3,1) · scale(2) · translate(1,1) on the unit square at the origin
  // gives [5,7]×[3,5].
  p = render(R"svg(<svg width="12" height="12"><g transform="translate(3,1)"><g transform="scale(2)">
    <rect width="1" height="1" fill="red" transform="translate(1 1)"/></g></g></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(5, 3, 6, 4));
  // matrix(a b c d e f) = [[a c e], [b d f]]: a pure translation by (4, 2).
  p = render(R"svg(<svg width="12" height="12"><rect width="2" height="3" fill="red" transform="matrix(1,0,0,1,4,2)"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(4, 2, 5, 4));
  // skewX(45): x' = x + y, so the unit-height rows of a 2×2 square shift right by their y.
  p = render(R"svg(<svg width="12" height="12"><rect width="2" height="2" fill="red" transform="translate(1,1) skewX(45)"/></svg>)svg");
  EXPECT_TRUE(p.cells(kRed).count({1, 1}) && p.cells(kRed).count({3, 2}) && !p.cells(kRed).count({1, 2}));
}

TEST(Svg, SkewAndRotateAnglesTakeThePortableFunctions) {
  // The playground (WebAssembly, musl's libm) must draw the native pixels, so skewX/skewY take
  // portable_tan and rotate portable_sin/portable_cos of the angle, not the C library's: glibc
  // rounds tan 36°, tan 57° and sin 46° otherwise than musl does.
  const SvgDocument d = parse_svg(R"svg(<svg width="12" height="12"><rect width="1" height="1" transform="skewX(36)"/>
    <rect width="1" height="1" transform="skewY(-57)"/><rect width="1" height="1" transform="rotate(46)"/></svg>)svg");
  ASSERT_EQ(d.items.size(), 3u);
  const double pi = std::numbers::pi;
  EXPECT_EQ(d.items[0].ctm.m[0][1], portable_tan(36 * pi / 180));
  EXPECT_EQ(d.items[1].ctm.m[1][0], portable_tan(-57 * pi / 180));
  EXPECT_EQ(d.items[2].ctm.m[1][0], portable_sin(46 * (pi / 180)));
  EXPECT_EQ(d.items[2].ctm.m[0][0], portable_cos(46 * (pi / 180)));
  // And they are the tangent, sine and cosine (tan 36° = √(5 − 2√5)).
  EXPECT_NEAR(d.items[0].ctm.m[0][1], std::sqrt(5 - 2 * std::sqrt(5.0)), 1e-15);
  EXPECT_NEAR(d.items[2].ctm.m[1][0], std::sin(46 * pi / 180), 1e-15);
}

TEST(Svg, OnePixelStrokeIsBresenham) {
  // Ends on pixel centres: (0.5, 0.5) is pixel (0, 0), (9.5, 3.5) pixel (9, 3); the line is
  // walked in image rows.
  const SvgRaster p = render(R"svg(<svg width="10" height="10"><line x1="0.5" y1="0.5" x2="9.5" y2="3.5" stroke="red"/></svg>)svg");
  std::set<std::pair<int, int>> expected;
  for (const Pixel& q : bresenham_line({0, 0}, {9, 3})) expected.insert({q.x, q.y});
  EXPECT_EQ(p.cells(kRed), expected);
}

TEST(Svg, WideStrokeOutline) {
  // A horizontal line of width 4 along y = 5: the outline spans y ∈ [3, 7], whose pixel centres
  // 3.5 .. 6.5 are rows 3..6; butt caps at x = 2 and 8 → columns 2..7.
  SvgRaster p = render(R"svg(<svg width="10" height="10"><line x1="2" y1="5" x2="8" y2="5" stroke="red" stroke-width="4"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(2, 3, 7, 6));
  // Square caps add half the width at each end.
  p = render(R"svg(<svg width="12" height="10"><line x1="2" y1="5" x2="8" y2="5" stroke="red" stroke-width="4" stroke-linecap="square"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed), box(0, 3, 9, 6));
  // A closed square outline of width 2 around [2,8]²: the ring between 1 and 9 minus [3,7]².
  p = render(R"svg(<svg width="10" height="10"><rect x="2" y="2" width="6" height="6" fill="none" stroke="red" stroke-width="2"/></svg>)svg");
  auto ring = box(1, 1, 8, 8);
  for (const auto& c : box(3, 3, 6, 6)) ring.erase(c);
  EXPECT_EQ(p.cells(kRed), ring);
}

TEST(Svg, FillRulesAndOpacity) {
  const std::string star = R"svg(d="M 10,0 L 16,19 L 0,7 L 20,7 L 4,19 Z")svg";
  SvgRaster p = render(R"svg(<svg width="20" height="20"><path )svg" + star + R"svg( fill="red" fill-rule="evenodd"/></svg>)svg");
  EXPECT_EQ(p.at(10, 11), kWhite8);
  p = render(R"svg(<svg width="20" height="20"><path )svg" + star + R"svg( fill="red"/></svg>)svg");
  EXPECT_EQ(p.at(10, 11), kRed);
  // Half-transparent red over white: (255, 127.5, 127.5) rounded.
  p = render(R"svg(<svg width="4" height="4"><rect width="4" height="4" fill="red" fill-opacity="0.5"/></svg>)svg");
  EXPECT_EQ(p.at(1, 1), rgba8(255, 128, 128));
  p = render(R"svg(<svg width="4" height="4"><g opacity="0.5"><rect width="4" height="4" style="fill: blue; fill-opacity: 50%"/></g></svg>)svg");
  EXPECT_EQ(p.at(1, 1), rgba8(191, 191, 255));  // 255·(1 − 0.25) = 191.25
}

TEST(Svg, StyleInheritanceAndCurrentColor) {
  const SvgRaster p = render(R"svg(<svg width="10" height="10"><g fill="blue" color="#0f0">
    <rect width="5" height="5"/><rect x="5" width="5" height="5" fill="currentColor"/>
    <rect y="5" width="5" height="5" style="fill:red"/><rect x="5" y="5" width="5" height="5" fill="none" display="none"/>
    </g></svg>)svg");
  EXPECT_EQ(p.at(1, 1), rgba8(0, 0, 255));
  EXPECT_EQ(p.at(7, 1), rgba8(0, 255, 0));
  EXPECT_EQ(p.at(1, 7), kRed);
  EXPECT_EQ(p.at(7, 7), kWhite8);
}

TEST(Svg, PathDataGrammar) {
  // Compact numbers: "1.5.5" is 1.5, .5; "10-20" is 10, −20; relative commands add the pen.
  const SvgDocument d = parse_svg(R"svg(<svg><path d="M1.5.5l2,0 10-20H0v1.5e1z m1 1"/></svg>)svg");
  ASSERT_EQ(d.items.size(), 1u);
  const auto& c = d.items[0].path.commands();
  ASSERT_GE(c.size(), 6u);
  EXPECT_EQ(c[0].p[0], (Vec2{1.5, 0.5}));
  EXPECT_EQ(c[1].p[0], (Vec2{3.5, 0.5}));
  EXPECT_EQ(c[2].p[0], (Vec2{13.5, -19.5}));
  EXPECT_EQ(c[3].p[0], (Vec2{0, -19.5}));
  EXPECT_EQ(c[4].p[0], (Vec2{0, -4.5}));
  EXPECT_EQ(c[5].op, PathCommand::Op::Close);
  // After Z the pen is back at the subpath start, so "m1 1" moves to (2.5, 1.5).
  EXPECT_EQ(c[6].p[0], (Vec2{2.5, 1.5}));
  // Smooth cubic: the first control point reflects the previous second one about the pen.
  const SvgDocument s = parse_svg(R"svg(<svg><path d="M0,0 C1,2 3,2 4,0 S7,-2 8,0"/></svg>)svg");
  const auto& sc = s.items[0].path.commands();
  EXPECT_EQ(sc[2].p[0], (Vec2{5, -2}));
  // Arc flags may be written without separators.
  EXPECT_NO_THROW(parse_svg(R"svg(<svg><path d="M0,0 a5 5 0 1010 0"/></svg>)svg"));
}

TEST(Svg, ArcAreaIsHalfDisk) {
  // Upper half of the disk of radius 20 centred at (32, 40): area 200π ≈ 628.3.
  const SvgRaster p = render(R"svg(<svg width="64" height="64"><path d="M12,40 A20,20 0 0,1 52,40 Z" fill="red"/></svg>)svg");
  const double n = static_cast<double>(p.cells(kRed).size());
  EXPECT_NEAR(n, 200 * M_PI, 0.05 * 200 * M_PI);
  EXPECT_EQ(p.at(32, 30), kRed);
  EXPECT_EQ(p.at(32, 45), kWhite8);
}

TEST(Svg, Colours) {
  EXPECT_EQ(parse_svg_color("#abc"), rgba8(0xaa, 0xbb, 0xcc));
  EXPECT_EQ(parse_svg_color("#A0b1C2"), rgba8(0xa0, 0xb1, 0xc2));
  EXPECT_EQ(parse_svg_color("rgb(10, 20 ,30)"), rgba8(10, 20, 30));
  EXPECT_EQ(parse_svg_color("rgb(100%, 50%, 0%)"), rgba8(255, 128, 0));
  EXPECT_EQ(parse_svg_color("rgb(300,-5,0)"), rgba8(255, 0, 0));  // clamped as CSS does
  EXPECT_EQ(parse_svg_color("CornflowerBlue"), rgba8(0x64, 0x95, 0xed));
  EXPECT_EQ(parse_svg_color("yellowgreen"), rgba8(0x9a, 0xcd, 0x32));
  EXPECT_EQ(parse_svg_color("aliceblue"), rgba8(0xf0, 0xf8, 0xff));
  EXPECT_FALSE(parse_svg_color("#abcd"));
  EXPECT_FALSE(parse_svg_color("rgb(1,2)"));
  EXPECT_FALSE(parse_svg_color("notacolour"));
}

TEST(Svg, UnsupportedElementsWarnOnce) {
  const SvgDocument d = parse_svg(R"svg(<svg><text x="1">hi</text><image href="a.png"/><defs><linearGradient id="g"/></defs>
    <title>t</title><rect width="1" height="1" fill="url(#g)"/><rect width="1" height="1" fill="url(#g) red"/></svg>)svg", "w.svg");
  ASSERT_EQ(d.warnings.size(), 4u);
  EXPECT_NE(d.warnings[0].find("w.svg:1: <text>"), std::string::npos) << d.warnings[0];
  EXPECT_NE(d.warnings[1].find("<image>"), std::string::npos);
  EXPECT_EQ(d.items.size(), 2u);
  EXPECT_TRUE(d.items[0].style.fill.none);
  EXPECT_EQ(d.items[1].style.fill.color, kRed);
}

TEST(Svg, MalformedInputIsAnErrorWithTheLine) {
  EXPECT_NE(expect_error("<svg><rect").find("bad.svg:1: malformed XML"), std::string::npos);
  EXPECT_NE(expect_error("<svg>\n<path d='M 0 0 L 5'/></svg>").find("bad.svg:2: path data"), std::string::npos);
  EXPECT_NE(expect_error("<html/>").find("not <svg>"), std::string::npos);
  expect_error("<svg><path d='L 1 1'/></svg>");
  expect_error("<svg><path d='M 1 1 X 2'/></svg>");
  expect_error("<svg><rect width='-1' height='2'/></svg>");
  expect_error("<svg><rect width='1e999' height='2'/></svg>");
  expect_error("<svg><rect width='abc' height='2'/></svg>");
  expect_error("<svg><rect width='2' height='2' fill='blurple'/></svg>");
  expect_error("<svg><polygon points='1,2 3'/></svg>");
  expect_error("<svg><g transform='rotate(1,2)'/></svg>");
  expect_error("<svg><g transform='spin(3)'/></svg>");
  expect_error("<svg viewBox='0 0 -1 5'/>");
  expect_error("<svg viewBox='0 0 1'/>");
  expect_error("<svg width='0'/>");
  expect_error("<svg preserveAspectRatio='xMidYMad'/>");
  expect_error("<svg><rect width='1' height='1' stroke-width='-2'/></svg>");
  expect_error("<svg><rect width='1' height='1' style='fill'/></svg>");
  expect_error("<svg width='20000' height='10'/>");
}

TEST(Svg, LimitsBoundDepthAndSize) {
  // 100 000 nested groups: an error, not a stack overflow.
  std::string deep = "<svg>";
  for (int i = 0; i < 100000; ++i) deep += "<g>";
  for (int i = 0; i < 100000; ++i) deep += "</g>";
  deep += "</svg>";
  EXPECT_THROW(parse_svg(deep), Error);
  std::string ok = "<svg>";
  for (int i = 0; i < 200; ++i) ok += "<g>";
  ok += "<rect width='5' height='5'/>";
  for (int i = 0; i < 200; ++i) ok += "</g>";
  ok += "</svg>";
  EXPECT_EQ(parse_svg(ok).items.size(), 1u);
  SvgLimits small;
  small.max_elements = 50;
  std::string many = "<svg>";
  for (int i = 0; i < 60; ++i) many += "<rect width='1' height='1'/>";
  many += "</svg>";
  EXPECT_THROW(parse_svg(many, "m.svg", small), Error);
  small = {};
  small.max_path_commands = 1000;
  std::string long_path = "<svg><path d='M0 0";
  for (int i = 0; i < 2000; ++i) long_path += " L1 1";
  long_path += "'/></svg>";
  EXPECT_THROW(parse_svg(long_path, "p.svg", small), Error);
  small = {};
  small.max_bytes = 10;
  EXPECT_THROW(parse_svg("<svg></svg>    ", "b.svg", small), Error);
  // Curves far off the canvas become chords (no subdivision of 1e15-sized curves), and the point
  // budget bounds what flattening may produce.
  std::string far = "<svg width='10' height='10'><path fill='red' d='M 0,0";
  for (int i = 0; i < 2000; ++i) far += " C -1e15,1e15 -1e15,-1e15 -5e14,0";
  far += " L 10,10 Z'/></svg>";
  SvgRenderOptions ro;
  EXPECT_NO_THROW(render_svg(parse_svg(far), ro));
  small = {};
  small.max_points = 1000;
  std::string curvy = "<svg width='100' height='100'><path stroke='red' d='M 0,0";
  for (int i = 0; i < 100; ++i) curvy += " C 100,0 0,100 100,100";
  curvy += "'/></svg>";
  EXPECT_THROW(render_svg(parse_svg(curvy), ro, small), Error);
  EXPECT_NO_THROW(render_svg(parse_svg(curvy), ro));
  // Huge coordinates are clipped, not overflowed (beyond 1e15 they are refused: svg_range_test).
  const SvgRaster p = render(R"svg(<svg width="10" height="10"><path d="M -1e15,-1e15 L 1e15,-1e15 L 0,1e15 Z" fill="red"/>
    <line x1="-1e15" y1="5" x2="1e15" y2="5" stroke="red"/></svg>)svg");
  EXPECT_EQ(p.cells(kRed).size(), 100u);
}

TEST(Svg, FuzzedDocumentsNeverCrash) {
  std::string base;
  {
    std::ifstream in(std::string(SOFTGFX_SOURCE_DIR) + "/examples/svg/paths.svg");
    std::stringstream ss;
    ss << in.rdbuf();
    base = ss.str();
  }
  ASSERT_FALSE(base.empty());
  std::mt19937_64 rng(99);
  const std::string junk = "<>/=\"' -.,0123456789eEMmLlCcQqAaZz#()%;:";
  int errors = 0, ok = 0;
  for (int it = 0; it < 400; ++it) {
    std::string s = base;
    const int kind = it % 3;
    if (kind == 0) {
      s.resize(rng() % s.size());  // truncated
    } else {
      for (int k = 0; k < 1 + it % 8; ++k) {  // random bytes overwritten
        const std::size_t at = rng() % s.size();
        s[at] = junk[rng() % junk.size()];
      }
    }
    try {
      SvgRenderOptions o;
      o.width = 64;
      (void)render_svg(parse_svg(s, "fuzz.svg"), o);
      ++ok;
    } catch (const Error&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(ok, 0);
}

TEST(Svg, ExampleDrawingsRender) {
  for (const char* name : {"shapes", "paths", "transforms", "house", "strokes"}) {
    const SvgDocument d = load_svg(std::string(SOFTGFX_SOURCE_DIR) + "/examples/svg/" + name + ".svg");
    const Canvas c = render_svg(d);
    EXPECT_GT(d.elements, 5u) << name;
    EXPECT_GT(c.count_not(rgba8(0, 0, 0, 0)), static_cast<std::size_t>(c.width()) * c.height() / 2) << name;
  }
  EXPECT_THROW(load_svg("/nonexistent/file.svg"), Error);
}

TEST(Svg, StrokeCapAndJoinNameTablesRoundTrip) {
  testing::expect_name_table_round_trips(
      kLineCapNames, {LineCap::Butt, LineCap::Round, LineCap::Square},
      [](const std::string& t) { return parse_enum(kLineCapNames, t, "stroke-linecap"); },
      [](LineCap c) { return enum_c_name(kLineCapNames, c); });
  testing::expect_name_table_round_trips(
      kLineJoinNames, {LineJoin::Miter, LineJoin::Round, LineJoin::Bevel},
      [](const std::string& t) { return parse_enum(kLineJoinNames, t, "stroke-linejoin"); },
      [](LineJoin j) { return enum_c_name(kLineJoinNames, j); });
  // SVG 2's spellings are drawn as miters but never listed.
  EXPECT_EQ(find_enum(kLineJoinNames, "arcs"), LineJoin::Miter);
  EXPECT_EQ(enum_choices(kLineJoinNames), "miter, round or bevel");
  for (const auto& [attribute, message] :
       {std::pair<std::string, std::string>{"stroke-linejoin=\"sharp\"", "stroke-linejoin: 'sharp' is not miter, round or bevel"},
        {"stroke-linecap=\"flat\"", "stroke-linecap: 'flat' is not butt, round or square"},
        {"fill-rule=\"odd\"", "fill-rule: 'odd' is not nonzero or evenodd"}}) {
    try {
      parse_svg("<svg><path d=\"M0,0 L1,1\" " + attribute + "/></svg>", "t.svg");
      FAIL() << attribute;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace softgfx
