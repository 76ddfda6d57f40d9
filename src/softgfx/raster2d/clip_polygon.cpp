#include <softgfx/raster2d/clip_polygon.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <softgfx/math/portable_atan2.h>
#include <softgfx/raster2d/orient2d.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx {
namespace {

Polygon2 checked_subject(std::span<const Vec2> poly, const char* what) {
  Polygon2 p = without_repeats(poly);
  if (p.size() < 3)
    fail_field(std::string(what), "a polygon needs at least 3 distinct vertices, got " + std::to_string(p.size()));
  return p;
}

// An empty result when what is left has no area (all vertices collinear).
Polygon2 finish(Polygon2 p) {
  p = without_repeats(p);
  if (p.size() < 3) return {};
  // p[0] ≠ p[1], so every vertex on their line means the polygon has no area.
  for (std::size_t i = 2; i < p.size(); ++i)
    if (orient2d_sign(p[0], p[1], p[i]) != 0) return p;
  return {};
}

// One Sutherland–Hodgman pass against a closed half-plane given by `side(p) ≥ 0` (inside) and
// `cross(s, p)`, the intersection of edge s→p with the boundary line.
// With `trace`, the pass `boundary` is recorded: every pair and the output.
template <class Side, class Cross>
void clip_pass(const Polygon2& in, Polygon2& out, Side side, Cross cross, SutherlandHodgmanTrace* trace = nullptr,
               std::string boundary = {}) {
  out.clear();
  const std::size_t n = in.size();
  const std::size_t pass = trace ? trace->passes.size() : 0;
  if (trace) trace->passes.push_back({std::move(boundary), {}});
  if (n == 0) return;
  Vec2 s = in[n - 1];
  bool s_in = side(s);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = in[i];
    const bool p_in = side(p);
    // The four cases of the algorithm: in→in emits p; in→out emits the crossing; out→in emits
    // the crossing and p; out→out emits nothing.
    Vec2 crossing{};
    if (p_in) {
      if (!s_in) out.push_back(crossing = cross(s, p));
      out.push_back(p);
    } else if (s_in) {
      out.push_back(crossing = cross(s, p));
    }
    if (trace) trace->steps.push_back({pass, s, p, s_in, p_in, crossing});
    s = p;
    s_in = p_in;
  }
  if (trace) trace->passes.back().output = out;
}

std::string num_text(double v) { return format_number(v); }

// The parameter t ∈ [0, 1] where the segment s→p meets the line through e0→e1, for s and p on
// different sides by the exact predicate (or one on it): t = d_s / (d_s − d_p) with the rounded
// determinants d, each given its exact sign first.  Both may round to zero or to the wrong sign
// when s and p lie within rounding of the line, where 0/0 would give no point at all; then the
// whole segment is that close to the line and any t is a crossing to that accuracy.
double line_crossing_parameter(Vec2 e0, Vec2 e1, Vec2 s, Vec2 p) {
  auto signed_det = [&](Vec2 v) {
    const int sign = orient2d_sign(e0, e1, v);
    const double d = orient2d_approx(e0, e1, v);
    constexpr double tiny = std::numeric_limits<double>::min();
    return sign == 0 ? 0.0 : sign > 0 ? std::max(d, tiny) : std::min(d, -tiny);
  };
  const double ds = signed_det(s), dp = signed_det(p);
  if (ds == dp) return 0.5;  // both on the line: not a crossing (no caller asks)
  return std::clamp(ds / (ds - dp), 0.0, 1.0);
}

}  // namespace

