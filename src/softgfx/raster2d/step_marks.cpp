// Step numbers and tested midpoints (see step_marks.h).
#include <softgfx/raster2d/step_marks.h>

#include <cstdlib>

namespace softgfx {
namespace {

Vec2 vec(Pixel p) { return {static_cast<double>(p.x), static_cast<double>(p.y)}; }

// Step 0 at `start`, then every row with the midpoint `m(previous pixel, row)` where it tested one.
template <class M>
std::vector<StepMark> walk(Pixel start, const DecisionTrace& trace, M&& m) {
  std::vector<StepMark> out;
  out.reserve(trace.size() + 1);
  out.push_back({start, 0, std::nullopt});
  Pixel prev = start;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const DecisionStep& s = trace[k];
    const Pixel p{s.x, s.y};
    out.push_back({p, static_cast<int>(k + 1), s.has_d ? std::optional<Vec2>(m(prev, s)) : std::nullopt});
    prev = p;
  }
  return out;
}

}  // namespace

std::vector<StepMark> numbered_steps(const DecisionTrace& trace) {
  std::vector<StepMark> out;
  out.reserve(trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k) out.push_back({{trace[k].x, trace[k].y}, static_cast<int>(k + 1), std::nullopt});
  return out;
}

std::vector<StepMark> line_steps(Pixel p0, Pixel p1, const DecisionTrace& trace) {
  // The major axis is x when |dx| ≥ |dy| (the contract's rule); each step moves one along it and
  // tests the midpoint half a step along the minor axis.
  const long long dx = static_cast<long long>(p1.x) - p0.x, dy = static_cast<long long>(p1.y) - p0.y;
  const double sx = dx < 0 ? -1 : 1, sy = dy < 0 ? -1 : 1;
  const bool x_major = std::llabs(dx) >= std::llabs(dy);
  const Vec2 major = x_major ? Vec2{sx, 0} : Vec2{0, sy}, minor = x_major ? Vec2{0, sy} : Vec2{sx, 0};
  return walk(p0, trace, [&](Pixel prev, const DecisionStep&) { return vec(prev) + major + minor * 0.5; });
}

std::vector<StepMark> circle_steps(Pixel c, int r, const DecisionTrace& trace) {
  // E = (x + 1, y), SE = (x + 1, y − 1): M = (x + 1, y − ½).
  return walk({c.x, c.y + r}, trace, [](Pixel prev, const DecisionStep&) { return Vec2{prev.x + 1.0, prev.y - 0.5}; });
}

std::vector<StepMark> ellipse_steps(Pixel c, int b, const DecisionTrace& trace) {
  // Region 1: E or SE, M = (x + 1, y − ½); region 2: S = (x, y − 1) or SE, M = (x + ½, y − 1).
  return walk({c.x, c.y + b}, trace, [](Pixel prev, const DecisionStep& s) {
    return s.region == 2 ? Vec2{prev.x + 0.5, prev.y - 1.0} : Vec2{prev.x + 1.0, prev.y - 0.5};
  });
}

}  // namespace softgfx
