// Wide strokes as filled outlines: the stroke of a polyline is the union of one rectangle per
// segment, a join piece at every interior vertex (miter within the miter limit, else bevel; or
// round) and caps at the ends of an open polyline (butt, round, square), as SVG defines them.
// Every piece is counterclockwise, so the pieces filled together under the non-zero rule give
// the union with each pixel painted once.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/path2d.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

enum class LineCap { Butt, Round, Square };
enum class LineJoin { Miter, Round, Bevel };
// SVG's names (stroke-linecap, stroke-linejoin); SVG 2's "miter-clip" and "arcs" are drawn as miters.
inline constexpr EnumName<LineCap> kLineCapNames[] = {{LineCap::Butt, "butt"}, {LineCap::Round, "round"}, {LineCap::Square, "square"}};
inline constexpr EnumName<LineJoin> kLineJoinNames[] = {{LineJoin::Miter, "miter"},
                                                 {LineJoin::Miter, "miter-clip"},
                                                 {LineJoin::Miter, "arcs"},
                                                 {LineJoin::Round, "round"},
                                                 {LineJoin::Bevel, "bevel"}};

struct StrokeStyle {
  double width = 1;
  LineCap cap = LineCap::Butt;
  LineJoin join = LineJoin::Miter;
  double miter_limit = 4;  // SVG's default: miter length / stroke width beyond which a miter bevels
};

// Many contours in two flat arrays (no allocation per contour): contour i is
// points[begin(i) .. ends[i]).
struct ContourSet {
  std::vector<Vec2> points;
  std::vector<std::size_t> ends;

  void clear() {
    points.clear();
    ends.clear();
  }
  std::size_t size() const { return ends.size(); }
  std::span<const Vec2> contour(std::size_t i) const {
    const std::size_t b = i == 0 ? 0 : ends[i - 1];
    return {points.data() + b, ends[i] - b};
  }
  // Adds the vertices as one contour, reversed if needed so that it is counterclockwise;
  // contours without area are dropped.
  void add_ccw(std::span<const Vec2> contour);
};

// Appends the stroke pieces of `line` to `out`.  `tolerance` bounds the chord error of round
// joins and caps (in the same units as the width).
void stroke_outline(const Polyline& line, const StrokeStyle& style, double tolerance, ContourSet& out);

// A circle as a counterclockwise polygon whose chords stay within `tolerance` of it.
void circle_polygon(Vec2 centre, double radius, double tolerance, std::vector<Vec2>& out);

}  // namespace softgfx
