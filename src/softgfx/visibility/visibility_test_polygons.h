// Test input for the id-buffer visibility methods: a screen-space polygon (x, y in pixels, z the
// depth) appended to a VisibilityInput as a fan of set-up raster triangles owned by one new id.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/raster/rasterizer.h>
#include <softgfx/visibility/visibility.h>

namespace softgfx::testing {

inline void add_polygon(VisibilityInput& in, const std::vector<Vec3>& v) {
  const auto id = static_cast<std::uint32_t>(in.polygon_count());
  for (const Vec3& p : v) in.points.push_back(p);
  in.first.push_back(static_cast<std::uint32_t>(in.points.size()));
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const Vec2f xy[3] = {{static_cast<float>(v[0].x), static_cast<float>(v[0].y)},
                         {static_cast<float>(v[k].x), static_cast<float>(v[k].y)},
                         {static_cast<float>(v[k + 1].x), static_cast<float>(v[k + 1].y)}};
    const float z[3] = {static_cast<float>(v[0].z), static_cast<float>(v[k].z), static_cast<float>(v[k + 1].z)};
    RasterTriangle t;
    if (!setup_triangle(xy, z, {0, 0, in.width, in.height}, t)) continue;
    in.triangles.push_back(t);
    in.owner.push_back(id);
  }
}

}  // namespace softgfx::testing
