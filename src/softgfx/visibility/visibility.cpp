#include <softgfx/visibility/visibility.h>

#include <softgfx/raster/geometry_stage.h>
#include <softgfx/util/error.h>

namespace softgfx {

Visibility parse_visibility(const std::string& text, const std::string& what) {
  if (const std::optional<Visibility> v = find_enum(kVisibilityNames, text)) return *v;
  fail_field(what, "unknown visibility method '" + text + "' (expected " + enum_choices(kVisibilityNames) + ")");
}

const char* to_string(Visibility v) { return enum_c_name(kVisibilityNames, v); }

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
