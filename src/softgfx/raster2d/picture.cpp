// The raster form of the display list (see picture.h) and the legend layout.
#include <softgfx/raster2d/picture.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <softgfx/math/portable_hypot.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/raster2d/bitmap_font.h>
#include <softgfx/raster2d/clip_line.h>
#include <softgfx/raster2d/lines.h>

namespace softgfx {
namespace {

// The pixels whose centres lie within `radius` of c (canvas coordinates, pixel centres at integers).
void stamp_disc(Canvas& cv, Vec2 c, double radius, Rgba8 color) {
  const int i0 = std::max(0, static_cast<int>(std::floor(c.x - radius)));
  const int i1 = std::min(cv.width() - 1, static_cast<int>(std::ceil(c.x + radius)));
  const int j0 = std::max(0, static_cast<int>(std::floor(c.y - radius)));
  const int j1 = std::min(cv.height() - 1, static_cast<int>(std::ceil(c.y + radius)));
  const double r2 = radius * radius;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double dx = i - c.x, dy = j - c.y;
      if (dx * dx + dy * dy <= r2) cv.plot(i, j, color);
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

void stamp_segment(Canvas& cv, Vec2 a, Vec2 b, double radius, Rgba8 color) {
  const Vec2 d = b - a;
  stamp_curve(cv, [&](double t) { return a + d * t; }, 0.0, 1.0, portable_hypot(d.x, d.y), radius, color);
}

// A segment as the clip diagrams draw it: clipped to the canvas with Liang–Barsky, then a
// Bresenham line (width ≤ 1) or the filled outline of the stroke (round caps).
void draw_segment(Canvas& cv, Vec2 a, Vec2 b, double width, Rgba8 color, PictureScratch& s) {
  const Rect2 box{0, 0, static_cast<double>(cv.width() - 1), static_cast<double>(cv.height() - 1)};
  const LineClip c = liang_barsky({a, b}, box);
  if (!c.visible) return;
  if (width <= 1) {
    auto px = [](Vec2 p) { return Pixel{static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; };
    draw_bresenham_line(cv, px(c.segment.p0), px(c.segment.p1), color);
    return;
  }
  s.pieces.clear();
  stroke_outline({{c.segment.p0, c.segment.p1}, false}, {width, LineCap::Round, LineJoin::Round, 4}, 0.25, s.pieces);
  s.filler.clear();
  for (std::size_t i = 0; i < s.pieces.size(); ++i) s.filler.add_contour(s.pieces.contour(i));
  s.filler.fill(cv, color, FillRule::NonZero);
}

double align_fraction(HAlign h) { return h == HAlign::Left ? 0 : h == HAlign::Centre ? 0.5 : 1; }
double align_fraction(VAlign v) { return v == VAlign::Bottom ? 0 : v == VAlign::Middle ? 0.5 : 1; }

}  // namespace

LatticeRect text_box(const PictureItem& t) {
  const int w = text_width(t.text, t.scale), h = text_height(t.scale);
  // The box's pixels x0 .. x0 + w − 1 have their centres spread over w − 1 pixels around `at`.
  const int x0 = static_cast<int>(std::lround(t.at.x - align_fraction(t.halign) * (w - 1)));
  const int y0 = static_cast<int>(std::lround(t.at.y - align_fraction(t.valign) * (h - 1)));
  return {x0, y0, x0 + w - 1, y0 + h - 1};
}

PictureItem& Picture::add(PictureItem item, std::string role) {
  if (!role.empty()) item.role = std::move(role);
  items.push_back(std::move(item));
  return items.back();
}

PictureItem& Picture::rects(std::vector<LatticeRect> r, Rgba8 color, std::string role) {
  PictureItem it;
  it.kind = PictureItem::Kind::Rects;
  it.rects = std::move(r);
  it.color = color;
  return add(std::move(it), std::move(role));
}

PictureItem& Picture::segment(Vec2 a, Vec2 b, Rgba8 color, double line_width, std::string role) {
  PictureItem it;
  it.kind = PictureItem::Kind::Segment;
  it.points = {a, b};
  it.color = color;
  it.width = line_width;
  return add(std::move(it), std::move(role));
}

PictureItem& Picture::fill(std::span<const Vec2> polygon, Rgba8 color, std::string role) {
  PictureItem it;
  it.kind = PictureItem::Kind::Fill;
  it.points.assign(polygon.begin(), polygon.end());
  it.color = color;
  return add(std::move(it), std::move(role));
}

PictureItem& Picture::disc(Vec2 centre, double radius, Rgba8 color, std::string role) {
  PictureItem it;
  it.kind = PictureItem::Kind::Disc;
  it.at = centre;
  it.width = radius;
  it.color = color;
  return add(std::move(it), std::move(role));
}

PictureItem& Picture::spot(Vec2 centre, double radius, Rgba8 color, std::string role) {
  PictureItem& it = disc(centre, radius, color, std::move(role));
  it.kind = PictureItem::Kind::Spot;
  return it;
}

PictureItem& Picture::text(Vec2 at, std::string text, int scale, Rgba8 color, HAlign h, VAlign v, std::string role) {
  PictureItem it;
  it.kind = PictureItem::Kind::Text;
  it.at = at;
  it.text = std::move(text);
  it.scale = std::max(1, scale);
  it.color = color;
  it.halign = h;
  it.valign = v;
  return add(std::move(it), std::move(role));
}

void Picture::translate(int dx, int dy) {
  const Vec2 d{static_cast<double>(dx), static_cast<double>(dy)};
  for (PictureItem& it : items) {
    it.at = it.at + d;
    for (Vec2& p : it.points) p = p + d;
    for (LatticeRect& r : it.rects) r = {r.xmin + dx, r.ymin + dy, r.xmax + dx, r.ymax + dy};
  }
}

void render_item(Canvas& cv, const PictureItem& it, PictureScratch& s) {
  using K = PictureItem::Kind;
  switch (it.kind) {
    case K::Rects:
      for (const LatticeRect& r : it.rects)
        for (int j = std::max(r.ymin, 0); j <= std::min(r.ymax, cv.height() - 1); ++j) cv.fill_span(j, r.xmin, r.xmax, it.color);
      break;
    case K::Dots:
      for (int j = 0; j < it.ny; ++j)
        for (int i = 0; i < it.nx; ++i)
          stamp_disc(cv, {it.at.x + i * it.size.x, it.at.y + j * it.size.y}, it.width, it.color);
      break;
    case K::Segment:
      if (it.points.size() == 2) draw_segment(cv, it.points[0], it.points[1], it.width, it.color, s);
      break;
    case K::Fill:
      s.filler.clear();
      s.filler.add_contour(it.points);
      s.filler.fill(cv, it.color, FillRule::NonZero);
      break;
    case K::Disc:
      s.polygon.clear();
      circle_polygon(it.at, it.width, 0.25, s.polygon);
      s.filler.clear();
      s.filler.add_contour(s.polygon);
      s.filler.fill(cv, it.color, FillRule::NonZero);
      break;
    case K::Spot: stamp_disc(cv, it.at, it.width, it.color); break;
    case K::Curve: {
      const std::size_t n = it.points.size();
      if (n == 1) stamp_disc(cv, it.points[0], it.width / 2, it.color);
      for (std::size_t i = 0; i + 1 < n || (it.closed && n > 2 && i < n); ++i)
        stamp_segment(cv, it.points[i], it.points[(i + 1) % n], it.width / 2, it.color);
      break;
    }
    case K::Ellipse: {
      const Vec2 c = it.at;
      const double ax = it.size.x, ay = it.size.y;
      stamp_curve(cv, [&](double t) { return Vec2{c.x + ax * portable_cos(t), c.y + ay * portable_sin(t)}; }, 0.0,
                  2 * std::numbers::pi, std::max(ax, ay), it.width / 2, it.color);
      break;
    }
    case K::Text: {
      const LatticeRect box = text_box(it);
      if (it.backdrop != 0)
        for (int j = box.ymin - it.scale; j <= box.ymax + it.scale; ++j)
          if (j >= 0 && j < cv.height()) cv.fill_span(j, box.xmin - it.scale, box.xmax + it.scale, it.backdrop);
      draw_text(cv, box.xmin, box.ymin, it.text, it.scale, it.color);
      break;
    }
  }
}

Canvas render_picture(const Picture& p) {
  Canvas cv(p.width, p.height, p.background);
  PictureScratch s;
  for (const PictureItem& it : p.items) render_item(cv, it, s);
  return cv;
}

// ---- legends ---------------------------------------------------------------------------------

namespace {

// An entry is a swatch 2·h wide and h high (h = the text height), a gap, its words; entries
// follow each other along a row with a wider gap and wrap to a new row where the band ends.
struct LegendMetrics {
  int pad, h, swatch, gap, between, row;
  explicit LegendMetrics(int scale)
      : pad(3 * scale), h(text_height(scale)), swatch(2 * text_height(scale)), gap(2 * scale), between(5 * scale),
        row(text_height(scale) + 3 * scale) {}
  // A text swatch is as wide as its sample needs.
  int swatch_width(const LegendEntry& e, int scale) const {
    return e.swatch == LegendEntry::Swatch::Text ? std::max(swatch, text_width(e.sample, scale) + 2 * scale) : swatch;
  }
  int entry_width(const LegendEntry& e, int scale) const { return swatch_width(e, scale) + gap + text_width(e.text, scale); }
};

// The entries' positions: (x offset from the band's left, row index from the top).
template <class F>
int layout(std::span<const LegendEntry> entries, int width, int scale, F&& place) {
  const LegendMetrics m(scale);
  int x = m.pad, row = 0;
  for (const LegendEntry& e : entries) {
    const int w = m.entry_width(e, scale);
    if (x > m.pad && x + w > width - m.pad) {
      x = m.pad;
      ++row;
    }
    place(e, x, row);
    x += w + m.between;
  }
  return entries.empty() ? 0 : 2 * m.pad + (row + 1) * m.row - (m.row - m.h);
}

}  // namespace

int legend_height(std::span<const LegendEntry> entries, int width, int scale) {
  return layout(entries, width, scale, [](const LegendEntry&, int, int) {});
}

void add_legend(Picture& p, std::span<const LegendEntry> entries, int x, int y, int width, int scale) {
  const LegendMetrics m(scale);
  const int height = legend_height(entries, width, scale);
  layout(entries, width, scale, [&](const LegendEntry& e, int ex, int row) {
    // The row's pixels: bottom b .. b + h − 1, counted down from the band's top.
    const int b = y + height - m.pad - row * m.row - m.h;
    const int l = x + ex;
    const double cy = b + (m.h - 1) / 2.0;
    switch (e.swatch) {
      case LegendEntry::Swatch::Cell: p.rects({{l, b, l + m.swatch - 1, b + m.h - 1}}, e.color, "legend"); break;
      case LegendEntry::Swatch::Outline: {
        if (e.fill != 0) p.rects({{l, b, l + m.swatch - 1, b + m.h - 1}}, e.fill, "legend");
        const int t = std::max(1, scale);
        p.rects({{l, b, l + m.swatch - 1, b + t - 1},
                 {l, b + m.h - t, l + m.swatch - 1, b + m.h - 1},
                 {l, b, l + t - 1, b + m.h - 1},
                 {l + m.swatch - t, b, l + m.swatch - 1, b + m.h - 1}},
                e.color, "legend");
        break;
      }
      case LegendEntry::Swatch::Line: {
        const int t = std::max(1, scale);
        const int j0 = static_cast<int>(std::lround(cy - (t - 1) / 2.0));
        p.rects({{l, j0, l + m.swatch - 1, j0 + t - 1}}, e.color, "legend");
        break;
      }
      case LegendEntry::Swatch::Dot: p.spot({l + (m.swatch - 1) / 2.0, cy}, m.h / 3.0, e.color, "legend"); break;
      case LegendEntry::Swatch::Text:
        p.text({l + (m.swatch_width(e, scale) - 1) / 2.0, static_cast<double>(b)}, e.sample, scale, e.color, HAlign::Centre, VAlign::Bottom, "legend");
        break;
    }
    p.text({static_cast<double>(l + m.swatch_width(e, scale) + m.gap), static_cast<double>(b)}, e.text, scale, kBlack8, HAlign::Left,
           VAlign::Bottom, "legend");
  });
}

}  // namespace softgfx
