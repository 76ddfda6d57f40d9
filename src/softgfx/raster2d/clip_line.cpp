#include <softgfx/raster2d/clip_line.h>

#include <algorithm>
#include <cmath>

#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

Vec2 clamp_to(Vec2 p, const Rect2& w) {
  return {std::clamp(p.x, w.xmin, w.xmax), std::clamp(p.y, w.ymin, w.ymax)};
}

// Rounding may leave a coordinate computed on one boundary a hair outside the other range when
// the exact intersection is a window corner; snapping it (only within a few ulps of the
// coordinates involved) keeps the iteration from bouncing between two boundaries.
double snap(double v, double lo, double hi, double scale) {
  const double tol = 8 * 2.220446049250313e-16 * scale;
  if (v < lo && lo - v <= tol) return lo;
  if (v > hi && v - hi <= tol) return hi;
  return v;
}

}  // namespace

void check_clip_window(const Rect2& w, const char* what) {
  if (!(w.xmin <= w.xmax) || !(w.ymin <= w.ymax))
    fail_field(what, "the window needs XMIN <= XMAX and YMIN <= YMAX");
}

unsigned outcode(Vec2 p, const Rect2& w) {
  unsigned c = 0;
  if (p.y > w.ymax) c |= kTop;
  if (p.x > w.xmax) c |= kRight;
  if (p.y < w.ymin) c |= kBottom;
  if (p.x < w.xmin) c |= kLeft;
  return c;
}

std::string outcode_bits(unsigned code) {
  std::string s(4, '0');
  for (int i = 0; i < 4; ++i)
    if (code & (8u >> i)) s[static_cast<std::size_t>(i)] = '1';
  return s;
}

LineClip cohen_sutherland(Segment2 s, const Rect2& w, std::vector<CohenSutherlandStep>* trace) {
  check_clip_window(w, "window");
  const Segment2 orig = s;
  const Vec2 d = orig.p1 - orig.p0;
  const double scale = std::max({1.0, std::fabs(orig.p0.x), std::fabs(orig.p0.y), std::fabs(orig.p1.x),
                                 std::fabs(orig.p1.y), std::fabs(w.xmin), std::fabs(w.xmax),
                                 std::fabs(w.ymin), std::fabs(w.ymax)});
  // In exact arithmetic each endpoint is clipped at most twice (once per axis), so four clips
  // and a final decision suffice; the bound only guards against pathological rounding.
  for (int iteration = 0; iteration < 12; ++iteration) {
    const unsigned c0 = outcode(s.p0, w), c1 = outcode(s.p1, w);
    CohenSutherlandStep step{s, c0, c1, "", -1, "", {}};
    // Trivial accept: both codes 0000.  Trivial reject: a common outside half-plane.
    if ((c0 | c1) == 0) {
      if (trace) trace->push_back({s, c0, c1, "accept", -1, "", {}});
      return {true, {clamp_to(s.p0, w), clamp_to(s.p1, w)}};
    }
    if ((c0 & c1) != 0) {
      if (trace) trace->push_back({s, c0, c1, "reject", -1, "", {}});
      return {};
    }
    // Clip an endpoint that is outside, against the boundary of its first set bit (b1..b4).
    // That bit is clear in the other endpoint's code, so the segment crosses the boundary line
    // and the divisions below are by non-zero amounts.  Intersections are computed on the
    // original segment so that error does not accumulate from one clip to the next.
    const int e = c0 != 0 ? 0 : 1;
    const unsigned c = e == 0 ? c0 : c1;
    Vec2 p;
    if (c & kTop) {
      p = {orig.p0.x + d.x * (w.ymax - orig.p0.y) / d.y, w.ymax};
      p.x = snap(p.x, w.xmin, w.xmax, scale);
      step.boundary = "top";
    } else if (c & kRight) {
      p = {w.xmax, orig.p0.y + d.y * (w.xmax - orig.p0.x) / d.x};
      p.y = snap(p.y, w.ymin, w.ymax, scale);
      step.boundary = "right";
    } else if (c & kBottom) {
      p = {orig.p0.x + d.x * (w.ymin - orig.p0.y) / d.y, w.ymin};
      p.x = snap(p.x, w.xmin, w.xmax, scale);
      step.boundary = "bottom";
    } else {
      p = {w.xmin, orig.p0.y + d.y * (w.xmin - orig.p0.x) / d.x};
      p.y = snap(p.y, w.ymin, w.ymax, scale);
      step.boundary = "left";
    }
    step.action = "clip";
    step.endpoint = e;
    step.point = p;
    if (trace) trace->push_back(step);
    (e == 0 ? s.p0 : s.p1) = p;
  }
  if (trace) trace->push_back({s, outcode(s.p0, w), outcode(s.p1, w), "reject", -1, "", {}});
  return {};
}

