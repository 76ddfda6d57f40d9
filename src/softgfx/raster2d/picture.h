// The display list of the teaching pictures (the --zoom view, the clip and curve diagrams): a
// picture is a list of primitives — rectangles of pixels, arrays of dots, segments, filled
// polygons, discs, curves, text — in canvas coordinates (y up, pixel (i, j) centred at (i, j)),
// drawn in order either onto the raster Canvas (render_item: exactly the raster algorithms of
// this folder the pictures always used) or written as SVG text (svg_writer.h).
// Invariants: an item's raster form depends on the item alone (drawing a picture item by item is
// drawing it whole), and the SVG form draws the same geometry at the same place.
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/raster2d/stroke.h>

namespace softgfx {

enum class HAlign { Left, Centre, Right };
enum class VAlign { Bottom, Middle, Top };

struct PictureItem {
  enum class Kind {
    Rects,    // `rects`: canvas pixels x0..x1 × y0..y1 (inclusive), filled
    Dots,     // nx × ny spots of radius `width` centred at `at` + (i, j)·`size` (the lattice points)
    Segment,  // points[0]→points[1], `width` pixels: 1 a Bresenham line, wider a filled outline (round caps)
    Fill,     // the polygon `points`, filled (non-zero rule)
    Disc,     // a disc of radius `width` at `at`, filled as a polygon (a marker)
    Spot,     // the pixels whose centres lie within `width` of `at`
    Curve,    // the polyline `points` (closed: back to the first) traced by spots of radius width/2
    Ellipse,  // the ellipse centre `at`, semi-axes `size`, traced likewise
    Text,     // `text` in the 5×7 bitmap font, `scale` pixels per font pixel, placed by `at` and align
  };
  Kind kind = Kind::Rects;
  Rgba8 color = kBlack8;
  std::vector<LatticeRect> rects;
  std::vector<Vec2> points;
  Vec2 at{}, size{};
  int nx = 0, ny = 0;
  double width = 1;
  bool closed = false;
  std::string text;
  int scale = 1;
  HAlign halign = HAlign::Left;
  VAlign valign = VAlign::Bottom;
  Rgba8 backdrop = 0;  // Text: a box of this colour behind it, `scale` pixels wider all round (0: none)
  std::string role;  // what the item shows ("window", "ideal", "legend"...): the SVG element's class
};

// The canvas pixel box a text item covers (its lower-left pixel and size).
LatticeRect text_box(const PictureItem& text);

struct Picture {
  int width = 1, height = 1;
  Rgba8 background = kWhite8;
  std::vector<PictureItem> items;

  PictureItem& add(PictureItem item, std::string role = {});
  PictureItem& rects(std::vector<LatticeRect> r, Rgba8 color, std::string role = {});
  PictureItem& segment(Vec2 a, Vec2 b, Rgba8 color, double line_width, std::string role = {});
  PictureItem& fill(std::span<const Vec2> polygon, Rgba8 color, std::string role = {});
  PictureItem& disc(Vec2 centre, double radius, Rgba8 color, std::string role = {});
  PictureItem& spot(Vec2 centre, double radius, Rgba8 color, std::string role = {});
  PictureItem& text(Vec2 at, std::string text, int scale, Rgba8 color, HAlign h = HAlign::Left,
                    VAlign v = VAlign::Bottom, std::string role = {});
  // Moves every item by (dx, dy) whole pixels.
  void translate(int dx, int dy);
};

// Reusable buffers of the raster forms (outlines, polygon fills).
struct PictureScratch {
  PolygonFiller filler;
  ContourSet pieces;
  std::vector<Vec2> polygon;
};

void render_item(Canvas& canvas, const PictureItem& item, PictureScratch& scratch);
// The picture on a new canvas of its size and background.
Canvas render_picture(const Picture& picture);

// One entry of a legend: a swatch showing the mark and the words saying what it means.
struct LegendEntry {
  enum class Swatch { Cell, Line, Dot, Outline, Text };
  LegendEntry(Swatch s, Rgba8 c, std::string words, std::string sample_text = {}, Rgba8 inside = 0)
      : swatch(s), color(c), text(std::move(words)), sample(std::move(sample_text)), fill(inside) {}
  Swatch swatch = Swatch::Cell;
  Rgba8 color = kBlack8;
  std::string text;
  std::string sample;  // Swatch::Text: the text shown as the swatch ("12")
  Rgba8 fill = 0;      // Swatch::Outline: the fill inside the outline (0: none)
};

// The legend laid out in rows from the top of a band `width` pixels wide, text at `scale`: the
// band's height, and (with `picture`) its items added with the band's lower-left at (x, y).
int legend_height(std::span<const LegendEntry> entries, int width, int scale);
void add_legend(Picture& picture, std::span<const LegendEntry> entries, int x, int y, int width, int scale);

}  // namespace softgfx
