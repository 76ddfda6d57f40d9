// Scan-line polygon fill (the notes' "umplerea poligonală": intersect each scan line with the
// edges, sort the crossings by x, fill between odd and even crossings) with an edge table sorted
// by first scan line and an active-edge list whose x advances incrementally by Δx/Δy per line.
// The contract's pixel rule: the pixel with integer centre (x, y) is inside when, over the
// non-horizontal edges with ymin ≤ y < ymax whose crossing with scan line y lies at or left of x,
// the count is odd (FillRule::EvenOdd) or the winding sum is non-zero (FillRule::NonZero).  So
// the pixels x_first..x_last of a span satisfy x_a ≤ x < x_b for consecutive crossings: left edges
// are inside, right and top edges outside, and polygons sharing an edge never share a pixel.
// Crossings are classified exactly (an exact orientation test decides every crossing that the
// incremental floating-point x cannot place on one side of an integer with certainty).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

enum class FillRule { EvenOdd, NonZero };
inline constexpr EnumName<FillRule> kFillRuleNames[] = {{FillRule::EvenOdd, "evenodd"}, {FillRule::NonZero, "nonzero"}};

// The pixels x_first..x_last (inclusive) of lattice row y (64-bit, as Pixel: pixel.h).
struct Span {
  std::int64_t y = 0, x_first = 0, x_last = 0;
  constexpr bool operator==(const Span&) const = default;
};

// A tile image repeated over the canvas, anchored at the lattice origin: lattice point (x, y)
// takes tile column x mod W and tile row H−1−(y mod H) (row 0 of the tile at its top, so the
// tile appears upright in the written image).  See pattern_fill.h.
struct Pattern;

// The trace of a fill: edge table, active-edge lists, spans (polygon_fill_trace.h).
struct PolygonFillTrace;

// Reusable rasteriser state.  Filling many polygons through one PolygonFiller allocates only
// while its buffers grow, never per polygon.
class PolygonFiller {
 public:
  // Starts a new polygon (keeps the buffers' capacity).
  void clear();
  // Adds one closed contour (the edge from the last vertex back to the first is implied).  A
  // polygon may have several contours (holes, SVG subpaths); the fill rule applies to all edges.
  void add_contour(std::span<const Vec2> vertices);

  // The spans of the polygon inside `clip` (lattice rectangle), sorted by y then x, each one
  // maximal.  The reference stays valid until the next call on this object.  More than
  // `max_pixels` pixels is an Error (the result is then not built).
  const std::vector<Span>& spans(FillRule rule, const LatticeRect& clip,
                                 std::size_t max_pixels = static_cast<std::size_t>(-1));

  // The same spans, recording the edge table and every scan line's active-edge list and spans
  // into `trace` (its rows capped at trace.limit per table; trace.rule is set to `rule`).
  const std::vector<Span>& spans(FillRule rule, const LatticeRect& clip, std::size_t max_pixels,
                                 PolygonFillTrace& trace);

  // Paints the polygon onto the canvas within its scissor rectangle (the clipping is analytic:
  // only rows and columns inside it are visited).
  void fill(Canvas& canvas, Rgba8 color, FillRule rule);
  void fill(Canvas& canvas, const Pattern& pattern, FillRule rule);

  // Total pixels of the spans from the last spans() call.
  std::size_t pixel_count() const;
  // Work spent keeping the active-edge list sorted, over this object's lifetime (element moves
  // of the insertion sort, n·log2(n) for a full sort): at most O(n log n) per scan line.
  std::size_t sort_work() const { return sort_work_; }

 private:
  // Edge-table entry (cold data, read when an edge becomes active or needs the exact test).
  struct Edge {
    double x0;     // crossing with the first scan line
    double dxdy;   // Δx per scan line
    double tol0;   // bound on the floating-point error of x0
    double tol_step;  // growth of that bound per incremental step
    int y_start;   // first scan line (already cut to the clip)
    int y_end;     // one past the last scan line
    int winding;   // +1 for an edge going up, −1 going down
    Vec2 lo, hi;   // end points, lo.y < hi.y (for the exact classification)
  };
  // Active-edge list entry: only what every scan line touches, kept small so that sorting and
  // compacting the list moves few bytes.
  struct Active {
    double x;      // crossing with the current scan line
    double dxdy;
    double tol;    // error bound of x on the current line
    double tol_step;
    int y_end;
    int cx;        // ceil of the exact crossing, clamped to the clip's columns
    int winding;
    int edge;      // index into the edge table
  };
  // observer(y, act, na) sees every scan line's sorted active-edge list before its spans.
  template <class Sink, class Observer>
  void scan(FillRule rule, const LatticeRect& clip, Sink&& sink, Observer&& observer);
  void prepare(const LatticeRect& clip);

  std::vector<Vec2> points_;
  std::vector<std::size_t> contour_ends_;
  std::vector<Edge> edges_;   // the edge table, sorted by first scan line
  std::vector<Active> active_;  // the active-edge list, sorted by cx on every line
  std::vector<Span> spans_;
  std::size_t sort_work_ = 0;
};

// One polygon's spans with no clipping, as `softgfx fill polygon` prints them.  Coordinates
// beyond 10^6 in magnitude, or more than `max_pixels` pixels (the contract's 10^7 by default), are
// an Error.  (PolygonFiller itself accepts coordinates up to about 10^9; the canvas clips.)
std::vector<Span> fill_polygon_spans(std::span<const Vec2> vertices, FillRule rule,
                                     std::size_t max_pixels = 10'000'000);

}  // namespace softgfx