Polygon2 sutherland_hodgman(std::span<const Vec2> subject, const Rect2& w, const char* what,
                            SutherlandHodgmanTrace* trace) {
  if (!(w.xmin <= w.xmax) || !(w.ymin <= w.ymax)) fail_field("window", "the window needs XMIN <= XMAX and YMIN <= YMAX");
  Polygon2 a = checked_subject(subject, what), b;
  // Crossings set the boundary coordinate exactly and interpolate the other one.
  auto at_x = [](Vec2 s, Vec2 p, double x) {
    return Vec2{x, s.y + (p.y - s.y) * ((x - s.x) / (p.x - s.x))};
  };
  auto at_y = [](Vec2 s, Vec2 p, double y) {
    return Vec2{s.x + (p.x - s.x) * ((y - s.y) / (p.y - s.y)), y};
  };
  clip_pass(a, b, [&](Vec2 p) { return p.x >= w.xmin; }, [&](Vec2 s, Vec2 p) { return at_x(s, p, w.xmin); },
            trace, "left (x >= " + num_text(w.xmin) + ")");
  clip_pass(b, a, [&](Vec2 p) { return p.x <= w.xmax; }, [&](Vec2 s, Vec2 p) { return at_x(s, p, w.xmax); },
            trace, "right (x <= " + num_text(w.xmax) + ")");
  clip_pass(a, b, [&](Vec2 p) { return p.y >= w.ymin; }, [&](Vec2 s, Vec2 p) { return at_y(s, p, w.ymin); },
            trace, "bottom (y >= " + num_text(w.ymin) + ")");
  clip_pass(b, a, [&](Vec2 p) { return p.y <= w.ymax; }, [&](Vec2 s, Vec2 p) { return at_y(s, p, w.ymax); },
            trace, "top (y <= " + num_text(w.ymax) + ")");
  // Interpolated coordinates may stray by an ulp; the result must lie in the window.
  for (Vec2& p : a) p = {std::clamp(p.x, w.xmin, w.xmax), std::clamp(p.y, w.ymin, w.ymax)};
  return finish(std::move(a));
}

Polygon2 sutherland_hodgman(std::span<const Vec2> subject, std::span<const Vec2> convex_clip, const char* what,
                            const char* clip_what, SutherlandHodgmanTrace* trace) {
  Polygon2 a = checked_subject(subject, what), b;
  const Polygon2 clip = convex_ccw(convex_clip, clip_what);
  const std::size_t m = clip.size();
  for (std::size_t k = 0; k < m && !a.empty(); ++k) {
    const Vec2 e0 = clip[k], e1 = clip[(k + 1) % m];
    // Inside = on or left of the counterclockwise edge e0→e1 (exact test).
    auto side = [&](Vec2 p) { return orient2d_sign(e0, e1, p) >= 0; };
    auto cross = [&](Vec2 s, Vec2 p) { return s + (p - s) * line_crossing_parameter(e0, e1, s, p); };
    clip_pass(a, b, side, cross, trace,
              trace ? "edge " + std::to_string(k + 1) + " (" + num_text(e0.x) + ", " + num_text(e0.y) + ") -> (" +
                          num_text(e1.x) + ", " + num_text(e1.y) + ")"
                    : std::string());
    std::swap(a, b);
  }
  return finish(std::move(a));
}

// ---- simplicity --------------------------------------------------------------------------

namespace {

// c is collinear with a→b (exactly); is it strictly between them?
bool strictly_between(Vec2 a, Vec2 b, Vec2 c) {
  if (std::fabs(b.x - a.x) >= std::fabs(b.y - a.y))
    return (a.x < c.x && c.x < b.x) || (b.x < c.x && c.x < a.x);
  return (a.y < c.y && c.y < b.y) || (b.y < c.y && c.y < a.y);
}

bool on_closed_segment(Vec2 a, Vec2 b, Vec2 c) { return c == a || c == b || strictly_between(a, b, c); }

bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = orient2d_sign(a, b, c), o2 = orient2d_sign(a, b, d);
  const int o3 = orient2d_sign(c, d, a), o4 = orient2d_sign(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_closed_segment(a, b, c)) || (o2 == 0 && on_closed_segment(a, b, d)) ||
         (o3 == 0 && on_closed_segment(c, d, a)) || (o4 == 0 && on_closed_segment(c, d, b));
}

}  // namespace

