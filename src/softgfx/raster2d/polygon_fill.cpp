#include <softgfx/raster2d/polygon_fill.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <softgfx/raster2d/limits.h>
#include <softgfx/raster2d/orient2d.h>
#include <softgfx/raster2d/pattern_fill.h>
#include <softgfx/raster2d/polygon_fill_trace.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The observer of the untraced scans: nothing to record.
struct NoObserver {
  void operator()(int, const void*, std::size_t) const {}
};

constexpr double kEps = 1.1102230246251565e-16;  // unit roundoff 2^-53

// Smallest integer X with the edge's crossing x_e(y) ≤ X, i.e. with (X, y) on or right of the
// upward edge lo→hi: orient2d(lo, hi, (X, y)) ≤ 0, a test that is monotone in X.  `guess` is the
// floating-point ceil(x); the answer is bracketed around it by doubling steps, then bisected, so
// even a poor guess costs only a few dozen exact tests.
double exact_ceil(Vec2 lo, Vec2 hi, double y, double guess) {
  auto right_of_crossing = [&](double X) { return orient2d_sign(lo, hi, {X, y}) <= 0; };
  if (!std::isfinite(guess)) guess = std::ceil(0.5 * (lo.x + hi.x));
  double a = guess - 1, b = guess;  // invariant sought: !right(a), right(b)
  double step = 1;
  for (int i = 0; i < 64 && right_of_crossing(a); ++i, step *= 2) {
    b = a;
    a -= step;
  }
  step = 1;
  for (int i = 0; i < 64 && !right_of_crossing(b); ++i, step *= 2) {
    a = b;
    b += step;
  }
  while (b - a > 1) {
    const double m = std::floor(0.5 * (a + b));
    (right_of_crossing(m) ? b : a) = m;
  }
  return b;
}

}  // namespace

void PolygonFiller::clear() {
  points_.clear();
  contour_ends_.clear();
}

void PolygonFiller::add_contour(std::span<const Vec2> vertices) {
  if (vertices.empty()) return;
  points_.insert(points_.end(), vertices.begin(), vertices.end());
  contour_ends_.push_back(points_.size());
}

// Builds the edge table: every non-horizontal edge that covers at least one scan line of the
// clip, its x at its first scan line, sorted by that line.
void PolygonFiller::prepare(const LatticeRect& clip) {
  edges_.clear();
  if (clip.empty()) return;
  std::size_t begin = 0;
  for (std::size_t end : contour_ends_) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 a = points_[i], b = points_[i + 1 < end ? i + 1 : begin];
      if (a.y == b.y) continue;  // horizontal edges never count
      Edge e;
      e.winding = a.y < b.y ? 1 : -1;
      e.lo = a.y < b.y ? a : b;
      e.hi = a.y < b.y ? b : a;
      // Scan lines y with lo.y ≤ y < hi.y: ceil(lo.y) … ceil(hi.y) − 1, cut to the clip rows.
      const double ys = std::max(std::ceil(e.lo.y), static_cast<double>(clip.ymin));
      const double ye = std::min(std::ceil(e.hi.y), static_cast<double>(clip.ymax) + 1);
      if (!(ys < ye)) continue;
      e.y_start = static_cast<int>(ys);
      e.y_end = static_cast<int>(ye);
      e.dxdy = (e.hi.x - e.lo.x) / (e.hi.y - e.lo.y);
      e.x0 = e.lo.x + (ys - e.lo.y) * e.dxdy;
      if (!std::isfinite(e.dxdy) || !std::isfinite(e.x0)) {
        // Δy so small that Δx/Δy overflows: the edge covers one scan line; decide it exactly.
        e.dxdy = 0;
        e.x0 = e.lo.x;
        e.tol0 = INFINITY;
        e.tol_step = 0;
      } else if (e.dxdy == 0) {
        e.tol0 = e.tol_step = 0;  // a vertical edge: x = lo.x exactly on every line
      } else {
        // Error bounds (ε = 2^-53): x0 = lo.x + (ys − lo.y)·m is exact when the edge starts on
        // the scan line (ys = lo.y), else off by a few ulps of its terms; each step x += m adds
        // one rounding of the sum (ε·|x|) and the error of the rounded m (3ε·|m|).  Both are
        // over-estimated by the factor 8.
        const double X = std::max(std::fabs(e.lo.x), std::fabs(e.hi.x)) + 1;
        const double ad = std::fabs(e.dxdy);
        e.tol0 = ys == e.lo.y ? 0 : 8 * kEps * ((ys - e.lo.y) * ad + X);
        e.tol_step = 8 * kEps * (X + ad);
      }
      edges_.push_back(e);
    }
    begin = end;
  }
  std::sort(edges_.begin(), edges_.end(), [](const Edge& p, const Edge& q) { return p.y_start < q.y_start; });
}

