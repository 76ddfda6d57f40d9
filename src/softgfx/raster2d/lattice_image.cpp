// Plain and teaching-view pictures of lattice results (see lattice_image.h).
#include <softgfx/raster2d/lattice_image.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/raster2d/bitmap_font.h>
#include <softgfx/raster2d/limits.h>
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

LatticeRect parse_lattice_view(const std::string& text, const std::string& what) {
  const std::vector<double> v = parse_number_tuple(text, 4, what);
  for (double c : v)
    if (c != std::floor(c) || std::fabs(c) > static_cast<double>(kMaxCoordinate))
      fail(what + ": '" + text + "' needs four integers X0,Y0,X1,Y1 (at most 1e6 in magnitude)");
  if (v[0] > v[2] || v[1] > v[3]) fail(what + ": '" + text + "' needs X0 <= X1 and Y0 <= Y1");
  return {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3])};
}

LatticeRect teaching_region(const PixelList& pixels, const std::vector<IdealShape>& ideal, int margin) {
  double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY;
  auto add = [&](double x0, double y0, double x1, double y1) {
    xmin = std::min(xmin, x0);
    ymin = std::min(ymin, y0);
    xmax = std::max(xmax, x1);
    ymax = std::max(ymax, y1);
  };
  if (!pixels.empty()) {
    const LatticeRect b = bounding_box(pixels);
    add(b.xmin, b.ymin, b.xmax, b.ymax);
  }
  for (const IdealShape& s : ideal) {
    if (s.kind == IdealShape::Kind::Circle || s.kind == IdealShape::Kind::Ellipse)
      add(s.centre.x - s.rx, s.centre.y - s.ry, s.centre.x + s.rx, s.centre.y + s.ry);
    for (const Vec2& p : s.points) add(p.x, p.y, p.x, p.y);
  }
  if (!(xmin <= xmax)) add(0, 0, 0, 0);
  // Whole lattice points around the shape (coordinates are bounded by the 2D limits, so int holds them).
  auto lo = [&](double v) { return static_cast<int>(std::clamp(std::floor(v), -4e6, 4e6)) - margin; };
  auto hi = [&](double v) { return static_cast<int>(std::clamp(std::ceil(v), -4e6, 4e6)) + margin; };
  return {lo(xmin), lo(ymin), hi(xmax), hi(ymax)};
}

