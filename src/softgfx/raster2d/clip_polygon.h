// Polygon clipping.  Sutherland–Hodgman (1974): the subject is clipped against one boundary at a
// time (the four sides of a rectangle, or the edges of any convex polygon), each pass keeping the
// vertices inside the closed half-plane and adding the crossings; a concave subject may come out
// as one polygon joined by zero-width edges along the boundary (the same region).  Weiler–
// Atherton (1977): both polygons may be concave; the intersection is traced along the subject
// boundary inside the clip, switching to the clip boundary at each intersection vertex, and may
// be several polygons.  Degenerate contacts (vertices on the other boundary, shared edges) are
// decided with the exact orientation predicate.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <softgfx/math/transform2d.h>
#include <softgfx/raster2d/clip_polygon_trace.h>
#include <softgfx/raster2d/polygon2d.h>

namespace softgfx {

// Subject: any polygon with at least 3 distinct vertices (an Error otherwise, naming `what`).
// Result: the clipped polygon (consecutive repeats removed), empty when nothing of positive area
// is inside the closed window.
// The window's boundaries are clipped against in the order left, right, bottom, top.  With
// `trace`, every pass is recorded (clip_polygon_trace.h); the result is the same.
Polygon2 sutherland_hodgman(std::span<const Vec2> subject, const Rect2& window, const char* what = "subject",
                            SutherlandHodgmanTrace* trace = nullptr);
// Against a convex polygon of either orientation (non-convex: Error naming `clip_what`), edge by
// edge of its counterclockwise order.
Polygon2 sutherland_hodgman(std::span<const Vec2> subject, std::span<const Vec2> convex_clip,
                            const char* what = "subject", const char* clip_what = "clip",
                            SutherlandHodgmanTrace* trace = nullptr);

// The intersection of two simple polygons (either orientation; concave allowed) as a list of
// counterclockwise simple polygons, possibly empty.  A self-intersecting polygon, one with fewer
// than 3 distinct vertices or one with more than kMaxWeilerAthertonVertices (the algorithm tests
// every pair of edges) is an Error naming it.  Holes cannot arise: the intersection of two
// simply connected regions is a union of simply connected ones.
inline constexpr std::size_t kMaxWeilerAthertonVertices = 10'000;
// With `trace`, the lists and the traversal are recorded (clip_polygon_trace.h); same result.
std::vector<Polygon2> weiler_atherton(std::span<const Vec2> subject, std::span<const Vec2> clip,
                                      const char* subject_what = "subject", const char* clip_what = "clip",
                                      WeilerAthertonTrace* trace = nullptr);

// Whether a polygon (repeats removed) is simple: no two edges meet except consecutive edges at
// their shared vertex.  When not, `*where` receives the two edge indices that meet.
bool is_simple(std::span<const Vec2> poly, int* edge_a = nullptr, int* edge_b = nullptr);

}  // namespace softgfx
