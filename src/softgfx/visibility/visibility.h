// Visible-surface determination ("eliminarea suprafețelor ascunse" in the notes): the interface
// the seven raster methods share.  Every method reads the same screen-space polygon list (the
// geometry stage's) and decides *what* is seen at each pixel centre; shading is done afterwards by
// one resolve pass, the z-buffer's own programs, so all methods render the same image of an
// opaque scene.  The z-buffer and the A-buffer decide per tile while drawing; the others
// (painter's, BSP, scan-line, Warnock) write a per-pixel id buffer of visible polygons.
// Conventions: a polygon's id is its index in the list (parts in order, polygons in order), the
// depth key ζ grows toward the eye (zbuffer.h), and a pixel belongs to a triangle exactly when the
// rasterizer would draw it (edge functions, top-left rule): coverage never depends on the method.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

struct ScreenPolygonList;

// The contract's --visibility zbuffer|abuffer|painter|bsp|scanline|warnock|weiler-atherton.
enum class Visibility { ZBuffer, ABuffer, Painter, Bsp, ScanLine, Warnock, WeilerAtherton };
inline constexpr EnumName<Visibility> kVisibilityNames[] = {
    {Visibility::ZBuffer, "zbuffer"}, {Visibility::ABuffer, "abuffer"},   {Visibility::Painter, "painter"},
    {Visibility::Bsp, "bsp"},         {Visibility::ScanLine, "scanline"}, {Visibility::Warnock, "warnock"},
    {Visibility::WeilerAtherton, "weiler-atherton"}};
// A name of kVisibilityNames; anything else is an Error about the field `what`.
Visibility parse_visibility(const std::string& text, const std::string& what = "visibility");
const char* to_string(Visibility v);

// No polygon (the background) in an id buffer.
inline constexpr std::uint32_t kNoPolygon = 0xffffffffu;

// What a method did in one frame, for students (the same for any thread count).  Only the fields
// of the method used are filled.
struct VisibilityStats {
  std::size_t polygons = 0;       // polygons the method received
  // A-buffer
  std::size_t fragments = 0;      // fragments listed in the per-pixel lists
  std::size_t max_fragments = 0;  // the longest list of one pixel
  std::size_t dropped = 0;        // fragments beyond the per-pixel cap (the farthest ones are dropped)
  std::size_t translucent = 0;    // pixels where more than one fragment contributes
  // Painter's (Newell) and BSP
  std::size_t splits = 0;         // polygons cut in two
  std::size_t pieces = 0;         // polygons painted (or stored in the tree) after splitting
  std::size_t reorders = 0;       // painter's: polygons moved to the far end of the list
  std::size_t unresolved = 0;     // painter's: cycles left unsplit at the work limit (see painters.h)
  std::size_t nodes = 0;          // BSP: tree nodes (one per splitting plane)
  std::size_t depth = 0;          // BSP: the longest root-to-leaf path
  // Scan-line
  std::size_t spans = 0;          // spans between consecutive edge crossings with a polygon in
  std::size_t depth_spans = 0;    // of those, spans where several polygons overlap (depth compared)
  // Warnock
  std::size_t windows = 0;        // windows examined (the whole screen included)
  std::size_t empty = 0, surrounded = 0, single = 0, pixels = 0;  // windows decided by each case
  // Weiler–Atherton (also `pieces`: the visible pieces, and `depth`: the deepest recursion)
  std::size_t clips = 0;          // polygon pairs clipped with the Weiler–Atherton clipper
  std::size_t edge_pixels = 0;    // covered pixels whose centre lies on a piece boundary (decided by depth)
};

// The screen-space polygons of one frame as the id-buffer methods read them.
struct VisibilityInput {
  int width = 0, height = 0;
  // Polygon i has the vertices points[first[i] .. first[i + 1]): raster x, y (pixels, y down) and
  // z = the depth key ζ (larger is nearer; affine in screen space, so the polygons stay planar).
  std::vector<Vec3> points;
  std::vector<std::uint32_t> first{0};
  // The polygons' fan triangles as the rasterizer sets them up, and the polygon each belongs to.
  std::vector<RasterTriangle> triangles;
  std::vector<std::uint32_t> owner;

  std::size_t polygon_count() const { return first.size() - 1; }
  std::span<const Vec3> polygon(std::size_t i) const { return {points.data() + first[i], points.data() + first[i + 1]}; }
};

// Fills `in` from the geometry stage's list for a width × height image.
void gather_visibility_input(const ScreenPolygonList& list, int width, int height, VisibilityInput& in);

// Does the triangle cover the centre of pixel (x, y)?  The rasterizer's own test (exact integers).
inline bool covers(const RasterEdges& t, int x, int y) {
  if (x < t.bounds.x0 || x >= t.bounds.x1 || y < t.bounds.y0 || y >= t.bounds.y1) return false;
  const std::int64_t u = x - t.bounds.x0, v = y - t.bounds.y0;
  for (int k = 0; k < 3; ++k)
    if (t.e0[k] + u * t.step_x(k) + v * t.step_y(k) < 0) return false;
  return true;
}
// The triangle's depth key at the centre of pixel (x, y).
inline float depth_at(const RasterEdges& t, int x, int y) { return t.depth.at(x - t.bounds.x0, y - t.bounds.y0); }

}  // namespace softgfx
