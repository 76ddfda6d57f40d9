// Huge, infinite and NaN numbers in SVG geometry, lengths and transforms: refused with one
// message naming the element and attribute (or, for values that only overflow once composed,
// the element), and large-but-valid geometry clipped in floating point before any conversion to
// integers (the sanitizer build runs these to catch any overflow).
#include <softgfx/raster2d/svg.h>

#include <string>

#include <gtest/gtest.h>

#include <softgfx/raster2d/stroke.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

std::string svg(const std::string& body, const std::string& attrs = "width='40' height='20'") {
  return "<svg xmlns='http://www.w3.org/2000/svg' " + attrs + ">\n" + body + "\n</svg>";
}

// The message of the Error that parsing and rendering `text` raises ("" and a failure if none).
std::string error_of(const std::string& text) {
  try {
    SvgRenderOptions o;
    o.background = kWhite8;
    (void)render_svg(parse_svg(text, "big.svg"), o);
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

Canvas draw(const std::string& text) {
  SvgRenderOptions o;
  o.background = kWhite8;
  return render_svg(parse_svg(text, "big.svg"), o);
}

TEST(SvgRange, TheIssuesLineIsRefusedNamingElementAndAttribute) {
  EXPECT_EQ(error_of(svg("<line x1='-1e308' y1='0' x2='1e308' y2='1' stroke='black'/>")),
            "big.svg:2: <line> attribute x1: '-1e308' is out of range (at most 1e15 in magnitude)");
}

TEST(SvgRange, HugeInfiniteAndNanNumbersEverywhere) {
  struct Case {
    std::string body, expected;
  };
  const Case cases[] = {
      {"<line x1='0' y1='0' x2='1e16' y2='1' stroke='black'/>", "<line> attribute x2: '1e16' is out of range"},
      {"<line x1='0' y1='1e309' x2='1' y2='1' stroke='black'/>", "<line> attribute y1: '1e309' is out of range"},
      {"<line x1='inf' stroke='black'/>", "attribute x1: 'inf' is not a length"},
      {"<line x1='nan' stroke='black'/>", "attribute x1: 'nan' is not a length"},
      {"<polyline points='0,0 1e308,5' stroke='black'/>", "<polyline> attribute points: '1e308' is out of range"},
      {"<polygon points='0,0 5,-1e300 9,9'/>", "<polygon> attribute points: '-1e300' is out of range"},
      {"<circle cx='5' cy='5' r='1e308'/>", "<circle> attribute r: '1e308' is out of range"},
      {"<ellipse cx='5' cy='5' rx='1' ry='1e20'/>", "<ellipse> attribute ry: '1e20' is out of range"},
      {"<rect width='1e300' height='5'/>", "<rect> attribute width: '1e300' is out of range"},
      {"<rect width='5' height='5' rx='-1e300'/>", "<rect> attribute rx: '-1e300' is out of range"},
      {"<rect width='2e14in' height='5'/>", "<rect> attribute width: '2e14in' is out of range"},
      {"<path d='M 0 0 L 1e308 0'/>", "<path> attribute d: '1e308' at character 9 is out of range"},
      {"<path d='M 0 0 A 1e300 1 0 0 1 5 5'/>", "<path> attribute d: '1e300' at character"},
      {"<path d='M 0 0 L 5 5' stroke='black' stroke-width='1e308'/>", "<path> stroke-width: '1e308' is out of range"},
      {"<g transform='scale(1e308)'><rect width='5' height='5'/></g>", "<g> transform: '1e308' is out of range"},
      {"<rect width='5' height='5' transform='translate(-inf)'/>", "transform: translate: malformed arguments"},
      {"<rect width='5' height='5' transform='matrix(1 0 0 1 0 1e40)'/>", "<rect> transform: '1e40' is out of range"},
      {"<rect width='5' height='5' transform='rotate(1e200)'/>", "<rect> transform: '1e200' is out of range"},
  };
  for (const Case& c : cases) EXPECT_NE(error_of(svg(c.body)).find(c.expected), std::string::npos) << c.body;
  EXPECT_NE(error_of(svg("<rect width='5' height='5'/>", "viewBox='0 0 1e300 1'")).find("<svg> attribute viewBox: '1e300'"),
            std::string::npos);
  EXPECT_NE(error_of(svg("<rect width='5' height='5'/>", "width='1e99' height='5'")).find("<svg> attribute width"),
            std::string::npos);
}

TEST(SvgRange, OverflowOnlyAfterComposingIsRefusedNamingTheElement) {
  // Each number is in range; their product is not.
  const std::string nested = "<g transform='scale(1e15)'><g transform='scale(1e15)'><line x1='0' x2='1e15' stroke='black'/></g></g>";
  EXPECT_EQ(error_of(svg(nested)),
            "big.svg:2: <line>: the geometry lies beyond 1e18 pixels after the transforms (a coordinate, length or "
            "transform is too large)");
  // Relative path coordinates add up.
  std::string d = "M 0 0";
  for (int i = 0; i < 2000; ++i) d += " l 1e15 0";
  EXPECT_NE(error_of(svg("<path d='" + d + "' stroke='black'/>")).find("<path>: the geometry lies beyond"), std::string::npos);
  // A tiny viewBox magnifies everything.
  EXPECT_NE(error_of(svg("<circle cx='1' cy='1' r='1'/>", "width='40' height='20' viewBox='0 0 1e-300 1e-300'"))
                .find("<circle>: the geometry lies beyond"),
            std::string::npos);
  // The outline of a wide stroke reaches farther than its path.
  EXPECT_NE(error_of(svg("<g transform='scale(1e5)'><path d='M 0 0 L 1 1' stroke='black' stroke-width='1e15'/></g>"))
                .find("<path>: the geometry lies beyond"),
            std::string::npos);
}

TEST(SvgRange, LargeValidGeometryIsClippedToTheCanvas) {
  // A line from −10^17 to 10^17 pixels along row 10: exactly that row of the canvas.
  const Canvas line = draw(svg("<line x1='-1e15' y1='1000' x2='1e15' y2='1000' stroke='black' transform='matrix(100 0 0 0.01 0 0)'/>"));
  for (int x = 0; x < 40; ++x) EXPECT_EQ(line.at(x, 20 - 1 - 10), kBlack8) << x;
  EXPECT_EQ(line.count_not(kWhite8), 40u);
  // A rectangle 10^15 wide, filled: the whole canvas.
  EXPECT_EQ(draw(svg("<rect x='-5e14' y='-5e14' width='1e15' height='1e15'/>")).count_not(kBlack8), 0u);
  // A wide round-joined stroke 10^15 units wide: the whole canvas, with no overflow in counting
  // the polygon of its joins.
  EXPECT_EQ(draw(svg("<polyline points='0,0 5,5 10,0' stroke='black' stroke-width='1e15' stroke-linejoin='round' "
                     "fill='none'/>"))
                .count_not(kBlack8),
            0u);
  // Underflow is zero, not an error.
  EXPECT_EQ(draw(svg("<rect x='1e-400' width='40' height='20'/>")).count_not(kBlack8), 0u);
}

TEST(SvgRange, CirclePolygonCountIsClampedBeforeConversion) {
  std::vector<Vec2> pts;
  circle_polygon({0, 0}, 1e15, 1e-9, pts);  // 1 − tol/r rounds to 1: acos gives 0
  EXPECT_EQ(pts.size(), 1024u);
  circle_polygon({0, 0}, 5, 0, pts);
  EXPECT_EQ(pts.size(), 1024u);
  circle_polygon({0, 0}, 5, 10, pts);
  EXPECT_EQ(pts.size(), 8u);
}

}  // namespace
}  // namespace softgfx
