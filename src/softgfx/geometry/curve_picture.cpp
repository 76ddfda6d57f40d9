// The curve pictures (see curve_picture.h): everything is first collected as polylines and dots in
// the picture plane, so the Diagram can be fitted to all of it, then drawn in order through the
// Diagram's own calls (never onto its canvas directly), so the display list — the SVG — holds all
// of it.  Each item is tagged with what it shows (its SVG class: "curve", "control-point", ...).
#include <softgfx/geometry/curve_picture.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <softgfx/math/transform2d.h>
#include <softgfx/raster2d/diagram.h>

namespace softgfx {
namespace {

constexpr Rgba8 kCurve = rgba8(30, 70, 200), kPolygon = rgba8(160, 160, 160), kControl = rgba8(220, 30, 30),
                kPoint = rgba8(0, 0, 0), kKnot = rgba8(0, 150, 150), kHandle = rgba8(230, 140, 0);
// One colour per construction level (cycled for high degrees).
constexpr Rgba8 kLevels[] = {rgba8(0, 160, 0), rgba8(230, 140, 0), rgba8(150, 60, 200), rgba8(0, 150, 170),
                             rgba8(200, 120, 150)};

Rgba8 level_color(std::size_t r) { return kLevels[(r - 1) % std::size(kLevels)]; }

// What a picture shows, in drawing order.
class Sketch {
 public:
  explicit Sketch(bool planar) : planar_(planar) {}
  void polyline(const std::vector<Vec3>& pts, Rgba8 color, double width, std::string role) {
    Item it{{}, color, width, false, std::move(role)};
    for (const Vec3& p : pts) it.points.push_back(picture_point(p, planar_));
    items_.push_back(std::move(it));
  }
  void dot(Vec3 p, Rgba8 color, double radius, std::string role) {
    items_.push_back({{picture_point(p, planar_)}, color, radius, true, std::move(role)});
  }

  Diagram draw(int side) const {
    Rect2 box{0, 0, 0, 0};
    bool first = true;
    for (const Item& it : items_)
      for (const Vec2& p : it.points) {
        if (first) box = {p.x, p.y, p.x, p.y};
        box = {std::min(box.xmin, p.x), std::min(box.ymin, p.y), std::max(box.xmax, p.x), std::max(box.ymax, p.y)};
        first = false;
      }
    Diagram d(box, side);
    for (const Item& it : items_) {
      d.set_role(it.role);
      if (it.is_dot) {
        d.mark(it.points[0], it.color, it.size);
        continue;
      }
      for (std::size_t k = 0; k + 1 < it.points.size(); ++k) d.segment(it.points[k], it.points[k + 1], it.color, it.size);
    }
    d.set_role("");
    return d;
  }

