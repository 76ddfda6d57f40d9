#include <softgfx/raster2d/flood_fill.h>

#include <algorithm>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// A row range still to scan.  Invariant: on row y − dy the pixels xl..xr are known not to be
// inside (they are filled, or are the ends of a maximal run), and every pixel of row y in xl..xr
// touches a filled pixel of row y − dy under the connectivity.
struct Entry {
  int y, xl, xr, dy;
};

// The span fill.  inside(x, y): whether the pixel belongs to the region and is not yet filled;
// fill_run(y, a, b) must make inside false for those pixels.
template <class Inside, class FillRun>
FloodResult span_fill(int w, int h, int sx, int sy, Connectivity conn, Inside inside, FillRun fill_run,
                      FloodTrace* trace) {
  FloodResult r;
  if (trace) {
    trace->steps.clear();
    trace->count = 0;
  }
  if (!inside(sx, sy)) return r;
  const int e = conn == Connectivity::Eight ? 1 : 0;
  std::vector<Entry> stack;
  stack.reserve(256);
  // The trace keeps its first `limit` steps and counts the rest.
  auto note = [&](std::string_view action, int y, int xl, int xr, int dy) {
    if (trace && trace->count++ < trace->limit) trace->steps.push_back({action, y, xl, xr, dy, stack.size()});
  };
  auto push = [&](Entry en) {
    stack.push_back(en);
    note("push", en.y, en.xl, en.xr, en.dy);
  };
  // The seed's own run, then both neighbouring rows.
  int a = sx, b = sx;
  while (a > 0 && inside(a - 1, sy)) --a;
  while (b + 1 < w && inside(b + 1, sy)) ++b;
  fill_run(sy, a, b);
  note("fill", sy, a, b, 0);
  r.pixels += static_cast<std::size_t>(b - a + 1);
  ++r.runs;
  push({sy + 1, a - e, b + e, 1});
  push({sy - 1, a - e, b + e, -1});
  while (!stack.empty()) {
    const Entry en = stack.back();
    stack.pop_back();
    const bool outside = en.y < 0 || en.y >= h;
    note(outside ? "skip" : "pop", en.y, en.xl, en.xr, en.dy);
    if (outside) continue;
    const int xl = std::max(en.xl, 0), xr = std::min(en.xr, w - 1);
    int x = xl;
    while (x <= xr) {
      if (!inside(x, en.y)) {
        ++x;
        continue;
      }
      // A run that starts at the range's left end may extend further left; a later one cannot
      // (its left neighbour was just found outside).
      a = x;
      if (x == xl)
        while (a > 0 && inside(a - 1, en.y)) --a;
      b = x;
      while (b + 1 < w && inside(b + 1, en.y)) ++b;
      fill_run(en.y, a, b);
      note("fill", en.y, a, b, 0);
      r.pixels += static_cast<std::size_t>(b - a + 1);
      ++r.runs;
      // Onward in the same direction, and back toward the row we came from only where the run
      // sticks out beyond the range already known there.
      push({en.y + en.dy, a - e, b + e, en.dy});
      if (a - e < en.xl) push({en.y - en.dy, a - e, en.xl - 1, -en.dy});
      if (b + e > en.xr) push({en.y - en.dy, en.xr + 1, b + e, -en.dy});
      x = b + 2;  // b + 1 is outside
    }
  }
  return r;
}

void check_seed(const PixelGrid& g, int x, int y) {
  if (x < 0 || y < 0 || x >= g.width || y >= g.height)
    fail("flood fill: seed " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
         std::to_string(g.width) + "x" + std::to_string(g.height) + " image");
}

}  // namespace

