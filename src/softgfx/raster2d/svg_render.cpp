// The SVG display list drawn with the 2D algorithms: scan-line fill for areas, Bresenham for
// 1-pixel strokes, stroke outlines through the scan-line fill for wider ones; clipping is
// analytic throughout (fills scan only the canvas rows and columns, lines are cut to the canvas
// before they are walked).  Opaque 1-pixel lines are queued and drawn band by band (LineBatch)
// until something else is drawn: the same pixels, written in cache-friendly order.
#include <softgfx/raster2d/svg.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <string>

#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/clip_line.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/line_batch.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

Vec2 apply(const Mat3& m, Vec2 p) {
  return {m.m[0][0] * p.x + m.m[0][1] * p.y + m.m[0][2], m.m[1][0] * p.x + m.m[1][1] * p.y + m.m[1][2]};
}

bool finite(const Mat3& m) {
  for (const auto& r : m.m)
    for (double v : r)
      if (!std::isfinite(v)) return false;
  return true;
}

// Whether a lattice point is within kMaxSvgLattice of the origin (false for NaN and infinity).
bool in_lattice_range(Vec2 p) { return std::fabs(p.x) <= kMaxSvgLattice && std::fabs(p.y) <= kMaxSvgLattice; }

// Source-over of a straight-alpha colour with coverage `a` onto a canvas pixel.
Rgba8 blend(Rgba8 dst, Rgba8 src, double a) {
  const double da = alpha8(dst) / 255.0;
  const double oa = a + da * (1 - a);
  if (oa <= 0) return rgba8(0, 0, 0, 0);
  auto ch = [&](std::uint8_t s, std::uint8_t d) {
    const double v = (s * a + d * da * (1 - a)) / oa;
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  };
  return rgba8(ch(red8(src), red8(dst)), ch(green8(src), green8(dst)), ch(blue8(src), blue8(dst)),
               static_cast<std::uint8_t>(std::clamp(std::lround(oa * 255), 0L, 255L)));
}

// A circle/ellipse element on the lattice: centre (x, y) and semi-axes a (along x), b (along y).
struct LatticeEllipse {
  Pixel c;
  int a = 0, b = 0;
};

// The lattice ellipse of an element under `m`, when m neither rotates nor skews it and puts its
// centre and radii on whole lattice units (within rounding); else nullopt (the path is drawn).
// The bounds are the midpoint routines' (ellipse semi-axes ≤ 32767, circle radius ≤ 10^6).
std::optional<LatticeEllipse> on_lattice(const SvgEllipse& e, const Mat3& m) {
  if (m.m[0][1] != 0 || m.m[1][0] != 0) return std::nullopt;
  auto whole = [](double v, double bound) -> std::optional<int> {
    // nearbyint (one instruction) rounds ties to even where round() rounds them away from zero;
    // at a tie |v − r| = ½ passes the tolerance only for |v| ≥ 5·10^6, beyond both bounds, so
    // the answer is round()'s.
    const double r = std::nearbyint(v);
    if (!(std::fabs(v - r) <= 1e-7 * std::max(1.0, std::fabs(v))) || std::fabs(r) > bound) return std::nullopt;
    return static_cast<int>(r);
  };
  const auto x = whole(m.m[0][0] * e.cx + m.m[0][2], 1e6), y = whole(m.m[1][1] * e.cy + m.m[1][2], 1e6);
  const auto a = whole(std::fabs(m.m[0][0]) * e.rx, 1e6), b = whole(std::fabs(m.m[1][1]) * e.ry, 1e6);
  if (!x || !y || !a || !b || *a < 1 || *b < 1) return std::nullopt;
  if (*a != *b && (*a > 32767 || *b > 32767)) return std::nullopt;
  return LatticeEllipse{{*x, *y}, *a, *b};
}

class Renderer {
 public:
  Renderer(Canvas& c, const SvgRenderOptions& o, const SvgLimits& l, const std::string& name)
      : canvas_(c), opt_(o), limits_(l), name_(name) {}

