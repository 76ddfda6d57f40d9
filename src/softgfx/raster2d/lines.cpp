// DDA and Bresenham line scan conversion (see lines.h).  Every routine reduces the line to
// octant 0 of the walk from P0: (major, minor) = (dx, dy) or (dy, dx) with step signs, so one
// decision sequence serves all eight octants and the tie rule is the same everywhere.
#include <softgfx/raster2d/lines.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The line in the frame of its walk: major axis (x when dx ≥ dy), its length, the minor
// extent, and the signs of a step along each.
struct Walk {
  bool x_major = true;
  long long major = 0, minor = 0;
  int s_major = 1, s_minor = 1;
  int maj0 = 0, min0 = 0;  // p0 in (major, minor) coordinates

  explicit Walk(Pixel p0, Pixel p1) {
    const long long dx = std::llabs(static_cast<long long>(p1.x) - p0.x);
    const long long dy = std::llabs(static_cast<long long>(p1.y) - p0.y);
    const int sx = p1.x < p0.x ? -1 : 1;
    const int sy = p1.y < p0.y ? -1 : 1;
    x_major = dx >= dy;
    major = x_major ? dx : dy;
    minor = x_major ? dy : dx;
    s_major = x_major ? sx : sy;
    s_minor = x_major ? sy : sx;
    maj0 = x_major ? p0.x : p0.y;
    min0 = x_major ? p0.y : p0.x;
  }
  Pixel pixel(long long i, long long v) const {
    const int a = static_cast<int>(maj0 + s_major * i);
    const int b = static_cast<int>(min0 + s_minor * v);
    return x_major ? Pixel{a, b} : Pixel{b, a};
  }
  // Compass names of a major-only step and of a major+minor step.
  std::string_view move_major() const {
    if (x_major) return s_major > 0 ? "E" : "W";
    return s_major > 0 ? "N" : "S";
  }
  std::string_view move_diagonal() const {
    const bool east = x_major ? s_major > 0 : s_minor > 0;
    const bool north = x_major ? s_minor > 0 : s_major > 0;
    if (north) return east ? "NE" : "NW";
    return east ? "SE" : "SW";
  }
};

void check_endpoints(Pixel p0, Pixel p1) {
  for (const Pixel p : {p0, p1})
    if (std::abs(p.x) > kMaxLineCoordinate || std::abs(p.y) > kMaxLineCoordinate)
      fail("line endpoint (" + std::to_string(p.x) + "," + std::to_string(p.y) +
           ") is out of range (at most 2^29 in magnitude)");
}

long long floor_div(long long a, long long b) {  // b > 0
  long long q = a / b;
  if ((a % b != 0) && (a < 0)) --q;
  return q;
}

// Bresenham's minor offset after i steps: ceil((2·minor·i − major) / (2·major)).
long long minor_offset(const Walk& w, long long i) {
  if (w.major == 0) return 0;
  return -floor_div(-(2 * w.minor * i - w.major), 2 * w.major);
}

// The DDA walk: visit(i, v, y) for every step i = 0..major with the rounded minor offset v
// (signed) and the accumulated minor coordinate y relative to p0.  m = Δminor / Δmajor with the
// sign of the minor step; y_{i+1} = y_i + m.  Kahan's compensated sum keeps the accumulated
// error near one rounding (plain summation drifts by up to n·ε·|y|, enough on long lines to
// round a value near a half the wrong way).
template <class Visit>
void dda_walk(const Walk& w, Visit&& visit) {
  visit(0LL, 0LL, 0.0);
  if (w.major == 0) return;
  const double m = static_cast<double>(w.s_minor) * static_cast<double>(w.minor) / static_cast<double>(w.major);
  double y = 0, comp = 0;
  for (long long i = 1; i <= w.major; ++i) {
    const double add = m - comp;
    const double t = y + add;
    comp = (t - y) - add;
    y = t;
    visit(i, static_cast<long long>(std::floor(y + 0.5)), y);  // round half up
  }
}

}  // namespace

