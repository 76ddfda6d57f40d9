// Weiler–Atherton hidden-surface removal (Weiler & Atherton 1977, among the notes' object-space
// methods): the polygons sorted by their nearest depth; the front one P clips every other
// polygon Q of the list with the Weiler–Atherton clipper (raster2d/clip_polygon.h) into an inside
// piece Q ∩ P and outside pieces Q − P; inside pieces behind P are hidden, and where an inside
// piece lies in front of P (a cyclic overlap, or Q crossing P's plane, cut along the line where
// their depths are equal) the inside pieces are resolved among themselves by the same procedure,
// recursively, before P keeps what they leave of it.  The result is the exactly visible part of
// every polygon, as convex pieces of the screen (x, y, pixels, y down).
// Invariants: the pieces do not overlap (up to rounding) and tile the union of the input
// polygons; each piece carries its input polygon's id; coplanar overlaps go to the polygon first
// in the list (the z-buffer's tie rule); the recursion depth is at most the number of polygons
// stacked over one point (a polygon already clipping at an outer level is never in front again)
// and the work is bounded (WeilerAthertonLimits: an Error beyond).
// The id buffer takes, at each pixel centre, the piece containing it; centres within
// kPieceEdgeMargin of a piece's boundary (where rounding decides) and centres that no covering
// polygon's piece contains take the nearest covering polygon at the centre, the z-buffer's rule.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/visibility/visibility.h>

namespace softgfx {

struct WeilerAthertonLimits {
  std::size_t max_clips = std::size_t{1} << 22;     // clipper calls in all
  std::size_t max_pieces = std::size_t{1} << 22;    // pieces alive at once (lists and output)
  std::size_t max_tests = std::size_t{1} << 28;     // bounding-box tests of pairs (O(n²) at worst)
  std::size_t max_depth = 256;                      // levels of recursive subdivision
};

// The advice ending the message of a limit hit under --visibility (a front end that calls the
// method for another purpose words its own, render/vector_drawing.h).
inline constexpr const char* kWeilerAthertonLimitAdvice = "; use another --visibility";

// A pixel centre this close to a piece's boundary (pixels) is decided by depth, not by the piece.
inline constexpr double kPieceEdgeMargin = 1e-4;

// One visible piece: a convex polygon (raster coordinates; counterclockwise in its coordinate
// values, so clockwise as seen on the y-down screen) and the input polygon it belongs to.
struct VisiblePiece {
  std::uint32_t id = 0;
  std::vector<Vec2> outline;
};

// The visible pieces of `in`'s polygons, back to front (a piece that a recursive subdivision
// resolved comes after the polygon it lies in front of), filling `stats.pieces`, `clips`,
// `depth` (the deepest recursion) and `polygons`.  The vertices are first snapped to the
// rasterizer's 1/256-pixel grid, so that the pieces' outer edges are the rasterizer's edges.
std::vector<VisiblePiece> weiler_atherton_pieces(const VisibilityInput& in, VisibilityStats& stats,
                                                 const WeilerAthertonLimits& limits = {});

// The id buffer of the pieces (see above); fills `stats.edge_pixels`.
void weiler_atherton_ids(const VisibilityInput& in, const std::vector<VisiblePiece>& pieces, std::vector<std::uint32_t>& ids,
                         VisibilityStats& stats);

// Both: the pieces (kept in `pieces` when given) and the id buffer.
void weiler_atherton_visibility(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& stats,
                                std::vector<VisiblePiece>* pieces = nullptr, const WeilerAthertonLimits& limits = {});

// The depth key over the screen of polygon `id` of `in`, ζ(x, y) = abc[0]·x + abc[1]·y + abc[2]
// (Newell's plane through its snapped vertices); false when it is seen edge-on.
bool polygon_depth_plane(const VisibilityInput& in, std::size_t id, double abc[3]);

// The area of a piece (shoelace). of a polygon (x right, y down: positive when clockwise on screen).
double piece_area(const std::vector<Vec2>& outline);


}  // namespace softgfx