  void item(const SvgItem& it, const Mat3& to_lattice, const Mat3& user_to_device) {
    // The matrices depend on the item's CTM only, which consecutive items mostly share: computed
    // again only when its bits change (so the results are those of computing them every time).
    if (!have_ctm_ || std::memcmp(&ctm_, &it.ctm, sizeof(Mat3)) != 0) {
      ctm_ = it.ctm;
      have_ctm_ = true;
      m_ = to_lattice * it.ctm;
      const Mat3 d = user_to_device * it.ctm;
      det_ = std::fabs(d.m[0][0] * d.m[1][1] - d.m[0][1] * d.m[1][0]);
      finite_ = finite(m_);
      // A command's unused points are (0, 0), which m takes exactly to its translation column.
      origin_in_range_ = in_lattice_range({m_.m[0][2], m_.m[1][2]});
    }
    // Every value is finite and bounded when the geometry reaches the raster code, which clips
    // it to the canvas in floating point before any conversion to integers.
    if (!finite_) out_of_range(it);
    const SvgStyle& st = it.style;
    // Shapes whose drawing needs no path on the lattice: the range check that decides the error
    // is then made without transforming the path (the same answer, see the two functions).
    if (segment_only(it) || (it.ellipse && midpoint_only(it))) return;
    // Into a reused path: no allocation per item once the buffers have grown.
    it.path.transform_into(m_, lattice_path_);
    const Path2& lattice_path = lattice_path_;
    for (const PathCommand& c : lattice_path.commands())
      for (const Vec2& q : c.p)
        if (!in_lattice_range(q)) out_of_range(it);
    const std::optional<LatticeEllipse> lattice = it.ellipse ? on_lattice(*it.ellipse, m_) : std::nullopt;
    if (it.fillable && !st.fill.none) {
      const double a = fill_alpha(st);
      if (lattice && a >= 1) midpoint(*lattice, opaque(st.fill.color), true);
      else if (a > 0) fill(lattice_path, st.fill.color, a, st.fill_rule);
    }
    if (!st.stroke.none && st.stroke_style.width > 0) {
      const double a = stroke_alpha(st);
      if (a <= 0) return;
      // 1-pixel (or thinner) strokes are Bresenham lines; wider ones are filled outlines.
      if (thin(st)) {
        if (lattice && a >= 1) midpoint(*lattice, opaque(st.stroke.color), false);
        else thin_stroke(lattice_path, st, a);
      } else {
        wide_stroke(it, m_, a);
      }
    }
  }

 private:
  static double fill_alpha(const SvgStyle& st) { return alpha8(st.fill.color) / 255.0 * st.fill_opacity * st.opacity; }
  static double stroke_alpha(const SvgStyle& st) {
    return alpha8(st.stroke.color) / 255.0 * st.stroke_opacity * st.opacity;
  }
  bool thin(const SvgStyle& st) const { return st.stroke_style.width * std::sqrt(det_) <= 1 + 1e-9; }

  // An unfilled move + line (a <line>) with an opaque 1-pixel stroke, drawn as item() would draw
  // it (range check, then thin_stroke's single segment) from its two transformed end points: the
  // path's other four points are (0, 0), checked once per CTM.  True if it was drawn, false (and
  // nothing done) where item() has to take the general way.
  bool segment_only(const SvgItem& it) {
    const auto& cmds = it.path.commands();
    const SvgStyle& st = it.style;
    if (cmds.size() != 2 || cmds[0].op != PathCommand::Op::Move || cmds[1].op != PathCommand::Op::Line) return false;
    if ((it.fillable && !st.fill.none) || st.stroke.none || !(st.stroke_style.width > 0)) return false;
    if (!(stroke_alpha(st) >= 1) || !thin(st) || points_ + 2 > limits_.max_points) return false;
    const Vec2 p0 = apply(m_, cmds[0].p[0]), p1 = apply(m_, cmds[1].p[0]);
    if (!origin_in_range_ || !in_lattice_range(p0) || !in_lattice_range(p1)) out_of_range(it);
    count_points(2);
    const Rgba8 c = opaque(st.stroke.color);
    if (p0 == p1) {
      if (st.stroke_style.cap != LineCap::Butt) segment(p0, p0, c, false);
    } else {
      segment(p0, p1, c, false);
    }
    return true;
  }

