#include <softgfx/raster/rasterizer.h>

#include <softgfx/raster/detail/triangle_setup.h>

namespace softgfx {

void RasterTriangle::planes(const float* a, const float* b, const float* c, int n, ScreenPlane* out) const {
  detail::basis_planes(detail::plane_basis(*this), a, b, c, n, out);
}

bool setup_triangle(const Vec2f p[3], const float depth[3], const ScreenRect& viewport, RasterTriangle& tri) {
  if (!detail::setup_edges(p, viewport, tri)) return false;
  tri.depth = tri.plane(depth[0], depth[1], depth[2]);
  return true;
}

}  // namespace softgfx
