// The renderer's shortcuts that draw without the item's path on the lattice (an opaque 1-pixel
// <line>; a circle on the lattice drawn by the midpoint algorithm) against second methods: the
// same segment as a longer path that takes the general way, and the range check made on every
// transformed point of the item's path; midpoint shapes drawn straight into the canvas' y-up rows
// against the library's routines on the y-down lattice with the rows mirrored after.
#include <softgfx/raster2d/svg.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

std::string shortcut_svg(const std::string& body) {
  return "<svg xmlns='http://www.w3.org/2000/svg' width='64' height='48'>\n" + body + "\n</svg>";
}

Canvas shortcut_draw(const std::string& body) {
  SvgRenderOptions o;
  o.background = kWhite8;
  return render_svg(parse_svg(shortcut_svg(body), "s.svg"), o);
}

std::string shortcut_num(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

TEST(SvgRenderShortcut, LineDrawsThePixelsOfTheGeneralPath) {
  // "M a L b L b" is flattened and walked segment by segment: the segment a–b, then the single
  // pixel b, which the segment already holds.  A <line> from a to b takes the shortcut.
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> near(-20, 90), far(-1e7, 1e7);
  int visible = 0;
  for (int i = 0; i < 300; ++i) {
    auto coord = [&]() { return i % 5 == 0 ? far(rng) : near(rng); };
    const double x1 = coord(), y1 = coord(), x2 = coord(), y2 = coord();
    const std::string a = shortcut_num(x1) + " " + shortcut_num(y1), b = shortcut_num(x2) + " " + shortcut_num(y2);
    const std::string transform = i % 3 == 0 ? " transform='rotate(17) scale(0.7 1.3)'" : "";
    const Canvas line = shortcut_draw("<line x1='" + shortcut_num(x1) + "' y1='" + shortcut_num(y1) + "' x2='" +
                                      shortcut_num(x2) + "' y2='" + shortcut_num(y2) + "' stroke='#123456'" + transform + "/>");
    const Canvas path = shortcut_draw("<path d='M " + a + " L " + b + " L " + b + "' fill='none' stroke='#123456'" + transform + "/>");
    ASSERT_TRUE(line == path) << a << " " << b;
    visible += line.count_not(kWhite8) > 0;
  }
  EXPECT_GT(visible, 150);  // most of them cross the canvas
}

TEST(SvgRenderShortcut, LineOfZeroLengthIsADotWithCapsOnly) {
  EXPECT_EQ(shortcut_draw("<line x1='10' y1='10' x2='10' y2='10' stroke='black'/>").count_not(kWhite8), 0u);
  const Canvas dot = shortcut_draw("<line x1='10.5' y1='10.5' x2='10.5' y2='10.5' stroke='black' stroke-linecap='round'/>");
  EXPECT_EQ(dot.count_not(kWhite8), 1u);
  EXPECT_EQ(dot.at(10, 48 - 1 - 10), kBlack8);  // lattice (10, 10) from the top: row 37 y-up
}

// Whether render_svg refuses the drawing as out of range.
bool shortcut_out_of_range(const std::string& body) {
  try {
    (void)shortcut_draw(body);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the geometry lies beyond 1e18 pixels"), std::string::npos) << e.what();
    return true;
  }
  return false;
}

// The second method: every point of every command of the item's path, mapped to the lattice as
// the renderer maps it (pixel centres at integers: translate(−½, −½) after the viewport).
bool any_point_beyond(const std::string& body) {
  const SvgDocument doc = parse_svg(shortcut_svg(body), "s.svg");
  const Mat3 m = translate2d(-0.5, -0.5) * svg_viewport_matrix(doc, 64, 48) * doc.items.at(0).ctm;
  const Path2 lattice = doc.items.at(0).path.transformed(m);
  for (const PathCommand& c : lattice.commands())
    for (const Vec2& q : c.p)
      if (!(std::fabs(q.x) <= kMaxSvgLattice && std::fabs(q.y) <= kMaxSvgLattice)) return true;
  return false;
}

TEST(SvgRenderShortcut, CircleOnTheLatticeIsRefusedExactlyWhenAPathPointIsOutOfRange) {
  // Translations that the circle's geometry cancels: centre and radius land on whole pixels and
  // the stroke is 1 pixel wide (so the midpoint circle draws it) while the path's unused points
  // (0, 0) go to the translation.
  std::mt19937 rng(7);
  int refused = 0, drawn = 0;
  for (int i = 0; i < 200; ++i) {
    // s·t from 10^16 to 9·10^20 (the bound, 10^18, in between); |cx| stays below 10^15.
    const double s = std::pow(10.0, std::uniform_int_distribution<int>(3, 6)(rng));
    const double t = std::pow(10.0, std::uniform_int_distribution<int>(13, 14)(rng)) *
                     std::uniform_int_distribution<int>(1, 9)(rng) * (i % 2 ? 1 : -1);
    const double r = std::uniform_int_distribution<int>(1, 9)(rng);
    const double cx = -t + 20.5 / s, cy = -t + 20.5 / s;
    const std::string body = "<g transform='scale(" + shortcut_num(s) + ")'><g transform='translate(" + shortcut_num(t) + " " +
                             shortcut_num(t) + ")'><circle cx='" + shortcut_num(cx) + "' cy='" + shortcut_num(cy) + "' r='" +
                             shortcut_num(r / s) + "' fill='none' stroke='black' stroke-width='" + shortcut_num(1 / s) + "'/></g></g>";
    const bool expected = any_point_beyond(body);
    ASSERT_EQ(shortcut_out_of_range(body), expected) << body;
    (expected ? refused : drawn) += 1;
  }
  EXPECT_GT(refused, 20);  // both answers occur
  EXPECT_GT(drawn, 20);
}

TEST(SvgRenderShortcut, LineIsRefusedForItsTranslationAlone) {
  // Each end is on the canvas and the stroke 1 pixel wide; the path's unused points are at the
  // translation, 10^19.
  const std::string body = "<g transform='scale(1e4)'><g transform='translate(1e15 0)'><line x1='-1e15' y1='1' x2='-1e15' "
                           "y2='3' stroke='black' stroke-width='1e-4'/></g></g>";
  EXPECT_TRUE(any_point_beyond(body));
  EXPECT_TRUE(shortcut_out_of_range(body));
  EXPECT_FALSE(shortcut_out_of_range("<line x1='1' y1='1' x2='5' y2='3' stroke='black'/>"));
}

}  // namespace
}  // namespace softgfx