  // A circle or ellipse on the lattice whose fill and stroke are each opaque midpoint pixels or
  // nothing: drawn as item() would draw it, with the range check of the path made on its
  // bounding box.  m neither rotates nor skews here (m01 = m10 = 0), so a transformed x is
  // fl(fl(m00·x) + m02) whatever y is, monotone in x (rounding is monotone), and likewise y: the
  // points' largest |x'| and |y'| are those of the box's corners.  False (nothing done) otherwise.
  // The box is that of the path the reader builds from the ellipse (svg_parse.cpp: four cubics
  // with arms κ·r, κ < 1, and (0, 0) for the unused points), taken from the ellipse without
  // reading the path, whose memory is the items' largest cost here: every point's x is one of
  // fl(cx ± rx), fl(cx ± fl(κ·rx)), cx or 0, and fl(κ·rx) ≤ rx, so by monotone rounding the
  // extremes are min(fl(cx − rx), 0) and max(fl(cx + rx), 0); likewise y.  (on_lattice has
  // checked that cx, cy, rx and ry are finite.)
  bool midpoint_only(const SvgItem& it) {
    const SvgStyle& st = it.style;
    const bool fills = it.fillable && !st.fill.none, strokes = !st.stroke.none && st.stroke_style.width > 0;
    const double fa = fills ? fill_alpha(st) : 0, sa = strokes ? stroke_alpha(st) : 0;
    // item()'s three cases of each (nothing, midpoint, path), NaN included.
    if (fills && !(fa >= 1) && fa > 0) return false;
    if (strokes && !(sa <= 0) && !(sa >= 1 && thin(st))) return false;
    const std::optional<LatticeEllipse> lattice = on_lattice(*it.ellipse, m_);
    if (!lattice) return false;
    const SvgEllipse& e = *it.ellipse;
    const Vec2 lo{std::min(e.cx - e.rx, 0.0), std::min(e.cy - e.ry, 0.0)};
    const Vec2 hi{std::max(e.cx + e.rx, 0.0), std::max(e.cy + e.ry, 0.0)};
    if (!in_lattice_range(apply(m_, lo)) || !in_lattice_range(apply(m_, hi))) out_of_range(it);
    if (fills && fa >= 1) midpoint(*lattice, opaque(st.fill.color), true);
    if (strokes && sa >= 1) midpoint(*lattice, opaque(st.stroke.color), false);
    return true;
  }

  [[noreturn]] void out_of_range(const SvgItem& it) const {
    fail(name_ + ":" + std::to_string(it.line) + ": <" + std::string(it.element) +
         ">: the geometry lies beyond 1e18 pixels after the transforms (a coordinate, length or transform is too "
         "large)");
  }

  static Rgba8 opaque(Rgba8 c) { return rgba8(red8(c), green8(c), blue8(c)); }

  // The midpoint circle (a = b) or ellipse: its outline, or its disc as spans between the
  // outline's outermost pixels.  Their pixel sets are symmetric about the centre's row, so while
  // the rows are still in the canvas' own y-up order the shape is drawn there directly, about
  // the mirrored centre row H − 1 − y: the same pixels as drawing it on the y-down lattice and
  // mirroring the rows after.
  void midpoint(const LatticeEllipse& e, Rgba8 color, bool filled) {
    draw_queued_lines();
    Pixel c = e.c;
    if (!rows_down_) {
      c.y = canvas_.height() - 1 - c.y;
      drawn_up_ = true;
    }
    if (e.a == e.b) {
      if (filled) fill_midpoint_circle(canvas_, c, e.a, color);
      else draw_midpoint_circle(canvas_, c, e.a, color);
    } else {
      if (filled) fill_midpoint_ellipse(canvas_, c, e.a, e.b, color);
      else draw_midpoint_ellipse(canvas_, c, e.a, e.b, color);
    }
  }

