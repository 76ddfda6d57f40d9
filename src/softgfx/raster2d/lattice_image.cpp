// Plain and teaching-view pictures of lattice results (see lattice_image.h).
#include <softgfx/raster2d/lattice_image.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/util/error.h>
#include <softgfx/util/parse.h>

namespace softgfx {
namespace {

void check_image_size(long long w, long long h, const char* what) {
  if (w < 1 || h < 1 || w > Image::kMaxSide || h > Image::kMaxSide)
    fail_field(what, "the image would be " + std::to_string(w) + "x" + std::to_string(h) + " pixels (at most 16384x16384)");
}

long long region_width(const LatticeRect& r) { return static_cast<long long>(r.xmax) - r.xmin + 1; }
long long region_height(const LatticeRect& r) { return static_cast<long long>(r.ymax) - r.ymin + 1; }

// The teaching view's drawing surface: canvas pixel (i, j), y up like the lattice, and the map
// from lattice coordinates (u, v) to continuous canvas coordinates ((u − xmin + ½)K, (v − ymin + ½)K)
// (a lattice point sits at the centre of its K×K cell).
struct ZoomFrame {
  LatticeRect region;
  double k;
  Vec2 to_canvas(Vec2 lattice) const {
    return {(lattice.x - region.xmin + 0.5) * k, (lattice.y - region.ymin + 0.5) * k};
  }
};

void stamp_disc(Canvas& cv, Vec2 c, double radius, Rgba8 color) {
  const int i0 = std::max(0, static_cast<int>(std::floor(c.x - radius)));
  const int i1 = std::min(cv.width() - 1, static_cast<int>(std::ceil(c.x + radius)));
  const int j0 = std::max(0, static_cast<int>(std::floor(c.y - radius)));
  const int j1 = std::min(cv.height() - 1, static_cast<int>(std::ceil(c.y + radius)));
  const double r2 = radius * radius;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double dx = i + 0.5 - c.x, dy = j + 0.5 - c.y;
      if (dx * dx + dy * dy <= r2) cv.plot_unchecked(i, j, color);
    }
}

// Draws the curve f(t), t in [t0, t1], whose speed |f'(t)| is at most `speed` canvas pixels per
// unit of t, as a chain of discs half a pixel apart.  Away from the canvas the parameter jumps by
// the distance to it divided by the speed: the curve cannot get there any sooner, so nothing
// visible is skipped and a huge circle seen through a small window costs little.
template <class F>
void stamp_curve(Canvas& cv, F&& f, double t0, double t1, double speed, double radius, Rgba8 color) {
  const double margin = radius + 1;
  auto distance_outside = [&](Vec2 p) {
    const double dx = std::max({-margin - p.x, 0.0, p.x - (cv.width() + margin)});
    const double dy = std::max({-margin - p.y, 0.0, p.y - (cv.height() + margin)});
    return std::max(dx, dy);
  };
  if (!(speed > 0)) {
    const Vec2 p = f(t0);
    if (distance_outside(p) == 0) stamp_disc(cv, p, radius, color);
    return;
  }
  for (double t = t0; t < t1;) {
    const Vec2 p = f(t);
    const double out = distance_outside(p);
    if (out == 0) stamp_disc(cv, p, radius, color);
    t += std::max(0.5, out) / speed;
  }
  const Vec2 end = f(t1);
  if (distance_outside(end) == 0) stamp_disc(cv, end, radius, color);
}

void draw_ideal(Canvas& cv, const ZoomFrame& z, const IdealShape& s, double radius, Rgba8 color) {
  auto segment = [&](Vec2 a, Vec2 b) {
    const Vec2 ca = z.to_canvas(a), cb = z.to_canvas(b);
    const Vec2 d = cb - ca;
    stamp_curve(cv, [&](double t) { return ca + d * t; }, 0.0, 1.0, std::hypot(d.x, d.y), radius, color);
  };
  switch (s.kind) {
    case IdealShape::Kind::Segment:
      if (s.points.size() == 2) segment(s.points[0], s.points[1]);
      break;
    case IdealShape::Kind::Polygon:
      for (std::size_t i = 0; i < s.points.size(); ++i) segment(s.points[i], s.points[(i + 1) % s.points.size()]);
      break;
    case IdealShape::Kind::Circle:
    case IdealShape::Kind::Ellipse: {
      const Vec2 c = z.to_canvas(s.centre);
      const double ax = s.rx * z.k, ay = s.ry * z.k;
      stamp_curve(cv, [&](double t) { return Vec2{c.x + ax * std::cos(t), c.y + ay * std::sin(t)}; }, 0.0,
                  2 * std::numbers::pi, std::max(ax, ay), radius, color);
      break;
    }
  }
}

}  // namespace

