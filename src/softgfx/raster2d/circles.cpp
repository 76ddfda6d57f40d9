// Explicit, polygonal and midpoint circles (see circles.h).
#include <softgfx/raster2d/circles.h>

#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/math/portable_trig.h>
#include <softgfx/raster2d/limits.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The midpoint walk over the second octant (x from 0 up, y from R down, while y > x), relative
// to the centre.  visit(x, y) for every point including the start (0, R); step(x, y, h, se)
// before each move from (x, y) with the tested h and the choice.
template <class Visit, class Step>
inline void midpoint_octant(int r, Visit&& visit, Step&& step) {
  int x = 0, y = r;
  long long h = 1 - static_cast<long long>(r);  // h = d − ¼, d_start = F(1, R − ½) = 5/4 − R
  visit(x, y);
  while (y > x) {
    const bool se = h >= 0;  // d < 0 ⇔ h < −¼ ⇔ h < 0 for integer h: midpoint inside → E
    step(x, y, h, se);
    if (se) {
      h += 2 * (static_cast<long long>(x) - y) + 5;
      --y;
    } else {
      h += 2 * static_cast<long long>(x) + 3;
    }
    ++x;
    visit(x, y);
  }
}

void check_circle(Pixel c, int r) {
  check_coordinate(c.x, "circle centre x");
  check_coordinate(c.y, "circle centre y");
  check_radius(r, "circle radius");
}

void check_canvas_circle(Pixel c, int r) {
  constexpr int kLimit = 100'000'000;
  if (std::abs(c.x) > kLimit || std::abs(c.y) > kLimit || r < 0 || r > kLimit)
    fail("circle (" + std::to_string(c.x) + "," + std::to_string(c.y) + ") radius " + std::to_string(r) +
         " is out of the canvas routines' range (1e8)");
}

// Round to nearest of √n for an integer n ≥ 0, exactly: with k = ⌊√n⌋, √n ≥ k + ½ ⇔ n > k² + k.
long long round_sqrt(long long n) {
  auto k = static_cast<long long>(std::sqrt(static_cast<double>(n)));
  while (k * k > n) --k;
  while ((k + 1) * (k + 1) <= n) ++k;
  return n > k * k + k ? k + 1 : k;
}

// The explicit form over the first quadrant: visit(x, y, R² − x²) with y = round(√(R² − x²)) for
// x = 0..R (y is 0 only at x = R).
template <class Visit>
inline void explicit_quadrant(int r, Visit&& visit) {
  const long long r2 = static_cast<long long>(r) * r;
  for (int x = 0; x <= r; ++x) {
    const long long n = r2 - static_cast<long long>(x) * x;
    visit(x, static_cast<int>(round_sqrt(n)), n);
  }
}

}  // namespace

PixelList midpoint_circle(Pixel c, int r, DecisionTrace* trace) {
  check_circle(c, r);
  PixelList out;
  out.reserve(8 * (static_cast<std::size_t>(r) * 3 / 4 + 2));
  // The images of the octant points are distinct by construction, so the set needs no search:
  // on x = 0 the 8 images are 4 (or 1 for R = 0); the walk's last point has y = x (4 images) or
  // y = x − 1, reached by SE from (x − 1, x), whose image (x, x − 1) it is (nothing new).
  midpoint_octant(
      r,
      [&](int x, int y) {
        if (y < x) return;
        if (y == 0) {
          out.push_back(c);
          return;
        }
        if (x == 0) {
          out.push_back({c.x, c.y + y});
          out.push_back({c.x, c.y - y});
          out.push_back({c.x + y, c.y});
          out.push_back({c.x - y, c.y});
          return;
        }
        // (±x, ±y), then (±y, ±x) unless they are the same points (on the diagonal).
        out.push_back({c.x + x, c.y + y});
        out.push_back({c.x - x, c.y + y});
        out.push_back({c.x + x, c.y - y});
        out.push_back({c.x - x, c.y - y});
        if (x == y) return;
        out.push_back({c.x + y, c.y + x});
        out.push_back({c.x - y, c.y + x});
        out.push_back({c.x + y, c.y - x});
        out.push_back({c.x - y, c.y - x});
      },
      [&](int x, int y, long long h, bool se) {
        if (trace)
          trace->push_back({c.x + x + 1, c.y + (se ? y - 1 : y), static_cast<double>(h), 0,
                            se ? "SE" : "E", se ? "SE" : "E", 0, true});
      });
  return out;
}

PixelList explicit_circle(Pixel c, int r, DecisionTrace* trace) {
  check_circle(c, r);
  PixelList out;
  out.reserve(4 * (static_cast<std::size_t>(r) + 1));
  int prev_y = r;
  explicit_quadrant(r, [&](int x, int y, long long n) {
    // One point per column, so the 4 images are distinct except on the axes.
    out.push_back({c.x + x, c.y + y});
    if (y != 0) out.push_back({c.x + x, c.y - y});
    if (x != 0) {
      out.push_back({c.x - x, c.y + y});
      if (y != 0) out.push_back({c.x - x, c.y - y});
    }
    if (trace) {
      // The move from the previous column's point: E (same row), SE (one row down), or a gap
      // (the steep part, where the curve drops more than one row per column and leaves holes).
      const int drop = prev_y - y;
      const std::string_view step = x == 0 ? "start" : drop == 0 ? "E" : drop == 1 ? "SE" : "gap";
      trace->push_back({c.x + x, c.y + y, std::sqrt(static_cast<double>(n)), 0, step,
                        x == 0 || drop > 1 ? "" : step, 0, true});
    }
    prev_y = y;
  });
  return out;
}