bool is_simple(std::span<const Vec2> poly, int* edge_a, int* edge_b) {
  const Polygon2 p = without_repeats(poly);
  const std::size_t n = p.size();
  auto report = [&](std::size_t i, std::size_t j) {
    if (edge_a) *edge_a = static_cast<int>(i);
    if (edge_b) *edge_b = static_cast<int>(j);
    return false;
  };
  if (n < 3) return report(0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n];
    // Consecutive edges share b; they may not fold back over each other.
    const Vec2 c = p[(i + 2) % n];
    if (orient2d_sign(a, b, c) == 0 && (strictly_between(a, b, c) || strictly_between(b, c, a) || a == c))
      return report(i, (i + 1) % n);
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // edges n−1 and 0 are consecutive (share p[0])
      if (segments_meet(a, b, p[j], p[(j + 1) % n])) return report(i, j);
    }
  }
  return true;
}

// ---- Weiler–Atherton ---------------------------------------------------------------------

namespace {

// The planar graph of both boundaries, split at every point where they meet.  Vertices are
// shared by both lists (the notes' "intersection vertices" linking the subject and clip lists).
struct Graph {
  std::vector<Vec2> pts;
  std::map<std::pair<double, double>, int> index;  // exact coordinates → vertex id

  int id(Vec2 p) {
    auto [it, inserted] = index.try_emplace({p.x, p.y}, static_cast<int>(pts.size()));
    if (inserted) pts.push_back(p);
    return it->second;
  }
  // A proper crossing is a point of one edge of each polygon only, never a vertex: its own
  // vertex even where its rounded coordinates equal another point's.
  int fresh(Vec2 p) {
    pts.push_back(p);
    return static_cast<int>(pts.size()) - 1;
  }
};

// A split point of one edge a→b: a vertex of the other polygon lying on it (`other_edge` −1,
// `point` exact), or its proper crossing with edge `other_edge` of the other polygon (`point`
// rounded).
struct BoundarySplit {
  int vertex = 0;
  int other_edge = -1;
  Vec2 point{};
  int other_vertex = -1;  // a vertex on the edge: its index in the other polygon
};
using BoundarySplits = std::vector<std::vector<BoundarySplit>>;

// The sign of the side of the line c→d where s lies (s a point, or a segment not crossing that
// line: a segment with an endpoint on it takes its other endpoint's side).
int side_of_segment(Vec2 c, Vec2 d, Vec2 s0, Vec2 s1) {
  const int o0 = orient2d_sign(c, d, s0), o1 = orient2d_sign(c, d, s1);
  return o0 != 0 ? o0 : o1;
}

// Whether split u comes before split v along a→b, decided exactly (orientation predicates only)
// rather than from the rounded crossing points, whose order may be wrong where two crossing
// edges meet close to a→b (a vertex of the other polygon just off it).  Two crossing edges do
// not cross each other (the other polygon is simple), so one of them lies wholly on one side of
// the other's line, and v comes after u exactly when it lies on the side of u's line where b is.
bool split_before(Vec2 a, Vec2 b, const BoundarySplit& u, const BoundarySplit& v, const Polygon2& other) {
  const std::size_t m = other.size();
  auto edge = [&](int j) {
    const std::size_t k = static_cast<std::size_t>(j);
    return std::pair<Vec2, Vec2>{other[k], other[(k + 1) % m]};
  };
  if (u.other_edge < 0 && v.other_edge < 0) {
    // Both exactly on a→b: their dominant-axis coordinates order them.
    if (std::fabs(b.x - a.x) >= std::fabs(b.y - a.y)) return b.x > a.x ? u.point.x < v.point.x : u.point.x > v.point.x;
    return b.y > a.y ? u.point.y < v.point.y : u.point.y > v.point.y;
  }
  auto beyond = [&](const BoundarySplit& c, Vec2 s0, Vec2 s1) {
    const auto [c0, c1] = edge(c.other_edge);
    const int ss = side_of_segment(c0, c1, s0, s1);
    return ss != 0 && ss == orient2d_sign(c0, c1, b);
  };
  if (v.other_edge < 0) return beyond(u, v.point, v.point);
  if (u.other_edge < 0) return u.point != v.point && !beyond(v, u.point, u.point);
  if (u.other_edge == v.other_edge) return false;
  const auto [u0, u1] = edge(u.other_edge);
  const auto [v0, v1] = edge(v.other_edge);
  const int o0 = orient2d_sign(u0, u1, v0), o1 = orient2d_sign(u0, u1, v1);
  if (o0 * o1 >= 0 && (o0 != 0 || o1 != 0)) return beyond(u, v0, v1);
  const int p0 = orient2d_sign(v0, v1, u0), p1 = orient2d_sign(v0, v1, u1);
  if (p0 * p1 >= 0 && (p0 != 0 || p1 != 0)) return !beyond(v, u0, u1);
  return false;  // collinear crossing edges cannot both cross a→b properly
}

// Where a point lies with respect to a simple polygon, exactly (the orientation predicate).
enum class PointPlace { Inside, Outside, Boundary };
PointPlace place_of(const Polygon2& poly, Vec2 p) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    if (orient2d_sign(a, b, p) == 0 && on_closed_segment(a, b, p)) return PointPlace::Boundary;
  }
  return point_in_polygon(poly, p) ? PointPlace::Inside : PointPlace::Outside;
}