template <class Sink, class Observer>
void PolygonFiller::scan(FillRule rule, const LatticeRect& clip, Sink&& sink, Observer&& observer) {
  prepare(clip);
  if (edges_.empty()) return;
  // The active list lives in a buffer that only grows (no allocation per polygon); it is
  // addressed through locals so that the pixel writes of the sink, which the compiler must
  // assume may alias members, do not force the loop bounds to be reloaded.
  if (active_.size() < edges_.size()) active_.resize(edges_.size());
  Active* const act = active_.data();
  const Edge* const et = edges_.data();
  const std::size_t ne = edges_.size();
  std::size_t na = 0, next = 0;
  // Crossings are clamped to [xmin, xmax + 1]: order and parity are kept, and the spans come
  // out already cut to the clip's columns.
  const double cx_lo = clip.xmin, cx_hi = static_cast<double>(clip.xmax) + 1;
  const bool even_odd = rule == FillRule::EvenOdd;
  int y = et[0].y_start;
  while (next < ne || na > 0) {
    if (na == 0) y = et[next].y_start;  // skip empty rows between contours
    // Move the edges that start on this line from the edge table to the active list.
    for (; next < ne && et[next].y_start == y; ++next) {
      const Edge& e = et[next];
      act[na++] = {e.x0, e.dxdy, e.tol0, e.tol_step, e.y_end, 0, e.winding, static_cast<int>(next)};
    }

    // Classify every crossing: ceil(x) from the incremental x when it is farther than the error
    // bound from an integer, otherwise from the exact orientation test.
    for (std::size_t i = 0; i < na; ++i) {
      Active& a = act[i];
      double c;
      if (a.x <= cx_lo - 1) {
        c = cx_lo;
      } else if (a.x >= cx_hi) {
        c = cx_hi;
      } else {
        c = std::ceil(a.x);
        // ceil is certain when the whole interval [x − tol, x + tol] lies in (c − 1, c].
        if (a.x - a.tol <= c - 1 || a.x + a.tol > c || !std::isfinite(c)) {
          const Edge& e = et[a.edge];
          c = exact_ceil(e.lo, e.hi, static_cast<double>(y), c);
        }
        c = std::clamp(c, cx_lo, cx_hi);
      }
      a.cx = static_cast<int>(c);
    }
    // Insertion sort by cx: the list is nearly sorted from the previous line (and usually holds
    // two edges).  Its cost is the number of edge pairs that swapped order since the last line,
    // which many crossing edges (a wide stroke of a long zigzag: thousands of pieces on one
    // row) make quadratic; past a budget of moves proportional to the list, the rest of the
    // list is sorted with std::sort instead, so a line costs O(n log n) at worst.
    std::size_t moves = 0;
    const std::size_t budget = 4 * na + 64;
    for (std::size_t i = 1; i < na; ++i) {
      if (act[i - 1].cx <= act[i].cx) continue;
      if (moves > budget) {
        std::sort(act, act + na, [](const Active& p, const Active& q) { return p.cx < q.cx; });
        sort_work_ += na * static_cast<std::size_t>(std::bit_width(na));
        break;
      }
      const Active t = act[i];
      std::size_t j = i;
      do {
        act[j] = act[j - 1];
        --j;
        ++moves;
      } while (j > 0 && act[j - 1].cx > t.cx);
      act[j] = t;
    }
    sort_work_ += std::min(moves, budget + 1);
    observer(y, static_cast<const Active*>(act), na);
    // Pixels x_a ≤ x < x_b between paired crossings are inside.
    if (even_odd) {
      for (std::size_t i = 0; i + 1 < na; i += 2) {
        const int a = act[i].cx, b = act[i + 1].cx;
        if (a < b) sink(y, a, b - 1);
      }
    } else {
      int w = 0, start = 0;
      for (std::size_t i = 0; i < na; ++i) {
        const int before = w, cx = act[i].cx;
        w += act[i].winding;
        if (before == 0) start = cx;
        else if (w == 0 && start < cx) sink(y, start, cx - 1);
      }
    }
    // Next scan line: drop the edges that end, step x on the others.
    ++y;
    std::size_t k = 0;
    for (std::size_t i = 0; i < na; ++i) {
      Active& a = act[i];
      if (a.y_end <= y) continue;
      a.x += a.dxdy;  // the incremental step x(y + 1) = x(y) + Δx/Δy
      a.tol += a.tol_step;
      if (k != i) act[k] = a;
      ++k;
    }
    na = k;
  }
}

const std::vector<Span>& PolygonFiller::spans(FillRule rule, const LatticeRect& clip, std::size_t max_pixels) {
  spans_.clear();
  std::size_t count = 0;
  scan(
      rule, clip,
      [&](int y, int a, int b) {
        count += static_cast<std::size_t>(b - a + 1);
        if (count > max_pixels) fail("the filled polygon has more than " + std::to_string(max_pixels) + " pixels");
        // Spans of one row arrive left to right; touching ones (a shared crossing) are merged.
        if (!spans_.empty() && spans_.back().y == y && spans_.back().x_last + 1 >= a) {
          spans_.back().x_last = std::max<std::int64_t>(spans_.back().x_last, b);
          return;
        }
        spans_.push_back({y, a, b});
      },
      NoObserver{});
  return spans_;
}