namespace {

// The pixels of `pixels` inside `region`, merged into runs along rows, as canvas rectangles of
// k×k pixels per lattice point with the region's lower-left cell at canvas pixel (ox, oy).
std::vector<LatticeRect> pixel_runs(const PixelList& pixels, const LatticeRect& region, int k, int ox, int oy) {
  std::vector<Pixel> inside;
  for (const Pixel& p : pixels)
    if (region.contains(p)) inside.push_back(p);
  std::sort(inside.begin(), inside.end(), [](Pixel a, Pixel b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  std::vector<LatticeRect> runs;
  for (std::size_t i = 0; i < inside.size();) {
    std::size_t j = i;
    while (j + 1 < inside.size() && inside[j + 1].y == inside[i].y && inside[j + 1].x <= inside[j].x + 1) ++j;
    const int i0 = static_cast<int>(ox + (inside[i].x - region.xmin) * k);
    const int j0 = static_cast<int>(oy + (inside[i].y - region.ymin) * k);
    const int i1 = static_cast<int>(ox + (inside[j].x - region.xmin + 1) * k - 1);
    runs.push_back({i0, j0, i1, j0 + k - 1});
    i = j + 1;
  }
  return runs;
}

}  // namespace

Picture lattice_picture(const PixelList& pixels, const LatticeRect& region, Rgba8 on, Rgba8 off) {
  const long long w = region_width(region), h = region_height(region);
  check_image_size(w, h, "region");
  Picture pic;
  pic.width = static_cast<int>(w);
  pic.height = static_cast<int>(h);
  pic.background = off;
  pic.rects(pixel_runs(pixels, region, 1, 0, 0), on, "pixel");
  return pic;
}

Canvas teaching_view(const PixelList& pixels, const LatticeRect& region, int zoom,
                    const std::vector<IdealShape>& ideal) {
  return render_picture(teaching_picture(pixels, region, zoom, ideal));
}

namespace {

constexpr Rgba8 kCell = rgba8(116, 166, 230);
constexpr Rgba8 kGrid = rgba8(200, 200, 200);
constexpr Rgba8 kAxis = rgba8(110, 110, 110);
constexpr Rgba8 kPoint = rgba8(70, 70, 70);
constexpr Rgba8 kIdeal = rgba8(220, 30, 30);
constexpr Rgba8 kIdeal2 = rgba8(150, 60, 200);
constexpr Rgba8 kMidpoint = rgba8(0, 150, 60);
constexpr Rgba8 kNumber = rgba8(20, 30, 90);
constexpr Rgba8 kLabel = rgba8(60, 60, 60);

// The smallest of 1, 2, 5, 10, 20, 50, ... with n·k ≥ need: labels every n lattice points.
int label_step(int k, int need) {
  for (long long n = 1;; n *= 10)
    for (long long m : {1, 2, 5})
      if (n * m * k >= need || n * m >= 10'000'000) return static_cast<int>(n * m);
}

int widest_label(int lo, int hi, int scale) {
  return std::max(text_width(std::to_string(lo), scale), text_width(std::to_string(hi), scale));
}

std::string ideal_name(const IdealShape& s, bool first) {
  switch (s.kind) {
    case IdealShape::Kind::Segment: return "ideal line";
    case IdealShape::Kind::Circle: return "ideal circle";
    case IdealShape::Kind::Ellipse: return "ideal ellipse";
    case IdealShape::Kind::Polygon: return first ? "ideal polygon" : "polygon";
  }
  return "ideal";
}

}  // namespace

Picture teaching_picture(const PixelList& pixels, const LatticeRect& region, int zoom,
                         const std::vector<IdealShape>& ideal, const TeachingOptions& opt) {
  if (zoom < 1 || zoom > kMaxZoom)
    fail_field("zoom", std::to_string(zoom) + " is out of range (1..1024)");
  const long long cells_w = region_width(region) * zoom, cells_h = region_height(region) * zoom;
  check_image_size(cells_w, cells_h, "zoom");
  const int k = zoom;
  const int cols = static_cast<int>(region_width(region)), rows = static_cast<int>(region_height(region));
  const int w0 = static_cast<int>(cells_w), h0 = static_cast<int>(cells_h);
  const int s = k >= 16 ? 2 : 1;  // text scale of labels and legend
  const int th = text_height(s);

  // Margins: labels left and below the cells, the legend band below everything.
  int left = 0, bottom = 0, right = 0, top = 0, nx = 1, ny = 1;
  if (opt.labels) {
    const int wx = widest_label(region.xmin, region.xmax, s), wy = widest_label(region.ymin, region.ymax, s);
    nx = label_step(k, wx + 3 * s);
    ny = label_step(k, th + 2 * s);
    left = wy + 3 * s;
    bottom = th + 3 * s;
    right = std::max(s, (wx - k) / 2 + s);
    top = std::max(s, (th - k) / 2 + s);
  }
  std::vector<LegendEntry> legend;
  const bool axis_x = region.xmin <= 0 && region.xmax >= 0, axis_y = region.ymin <= 0 && region.ymax >= 0;
  if (opt.legend) {
    legend.push_back({LegendEntry::Swatch::Cell, kCell, "chosen pixel"});
    for (std::size_t i = 0; i < ideal.size() && i < 2; ++i)
      legend.push_back({LegendEntry::Swatch::Line, i == 0 ? kIdeal : kIdeal2,
                        i == 0 && !opt.ideal_name.empty() ? opt.ideal_name : ideal_name(ideal[i], i == 0)});
    if (k >= 8) legend.push_back({LegendEntry::Swatch::Dot, kPoint, "lattice point"});
    if (axis_x || axis_y) legend.push_back({LegendEntry::Swatch::Line, kAxis, axis_x && axis_y ? "axes x=0, y=0" : axis_x ? "axis x=0" : "axis y=0"});
    if (opt.midpoints) legend.push_back({LegendEntry::Swatch::Dot, kMidpoint, "midpoint the decision tested"});
    if (opt.numbers) legend.push_back({LegendEntry::Swatch::Text, kNumber, "step (trace row)", "3"});
  }
  long long width = left + static_cast<long long>(w0) + right;
  if (!legend.empty()) {
    int widest = 0;
    for (const LegendEntry& e : legend) widest = std::max(widest, 2 * th + 2 * s + text_width(e.text, s));
    width = std::max(width, static_cast<long long>(widest + 6 * s));
  }
  check_image_size(width, h0 + bottom + top, "zoom");
  const int band = legend.empty() ? 0 : legend_height(legend, static_cast<int>(width), s);
  const long long height = static_cast<long long>(band) + bottom + h0 + top;
  check_image_size(width, height, "zoom");

  Picture pic;
  pic.width = static_cast<int>(width);
  pic.height = static_cast<int>(height);
  pic.background = rgba8(255, 255, 255);
  const int ox = left, oy = band + bottom;  // canvas pixel of the cells' lower-left corner
  // Lattice (u, v) → canvas coordinates of the centre of its K×K cell (pixel centres at integers).
  auto centre = [&](Vec2 u) {
    return Vec2{ox + (u.x - region.xmin + 0.5) * k - 0.5, oy + (u.y - region.ymin + 0.5) * k - 0.5};
  };

  // Chosen pixels: their whole cells, runs of a row as one rectangle.
  pic.rects(pixel_runs(pixels, region, k, ox, oy), kCell, "pixel");
  // The grid on the cell borders (the pixels' extents, half-way between lattice points).
  if (k >= 4) {
    std::vector<LatticeRect> lines;
    for (int c = 0; c <= cols; ++c) {
      const int i = ox + std::min(c * k, w0 - 1);
      lines.push_back({i, oy, i, oy + h0 - 1});
    }
    for (int r = 0; r <= rows; ++r) {
      const int j = oy + std::min(r * k, h0 - 1);
      lines.push_back({ox, j, ox + w0 - 1, j});
    }
    pic.rects(std::move(lines), kGrid, "grid");
  }
  // The axes through the lattice points x = 0 and y = 0.
  if (axis_x) {
    const int i = ox + (0 - region.xmin) * k + k / 2;
    pic.rects({{i, oy, i, oy + h0 - 1}}, kAxis, "axis");
  }
  if (axis_y) {
    const int j = oy + (0 - region.ymin) * k + k / 2;
    pic.rects({{ox, j, ox + w0 - 1, j}}, kAxis, "axis");
  }
  // The lattice points themselves.
  if (k >= 8) {
    PictureItem dots;
    dots.kind = PictureItem::Kind::Dots;
    dots.at = centre({static_cast<double>(region.xmin), static_cast<double>(region.ymin)});
    dots.size = {static_cast<double>(k), static_cast<double>(k)};
    dots.nx = cols;
    dots.ny = rows;
    dots.width = std::max(1.0, k / 12.0);
    dots.color = kPoint;
    pic.add(std::move(dots), "lattice-point");
  }
  // The ideal primitives on top (the first red, the others, e.g. the inscribed polygon, purple).
  const double line = 2 * std::max(0.6, k / 16.0);
  for (std::size_t n = 0; n < ideal.size(); ++n) {
    const IdealShape& sh = ideal[n];
    PictureItem it;
    it.color = n == 0 ? kIdeal : kIdeal2;
    it.width = line;
    if (sh.kind == IdealShape::Kind::Circle || sh.kind == IdealShape::Kind::Ellipse) {
      it.kind = PictureItem::Kind::Ellipse;
      it.at = centre(sh.centre);
      it.size = {sh.rx * k, sh.ry * k};
    } else {
      it.kind = PictureItem::Kind::Curve;
      for (const Vec2& p : sh.points) it.points.push_back(centre(p));
      it.closed = sh.kind == IdealShape::Kind::Polygon;
    }
    pic.add(std::move(it), "ideal");
  }
  // The algorithm's steps: the midpoints it tested, the step numbers in the cells.
  auto near = [&](Vec2 u) { return u.x >= region.xmin - 1 && u.x <= region.xmax + 1 && u.y >= region.ymin - 1 && u.y <= region.ymax + 1; };
  if (opt.midpoints)
    for (const StepMark& m : opt.steps)
      if (m.midpoint && near(*m.midpoint)) pic.spot(centre(*m.midpoint), std::max(1.5, k / 7.0), kMidpoint, "midpoint");
  if (opt.numbers) {
    const int ns = k >= 28 ? 2 : 1;
    for (const StepMark& m : opt.steps) {
      if (!region.contains(m.pixel)) continue;
      const Vec2 c = centre({static_cast<double>(m.pixel.x), static_cast<double>(m.pixel.y)});
      const double half = (k - 1) / 2.0;
      pic.text({c.x - half + 1 + ns, c.y + half - 1 - ns}, std::to_string(m.step), ns, kNumber, HAlign::Left, VAlign::Top,
               "step");
    }
  }
  // Coordinates along the bottom and the left edge, every nx and ny lattice points.
  if (opt.labels) {
    auto first_multiple = [](int lo, int n) { return static_cast<int>(std::ceil(static_cast<double>(lo) / n) * n); };
    for (long long x = first_multiple(region.xmin, nx); x <= region.xmax; x += nx)
      pic.text({centre({static_cast<double>(x), 0}).x, oy - 2.0 * s}, std::to_string(x), s, kLabel, HAlign::Centre,
               VAlign::Top, "label");
    for (long long y = first_multiple(region.ymin, ny); y <= region.ymax; y += ny)
      pic.text({ox - 2.0 * s, centre({0, static_cast<double>(y)}).y}, std::to_string(y), s, kLabel, HAlign::Right,
               VAlign::Middle, "label");
  }
  if (!legend.empty()) add_legend(pic, legend, 0, 0, pic.width, s);
  return pic;
}

}  // namespace softgfx