// A piece of a boundary between split points, of edge `edge` of its polygon; `inside` is 1 or
// 0 when its side of the other polygon follows exactly from the edge's ends (below), −1 when
// only its midpoint can tell.
struct SubEdge {
  int from, to;
  std::size_t edge = 0;
  int inside = -1;
};

// The pieces of every edge, in order.  A piece's side of the other polygon is decided without
// rounded points where possible: from an end of the edge strictly inside or outside (an exact
// test on input coordinates), the side changes at each proper crossing and at each vertex of the
// other polygon where its boundary passes through the edge (its neighbours strictly on opposite
// sides), and stays at a vertex it only touches; a neighbour on the edge's line (an overlap)
// leaves the pieces beyond it to the midpoint test.  A rounded midpoint of a piece running
// within rounding of the other boundary may fall on its wrong side.
std::vector<SubEdge> sub_edges(const Polygon2& poly, const std::vector<int>& ids, BoundarySplits& splits, const Polygon2& other,
                               const std::vector<PointPlace>& places) {
  std::vector<SubEdge> out;
  const std::size_t n = poly.size(), m = other.size();
  std::vector<int> toggles;
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = splits[i];
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    std::sort(s.begin(), s.end(), [&](const BoundarySplit& u, const BoundarySplit& v) { return split_before(a, b, u, v, other); });
    // A vertex found from both of its edges is one split point.
    s.erase(std::unique(s.begin(), s.end(), [](const BoundarySplit& u, const BoundarySplit& v) { return u.vertex == v.vertex; }), s.end());
    toggles.clear();
    for (const BoundarySplit& sp : s) {
      if (sp.other_edge >= 0) {
        toggles.push_back(1);
        continue;
      }
      const std::size_t k = static_cast<std::size_t>(sp.other_vertex);
      const int op = orient2d_sign(a, b, other[(k + m - 1) % m]), on = orient2d_sign(a, b, other[(k + 1) % m]);
      toggles.push_back(op * on < 0 ? 1 : op * on > 0 ? 0 : -1);
    }
    // Forward from the start, backward from the end: the side of piece k (between split k − 1
    // and split k), or −1.
    const std::size_t pieces = s.size() + 1;
    std::vector<int> side(pieces, -1);
    auto walk = [&](PointPlace from, bool forward) {
      if (from == PointPlace::Boundary) return;
      int state = from == PointPlace::Inside ? 1 : 0;
      for (std::size_t step = 0; step < pieces; ++step) {
        const std::size_t k = forward ? step : pieces - 1 - step;
        if (side[k] < 0) side[k] = state;
        const std::size_t at = forward ? k : k - 1;  // the split passed next
        if (step + 1 == pieces) break;
        const int t = toggles[at];
        if (t < 0) return;
        state ^= t;
      }
    };
    walk(places[i], true);
    walk(places[(i + 1) % n], false);
    int prev = ids[i];
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (s[k].vertex != prev) out.push_back({prev, s[k].vertex, i, side[k]});
      prev = s[k].vertex;
    }
    const int last = ids[(i + 1) % n];
    if (last != prev) out.push_back({prev, last, i, side[s.size()]});
  }
  return out;
}