const std::vector<Span>& PolygonFiller::spans(FillRule rule, const LatticeRect& clip, std::size_t max_pixels,
                                              PolygonFillTrace& trace) {
  trace.rule = rule;
  trace.edges.clear();
  trace.entries.clear();
  trace.edge_count = trace.entry_count = 0;
  auto keep = [&](const FillTraceEntry& e) {
    if (trace.entry_count++ < trace.limit) trace.entries.push_back(e);
  };
  spans_.clear();
  std::size_t count = 0;
  auto on_line = [&](int y, const Active* act, std::size_t na) {
    int after = 0;
    for (std::size_t i = 0; i < na; ++i) {
      const Active& a = act[i];
      after = rule == FillRule::EvenOdd ? after + 1 : after + a.winding;
      FillTraceEntry e;
      e.y = y;
      e.edge = a.edge;
      e.x = a.x;
      e.pixel = a.cx;
      e.winding = a.winding;
      e.after = after;
      e.leaves = a.y_end <= y + 1;
      e.next_x = e.leaves ? 0 : a.x + a.dxdy;  // the step the scan applies next
      keep(e);
    }
  };
  scan(
      rule, clip,
      [&](int y, int a, int b) {
        count += static_cast<std::size_t>(b - a + 1);
        if (count > max_pixels) fail("the filled polygon has more than " + std::to_string(max_pixels) + " pixels");
        FillTraceEntry e;
        e.y = y;
        e.span = true;
        e.first = a;
        e.last = b;
        keep(e);
        if (!spans_.empty() && spans_.back().y == y && spans_.back().x_last + 1 >= a) {
          spans_.back().x_last = std::max<std::int64_t>(spans_.back().x_last, b);
          return;
        }
        spans_.push_back({y, a, b});
      },
      on_line);
  // The edge table the scan used (prepare() keeps it).
  trace.edge_count = edges_.size();
  for (std::size_t i = 0; i < edges_.size() && i < trace.limit; ++i) {
    const Edge& e = edges_[i];
    trace.edges.push_back({e.lo.y, e.hi.y, e.lo.x, e.dxdy, e.winding, e.y_start, e.y_end - 1, e.x0});
  }
  return spans_;
}

std::size_t PolygonFiller::pixel_count() const {
  std::size_t n = 0;
  for (const Span& s : spans_) n += static_cast<std::size_t>(s.x_last - s.x_first + 1);
  return n;
}

void PolygonFiller::fill(Canvas& canvas, Rgba8 color, FillRule rule) {
  scan(rule, canvas.scissor(), [&](int y, int a, int b) { canvas.fill_span_unchecked(y, a, b, color); },
       NoObserver{});
}

void PolygonFiller::fill(Canvas& canvas, const Pattern& pattern, FillRule rule) {
  scan(rule, canvas.scissor(), [&](int y, int a, int b) { pattern_span(canvas, pattern, y, a, b); }, NoObserver{});
}

namespace {

// The lattice rectangle fill_polygon_spans fills in: the vertices' bounding box and a margin
// (after the contract's input checks).
LatticeRect checked_polygon_box(std::span<const Vec2> vertices) {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const Vec2& v : vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) fail("fill polygon: vertices must be finite numbers");
    xmin = std::min(xmin, v.x);
    xmax = std::max(xmax, v.x);
    ymin = std::min(ymin, v.y);
    ymax = std::max(ymax, v.y);
  }
  const double lim = static_cast<double>(kMaxCoordinate);
  if (xmin < -lim || xmax > lim || ymin < -lim || ymax > lim)
    fail("fill polygon: coordinates must be at most 1e6 in magnitude");
  return {static_cast<int>(std::floor(xmin)) - 1, static_cast<int>(std::floor(ymin)) - 1,
          static_cast<int>(std::ceil(xmax)) + 1, static_cast<int>(std::ceil(ymax)) + 1};
}

}  // namespace

std::vector<Span> fill_polygon_spans(std::span<const Vec2> vertices, FillRule rule, std::size_t max_pixels) {
  if (vertices.empty()) return {};
  const LatticeRect box = checked_polygon_box(vertices);
  PolygonFiller f;
  f.add_contour(vertices);
  return f.spans(rule, box, max_pixels);
}

std::vector<Span> fill_polygon_spans_traced(std::span<const Vec2> vertices, FillRule rule, PolygonFillTrace& trace,
                                            std::size_t max_pixels) {
  trace.rule = rule;
  trace.edges.clear();
  trace.entries.clear();
  trace.edge_count = trace.entry_count = 0;
  if (vertices.empty()) return {};
  const LatticeRect box = checked_polygon_box(vertices);
  PolygonFiller f;
  f.add_contour(vertices);
  return f.spans(rule, box, max_pixels, trace);
}

}  // namespace softgfx