 public:
  // Puts the rows in y-down order for the drawing routines that are not symmetric about a row
  // (lines, spans of fills, blends).  A canvas with nothing drawn yet is one colour, the same in
  // either order, so only drawn rows are mirrored.
  void rows_down() {
    if (rows_down_) return;
    draw_queued_lines();
    if (drawn_up_) mirror_rows(canvas_);
    rows_down_ = true;
  }
  // The canvas in its own y-up row order, as render_svg returns it.
  void rows_up() {
    if (!rows_down_) return;
    draw_queued_lines();
    mirror_rows(canvas_);
    rows_down_ = false;
  }

 private:
  // Draws the queued opaque lines: before anything else touches the canvas, so that every pixel
  // still receives the writes in the drawing's order.
  void draw_queued_lines() {
    if (!queued_lines_.empty()) queued_lines_.flush(canvas_);
  }

  static void mirror_rows(Canvas& c) {
    const int w = c.width(), h = c.height();
    for (int y = 0; y < h / 2; ++y) std::swap_ranges(c.row(y), c.row(y) + w, c.row(h - 1 - y));
  }

  void count_points(std::size_t n) {
    points_ += n;
    if (points_ > limits_.max_points)
      fail("the drawing flattens to more than " + std::to_string(limits_.max_points) + " points");
  }

  void paint_spans(Rgba8 color, double a, FillRule rule) {
    rows_down();
    draw_queued_lines();
    if (a >= 1) {
      filler_.fill(canvas_, rgba8(red8(color), green8(color), blue8(color)), rule);
      return;
    }
    for (const Span& s : filler_.spans(rule, canvas_.scissor())) {
      Rgba8* row = canvas_.row(s.y);
      for (int x = s.x_first; x <= s.x_last; ++x) row[x] = blend(row[x], color, a);
    }
  }

  // Flattening options on the canvas lattice: curves entirely beyond one side of the canvas
  // become chords, and the drawing's point budget bounds the memory.
  FlattenOptions lattice_flattening() const {
    FlattenOptions f;
    f.tolerance = opt_.tolerance;
    f.cull = true;
    f.view = {-1.0, -1.0, canvas_.width() + 1.0, canvas_.height() + 1.0};
    f.max_points = limits_.max_points - std::min(points_, limits_.max_points);
    return f;
  }

  void fill(const Path2& lattice_path, Rgba8 color, double a, FillRule rule) {
    const std::size_t n = flatten_reuse(lattice_path, lattice_flattening(), lines_);
    filler_.clear();
    for (const Polyline& l : std::span(lines_).first(n)) {
      count_points(l.points.size());
      if (l.points.size() >= 3) filler_.add_contour(l.points);
    }
    paint_spans(color, a, rule);
  }

  void wide_stroke(const SvgItem& it, const Mat3& m, double a) {
    const Path2& user_path = it.path;
    const SvgStyle& st = it.style;
    // The outline is built in user units (so non-uniform scaling and skews shape the stroke as
    // SVG requires), then mapped to the canvas; tolerances are divided by the largest stretch.
    const double stretch = std::max(max_stretch(m), 1e-300);
    const double tol = opt_.tolerance / stretch;
    FlattenOptions f;
    f.tolerance = tol;
    f.max_points = limits_.max_points - std::min(points_, limits_.max_points);
    const std::size_t n = flatten_reuse(user_path, f, lines_);
    contours_.clear();
    for (const Polyline& l : std::span(lines_).first(n)) {
      count_points(l.points.size());
      stroke_outline(l, st.stroke_style, tol, contours_);
      if (contours_.points.size() > limits_.max_points) count_points(contours_.points.size());  // fails
    }
    count_points(contours_.points.size());
    for (Vec2& p : contours_.points) {
      p = apply(m, p);
      if (!in_lattice_range(p)) out_of_range(it);  // the outline reaches farther than the path
    }
    // Every piece has the same orientation (all counterclockwise in user units, all flipped
    // together by a reflecting matrix), so non-zero filling paints their union once.
    filler_.clear();
    for (std::size_t i = 0; i < contours_.size(); ++i) filler_.add_contour(contours_.contour(i));
    paint_spans(st.stroke.color, a, FillRule::NonZero);
  }