LineClip liang_barsky(Segment2 s, const Rect2& w, std::vector<LiangBarskyStep>* trace) {
  check_clip_window(w, "window");
  const Vec2 d = s.p1 - s.p0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {s.p0.x - w.xmin, w.xmax - s.p0.x, s.p0.y - w.ymin, w.ymax - s.p0.y};
  static const char* const names[4] = {"left", "right", "bottom", "top"};
  double t0 = 0, t1 = 1;
  int k0 = -1, k1 = -1;  // the boundaries that set t0 and t1 (for exact snapping)
  bool visible = true;
  for (int k = 0; k < 4; ++k) {
    LiangBarskyStep st{names[k], p[k], q[k], 0, "", t0, t1};
    if (p[k] == 0) {
      // Parallel to this boundary: entirely outside it when q < 0 (the window is closed).
      st.kind = q[k] < 0 ? "parallel-outside" : "parallel-inside";
      if (q[k] < 0) visible = false;
    } else {
      const double r = q[k] / p[k];
      st.t = r;
      if (p[k] < 0) {
        st.kind = "entering";
        if (r > t0) { t0 = r; k0 = k; }
      } else {
        st.kind = "leaving";
        if (r < t1) { t1 = r; k1 = k; }
      }
      if (t0 > t1) visible = false;
    }
    st.t_enter = t0;
    st.t_leave = t1;
    if (trace) trace->push_back(st);
    if (!visible) return {};
  }
  auto point_at = [&](double t, int k, Vec2 end) {
    if (k < 0) return end;  // t = 0 or 1 exactly: the original endpoint
    Vec2 r = s.p0 + d * t;
    if (k == 0) r.x = w.xmin;
    else if (k == 1) r.x = w.xmax;
    else if (k == 2) r.y = w.ymin;
    else r.y = w.ymax;
    return clamp_to(r, w);
  };
  return {true, {point_at(t0, k0, s.p0), point_at(t1, k1, s.p1)}};
}

LineClip cyrus_beck(Segment2 s, std::span<const Vec2> polygon, CyrusBeckTrace* trace, const char* what) {
  // Validates convexity (and rejects degenerate clip regions); the edges are then walked in
  // the order given, with the outward normal's sign taken from the orientation.
  (void)convex_ccw(polygon, what);
  const Polygon2 poly = without_repeats(polygon);
  const double orientation = signed_area(poly) > 0 ? 1.0 : -1.0;
  const Vec2 d = s.p1 - s.p0;
  double te = 0, tl = 1;
  std::size_t ke = 0, kl = 0;  // the edges that set te and tl (meaningful when te > 0, tl < 1)
  bool visible = true;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    const Vec2 e = b - a;
    // Outward normal: right of the edge for a counterclockwise polygon.
    const Vec2 normal{orientation * e.y, -orientation * e.x};
    CyrusBeckStep st;
    st.edge = static_cast<int>(i);
    st.normal = normal;
    st.numerator = dot(normal, s.p0 - a);
    st.denominator = -dot(normal, d);
    if (st.denominator == 0) {
      // P0P1 parallel to E_i: outside that edge's half-plane means nothing is visible.
      st.kind = st.numerator > 0 ? "parallel-outside" : "parallel-inside";
      if (st.numerator > 0) visible = false;
    } else {
      st.t = st.numerator / st.denominator;
      if (st.denominator > 0) {  // n_i·D < 0
        st.kind = "PE";
        if (st.t > te) {
          te = st.t;
          ke = i;
        }
      } else {
        st.kind = "PL";
        if (st.t < tl) {
          tl = st.t;
          kl = i;
        }
      }
    }
    if (trace) trace->steps.push_back(st);
  }
  if (trace) {
    trace->t_enter = te;
    trace->t_leave = tl;
  }
  if (!visible || te > tl) return {};
  // P(t) = P0 + t·D; on an axis-parallel edge the coordinate across it is known exactly.
  auto point_on = [&](double t, std::size_t k) {
    Vec2 p = s.p0 + d * t;
    const Vec2 a = poly[k], b = poly[(k + 1) % n];
    if (a.x == b.x) p.x = a.x;
    if (a.y == b.y) p.y = a.y;
    return p;
  };
  const Vec2 q0 = te == 0 ? s.p0 : point_on(te, ke);
  const Vec2 q1 = tl == 1 ? s.p1 : point_on(tl, kl);
  return {true, {q0, q1}};
}

}  // namespace softgfx
