// Two-region midpoint ellipse (see ellipses.h).
#include <softgfx/raster2d/ellipses.h>

#include <string>

#include <softgfx/raster2d/limits.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The first-quadrant walk relative to the centre, for A, B > 0.  visit(x, y) for every point,
// starting with (0, B); step(x, y, d4, region, choice) before each move from (x, y), with the
// tested decision variable scaled by 4 (so A²/4 and the ½ offsets stay integral).
enum class Move { E, SE, S, Finish };

template <class Visit, class Step>
inline void midpoint_quadrant(long long a, long long b, Visit&& visit, Step&& step) {
  const long long a2 = a * a, b2 = b * b;  // ≤ 2^30 each: every product below fits 64 bits
  long long x = 0, y = b;
  visit(x, y);
  // Region 1: 4·d1 = 4B² − 4A²B + A²; E adds 4B²(2x + 3), SE adds 4B²(2x + 3) + 4A²(2 − 2y).
  long long d = 4 * b2 - 4 * a2 * b + a2;
  // While A²(y − ½) > B²(x + 1), i.e. A²(2y − 1) > 2B²(x + 1): the gradient's y part dominates.
  while (a2 * (2 * y - 1) > 2 * b2 * (x + 1)) {
    const bool se = d >= 0;
    step(x, y, d, 1, se ? Move::SE : Move::E);
    d += 4 * b2 * (2 * x + 3);
    if (se) {
      d += 4 * a2 * (2 - 2 * y);
      --y;
    }
    ++x;
    visit(x, y);
  }
  // Region 2: 4·d2 = B²(2x + 1)² + 4A²(y − 1)² − 4A²B² (summed so no partial sum leaves 64
  // bits); S adds 4A²(3 − 2y), SE adds 4B²(2x + 2) + 4A²(3 − 2y).
  d = b2 * (2 * x + 1) * (2 * x + 1) - 4 * a2 * b2 + 4 * a2 * (y - 1) * (y - 1);
  while (y > 0) {
    const bool se = d < 0;  // d2 < 0: the midpoint is inside, move out to x + 1; ties S
    step(x, y, d, 2, se ? Move::SE : Move::S);
    d += 4 * a2 * (3 - 2 * y);
    if (se) {
      d += 4 * b2 * (2 * x + 2);
      ++x;
    }
    --y;
    visit(x, y);
  }
  // A flat ellipse leaves region 2 at y = 0 short of x = A: finish along the axis.
  while (x < a) {
    step(x, y, 0, 2, Move::Finish);
    ++x;
    visit(x, y);
  }
}

void check_ellipse(Pixel c, int a, int b) {
  check_coordinate(c.x, "ellipse centre x");
  check_coordinate(c.y, "ellipse centre y");
  check_semi_axis(a, "ellipse semi-axis A");
  check_semi_axis(b, "ellipse semi-axis B");
}

// Calls visit(x, y) for every first-quadrant point, degenerate ellipses included (A or B = 0:
// the half-segment along the other axis).
template <class Visit, class Step>
inline void quadrant_points(int a, int b, Visit&& visit, Step&& step) {
  if (a == 0 || b == 0) {
    if (a == 0)
      for (int y = 0; y <= b; ++y) visit(0LL, static_cast<long long>(y));
    else
      for (int x = 0; x <= a; ++x) visit(static_cast<long long>(x), 0LL);
    return;
  }
  midpoint_quadrant(a, b, visit, step);
}

std::string_view step_name(Move m) {
  switch (m) {
    case Move::E: return "E";
    case Move::SE: return "SE";
    case Move::S: return "S";
    case Move::Finish: return "E";
  }
  return "";
}

}  // namespace

PixelList midpoint_ellipse(Pixel c, int a, int b, DecisionTrace* trace) {
  check_ellipse(c, a, b);
  PixelList out;
  out.reserve(4 * (static_cast<std::size_t>(a) + static_cast<std::size_t>(b) + 2));
  // Every move reaches a new first-quadrant point, so the 4 images are distinct except on the
  // axes: no search is needed for the set.
  quadrant_points(
      a, b,
      [&](long long x, long long y) {
        const int px = static_cast<int>(x), py = static_cast<int>(y);
        out.push_back({c.x + px, c.y + py});
        if (py != 0) out.push_back({c.x + px, c.y - py});
        if (px != 0) {
          out.push_back({c.x - px, c.y + py});
          if (py != 0) out.push_back({c.x - px, c.y - py});
        }
      },
      [&](long long x, long long y, long long d4, int region, Move m) {
        if (!trace) return;
        const long long nx = (m == Move::S) ? x : x + 1;
        const long long ny = (m == Move::SE || m == Move::S) ? y - 1 : y;
        trace->push_back({c.x + static_cast<int>(nx), c.y + static_cast<int>(ny),
                          static_cast<double>(d4) / 4.0, 0, step_name(m), step_name(m), region,
                          m != Move::Finish});
      });
  return out;
}

void draw_midpoint_ellipse(Canvas& canvas, Pixel c, int a, int b, Rgba8 color) {
  check_ellipse(c, a, b);
  const LatticeRect& clip = canvas.scissor();
  const LatticeRect box = lattice_rect({c.x - a, c.y - b}, {c.x + a, c.y + b});
  if (clip.intersect(box).empty()) return;
  auto no_step = [](long long, long long, long long, int, Move) {};
  if (clip.contains(box.xmin, box.ymin) && clip.contains(box.xmax, box.ymax)) {
    Rgba8* o = canvas.pixel_ptr(c.x, c.y);
    const std::ptrdiff_t s = canvas.stride();
    quadrant_points(
        a, b,
        [&](long long x, long long y) {
          const std::ptrdiff_t ys = y * s;
          o[x + ys] = color;
          o[-x + ys] = color;
          o[x - ys] = color;
          o[-x - ys] = color;
        },
        no_step);
    return;
  }
  quadrant_points(
      a, b,
      [&](long long x, long long y) {
        const int px = static_cast<int>(x), py = static_cast<int>(y);
        canvas.plot(c.x + px, c.y + py, color);
        canvas.plot(c.x - px, c.y + py, color);
        canvas.plot(c.x + px, c.y - py, color);
        canvas.plot(c.x - px, c.y - py, color);
      },
      no_step);
}

void fill_midpoint_ellipse(Canvas& canvas, Pixel c, int a, int b, Rgba8 color) {
  check_ellipse(c, a, b);
  const LatticeRect& clip = canvas.scissor();
  const LatticeRect box = lattice_rect({c.x - a, c.y - b}, {c.x + a, c.y + b});
  if (clip.intersect(box).empty()) return;
  auto rows = [&](long long dy, long long hw) {
    const int y = static_cast<int>(dy), w = static_cast<int>(hw);
    canvas.fill_span(c.y + y, c.x - w, c.x + w, color);
    if (y != 0) canvas.fill_span(c.y - y, c.x - w, c.x + w, color);
  };
  // The walk's x never decreases, so a row's widest point is its last one: emit a row when the
  // walk leaves it (and the final row at the end).
  bool started = false;
  long long row_y = 0, row_x = 0;
  quadrant_points(
      a, b,
      [&](long long x, long long y) {
        if (started && y != row_y) rows(row_y, row_x);
        started = true;
        row_y = y;
        row_x = x;
      },
      [](long long, long long, long long, int, Move) {});
  rows(row_y, row_x);
}

}  // namespace softgfx