  void thin_stroke(const Path2& lattice_path, const SvgStyle& st, double a) {
    const Rgba8 opaque = rgba8(red8(st.stroke.color), green8(st.stroke.color), blue8(st.stroke.color));
    const auto& cmds = lattice_path.commands();
    if (a >= 1 && cmds.size() == 2 && cmds[0].op == PathCommand::Op::Move && cmds[1].op == PathCommand::Op::Line &&
        points_ + 2 <= limits_.max_points) {
      // One straight segment (a <line>) within the point budget: the polyline flatten() would
      // make, without making it.
      count_points(2);
      const Vec2 p0 = cmds[0].p[0], p1 = cmds[1].p[0];
      if (p0 == p1) {
        if (st.stroke_style.cap != LineCap::Butt) segment(p0, p0, opaque, false);
      } else {
        segment(p0, p1, opaque, false);
      }
      return;
    }
    const std::size_t count = flatten_reuse(lattice_path, lattice_flattening(), lines_);
    translucent_.clear();
    const bool blended = a < 1;
    for (const Polyline& l : std::span(lines_).first(count)) {
      count_points(l.points.size());
      const std::size_t n = l.points.size();
      if (n == 1 || (n == 2 && l.points[0] == l.points[1])) {
        if (st.stroke_style.cap != LineCap::Butt) segment(l.points[0], l.points[0], opaque, blended);
        continue;
      }
      for (std::size_t i = 0; i + 1 < n; ++i) segment(l.points[i], l.points[i + 1], opaque, blended);
      if (l.closed && !(l.points.back() == l.points.front())) segment(l.points.back(), l.points.front(), opaque, blended);
    }
    if (blended) {
      rows_down();
      draw_queued_lines();
      // A pixel shared by consecutive segments is blended once.
      std::sort(translucent_.begin(), translucent_.end());
      translucent_.erase(std::unique(translucent_.begin(), translucent_.end()), translucent_.end());
      for (const Pixel& p : translucent_) {
        Rgba8& px = canvas_.row(p.y)[p.x];
        px = blend(px, st.stroke.color, a);
      }
    }
  }

  // One Bresenham line between the lattice points nearest to the ends (ties half up).  Ends far
  // outside are first brought within 2^20 of the canvas by Liang–Barsky (which moves them along
  // the line), so the integer walk stays in range; the walk itself is clipped to the canvas
  // analytically, giving exactly the pixels of the whole line that fall on the canvas.
  void segment(Vec2 a, Vec2 b, Rgba8 color, bool blended) {
    rows_down();
    const double m = 1 << 20;
    const Rect2 big{-m, -m, canvas_.width() + m, canvas_.height() + m};
    auto inside = [&](Vec2 p) { return p.x >= big.xmin && p.x <= big.xmax && p.y >= big.ymin && p.y <= big.ymax; };
    // Both ends inside: Liang–Barsky would return them unchanged (t stays 0 and 1 exactly).
    const LineClip c = inside(a) && inside(b) ? LineClip{true, {a, b}} : liang_barsky({a, b}, big);
    if (!c.visible) return;
    auto px = [](Vec2 p) { return Pixel{static_cast<int>(std::floor(p.x + 0.5)), static_cast<int>(std::floor(p.y + 0.5))}; };
    const Pixel p0 = px(c.segment.p0), p1 = px(c.segment.p1);
    if (!blended) {
      // Queued (a batch of up to 2^16 lines, whose bands then hold many lines each).
      queued_lines_.add(p0, p1, color);
      if (queued_lines_.size() >= (1u << 16)) draw_queued_lines();
      return;
    }
    const auto steps = clip_bresenham_steps(p0, p1, canvas_.scissor());
    if (!steps) return;
    for (long long s = steps->first; s <= steps->last; ++s) translucent_.push_back(bresenham_pixel_at(p0, p1, s));
  }