 private:
  struct Item {
    std::vector<Vec2> points;
    Rgba8 color;
    double size;  // line width or dot radius, in pixels
    bool is_dot;
    std::string role;  // the SVG class of its elements
  };
  bool planar_;
  std::vector<Item> items_;
};

bool all_planar(const std::vector<Vec3>& pts) {
  return std::all_of(pts.begin(), pts.end(), [](const Vec3& p) { return p.z == 0; });
}

template <typename Eval>
std::vector<Vec3> sampled(Eval eval, double a = 0, double b = 1) {
  std::vector<Vec3> pts(static_cast<std::size_t>(kCurvePictureSamples));
  for (int i = 0; i < kCurvePictureSamples; ++i)
    pts[static_cast<std::size_t>(i)] = eval(i == kCurvePictureSamples - 1 ? b : a + (b - a) * i / (kCurvePictureSamples - 1));
  return pts;
}

void control_polygon(Sketch& s, const std::vector<Vec3>& cp) {
  s.polyline(cp, kPolygon, 1, "control-polygon");
}

void control_points(Sketch& s, const std::vector<Vec3>& cp) {
  for (const Vec3& p : cp) s.dot(p, kControl, 4, "control-point");
}

// A construction level: its points joined in order, each marked.
void level(Sketch& s, const std::vector<Vec3>& pts, std::size_t r) {
  const std::string role = "level-" + std::to_string(r);
  s.polyline(pts, level_color(r), 1, role);
  for (const Vec3& p : pts) s.dot(p, level_color(r), 3, role);
}

}  // namespace

Vec2 picture_point(Vec3 p, bool planar) {
  if (planar) return {p.x, p.y};
  // Isometric, view direction −(1, 1, 1), z up: right (−1, 1, 0)/√2, up (−1, −1, 2)/√6.
  return {(p.y - p.x) / std::sqrt(2.0), (2 * p.z - p.x - p.y) / std::sqrt(6.0)};
}

Diagram bezier_diagram(const BezierCurve& curve, std::optional<double> at, int side) {
  const std::vector<Vec3>& cp = curve.control_points();
  Sketch s(all_planar(cp));
  control_polygon(s, cp);
  s.polyline(sampled([&](double u) { return curve.evaluate(u); }), kCurve, 2, "curve");
  if (at) {
    const auto levels = curve.de_casteljau_levels(*at);
    for (std::size_t r = 1; r + 1 < levels.size(); ++r) level(s, levels[r], r);
  }
  control_points(s, cp);
  if (at) s.dot(curve.evaluate(*at), kPoint, 5, "point");
  return s.draw(side);
}

Diagram bspline_diagram(const BSplineCurve& curve, std::optional<double> at, int side) {
  const std::vector<Vec3>& cp = curve.control_points();
  Sketch s(all_planar(cp));
  control_polygon(s, cp);
  // One polyline per non-empty span [t_s, t_{s+1}], its share of the samples by length, so that a
  // break (a knot of multiplicity K + 1, every knot of degree 0) is not bridged; the span's right
  // end is taken just inside it (t_{s+1} itself belongs to the next span).
  const auto [a, b] = curve.domain();
  const std::vector<double>& t = curve.knots();
  for (std::size_t k = static_cast<std::size_t>(curve.degree()); k < curve.size(); ++k) {
    const double lo = t[k], hi = t[k + 1];
    if (!(lo < hi)) continue;
    const int count = 2 + static_cast<int>((kCurvePictureSamples - 1) * (hi - lo) / (b - a));
    std::vector<Vec3> pts(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
      pts[static_cast<std::size_t>(i)] =
          curve.evaluate(i == count - 1 ? (k + 1 == curve.size() ? hi : std::nextafter(hi, lo)) : lo + (hi - lo) * i / (count - 1));
    s.polyline(pts, kCurve, 2, "curve");
  }
  // The knots on the curve: C(t_i) for each distinct knot of the domain [t_K, t_n].
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a && t[i] <= b && (i == 0 || t[i] != t[i - 1])) s.dot(curve.evaluate(t[i]), kKnot, 3, "knot");
  std::optional<Vec3> point;
  if (at) {
    const DeBoorTrace tr = curve.de_boor_trace(curve.parameter(*at));
    for (int r = 1; r < curve.degree(); ++r) {
      std::vector<Vec3> pts;
      for (const DeBoorPoint& p : tr.points)
        if (p.r == r) pts.push_back(p.point);
      level(s, pts, static_cast<std::size_t>(r));
    }
    point = tr.points.back().point;
  }
  control_points(s, cp);
  if (point) s.dot(*point, kPoint, 5, "point");
  return s.draw(side);
}

Diagram hermite_diagram(const HermiteCurve& curve, std::optional<double> at, int side) {
  const Vec3 h0 = curve.p0 + curve.t0 / 3.0, h1 = curve.p1 - curve.t1 / 3.0;
  Sketch s(all_planar({curve.p0, curve.p1, h0, h1}));
  s.polyline(sampled([&](double t) { return curve.evaluate(t); }), kCurve, 2, "curve");
  s.polyline({curve.p0, h0}, kHandle, 2, "handle");
  s.polyline({curve.p1, h1}, kHandle, 2, "handle");
  s.dot(h0, kHandle, 3, "handle");
  s.dot(h1, kHandle, 3, "handle");
  control_points(s, {curve.p0, curve.p1});
  if (at) s.dot(curve.evaluate(*at), kPoint, 5, "point");
  return s.draw(side);
}

Diagram lagrange_diagram(const LagrangePolynomial& poly, std::optional<double> at, int side) {
  const std::vector<Vec2>& nodes = poly.points();
  double lo = nodes[0].x, hi = nodes[0].x;
  for (const Vec2& p : nodes) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  if (at) lo = std::min(lo, *at), hi = std::max(hi, *at);
  Sketch s(true);
  if (hi > lo) s.polyline(sampled([&](double x) { return Vec3{x, poly(x), 0}; }, lo, hi), kCurve, 2, "curve");
  for (const Vec2& p : nodes) s.dot({p.x, p.y, 0}, kControl, 4, "control-point");
  if (at) s.dot({*at, poly(*at), 0}, kPoint, 5, "point");
  return s.draw(side);
}

Diagram bezier_patch_diagram(const BezierPatch& patch, std::optional<std::pair<double, double>> at, int side) {
  Sketch s(false);
  const int m = patch.degree_u(), n = patch.degree_v();
  // The control net: its rows (i fixed) and columns (j fixed).
  for (int i = 0; i <= m; ++i) {
    std::vector<Vec3> row;
    for (int j = 0; j <= n; ++j) row.push_back(patch.control(i, j));
    s.polyline(row, kPolygon, 1, "control-net");
  }
  for (int j = 0; j <= n; ++j) {
    std::vector<Vec3> column;
    for (int i = 0; i <= m; ++i) column.push_back(patch.control(i, j));
    s.polyline(column, kPolygon, 1, "control-net");
  }
  // Iso-parameter lines: u = k/8 (curves in v) and v = k/8 (curves in u).
  for (int k = 0; k < kPatchPictureLines; ++k) {
    const double w = static_cast<double>(k) / (kPatchPictureLines - 1);
    s.polyline(patch.curve_at_u(w).sample(kPatchPictureSamples), kCurve, 1, "iso-line");
    s.polyline(patch.curve_at_v(w).sample(kPatchPictureSamples), kCurve, 1, "iso-line");
  }
  control_points(s, patch.control_points());
  if (at) s.dot(patch.evaluate(at->first, at->second), kPoint, 5, "point");
  return s.draw(side);
}

// The raster forms: the diagrams' canvases.
Canvas bezier_picture(const BezierCurve& curve, std::optional<double> at, int side) {
  return std::move(bezier_diagram(curve, at, side).canvas());
}
Canvas bspline_picture(const BSplineCurve& curve, std::optional<double> at, int side) {
  return std::move(bspline_diagram(curve, at, side).canvas());
}
Canvas hermite_picture(const HermiteCurve& curve, std::optional<double> at, int side) {
  return std::move(hermite_diagram(curve, at, side).canvas());
}
Canvas lagrange_picture(const LagrangePolynomial& poly, std::optional<double> at, int side) {
  return std::move(lagrange_diagram(poly, at, side).canvas());
}
Canvas bezier_patch_picture(const BezierPatch& patch, std::optional<std::pair<double, double>> at, int side) {
  return std::move(bezier_patch_diagram(patch, at, side).canvas());
}

}  // namespace softgfx
