// The mesh's u direction as the anisotropy's default axis, in the rasterizer (flat, Gouraud, Phong)
// and the ray tracer: a Ward-brushed square whose texture coordinates run u along x renders as
// the same square with "tangent": [1, 0, 0] and unlike the one with "tangent": [0, 0, 1] (the old
// default x̂ × n for this floor), which a square with u along z matches instead.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/detail/brushed_test_scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx {
namespace {

// The square [−1, 1]² in the x–z plane facing +y as a grid of 8 × 8 quads (Gouraud and flat
// shading see the highlight at its vertices and centroids); u along x (or along z).
Scene brushed_square(bool u_along_x, Vec3 tangent) {
  auto mesh = std::make_shared<Mesh>();
  const int n = 8;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double a = double(i) / n, b = double(j) / n;
      mesh->add_vertex({2 * a - 1, 0, 1 - 2 * b});
      mesh->texcoords.push_back(u_along_x ? Vec2{a, b} : Vec2{b, a});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto at = [&](int di, int dj) { return static_cast<std::uint32_t>((j + dj) * (n + 1) + i + di); };
      const std::uint32_t v[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};  // counterclockwise from +y
      mesh->add_face(v, v, {});
    }
  Scene s = testing::brushed_stage(tangent);
  SceneObject o;
  MeshShape shape;
  shape.mesh = mesh;
  o.shape = shape;
  o.name = "square";
  s.objects.push_back(o);
  return s;
}

// The largest difference of any channel between two images of the same size.
double max_difference(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  double d = 0;
  for (int j = 0; j < a.height() && j < b.height(); ++j)
    for (int i = 0; i < a.width() && i < b.width(); ++i) {
      const Rgba p = a.at(i, j), q = b.at(i, j);
      d = std::max({d, double(std::fabs(p.r - q.r)), double(std::fabs(p.g - q.g)), double(std::fabs(p.b - q.b))});
    }
  return d;
}

Image raster(const Scene& s, ShadingMode mode) { return testing::brushed_raster(s, mode); }
Image raytrace(const Scene& s) { return testing::brushed_raytrace(s); }

template <typename Render> void expect_u_direction_is_the_axis(Render render) {
  const Image by_uv = render(brushed_square(true, {}));
  const Image named_x = render(brushed_square(true, {1, 0, 0}));
  const Image named_z = render(brushed_square(true, {0, 0, 1}));
  const Image by_uv_z = render(brushed_square(false, {}));
  EXPECT_LT(max_difference(by_uv, named_x), 2e-3);  // float rounding of the interpolated axis
  EXPECT_GT(max_difference(by_uv, named_z), 0.1);   // the highlight turned by 90°
  EXPECT_LT(max_difference(by_uv_z, named_z), 2e-3);
}

TEST(UvTangentRender, RayTracerUsesTheMeshsUDirection) { expect_u_direction_is_the_axis(raytrace); }
TEST(UvTangentRender, RasterPhongUsesTheMeshsUDirection) {
  expect_u_direction_is_the_axis([](const Scene& s) { return raster(s, ShadingMode::Phong); });
}
TEST(UvTangentRender, RasterGouraudAndFlatUseTheMeshsUDirection) {
  expect_u_direction_is_the_axis([](const Scene& s) { return raster(s, ShadingMode::Gouraud); });
  expect_u_direction_is_the_axis([](const Scene& s) { return raster(s, ShadingMode::Flat); });
}

}  // namespace
}  // namespace softgfx