  Canvas& canvas_;
  const SvgRenderOptions& opt_;
  const SvgLimits& limits_;
  const std::string& name_;
  PolygonFiller filler_;
  LineBatch queued_lines_;  // opaque 1-pixel lines not yet drawn
  ContourSet contours_;
  Mat3 ctm_, m_;  // the last item's CTM, and to_lattice · CTM
  double det_ = 0;  // |det| of user_to_device · CTM
  bool have_ctm_ = false;
  // Whether the canvas rows are in the drawing lattice's y-down order (mirrored at the end), and
  // whether anything was drawn while they were in the canvas' y-up order.
  bool rows_down_ = false, drawn_up_ = false;
  bool finite_ = true, origin_in_range_ = true;  // of m_, and of where it takes (0, 0)
  Path2 lattice_path_;           // the item's path on the lattice
  std::vector<Polyline> lines_;  // a pool: flatten_reuse fills its first slots
  std::vector<Pixel> translucent_;
  std::size_t points_ = 0;
};

}  // namespace

Mat3 svg_viewbox_transform(const Rect2& vb, double w, double h, std::string_view align, bool slice) {
  const Rect2 port{0, 0, w, h};
  if (align == "none") return window_viewport(vb, port);
  if (align == "xMidYMid" && !slice) return window_viewport_uniform(vb, port);
  const double sx = w / (vb.xmax - vb.xmin), sy = h / (vb.ymax - vb.ymin);
  const double s = slice ? std::max(sx, sy) : std::min(sx, sy);
  // align is "xM" (in|id|ax) "YM" (in|id|ax): characters 3 and 7 tell min, mid and max apart.
  auto place = [&](char which, double port_len, double win_len) {
    return which == 'n' ? 0.0 : which == 'd' ? 0.5 * (port_len - win_len * s) : port_len - win_len * s;
  };
  const double tx = place(align[3], w, vb.xmax - vb.xmin), ty = place(align[7], h, vb.ymax - vb.ymin);
  return translate2d(tx - s * vb.xmin, ty - s * vb.ymin) * scale2d(s, s);
}

void svg_output_size(const SvgDocument& doc, const SvgRenderOptions& opt, int& width, int& height) {
  if (opt.width < 0 || opt.height < 0) fail_field(opt.width < 0 ? "width" : "height", "the size must be positive");
  auto side = [](double v, const char* what) {
    if (!(v >= 0.5) || v > Image::kMaxSide)
      fail_field(what, std::to_string(static_cast<long long>(std::llround(std::min(v, 1e18)))) + " is out of range (1..16384)");
    return static_cast<int>(std::lround(v));
  };
  if (opt.width > 0 && opt.height > 0) {
    width = side(opt.width, "width");
    height = side(opt.height, "height");
  } else if (opt.width > 0) {
    width = side(opt.width, "width");
    height = side(std::max(1.0, opt.width * doc.height / doc.width), "height");
  } else if (opt.height > 0) {
    height = side(opt.height, "height");
    width = side(std::max(1.0, opt.height * doc.width / doc.height), "width");
  } else {
    width = side(doc.width, "the drawing's width");
    height = side(doc.height, "the drawing's height");
  }
}

Mat3 svg_viewport_matrix(const SvgDocument& doc, int width, int height) {
  return svg_viewbox_transform(doc.viewbox, width, height, doc.align, doc.slice);
}

Canvas render_svg(const SvgDocument& doc, const SvgRenderOptions& opt, const SvgLimits& limits) {
  int w = 0, h = 0;
  svg_output_size(doc, opt, w, h);
  Canvas canvas(w, h, opt.background);
  // Drawing happens on a lattice whose rows run downward like the image's: canvas pixel (i, j)
  // covers [i, i+1] × [j, j+1] and has its centre at lattice point (i, j), so x = u − ½,
  // y = v − ½.  The scan-line rule's half-open rows then include top edges and exclude bottom
  // ones in the picture (the top-left rule of image-space rasterisers).  The rows are mirrored
  // at the end into the canvas' own y-up orientation (not at all where only midpoint shapes,
  // symmetric about a row, were drawn: see Renderer::midpoint).
  const Mat3 to_pixels = translate2d(-0.5, -0.5);
  const Mat3 vp = svg_viewport_matrix(doc, w, h);
  const Mat3 to_lattice = to_pixels * vp;
  Renderer r(canvas, opt, limits, doc.name);
  for (const SvgItem& it : doc.items) r.item(it, to_lattice, vp);
  r.rows_up();
  return canvas;
}

}  // namespace softgfx