std::uint64_t edge_key(int a, int b) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
}

// The trace's vertex lists: the subject list is the start vertices of the subject pieces in
// order (every vertex and every split point), the clip list the same for the clip; a vertex of
// both is an intersection, labelled by the subject pieces around it (`sel_list`/`sel_pos` name
// the selected pieces: those inside the other polygon).
void record_lists(const std::vector<Vec2>& pts, const std::vector<SubEdge>& se, const std::vector<SubEdge>& ce,
                  const std::vector<int>& sel_list, const std::vector<int>& sel_pos, WeilerAthertonTrace& trace) {
  std::vector<char> s_in(se.size(), 0);
  for (std::size_t k = 0; k < sel_list.size(); ++k)
    if (sel_list[k] == 0) s_in[static_cast<std::size_t>(sel_pos[k])] = 1;
  std::unordered_map<int, int> at_subject, at_clip;
  for (std::size_t i = 0; i < se.size(); ++i) at_subject.try_emplace(se[i].from, static_cast<int>(i));
  for (std::size_t j = 0; j < ce.size(); ++j) at_clip.try_emplace(ce[j].from, static_cast<int>(j));
  trace.subject.clear();
  trace.clip.clear();
  for (std::size_t i = 0; i < se.size(); ++i) {
    WeilerAthertonVertex v;
    v.point = pts[static_cast<std::size_t>(se[i].from)];
    if (const auto it = at_clip.find(se[i].from); it != at_clip.end()) {
      v.intersection = true;
      v.other = it->second;
      const bool before = s_in[(i + se.size() - 1) % se.size()] != 0, after = s_in[i] != 0;
      v.label = after && !before ? WeilerAthertonLabel::Entry
                : before && !after ? WeilerAthertonLabel::Exit
                                   : WeilerAthertonLabel::None;
    }
    trace.subject.push_back(v);
  }
  for (std::size_t j = 0; j < ce.size(); ++j) {
    WeilerAthertonVertex v;
    v.point = pts[static_cast<std::size_t>(ce[j].from)];
    if (const auto it = at_subject.find(ce[j].from); it != at_subject.end()) {
      v.intersection = true;
      v.other = it->second;
      v.label = trace.subject[static_cast<std::size_t>(it->second)].label;
    }
    trace.clip.push_back(v);
  }
}