PixelList circle_polygon_vertices(Pixel c, int r, int segments) {
  check_circle(c, r);
  if (segments < 3 || segments > kMaxCircleSegments)
    fail_field("segments", std::to_string(segments) + " is out of range (3..100000)");
  PixelList v;
  v.reserve(static_cast<std::size_t>(segments));
  for (int k = 0; k < segments; ++k) {
    const double t = 2.0 * std::numbers::pi * k / segments;
    v.push_back({static_cast<int>(std::round(c.x + r * portable_cos(t))),
                 static_cast<int>(std::round(c.y + r * portable_sin(t)))});
  }
  return v;
}

PixelList polygon_circle(Pixel c, int r, int segments, DecisionTrace* trace) {
  const PixelList v = circle_polygon_vertices(c, r, segments);
  PixelList raw;
  for (int k = 0; k < segments; ++k) {
    const PixelList edge = bresenham_line(v[k], v[(k + 1) % segments]);
    raw.insert(raw.end(), edge.begin(), edge.end());
    if (trace)
      trace->push_back({v[k].x, v[k].y, 360.0 * k / segments, 0, "vertex", "", 0, true});
  }
  return unique_in_order(raw);
}

void draw_midpoint_circle(Canvas& canvas, Pixel c, int r, Rgba8 color) {
  check_canvas_circle(c, r);
  const LatticeRect& clip = canvas.scissor();
  const LatticeRect box = lattice_rect({c.x - r, c.y - r}, {c.x + r, c.y + r});
  if (clip.intersect(box).empty()) return;
  auto no_step = [](int, int, long long, bool) {};
  if (clip.contains(box.xmin, box.ymin) && clip.contains(box.xmax, box.ymax)) {
    // Wholly inside: midpoint_octant's walk with the 8 images written through four row pointers
    // kept beside it, o ± y·s (the rows of (±x, ±y)) and o ± x·s (those of (±y, ±x)), so a step
    // is a few additions and each image one store, without tests.
    Rgba8* const o = canvas.pixel_ptr(c.x, c.y);
    const std::ptrdiff_t s = canvas.stride();
    Rgba8 *up_y = o + r * s, *down_y = o - r * s, *up_x = o, *down_x = o;
    std::ptrdiff_t x = 0, y = r;
    long long h = 1 - static_cast<long long>(r);  // as in midpoint_octant
    for (;;) {
      up_y[x] = color;
      up_y[-x] = color;
      down_y[x] = color;
      down_y[-x] = color;
      up_x[y] = color;
      up_x[-y] = color;
      down_x[y] = color;
      down_x[-y] = color;
      if (!(y > x)) break;
      if (h >= 0) {
        h += 2 * (x - y) + 5;
        --y;
        up_y -= s;
        down_y += s;
      } else {
        h += 2 * x + 3;
      }
      ++x;
      up_x += s;
      down_x -= s;
    }
    return;
  }
  midpoint_octant(
      r,
      [&](int x, int y) {
        canvas.plot(c.x + x, c.y + y, color);
        canvas.plot(c.x - x, c.y + y, color);
        canvas.plot(c.x + x, c.y - y, color);
        canvas.plot(c.x - x, c.y - y, color);
        canvas.plot(c.x + y, c.y + x, color);
        canvas.plot(c.x - y, c.y + x, color);
        canvas.plot(c.x + y, c.y - x, color);
        canvas.plot(c.x - y, c.y - x, color);
      },
      no_step);
}

void draw_explicit_circle(Canvas& canvas, Pixel c, int r, Rgba8 color) {
  check_canvas_circle(c, r);
  explicit_quadrant(r, [&](int x, int y, long long) {
    canvas.plot(c.x + x, c.y + y, color);
    canvas.plot(c.x - x, c.y + y, color);
    canvas.plot(c.x + x, c.y - y, color);
    canvas.plot(c.x - x, c.y - y, color);
  });
}

void draw_polygon_circle(Canvas& canvas, Pixel c, int r, int segments, Rgba8 color) {
  const PixelList v = circle_polygon_vertices(c, r, segments);
  for (std::size_t k = 0; k < v.size(); ++k) draw_bresenham_line(canvas, v[k], v[(k + 1) % v.size()], color);
}

void fill_midpoint_circle(Canvas& canvas, Pixel c, int r, Rgba8 color) {
  check_canvas_circle(c, r);
  const LatticeRect& clip = canvas.scissor();
  const LatticeRect box = lattice_rect({c.x - r, c.y - r}, {c.x + r, c.y + r});
  if (clip.intersect(box).empty()) return;
  const bool inside = clip.contains(box.xmin, box.ymin) && clip.contains(box.xmax, box.ymax);
  // Rows yc ± dy, columns xc − hw .. xc + hw (the row yc once).
  auto rows = [&](int dy, int hw) {
    if (inside) {
      canvas.fill_span_unchecked(c.y + dy, c.x - hw, c.x + hw, color);
      if (dy != 0) canvas.fill_span_unchecked(c.y - dy, c.x - hw, c.x + hw, color);
    } else {
      canvas.fill_span(c.y + dy, c.x - hw, c.x + hw, color);
      if (dy != 0) canvas.fill_span(c.y - dy, c.x - hw, c.x + hw, color);
    }
  };
  // A row's outermost outline pixel is either the image (y, x) of the octant point with x equal
  // to the row (rows 0..x_last: half-width y), or the last octant point on that row before an
  // SE step lowers y (rows above: half-width x).  Emitting both families covers every row with
  // its widest span; the one or two rows where they meet are written twice, harmlessly.
  int last_x = 0, last_y = r;
  midpoint_octant(
      r,
      [&](int x, int y) {
        rows(x, y);
        last_x = x;
        last_y = y;
      },
      [&](int x, int y, long long, bool se) {
        if (se) rows(y, x);
      });
  rows(last_y, last_x);
}

}  // namespace softgfx
