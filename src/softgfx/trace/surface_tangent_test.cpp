// The ray tracer's u directions at hits on the analytic shapes (SceneAccel::surface), derived by
// hand under transforms: a quad's edge1 (a mirrored quad's too), a box face's u axis (to the right
// seen from outside, +x on top and bottom), a sphere's longitude; and none for isotropic materials.
#include <softgfx/trace/scene_accel.h>

#include <cmath>

#include <gtest/gtest.h>

#include <softgfx/math/transform3d.h>
#include <softgfx/scene/scene.h>

namespace softgfx::trace {
namespace {

Scene one_shape_scene(Shape shape, const Mat4& transform, ReflectionModel model) {
  Scene s;
  Material m;
  m.name = "m";
  m.model = model;
  s.materials.push_back(m);
  SceneObject o;
  o.name = "shape";
  o.shape = std::move(shape);
  o.transform = transform;
  s.objects.push_back(o);
  return s;
}

// The surface where the ray from `from` toward `to` first meets the scene's one object.
SurfacePoint hit_surface(const Scene& s, Vec3 from, Vec3 to) {
  const SceneAccel accel(scene_geometry(s));
  Ray r{to_float(from), to_float(normalize(to - from))};
  Hit h;
  EXPECT_TRUE(accel.intersect(r, h));
  return accel.surface(r, h);
}

void expect_hit_tangent(const SurfacePoint& sp, Vec3 want, const std::string& what) {
  EXPECT_NEAR(sp.tangent.x, want.x, 1e-6) << what;
  EXPECT_NEAR(sp.tangent.y, want.y, 1e-6) << what;
  EXPECT_NEAR(sp.tangent.z, want.z, 1e-6) << what;
}

TEST(SurfaceTangent, QuadTakesItsFirstEdge) {
  const QuadShape q{{-1, 0, 1}, {2, 0, 0}, {0, 0, -2}};  // facing +y, u along x
  expect_hit_tangent(hit_surface(one_shape_scene(q, Mat4::identity(), ReflectionModel::Ward), {0.2, 5, 0.3}, {0.2, 0, 0.3}),
                 {1, 0, 0}, "quad");
  // Turned 90° about y: edge1 = (2, 0, 0) → (0, 0, −2).
  expect_hit_tangent(hit_surface(one_shape_scene(q, rotate_y(90), ReflectionModel::Ward), {0.2, 5, 0.3}, {0.2, 0, 0.3}),
                 {0, 0, -1}, "turned quad");
  // Mirrored in x: the tracer exchanges the edges to keep the front; u stays along edge1's image.
  expect_hit_tangent(hit_surface(one_shape_scene(q, scale3d(-1, 1, 1), ReflectionModel::AshikhminShirley), {0.2, 5, 0.3},
                             {0.2, 0, 0.3}),
                 {-1, 0, 0}, "mirrored quad");
}

TEST(SurfaceTangent, BoxFacesTakeTheirUAxes) {
  // [−1, 1]³ turned 90° about z (x → y, y → −x), at x = 10.  By hand: the world +x face was the
  // −y face (u = +x → +y); +y was +x (u = −z, unchanged by the turn); +z was +z (u = +x → +y);
  // −x was +y (u = +x → +y).
  const Scene s = one_shape_scene(BoxShape{{-1, -1, -1}, {1, 1, 1}}, translate3d(10, 0, 0) * rotate_z(90),
                                  ReflectionModel::Ward);
  const Vec3 c{10, 0, 0};
  expect_hit_tangent(hit_surface(s, c + Vec3{5, 0.2, 0.1}, c + Vec3{0, 0.2, 0.1}), {0, 1, 0}, "+x face");
  expect_hit_tangent(hit_surface(s, c + Vec3{0.2, 5, 0.1}, c + Vec3{0.2, 0, 0.1}), {0, 0, -1}, "+y face");
  expect_hit_tangent(hit_surface(s, c + Vec3{0.2, 0.1, 5}, c + Vec3{0.2, 0.1, 0}), {0, 1, 0}, "+z face");
  expect_hit_tangent(hit_surface(s, c + Vec3{-5, 0.2, 0.1}, c + Vec3{0, 0.2, 0.1}), {0, 1, 0}, "−x face");
}

TEST(SurfaceTangent, SphereTakesItsLongitude) {
  // Unit sphere turned 90° about x (its y axis → z), at z = −10: u along ẑ × n.
  const Scene s = one_shape_scene(SphereShape{{0, 0, 0}, 1}, translate3d(0, 0, -10) * rotate_x(90), ReflectionModel::Ward);
  for (Vec3 aim : {Vec3{0.5, 0.3, -10}, Vec3{-0.2, 0.6, -10}, Vec3{0.1, -0.4, -10}}) {
    const SurfacePoint sp = hit_surface(s, {0, 0, 0}, aim);
    const Vec3 n = to_double(sp.geometric_normal);
    expect_hit_tangent(sp, normalize(cross(Vec3{0, 0, 1}, n)), "sphere");
  }
}

TEST(SurfaceTangent, IsotropicMaterialsGetNone) {
  const Shape shapes[] = {QuadShape{{-1, 0, 1}, {2, 0, 0}, {0, 0, -2}}, BoxShape{{-1, -1, -1}, {1, 1, 1}},
                          SphereShape{{0, 0, 0}, 1}};
  for (const Shape& sh : shapes) {
    const SurfacePoint sp = hit_surface(one_shape_scene(sh, Mat4::identity(), ReflectionModel::Phong), {0.2, 5, 0.3},
                                        {0.2, 0, 0.3});
    EXPECT_EQ(sp.tangent, Vec3f{}) << shape_name(sh);
  }
  // An anisotropic material with a "tangent" of its own needs no u direction either.
  Scene named = one_shape_scene(shapes[0], Mat4::identity(), ReflectionModel::Ward);
  named.materials[0].tangent = {0, 0, 1};
  EXPECT_EQ(hit_surface(named, {0.2, 5, 0.3}, {0.2, 0, 0.3}).tangent, Vec3f{});
}

}  // namespace
}  // namespace softgfx::trace
