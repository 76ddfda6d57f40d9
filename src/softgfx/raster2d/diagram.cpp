#include <softgfx/raster2d/diagram.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <softgfx/raster2d/clip_line.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/svg_writer.h>

namespace softgfx {
namespace {

Rect2 widened(Rect2 w) {
  // A zero-size side gets the other side's extent (or 1), so a vertical segment still shows.
  const double span = std::max({w.xmax - w.xmin, w.ymax - w.ymin, 1e-9});
  if (w.xmax - w.xmin < 1e-3 * span) {
    w.xmin -= 0.5 * span;
    w.xmax += 0.5 * span;
  }
  if (w.ymax - w.ymin < 1e-3 * span) {
    w.ymin -= 0.5 * span;
    w.ymax += 0.5 * span;
  }
  return w;
}

}  // namespace

Canvas Diagram::make_canvas(Rect2 world, int side, int margin, Rgba8 background) {
  const Rect2 w = widened(world);
  const double s = (side - 2.0 * margin) / std::max(w.xmax - w.xmin, w.ymax - w.ymin);
  const int width = std::clamp(static_cast<int>(std::ceil((w.xmax - w.xmin) * s)) + 2 * margin, 1, 16384);
  const int height = std::clamp(static_cast<int>(std::ceil((w.ymax - w.ymin) * s)) + 2 * margin, 1, 16384);
  return Canvas(width, height, background);
}

Diagram::Diagram(Rect2 world, int side, int margin, Rgba8 background)
    : canvas_(make_canvas(world, side, margin, background)) {
  const Rect2 w = widened(world);
  scale_ = (side - 2.0 * margin) / std::max(w.xmax - w.xmin, w.ymax - w.ymin);
  offset_ = {margin - scale_ * w.xmin, margin - scale_ * w.ymin};
  picture_.width = canvas_.width();
  picture_.height = canvas_.height();
  picture_.background = background;
}

void Diagram::draw(PictureItem& item) {
  if (!role_.empty()) item.role = role_;
  render_item(canvas_, item, scratch_);
}

void Diagram::segment(Vec2 a, Vec2 b, Rgba8 color, double width) {
  draw(picture_.segment(to_lattice(a), to_lattice(b), color, width));
}

void Diagram::outline(std::span<const Vec2> polygon, Rgba8 color, double width) {
  for (std::size_t i = 0; i < polygon.size(); ++i) segment(polygon[i], polygon[(i + 1) % polygon.size()], color, width);
}

void Diagram::fill(std::span<const Vec2> polygon, Rgba8 color) {
  std::vector<Vec2> lattice;
  lattice.reserve(polygon.size());
  for (const Vec2& p : polygon) lattice.push_back(to_lattice(p));
  draw(picture_.fill(lattice, color));
}

void Diagram::mark(Vec2 p, Rgba8 color, double radius) { draw(picture_.disc(to_lattice(p), radius, color)); }

Rect2 Diagram::visible_world() const {
  // Canvas pixel centres 0 .. W−1 and band .. H−1 back through the world → lattice map.
  const double y0 = -offset_.y / scale_ + band_ / scale_;
  return {-offset_.x / scale_, y0, (canvas_.width() - 1 - offset_.x) / scale_, (canvas_.height() - 1 - offset_.y) / scale_};
}

void Diagram::text(Vec2 world, const std::string& text, Rgba8 color, HAlign h, VAlign v, Vec2 offset, int scale,
                   Rgba8 backdrop) {
  PictureItem& item = picture_.text(to_lattice(world) + offset, text, scale > 0 ? scale : text_scale_, color, h, v);
  item.backdrop = backdrop;
  draw(item);
}

void Diagram::legend(std::span<const LegendEntry> entries) {
  const int band = legend_height(entries, canvas_.width(), text_scale_);
  if (band <= 0) return;
  // The drawing moves up by the band: the canvas rows are copied, the display list translated.
  Canvas grown(canvas_.width(), std::min(canvas_.height() + band, Image::kMaxSide), picture_.background);
  for (int y = 0; y < canvas_.height() && y + band < grown.height(); ++y)
    std::copy(canvas_.row(y), canvas_.row(y) + canvas_.width(), grown.row(y + band));
  canvas_ = std::move(grown);
  picture_.height = canvas_.height();
  picture_.translate(0, band);
  offset_.y += band;
  band_ += band;
  const std::size_t first = picture_.items.size();
  add_legend(picture_, entries, 0, 0, canvas_.width(), text_scale_);
  for (std::size_t i = first; i < picture_.items.size(); ++i) render_item(canvas_, picture_.items[i], scratch_);
}

std::string Diagram::svg() const { return picture_svg(picture_); }

}  // namespace softgfx