Polygon2 prepared(std::span<const Vec2> poly, const char* what) {
  Polygon2 p = without_repeats(poly);
  if (p.size() < 3)
    fail_field(std::string(what), "a polygon needs at least 3 distinct vertices, got " + std::to_string(p.size()));
  if (p.size() > kMaxWeilerAthertonVertices)
    fail_field(std::string(what), std::to_string(p.size()) + " vertices; Weiler-Atherton takes at most " +
         std::to_string(kMaxWeilerAthertonVertices));
  int ea = 0, eb = 0;
  if (!is_simple(p, &ea, &eb))
    fail_field(std::string(what), "the polygon is not simple (edges " + std::to_string(ea + 1) + " and " +
         std::to_string(eb + 1) + " meet)");
  // Counterclockwise, so the region is on the left of every boundary edge.
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace

std::vector<Polygon2> weiler_atherton(std::span<const Vec2> subject_in, std::span<const Vec2> clip_in,
                                      const char* subject_what, const char* clip_what, WeilerAthertonTrace* trace) {
  const Polygon2 S = prepared(subject_in, subject_what);
  const Polygon2 C = prepared(clip_in, clip_what);
  const std::size_t n = S.size(), m = C.size();

  Graph g;
  std::vector<int> sid(n), cid(m);
  for (std::size_t i = 0; i < n; ++i) sid[i] = g.id(S[i]);
  for (std::size_t j = 0; j < m; ++j) cid[j] = g.id(C[j]);

  // Find where the boundaries meet: proper crossings become new vertices inserted in both
  // lists; a vertex of one polygon lying on an edge of the other splits that edge; collinear
  // overlaps split each edge at the other's endpoints.
  BoundarySplits ssplit(n), csplit(m);
  // Every boundary piece is later classified by a point-in-polygon test against the other
  // polygon; zig-zag polygons can meet in n·m points, so that work is bounded as the split points
  // are found.
  const double max_pieces = 4e8 / static_cast<double>(std::max(n, m));
  std::size_t splits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<double>(n + m + splits) > max_pieces)
      fail_field(std::string(subject_what), "the polygons meet in more than " + std::to_string(splits) +
           " points, too many for Weiler-Atherton on polygons of this size");
    const Vec2 a = S[i], b = S[(i + 1) % n];
    for (std::size_t j = 0; j < m; ++j) {
      const Vec2 c = C[j], d = C[(j + 1) % m];
      const int oc = orient2d_sign(a, b, c), od = orient2d_sign(a, b, d);
      const int oa = orient2d_sign(c, d, a), ob = orient2d_sign(c, d, b);
      if (oc == 0 && strictly_between(a, b, c)) {
        ssplit[i].push_back({cid[j], -1, c, static_cast<int>(j)});
        ++splits;
      }
      if (od == 0 && strictly_between(a, b, d)) {
        ssplit[i].push_back({cid[(j + 1) % m], -1, d, static_cast<int>((j + 1) % m)});
        ++splits;
      }
      if (oa == 0 && strictly_between(c, d, a)) {
        csplit[j].push_back({sid[i], -1, a, static_cast<int>(i)});
        ++splits;
      }
      if (ob == 0 && strictly_between(c, d, b)) {
        csplit[j].push_back({sid[(i + 1) % n], -1, b, static_cast<int>((i + 1) % n)});
        ++splits;
      }
      if (oc * od < 0 && oa * ob < 0) {
        // Proper crossing: P = a + t(b − a) with t = orient(c,d,a) / (orient(c,d,a) − orient(c,d,b)).
        const double t = line_crossing_parameter(c, d, a, b);
        const Vec2 p = a + (b - a) * t;
        const int v = g.fresh(p);
        ssplit[i].push_back({v, static_cast<int>(j), p});
        csplit[j].push_back({v, static_cast<int>(i), p});
        splits += 2;
      }
    }
  }
  auto places = [](const Polygon2& own, const Polygon2& other) {
    std::vector<PointPlace> out;
    for (Vec2 v : own) out.push_back(place_of(other, v));
    return out;
  };
  const std::vector<SubEdge> se = sub_edges(S, sid, ssplit, C, places(S, C));
  const std::vector<SubEdge> ce = sub_edges(C, cid, csplit, S, places(C, S));

  // Classify every piece: a subject piece inside the clip (or on a clip piece running the same
  // way, both regions then lying on its left) belongs to the intersection's boundary, and so does
  // a clip piece inside the subject.  Pieces shared in opposite directions separate the regions.
  std::unordered_set<std::uint64_t> clip_keys;
  for (const SubEdge& e : ce) clip_keys.insert(edge_key(e.from, e.to));
  std::unordered_set<std::uint64_t> subject_keys;
  for (const SubEdge& e : se) subject_keys.insert(edge_key(e.from, e.to));

  std::vector<SubEdge> sel;
  // For the trace: which list each selected piece comes from (0 subject, 1 clip) and where.
  std::vector<int> sel_list, sel_pos;
  auto select = [&](const SubEdge& e, int list, std::size_t pos) {
    sel.push_back(e);
    if (trace) {
      sel_list.push_back(list);
      sel_pos.push_back(static_cast<int>(pos));
    }
  };
  // A piece's side as sub_edges found it, else its midpoint's.
  auto midpoint = [&](const SubEdge& e) { return (g.pts[static_cast<std::size_t>(e.from)] + g.pts[static_cast<std::size_t>(e.to)]) * 0.5; };
  auto inside = [&](const SubEdge& e, const Polygon2& other) {
    return e.inside >= 0 ? e.inside == 1 : point_in_polygon(other, midpoint(e));
  };
  for (std::size_t i = 0; i < se.size(); ++i) {
    const SubEdge& e = se[i];
    if (clip_keys.count(edge_key(e.from, e.to))) select(e, 0, i);
    else if (clip_keys.count(edge_key(e.to, e.from))) continue;
    else if (inside(e, C)) select(e, 0, i);
  }
  for (std::size_t j = 0; j < ce.size(); ++j) {
    const SubEdge& e = ce[j];
    if (subject_keys.count(edge_key(e.from, e.to)) || subject_keys.count(edge_key(e.to, e.from))) continue;
    if (inside(e, S)) select(e, 1, j);
  }
  if (trace) record_lists(g.pts, se, ce, sel_list, sel_pos, *trace);

  // Trace the loops.  At a vertex where two output polygons touch, the next piece is the first
  // one clockwise from the reversed incoming direction: it keeps the region on the left and
  // separates the polygons instead of joining them through the contact point.
  std::unordered_map<int, std::vector<int>> out_edges;
  for (std::size_t k = 0; k < sel.size(); ++k) out_edges[sel[k].from].push_back(static_cast<int>(k));
  auto dir = [&](const SubEdge& e) { return g.pts[static_cast<std::size_t>(e.to)] - g.pts[static_cast<std::size_t>(e.from)]; };
  std::vector<int> next(sel.size(), -1);
  for (std::size_t k = 0; k < sel.size(); ++k) {
    const auto it = out_edges.find(sel[k].to);
    if (it == out_edges.end()) continue;
    const Vec2 back = -dir(sel[k]);
    double best = INFINITY;
    for (int cand : it->second) {
      const Vec2 o = dir(sel[static_cast<std::size_t>(cand)]);
      double ccw = portable_atan2(back.x * o.y - back.y * o.x, dot(back, o));  // (−π, π]
      double cw = ccw <= 0 ? -ccw : 2 * std::numbers::pi - ccw;         // clockwise angle in [0, 2π)
      if (cw == 0) cw = 2 * std::numbers::pi;                             // straight back: last resort
      if (cw < best) {
        best = cw;
        next[k] = cand;
      }
    }
  }
  std::vector<Polygon2> result;
  std::vector<char> used(sel.size(), 0);
  for (std::size_t k0 = 0; k0 < sel.size(); ++k0) {
    if (used[k0]) continue;
    Polygon2 loop;
    int k = static_cast<int>(k0);
    while (k >= 0 && !used[static_cast<std::size_t>(k)]) {
      const std::size_t uk = static_cast<std::size_t>(k);
      used[uk] = 1;
      loop.push_back(g.pts[static_cast<std::size_t>(sel[uk].from)]);
      if (trace) {
        const bool first = loop.size() == 1;
        trace->moves.push_back({static_cast<int>(trace->loops.size()) + 1, sel_list[uk], sel_pos[uk], loop.back(),
                                !first && sel_list[uk] != trace->moves.back().list});
      }
      k = next[uk];
    }
    // Drop repeated points (a crossing rounded onto a vertex) and vertices that only split a
    // straight edge (the intersection points on a through edge).
    loop = without_repeats(loop);
    Polygon2 simple;
    const std::size_t L = loop.size();
    for (std::size_t i = 0; i < L; ++i) {
      const Vec2 prev = loop[(i + L - 1) % L], cur = loop[i], nxt = loop[(i + 1) % L];
      if (orient2d_sign(prev, cur, nxt) == 0 && strictly_between(prev, nxt, cur)) continue;
      simple.push_back(cur);
    }
    const bool kept = simple.size() >= 3 && signed_area(simple) > 0;
    if (kept) result.push_back(std::move(simple));
    if (trace) trace->loops.push_back({kept ? static_cast<int>(result.size()) : 0});
  }
  return result;
}

}  // namespace softgfx
