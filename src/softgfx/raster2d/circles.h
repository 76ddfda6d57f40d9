// Circle scan conversion, the three methods of the notes: the explicit form y = √(R² − x²)
// (4 symmetric images; it leaves gaps where the circle is steep), the inscribed regular polygon
// (vertices round(c + R·(cos 2πk/N, sin 2πk/N)) joined by Bresenham lines) and the midpoint
// algorithm with 8-way symmetry (Bresenham 1977; h = d − ¼ starts at 1 − R, E when h < 0:
// h += 2x + 3, else SE: h += 2(x − y) + 5, y −= 1; then x += 1; while y > x).
#pragma once

#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/decision_trace.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

enum class CircleAlgo { Midpoint, Explicit, Polygon };
inline constexpr EnumName<CircleAlgo> kCircleAlgoNames[] = {
    {CircleAlgo::Midpoint, "midpoint"}, {CircleAlgo::Explicit, "explicit"}, {CircleAlgo::Polygon, "polygon"}};

inline constexpr int kDefaultCircleSegments = 64;
inline constexpr int kMaxCircleSegments = 100000;

// Each returns the circle's pixel set without duplicates, in generation order.  Centre
// coordinates within ±10^6 and 0 ≤ R ≤ 10^6 (checked: an Error otherwise); R = 0 is the
// centre pixel.  The trace lists the points of the generating octant (midpoint: x = 0.. while
// y > x, d = h) or quadrant (explicit: d = √(R² − x²)) or the polygon's vertices (d = the
// vertex angle in degrees), in absolute coordinates.
PixelList midpoint_circle(Pixel c, int r, DecisionTrace* trace = nullptr);
PixelList explicit_circle(Pixel c, int r, DecisionTrace* trace = nullptr);
PixelList polygon_circle(Pixel c, int r, int segments = kDefaultCircleSegments, DecisionTrace* trace = nullptr);

// The N polygon vertices round(xc + R cos 2πk/N), round(yc + R sin 2πk/N), k = 0..N−1.
PixelList circle_polygon_vertices(Pixel c, int r, int segments);

// Canvas paths (no allocation; clipped to the scissor rectangle, exactly the pixels of
// midpoint_circle).  The filled disc is, row by row, the span between the outline's outermost
// pixels of that row, produced from the same decisions.  Centre within ±10^8, 0 ≤ R ≤ 10^8.
void draw_midpoint_circle(Canvas& canvas, Pixel c, int r, Rgba8 color);
void fill_midpoint_circle(Canvas& canvas, Pixel c, int r, Rgba8 color);
// The other two methods on a canvas (per-pixel scissoring; the polygon's edges are Bresenham
// lines with analytic clipping).  Same pixels as explicit_circle / polygon_circle, clipped.
void draw_explicit_circle(Canvas& canvas, Pixel c, int r, Rgba8 color);
void draw_polygon_circle(Canvas& canvas, Pixel c, int r, int segments, Rgba8 color);

}  // namespace softgfx
