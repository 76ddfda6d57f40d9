#include <softgfx/raster2d/svg_writer.h>

#include <string>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <softgfx/raster2d/svg.h>

namespace softgfx {
namespace {

pugi::xml_document parse(const std::string& text) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_string(text.c_str());
  EXPECT_TRUE(r) << r.description() << "\n" << text;
  return doc;
}

int count(const pugi::xml_node& root, const char* name) {
  int n = 0;
  for (pugi::xml_node c : root.children(name)) n += c ? 1 : 0;
  return n;
}

TEST(SvgWriter, EscapesText) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(xml_escape(std::string("x\x01y")), "x?y");
}

TEST(SvgWriter, ElementsAndCoordinates) {
  Picture p;
  p.width = 40;
  p.height = 30;
  p.rects({{2, 3, 5, 4}}, rgba8(10, 20, 30), "pixel");
  p.segment({1, 2}, {11, 7}, rgba8(255, 0, 0), 3, "segment");
  p.disc({20, 10}, 4, rgba8(0, 255, 0));
  p.text({5, 5}, "P<0>&", 2, kBlack8, HAlign::Left, VAlign::Bottom, "label");
  PictureItem e;
  e.kind = PictureItem::Kind::Ellipse;
  e.at = {20, 15};
  e.size = {8, 5};
  e.width = 2;
  p.add(e, "ideal");
  const std::string text = picture_svg(p);
  const pugi::xml_document doc = parse(text);
  const pugi::xml_node svg = doc.child("svg");
  ASSERT_TRUE(svg);
  EXPECT_STREQ(svg.attribute("viewBox").value(), "0 0 40 30");
  EXPECT_EQ(svg.attribute("width").as_int(), 40);
  EXPECT_EQ(svg.attribute("height").as_int(), 30);
  EXPECT_EQ(count(svg, "rect"), 2);  // background + the pixels
  EXPECT_EQ(count(svg, "line"), 1);
  EXPECT_EQ(count(svg, "circle"), 1);
  EXPECT_EQ(count(svg, "ellipse"), 1);
  EXPECT_EQ(count(svg, "text"), 1);
  // Pixels x 2..5, y 3..4 (y up, 30 rows): the SVG square x 2..6, y 30 − 5 = 25 .. 27.
  const pugi::xml_node r = svg.find_child_by_attribute("rect", "class", "pixel");
  EXPECT_EQ(r.attribute("x").as_double(), 2);
  EXPECT_EQ(r.attribute("y").as_double(), 25);
  EXPECT_EQ(r.attribute("width").as_double(), 4);
  EXPECT_EQ(r.attribute("height").as_double(), 2);
  EXPECT_STREQ(r.attribute("fill").value(), "#0a141e");
  // Canvas point (x, y) is SVG (x + ½, 30 − ½ − y).
  const pugi::xml_node l = svg.child("line");
  EXPECT_EQ(l.attribute("x1").as_double(), 1.5);
  EXPECT_EQ(l.attribute("y1").as_double(), 27.5);
  EXPECT_EQ(l.attribute("x2").as_double(), 11.5);
  EXPECT_EQ(l.attribute("y2").as_double(), 22.5);
  EXPECT_EQ(l.attribute("stroke-width").as_double(), 3);
  EXPECT_EQ(svg.child("circle").attribute("cx").as_double(), 20.5);
  EXPECT_EQ(svg.child("circle").attribute("cy").as_double(), 19.5);
  EXPECT_EQ(svg.child("ellipse").attribute("rx").as_double(), 8);
  EXPECT_EQ(svg.child("ellipse").attribute("ry").as_double(), 5);
  const pugi::xml_node t = svg.child("text");
  EXPECT_STREQ(t.child_value(), "P<0>&");
  // The text box starts at canvas pixel (5, 5): SVG x 5, baseline at its bottom, 30 − 5 = 25.
  EXPECT_EQ(t.attribute("x").as_double(), 5);
  EXPECT_EQ(t.attribute("y").as_double(), 25);
}

TEST(SvgWriter, AreasRasteriseBackToTheCanvasPixels) {
  // The library's own SVG reader and renderer draw the rects and filled polygons of the SVG on
  // the same pixels as the raster form of the picture: the coordinate maps agree.
  Picture p;
  p.width = 37;
  p.height = 23;
  p.background = rgba8(255, 255, 255);
  p.rects({{0, 0, 3, 2}, {10, 5, 30, 6}, {36, 22, 36, 22}}, rgba8(116, 166, 230));
  const std::vector<Vec2> tri{{2.3, 4.1}, {33.7, 9.6}, {12.2, 20.4}};
  p.fill(tri, rgba8(200, 20, 20));
  const Canvas raster = render_picture(p);
  const Canvas back = render_svg(parse_svg(picture_svg(p)));
  ASSERT_EQ(back.width(), raster.width());
  ASSERT_EQ(back.height(), raster.height());
  for (int y = 0; y < raster.height(); ++y)
    for (int x = 0; x < raster.width(); ++x) EXPECT_EQ(back.at(x, y), raster.at(x, y)) << x << "," << y;
}

TEST(SvgWriter, LatticePointsAreOnePattern) {
  Picture p;
  p.width = 100;
  p.height = 100;
  PictureItem dots;
  dots.kind = PictureItem::Kind::Dots;
  dots.at = {4.5, 4.5};
  dots.size = {10, 10};
  dots.nx = dots.ny = 10;
  dots.width = 1;
  p.add(dots, "lattice-point");
  const pugi::xml_document doc = parse(picture_svg(p));
  const pugi::xml_node pattern = doc.child("svg").child("defs").child("pattern");
  ASSERT_TRUE(pattern);
  EXPECT_EQ(pattern.attribute("width").as_double(), 10);
  // The array spans the whole picture: canvas dot centres 4.5 .. 94.5 are SVG 5 .. 95, tiles from 0.
  const pugi::xml_node r = doc.child("svg").find_child_by_attribute("rect", "class", "lattice-point");
  EXPECT_EQ(r.attribute("x").as_double(), 0);
  EXPECT_EQ(r.attribute("y").as_double(), 0);
  EXPECT_EQ(r.attribute("width").as_double(), 100);
}

}  // namespace
}  // namespace softgfx
