// The object's u direction as the anisotropy's default axis on the shapes that are not UV-mapped
// meshes, by the ray tracer and the rasterizer: a brushed quad follows its edge1 (turning the
// quad's parametrisation turns the highlight), a brushed box each face's u axis, and the teapot
// renders as the mesh of its own tessellation with the patches' (u, v) as texture coordinates.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/teapot.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/detail/brushed_test_scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx {
namespace {

Scene brushed_scene(Shape shape, Vec3 tangent, const Mat4& transform = Mat4::identity()) {
  Scene s = testing::brushed_stage(tangent);
  SceneObject o;
  o.shape = std::move(shape);
  o.name = "brushed";
  o.transform = transform;
  s.objects.push_back(o);
  return s;
}

// The mean and the largest difference of any channel between two images of the same size.
struct ImageDifference {
  double mean = 0, max = 0;
};
ImageDifference shape_image_difference(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  ImageDifference d;
  std::size_t n = 0;
  for (int j = 0; j < a.height() && j < b.height(); ++j)
    for (int i = 0; i < a.width() && i < b.width(); ++i) {
      const Rgba p = a.at(i, j), q = b.at(i, j);
      for (double e : {std::fabs(p.r - q.r), std::fabs(p.g - q.g), std::fabs(p.b - q.b)}) {
        d.mean += e;
        d.max = std::max(d.max, e);
        ++n;
      }
    }
  if (n > 0) d.mean /= double(n);
  return d;
}

Image shape_raster(const Scene& s) { return testing::brushed_raster(s); }
Image shape_raytrace(const Scene& s) { return testing::brushed_raytrace(s); }

// The square [−1, 1]² facing +y with u along x (edge1 = 2x̂) or along z (edge1 = 2ẑ).
const QuadShape kUAlongX{{-1, 0, 1}, {2, 0, 0}, {0, 0, -2}};
const QuadShape kUAlongZ{{-1, 0, -1}, {0, 0, 2}, {2, 0, 0}};

template <typename Render> void expect_quad_follows_edge1(Render render) {
  const Image by_u = render(brushed_scene(kUAlongX, {}));
  EXPECT_LT(shape_image_difference(by_u, render(brushed_scene(kUAlongX, {1, 0, 0}))).max, 2e-3);
  EXPECT_GT(shape_image_difference(by_u, render(brushed_scene(kUAlongX, {0, 0, 1}))).max, 0.1);  // turned by 90°
  EXPECT_LT(shape_image_difference(render(brushed_scene(kUAlongZ, {})), render(brushed_scene(kUAlongX, {0, 0, 1}))).max,
            2e-3);
  // Turning the quad 90° about y maps the square onto itself and its u onto z: the highlight turns.
  EXPECT_LT(shape_image_difference(render(brushed_scene(kUAlongX, {}, rotate_y(90))),
                                   render(brushed_scene(kUAlongX, {0, 0, 1}))).max,
            2e-3);
}

TEST(ShapeTangentRender, RayTracedQuadFollowsItsFirstEdge) { expect_quad_follows_edge1(shape_raytrace); }
TEST(ShapeTangentRender, RasterQuadFollowsItsFirstEdge) { expect_quad_follows_edge1(shape_raster); }

// A box seen from above its +x, +y, +z corner: on those faces the u axes (+x on top, +x on the
// +z face, −z on the +x face) are what "tangent": [1, 0, 0] gives (projected, and ŷ × n = −ẑ
// where it is parallel to n), and unlike [0, 0, 1] on the top.
template <typename Render> void expect_box_follows_its_faces(Render render) {
  auto box = [](Vec3 t) {
    Scene s = brushed_scene(BoxShape{{-0.7, -0.7, -0.7}, {0.7, 0.7, 0.7}}, t);
    s.camera.eye = {2.2, 2.6, 3.0};
    s.lights[0].position = {-1.5, 3, -1};
    return s;
  };
  const Image by_u = render(box({}));
  EXPECT_LT(shape_image_difference(by_u, render(box({1, 0, 0}))).max, 2e-3);
  EXPECT_GT(shape_image_difference(by_u, render(box({0, 0, 1}))).max, 0.1);
}

TEST(ShapeTangentRender, RayTracedBoxFollowsItsFaces) { expect_box_follows_its_faces(shape_raytrace); }
TEST(ShapeTangentRender, RasterBoxFollowsItsFaces) { expect_box_follows_its_faces(shape_raster); }

// The teapot against a mesh of its tessellation whose texture coordinates are the patches' (u, v):
// the mesh's tangents (Lengyel's, from the uvs) approximate the patches' ∂P/∂u, so the pictures
// agree but for the discretisation; a mesh without uvs (the old default ŷ × n) does not.
template <typename Render> void expect_teapot_follows_its_patches(Render render) {
  const int steps = 12;
  auto teapot_scene = [&](Shape shape) {
    Scene s = brushed_scene(std::move(shape), {}, scale3d(0.5, 0.5, 0.5));
    s.objects[0].tessellation = steps;
    s.camera.eye = {0, 2.5, 3.5};
    s.camera.target = {0, 0.7, 0};
    s.lights[0].position = {2, 3, 1};
    s.image.width = 96;
    s.image.height = 72;
    return s;
  };
  auto mesh = std::make_shared<Mesh>(tessellate(teapot_patches(), {steps, steps, true}));
  auto bare = std::make_shared<Mesh>(*mesh);
  bare->texcoords.clear();
  bare->texcoord_indices.clear();
  const Image patches = render(teapot_scene(TeapotShape{}));
  const ImageDifference mapped = shape_image_difference(patches, render(teapot_scene(MeshShape{"", mesh})));
  const ImageDifference old_default = shape_image_difference(patches, render(teapot_scene(MeshShape{"", bare})));
  EXPECT_LT(mapped.mean, 1e-3);
  EXPECT_GT(old_default.mean, 5 * mapped.mean);
  EXPECT_GT(old_default.max, 0.1);
}

TEST(ShapeTangentRender, RayTracedTeapotFollowsItsPatches) { expect_teapot_follows_its_patches(shape_raytrace); }
TEST(ShapeTangentRender, RasterTeapotFollowsItsPatches) { expect_teapot_follows_its_patches(shape_raster); }

}  // namespace
}  // namespace softgfx
