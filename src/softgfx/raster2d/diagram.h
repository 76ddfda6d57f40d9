// Pictures of continuous 2D geometry (clipping windows, segments, polygons) for the CLI's --png:
// a world rectangle fitted into a canvas with a margin, y up, everything drawn with the raster
// algorithms of this folder (segments clipped to the canvas with Liang–Barsky, then Bresenham;
// areas with the scan-line fill).  Every call is also recorded in a display list (picture.h),
// so the same diagram can be written as SVG (svg()); drawing straight onto canvas() reaches the
// raster picture only.
#pragma once

#include <span>
#include <string>

#include <softgfx/image/image.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/math/vec.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/picture.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/raster2d/stroke.h>

namespace softgfx {

class Diagram {
 public:
  // `world` is the region to show (a zero-size side is widened); the longer side maps to about
  // `side` pixels.
  explicit Diagram(Rect2 world, int side = 512, int margin = 24, Rgba8 background = kWhite8);

  Vec2 to_lattice(Vec2 world) const { return {offset_.x + scale_ * world.x, offset_.y + scale_ * world.y}; }
  // A segment `width` pixels wide (1: a Bresenham line; wider: a filled outline, round caps).
  void segment(Vec2 a, Vec2 b, Rgba8 color, double width = 1);
  void outline(std::span<const Vec2> polygon, Rgba8 color, double width = 1);
  void fill(std::span<const Vec2> polygon, Rgba8 color);
  // A dot marking a point.
  void mark(Vec2 p, Rgba8 color, double radius = 4);

  Canvas& canvas() { return canvas_; }
  Image image() const { return canvas_.to_image(); }

  // ---- labels, legend, vector output ----
  // The world rectangle the whole canvas shows (margins included; the legend band excluded).
  Rect2 visible_world() const;
  // Text placed by `align` at the world point moved by `offset` canvas pixels (y up), at `scale`
  // canvas pixels per font pixel (0: the diagram's text scale, 2 for the default 512 pixels).
  // With `backdrop` (not 0) the text sits on a box of that colour, so it reads over lines.
  void text(Vec2 world, const std::string& text, Rgba8 color, HAlign h = HAlign::Left, VAlign v = VAlign::Bottom,
            Vec2 offset = {}, int scale = 0, Rgba8 backdrop = 0);
  int text_scale() const { return text_scale_; }
  // A band below the drawing holding the legend; the canvas grows by its height and what was
  // drawn moves up with it (call it last: later drawing in world coordinates lands above it).
  void legend(std::span<const LegendEntry> entries);
  // Tags the next recorded items' SVG class (empty: none).
  void set_role(std::string role) { role_ = std::move(role); }

  const Picture& picture() const { return picture_; }
  // The display list as an SVG document of the canvas' size (svg_writer.h).
  std::string svg() const;

 private:
  static Canvas make_canvas(Rect2 world, int side, int margin, Rgba8 background);
  void draw(PictureItem& item);
  Canvas canvas_;
  double scale_ = 1;
  Vec2 offset_{};
  Picture picture_;
  PictureScratch scratch_;
  std::string role_;
  int text_scale_ = 2;
  int band_ = 0;  // the legend band's height
};

}  // namespace softgfx
