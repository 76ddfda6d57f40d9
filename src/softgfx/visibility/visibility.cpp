#include <softgfx/visibility/visibility.h>

#include <softgfx/raster/geometry_stage.h>
#include <softgfx/util/error.h>

namespace softgfx {

Visibility parse_visibility(const std::string& text, const std::string& what) {
  if (text == "zbuffer") return Visibility::ZBuffer;
  if (text == "abuffer") return Visibility::ABuffer;
  if (text == "painter") return Visibility::Painter;
  if (text == "bsp") return Visibility::Bsp;
  if (text == "scanline") return Visibility::ScanLine;
  if (text == "warnock") return Visibility::Warnock;
  fail(what + ": unknown visibility method '" + text + "' (expected zbuffer, abuffer, painter, bsp, scanline or warnock)");
}

const char* to_string(Visibility v) {
  switch (v) {
    case Visibility::ZBuffer: return "zbuffer";
    case Visibility::ABuffer: return "abuffer";
    case Visibility::Painter: return "painter";
    case Visibility::Bsp: return "bsp";
    case Visibility::ScanLine: return "scanline";
    case Visibility::Warnock: return "warnock";
  }
  return "zbuffer";
}

void gather_visibility_input(const ScreenPolygonList& list, int width, int height, VisibilityInput& in) {
  in.width = width;
  in.height = height;
  in.points.clear();
  in.first.assign(1, 0);
  in.triangles.clear();
  in.owner.clear();
  const ScreenRect viewport{0, 0, width, height};
  std::uint32_t id = 0;
  for (const ScreenPolygonList::Part& part : list.parts)
    for (const ScreenPolygon& poly : part.polygons) {
      for (int k = 0; k < poly.count; ++k) {
        const ScreenVertex& v = list.vertex(part, part.corners[poly.first + static_cast<std::uint32_t>(k)]);
        in.points.push_back({v.x, v.y, v.depth});
      }
      in.first.push_back(static_cast<std::uint32_t>(in.points.size()));
      // (The same fan and set-up as the z-buffer's, so coverage and depth planes agree exactly.)
      for_each_fan_triangle(list, part, poly, viewport, [&](const RasterTriangle& t, const std::uint32_t*) {
        in.triangles.push_back(t);
        in.owner.push_back(id);
      });
      ++id;
    }
}

}  // namespace softgfx