LatticeRect image_region(const PixelList& pixels, std::optional<LatticeSize> size) {
  if (size) return {0, 0, size->width - 1, size->height - 1};
  if (pixels.empty()) return {0, 0, 0, 0};
  return bounding_box(pixels);
}

LatticeSize parse_lattice_size(const std::string& text, const std::string& what) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) fail(what + ": '" + text + "' is not WxH (e.g. 64x48)");
  const long long w = parse_integer_or_fail(text.substr(0, x), what + " width");
  const long long h = parse_integer_or_fail(text.substr(x + 1), what + " height");
  check_image_size(w, h, what.c_str());
  return {static_cast<int>(w), static_cast<int>(h)};
}

Canvas lattice_image(const PixelList& pixels, const LatticeRect& region, Rgba8 on, Rgba8 off) {
  const long long w = region_width(region), h = region_height(region);
  check_image_size(w, h, "region");
  Canvas cv(static_cast<int>(w), static_cast<int>(h), off);
  for (const Pixel& p : pixels)
    if (region.contains(p)) cv.plot_unchecked(p.x - region.xmin, p.y - region.ymin, on);
  return cv;
}

Canvas teaching_view(const PixelList& pixels, const LatticeRect& region, int zoom,
                    const std::vector<IdealShape>& ideal) {
  if (zoom < 1 || zoom > kMaxZoom)
    fail_field("zoom", std::to_string(zoom) + " is out of range (1..1024)");
  const long long w = region_width(region) * zoom, h = region_height(region) * zoom;
  check_image_size(w, h, "zoom");
  constexpr Rgba8 kBackground = rgba8(255, 255, 255);
  constexpr Rgba8 kCell = rgba8(116, 166, 230);
  constexpr Rgba8 kGrid = rgba8(200, 200, 200);
  constexpr Rgba8 kAxis = rgba8(110, 110, 110);
  constexpr Rgba8 kPoint = rgba8(70, 70, 70);
  constexpr Rgba8 kIdeal = rgba8(220, 30, 30);
  Canvas cv(static_cast<int>(w), static_cast<int>(h), kBackground);
  const int k = zoom;
  const int cols = static_cast<int>(region_width(region)), rows = static_cast<int>(region_height(region));

  // Chosen pixels: their whole cells.
  for (const Pixel& p : pixels) {
    if (!region.contains(p)) continue;
    const int i0 = (p.x - region.xmin) * k, j0 = (p.y - region.ymin) * k;
    for (int j = j0; j < j0 + k; ++j) cv.fill_span_unchecked(j, i0, i0 + k - 1, kCell);
  }
  // The grid on the cell borders (the pixels' extents, half-way between lattice points).
  if (k >= 4) {
    for (int c = 0; c <= cols; ++c) {
      const int i = std::min(c * k, static_cast<int>(w) - 1);
      for (int j = 0; j < h; ++j) cv.plot_unchecked(i, j, kGrid);
    }
    for (int r = 0; r <= rows; ++r) cv.fill_span_unchecked(std::min(r * k, static_cast<int>(h) - 1), 0, static_cast<int>(w) - 1, kGrid);
  }
  // The axes through the lattice points x = 0 and y = 0.
  if (region.xmin <= 0 && region.xmax >= 0) {
    const int i = (0 - region.xmin) * k + k / 2;
    for (int j = 0; j < h; ++j) cv.plot_unchecked(i, j, kAxis);
  }
  if (region.ymin <= 0 && region.ymax >= 0) cv.fill_span_unchecked((0 - region.ymin) * k + k / 2, 0, static_cast<int>(w) - 1, kAxis);
  // The lattice points themselves.
  if (k >= 8) {
    const double dot = std::max(1.0, k / 12.0);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) stamp_disc(cv, {(c + 0.5) * k, (r + 0.5) * k}, dot, kPoint);
  }
  // The ideal primitive on top.
  const ZoomFrame frame{region, static_cast<double>(k)};
  const double line = std::max(0.6, k / 16.0);
  for (const IdealShape& s : ideal) draw_ideal(cv, frame, s, line, kIdeal);
  return cv;
}

}  // namespace softgfx