namespace softgfx {
namespace {

// Midpoint circles and ellipses are drawn in the canvas' own row order until an item needs the
// drawing lattice's (a line here), when the rows drawn so far are mirrored once.  The second
// method: the library's routines on a canvas in lattice rows (y down from the top of the
// picture, pixel centre (i + ½, j + ½) at lattice (i, j)), then every row mirrored by hand.
TEST(SvgRenderShortcut, MidpointShapesInEitherRowOrderMatchTheMirroredLattice) {
  std::mt19937 rng(1225);
  std::uniform_int_distribution<int> cx(-10, 73), cy(-10, 57), rad(1, 30), kind(0, 3), colour(0, 0xffffff);
  for (int round = 0; round < 60; ++round) {
    // round % 3: shapes only (never mirrored); a line first (no rows drawn yet); a line between.
    const int line_at = round % 3 == 0 ? -1 : round % 3 == 1 ? 0 : 4;
    std::string body;
    Canvas lattice(64, 48, kWhite8);
    for (int i = 0; i < 9; ++i) {
      if (i == line_at) {
        body += "<line x1='3.5' y1='40.5' x2='60.5' y2='2.5' stroke='#ff0000'/>\n";
        draw_bresenham_line(lattice, {3, 40}, {60, 2}, rgba8(255, 0, 0), ClipMode::Analytic);
      }
      const int x = cx(rng), y = cy(rng), a = rad(rng), b = rad(rng), k = kind(rng);
      const int c = colour(rng);
      char hex[8];
      std::snprintf(hex, sizeof hex, "#%06x", c);
      const Rgba8 c8 = rgba8(static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>(c >> 8), static_cast<std::uint8_t>(c));
      const std::string centre = "cx='" + shortcut_num(x + 0.5) + "' cy='" + shortcut_num(y + 0.5) + "'";
      const std::string paint = k % 2 ? std::string("fill='") + hex + "'" : std::string("fill='none' stroke='") + hex + "'";
      if (k < 2) {
        body += "<circle " + centre + " r='" + std::to_string(a) + "' " + paint + "/>\n";
        if (k % 2) fill_midpoint_circle(lattice, {x, y}, a, c8);
        else draw_midpoint_circle(lattice, {x, y}, a, c8);
      } else {
        body += "<ellipse " + centre + " rx='" + std::to_string(a) + "' ry='" + std::to_string(b) + "' " + paint + "/>\n";
        if (k % 2) fill_midpoint_ellipse(lattice, {x, y}, a, b, c8);
        else draw_midpoint_ellipse(lattice, {x, y}, a, b, c8);
      }
    }
    Canvas mirrored(64, 48, kWhite8);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) mirrored.plot_unchecked(x, 47 - y, lattice.at(x, y));
    const Canvas drawn = shortcut_draw(body);
    ASSERT_TRUE(drawn == mirrored) << body;
    ASSERT_GT(drawn.count_not(kWhite8), 0u);
  }
}

}  // namespace
}  // namespace softgfx