FloodResult seed_fill(PixelGrid g, int x, int y, Rgba8 fill, Connectivity conn, FloodTrace* trace) {
  check_seed(g, x, y);
  const Rgba8 old = g.row(y)[x];
  if (old == fill) {
    if (trace) *trace = FloodTrace{trace->limit, {}, 0};
    return {};
  }
  return span_fill(
      g.width, g.height, x, y, conn, [&](int i, int j) { return g.row(j)[i] == old; },
      [&](int j, int a, int b) { std::fill(g.row(j) + a, g.row(j) + b + 1, fill); }, trace);
}

FloodResult boundary_fill(PixelGrid g, int x, int y, Rgba8 boundary, Rgba8 fill, Connectivity conn,
                          FloodTrace* trace) {
  check_seed(g, x, y);
  return span_fill(
      g.width, g.height, x, y, conn,
      [&](int i, int j) {
        const Rgba8 c = g.row(j)[i];
        return c != boundary && c != fill;
      },
      [&](int j, int a, int b) { std::fill(g.row(j) + a, g.row(j) + b + 1, fill); }, trace);
}

std::vector<Span> seed_region(const PixelGrid& g, int x, int y, Connectivity conn, FloodTrace* trace) {
  check_seed(g, x, y);
  const Rgba8 old = g.row(y)[x];
  const std::size_t w = static_cast<std::size_t>(g.width);
  std::vector<unsigned char> visited(w * static_cast<std::size_t>(g.height), 0);
  std::vector<Span> spans;
  span_fill(
      g.width, g.height, x, y, conn,
      [&](int i, int j) {
        return !visited[static_cast<std::size_t>(j) * w + static_cast<std::size_t>(i)] && g.row(j)[i] == old;
      },
      [&](int j, int a, int b) {
        unsigned char* v = visited.data() + static_cast<std::size_t>(j) * w;
        std::fill(v + a, v + b + 1, 1);
        spans.push_back({j, a, b});
      },
      trace);
  std::sort(spans.begin(), spans.end(),
            [](const Span& p, const Span& q) { return p.y != q.y ? p.y < q.y : p.x_first < q.x_first; });
  return spans;
}

FloodResult seed_fill_pattern(Canvas& canvas, int x, int y, const Pattern& pattern, Connectivity conn,
                              FloodTrace* trace) {
  const std::vector<Span> region = seed_region(PixelGrid::of(canvas), x, y, conn, trace);
  FloodResult r;
  for (const Span& s : region) {
    pattern_span(canvas, pattern, s.y, s.x_first, s.x_last);
    r.pixels += static_cast<std::size_t>(s.x_last - s.x_first + 1);
    ++r.runs;
  }
  return r;
}

TraceTable flood_trace_table(const FloodTrace& trace, int flip_height) {
  TraceTable t;
  t.algorithm = "span flood fill";
  const bool flip = flip_height > 0;
  t.columns = {{"step", "1, 2, ...: the visiting order"},
               {"action", "fill (a maximal run), push (a range of a neighbouring row to scan), pop (taken from "
                          "the stack to scan), skip (popped, its row outside the image)"},
               {"y", flip ? "the row (image row, 0 at the top)" : "the grid row"},
               {"x_first", "the run's or range's first column"},
               {"x_last", "its last column"},
               {"dy", flip ? "push/pop: the direction the scan goes on in (+1: down the image)"
                           : "push/pop: the direction the scan goes on in (+1: rows increasing)", true},
               {"stack", "ranges on the stack after this step"}};
  long long n = 0;
  for (const FloodTraceStep& s : trace.steps) {
    const bool ranged = s.action == "push" || s.action == "pop" || s.action == "skip";
    const int row = flip ? flip_height - 1 - s.row : s.row;
    const int dy = flip ? -s.dy : s.dy;
    t.rows.push_back({++n, std::string(s.action), static_cast<long long>(row), static_cast<long long>(s.x_first),
                      static_cast<long long>(s.x_last),
                      ranged ? TraceValue(static_cast<long long>(dy)) : TraceValue(TraceNone{}),
                      static_cast<long long>(s.stack)});
  }
  return t;
}

}  // namespace softgfx