PixelList bresenham_line(Pixel p0, Pixel p1, DecisionTrace* trace) {
  check_endpoints(p0, p1);
  const Walk w(p0, p1);
  PixelList out;
  out.reserve(static_cast<std::size_t>(w.major) + 1);
  if (trace) trace->reserve(trace->size() + static_cast<std::size_t>(w.major));
  // The notes' F(x, y) = 2(a·x + b·y + c) at the midpoint M between E and NE:
  // d_start = 2·dy − dx, i_neg = 2·dy (E), i_pos = 2·(dy − dx) (NE), in octant-0 terms.
  long long d = 2 * w.minor - w.major;
  const long long inc_e = 2 * w.minor;
  const long long inc_ne = 2 * (w.minor - w.major);
  long long v = 0;
  out.push_back(p0);
  for (long long i = 1; i <= w.major; ++i) {
    const long long tested = d;
    const bool ne = d > 0;  // d = 0: M lies on the line, stay (E)
    if (ne) {
      ++v;
      d += inc_ne;
    } else {
      d += inc_e;
    }
    const Pixel p = w.pixel(i, v);
    out.push_back(p);
    if (trace)
      trace->push_back({p.x, p.y, static_cast<double>(tested), 0, ne ? "NE" : "E",
                        ne ? w.move_diagonal() : w.move_major(), 0, true});
  }
  return out;
}

PixelList dda_line(Pixel p0, Pixel p1, DecisionTrace* trace) {
  check_endpoints(p0, p1);
  const Walk w(p0, p1);
  PixelList out;
  out.reserve(static_cast<std::size_t>(w.major) + 1);
  long long prev = 0;
  // The increment the walk adds (the same expression as in dda_walk), for the trace.
  const double m = w.major == 0 ? 0.0
                                : static_cast<double>(w.s_minor) * static_cast<double>(w.minor) /
                                      static_cast<double>(w.major);
  dda_walk(w, [&](long long i, long long v, double y) {
    const Pixel p = w.pixel(i, w.s_minor * v);
    out.push_back(p);
    if (trace && i > 0) {
      const bool moved = v != prev;
      trace->push_back({p.x, p.y, static_cast<double>(w.min0) + y, m, moved ? "NE" : "E",
                        moved ? w.move_diagonal() : w.move_major(), 0, true});
    }
    prev = v;
  });
  return out;
}

DecisionName dda_trace_name(Pixel p0, Pixel p1) {
  return Walk(p0, p1).x_major ? DecisionName::DdaXMajor : DecisionName::DdaYMajor;
}

PixelList line_pixels(LineAlgo algo, Pixel p0, Pixel p1, DecisionTrace* trace) {
  return algo == LineAlgo::Dda ? dda_line(p0, p1, trace) : bresenham_line(p0, p1, trace);
}

Pixel bresenham_pixel_at(Pixel p0, Pixel p1, long long step) {
  const Walk w(p0, p1);
  return w.pixel(step, minor_offset(w, step));
}

