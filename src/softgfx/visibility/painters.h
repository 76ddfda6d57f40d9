// The painter's algorithm with the tests of Newell, Newell & Sancha (1972) ("algoritmul picturii"
// in the notes): polygons sorted by their farthest point, the tests 2.1–2.5 (extents in x and y,
// the two plane-side tests, overlap of the projections) against every polygon whose depth extent
// overlaps, the reversed tests 2.3'/2.4', moving a polygon to the far end of the list and marking
// it, and splitting a polygon by another's plane on a cycle or an interpenetration.  Polygons are
// then painted far to near into an id buffer.
// Works in screen space (x, y, ζ): after the perspective division the projection is parallel to
// the depth axis and planes stay planes, which is the setting of the notes' tests.
// Invariants: every polygon painted is a convex piece of one input polygon and carries its id; a
// piece is painted as its input polygon's own pixels (the rasterizer's coverage) that lie in the
// half-spaces of the planes that cut it, so the pieces partition exactly the pixels the polygon
// covers; the work is bounded (see PainterLimits), so the method always terminates; the result
// depends only on the input order, not on threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/visibility/visibility.h>

namespace softgfx {

struct PainterLimits {
  // Moves plus splits allowed per input polygon (plus a constant): beyond that the remaining
  // list is painted in its current order and VisibilityStats::unresolved counts the cases left.
  std::size_t work_per_polygon = 16;
  std::size_t work_base = 4096;
  // Pair tests (P against a Q whose depth extent overlaps) allowed in all: the scan is O(n·k) for
  // k polygons overlapping in depth, which a huge scene at one depth makes O(n²).  Beyond it the
  // rest of the list is painted in its current order (counted in `unresolved` as one).
  std::size_t max_tests = std::size_t{1} << 28;
};

// The painting order, for the stage picture of the method (render/stage_images.h): the pieces in
// the order painted (far first), and per pixel the piece that painted it last.
struct PainterTrace {
  struct Piece {
    std::uint32_t id = 0;  // the input polygon
    bool split = false;    // a piece of a polygon that was split
  };
  std::vector<Piece> order;
  std::vector<std::uint32_t> pixel_piece;  // per pixel (row-major): index into order, kNoPolygon where none
};

// Paints the polygons of `in` far to near into `ids` (in.width × in.height, row-major, starting
// as kNoPolygon) and fills the painter's fields of `stats`; with `trace`, also records the order.
void painters_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats,
                         const PainterLimits& limits = {}, PainterTrace* trace = nullptr);

}  // namespace softgfx
