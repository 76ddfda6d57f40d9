#include <softgfx/raster2d/clip_line.h>

#include <algorithm>
#include <cmath>

#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/raster2d/trace_point.h>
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
    LiangBarskyStep st{names[k], p[k], q[k], 0, "", t0, t1, ""};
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
    if (!visible) st.action = "reject";
    if (trace) trace->push_back(st);
    if (!visible) return {};
  }
  // The point on boundary k: its coordinate across the boundary is the boundary's, the other one
  // is interpolated as x0 + Δx·(q/p) written (Δx·q)/p — one rounding less than with t itself, so
  // a crossing at a lattice point comes out exactly (1, not 0.9999999999999998), as from
  // Cohen–Sutherland's formula.
  auto point_at = [&](int k, Vec2 end) {
    if (k < 0) return end;  // t = 0 or 1 exactly: the original endpoint
    Vec2 r;
    if (k <= 1) {
      r.x = k == 0 ? w.xmin : w.xmax;
      r.y = s.p0.y + d.y * (r.x - s.p0.x) / d.x;
    } else {
      r.y = k == 2 ? w.ymin : w.ymax;
      r.x = s.p0.x + d.x * (r.y - s.p0.y) / d.y;
    }
    return clamp_to(r, w);
  };
  if (trace && !trace->empty()) trace->back().action = "accept";
  return {true, {point_at(k0, s.p0), point_at(k1, s.p1)}};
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

// ---- the traces as data --------------------------------------------------------------------

namespace {

TraceValue text_or_none(bool present, const std::string& s) { return present ? TraceValue(s) : TraceValue(TraceNone{}); }

}  // namespace

TraceTable cohen_sutherland_table(const std::vector<CohenSutherlandStep>& steps) {
  TraceTable t;
  t.algorithm = "cohen-sutherland";
  t.columns = {{"iteration", "1, 2, ...: one pass of the loop"},
               {"p0", "the segment's P0 at the start of the iteration"},
               {"p1", "the segment's P1 at the start of the iteration"},
               {"code0", "the outcode b1b2b3b4 of P0 (b1: y > ymax, b2: x > xmax, b3: y < ymin, b4: x < xmin)"},
               {"code1", "the outcode of P1"},
               {"action", "accept (code0 | code1 = 0000), reject (code0 & code1 != 0000) or clip"},
               {"endpoint", "the end moved: P0 or P1", true},
               {"boundary", "the boundary line it was clipped against: top, right, bottom or left", true},
               {"point", "the intersection that replaced it", true}};
  long long iteration = 0;
  for (const CohenSutherlandStep& s : steps) {
    const bool clip = s.action == "clip";
    t.rows.push_back({++iteration, trace_point(s.segment.p0), trace_point(s.segment.p1), outcode_bits(s.code0),
                      outcode_bits(s.code1), s.action, text_or_none(clip, s.endpoint == 0 ? "P0" : "P1"),
                      text_or_none(clip, s.boundary),
                      clip ? TraceValue(trace_point(s.point)) : TraceValue(TraceNone{})});
  }
  return t;
}

TraceTable liang_barsky_table(const std::vector<LiangBarskyStep>& steps) {
  TraceTable t;
  t.algorithm = "liang-barsky";
  t.columns = {{"boundary", "left, right, bottom or top: the inequality p·t <= q"},
               {"p", "-dx, dx, -dy or dy"},
               {"q", "x0 - xmin, xmax - x0, y0 - ymin or ymax - y0"},
               {"t", "q/p, where the line crosses the boundary", true},
               {"kind", "entering (p < 0), leaving (p > 0), parallel-inside or parallel-outside"},
               {"t_enter", "the largest entering t so far (from 0)"},
               {"t_leave", "the smallest leaving t so far (from 1)"},
               {"action", "the decision, on the last row: accept (t_enter <= t_leave after all four) or reject "
                          "(t_enter > t_leave, or parallel and outside)", true}};
  double t_enter = 0, t_leave = 1;
  for (const LiangBarskyStep& s : steps) {
    t.rows.push_back({s.boundary, s.p, s.q, s.p != 0 ? TraceValue(s.t) : TraceValue(TraceNone{}), s.kind,
                      s.t_enter, s.t_leave, text_or_none(!s.action.empty(), s.action)});
    t_enter = s.t_enter;
    t_leave = s.t_leave;
  }
  t.results = {{"t_enter", t_enter}, {"t_leave", t_leave}};
  return t;
}

TraceTable cyrus_beck_table(const CyrusBeckTrace& trace) {
  TraceTable t;
  t.algorithm = "cyrus-beck";
  t.columns = {{"edge", "i: the clip polygon's edge V_i -> V_i+1"},
               {"normal", "its outward normal n_i"},
               {"numerator", "n_i.(P0 - P_Ei)"},
               {"denominator", "-n_i.D with D = P1 - P0"},
               {"t", "numerator / denominator, where the line crosses the edge", true},
               {"kind", "PE (n_i.D < 0), PL (n_i.D > 0), parallel-inside or parallel-outside"}};
  for (const CyrusBeckStep& s : trace.steps)
    t.rows.push_back({static_cast<long long>(s.edge), trace_point(s.normal), s.numerator, s.denominator,
                      s.denominator != 0 ? TraceValue(s.t) : TraceValue(TraceNone{}), s.kind});
  t.results = {{"t_enter", trace.t_enter}, {"t_leave", trace.t_leave}};
  return t;
}

}  // namespace softgfx