std::optional<StepRange> clip_bresenham_steps(Pixel p0, Pixel p1, const LatticeRect& rect) {
  check_endpoints(p0, p1);
  if (rect.empty()) return std::nullopt;
  const Walk w(p0, p1);
  const int maj_min = w.x_major ? rect.xmin : rect.ymin, maj_max = w.x_major ? rect.xmax : rect.ymax;
  const int min_min = w.x_major ? rect.ymin : rect.xmin, min_max = w.x_major ? rect.ymax : rect.xmax;
  // Major axis: maj0 + s·i in [maj_min, maj_max].
  long long lo = 0, hi = w.major;
  if (w.s_major > 0) {
    lo = std::max(lo, static_cast<long long>(maj_min) - w.maj0);
    hi = std::min(hi, static_cast<long long>(maj_max) - w.maj0);
  } else {
    lo = std::max(lo, static_cast<long long>(w.maj0) - maj_max);
    hi = std::min(hi, static_cast<long long>(w.maj0) - maj_min);
  }
  if (lo > hi) return std::nullopt;
  // Minor axis: the offset v_i (non-decreasing in i, 0..minor) must lie in [klo, khi].
  const long long klo = w.s_minor > 0 ? static_cast<long long>(min_min) - w.min0
                                      : static_cast<long long>(w.min0) - min_max;
  const long long khi = w.s_minor > 0 ? static_cast<long long>(min_max) - w.min0
                                      : static_cast<long long>(w.min0) - min_min;
  if (khi < 0 || klo > w.minor || klo > khi) return std::nullopt;
  if (w.minor > 0) {
    // v_i ≥ k  ⇔  2·minor·i > major·(2k − 1)  ⇔  i ≥ floor(major·(2k − 1) / (2·minor)) + 1
    if (klo > 0) lo = std::max(lo, floor_div(w.major * (2 * klo - 1), 2 * w.minor) + 1);
    // v_i ≤ k  ⇔  2·minor·i ≤ major·(2k + 1)  ⇔  i ≤ floor(major·(2k + 1) / (2·minor))
    if (khi < w.minor) hi = std::min(hi, floor_div(w.major * (2 * khi + 1), 2 * w.minor));
  }
  if (lo > hi) return std::nullopt;
  return StepRange{lo, hi};
}

void draw_bresenham_line(Canvas& canvas, Pixel p0, Pixel p1, Rgba8 color, ClipMode mode) {
  check_endpoints(p0, p1);
  const LatticeRect& clip = canvas.scissor();
  if (clip.empty()) return;
  const Walk w(p0, p1);
  const long long inc_e = 2 * w.minor;
  const long long inc_ne = 2 * (w.minor - w.major);

  if (mode == ClipMode::Scissor) {
    long long d = 2 * w.minor - w.major;
    long long v = 0;
    for (long long i = 0;; ++i) {
      const Pixel p = w.pixel(i, v);
      canvas.plot(p.x, p.y, color);
      if (i == w.major) break;
      if (d > 0) {
        ++v;
        d += inc_ne;
      } else {
        d += inc_e;
      }
    }
    return;
  }

  const auto range = clip_bresenham_steps(p0, p1, clip);
  if (!range) return;
  // Restart the walk at step `first` with the state Bresenham would have there.
  const long long i0 = range->first;
  const long long v0 = minor_offset(w, i0);
  long long d = 2 * w.minor * (i0 + 1) - w.major * (2 * v0 + 1);
  const Pixel start = w.pixel(i0, v0);
  // Direct pointer stepping: a major step is ±1 pixel (x-major) or ±stride (y-major); a minor
  // step the other.
  const std::ptrdiff_t stride = canvas.stride();
  const std::ptrdiff_t step_x = p1.x < p0.x ? -1 : 1;
  const std::ptrdiff_t step_y = p1.y < p0.y ? -stride : stride;
  const std::ptrdiff_t step_major = w.x_major ? step_x : step_y;
  const std::ptrdiff_t step_minor = w.x_major ? step_y : step_x;
  Rgba8* p = canvas.pixel_ptr(start.x, start.y);
  long long n = range->last - i0;
  *p = color;
  while (n-- > 0) {
    if (d > 0) {
      p += step_minor;
      d += inc_ne;
    } else {
      d += inc_e;
    }
    p += step_major;
    *p = color;
  }
}

void draw_dda_line(Canvas& canvas, Pixel p0, Pixel p1, Rgba8 color) {
  check_endpoints(p0, p1);
  const Walk w(p0, p1);
  dda_walk(w, [&](long long i, long long v, double) {
    const Pixel p = w.pixel(i, w.s_minor * v);
    canvas.plot(p.x, p.y, color);
  });
}

}  // namespace softgfx
