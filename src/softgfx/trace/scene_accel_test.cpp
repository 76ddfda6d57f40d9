#include <softgfx/trace/scene_accel.h>

#include <gtest/gtest.h>

#include <random>

#include <softgfx/math/transform3d.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/trace/detail/testing.h>

namespace softgfx::trace {
namespace {

TEST(SceneAccel, MixedPrimitivesNearestFirst) {
  SceneGeometry g;
  g.add_sphere({0, 0, 10}, 1, Mat4::identity(), {0, true});
  g.add_quad({-5, -5, 20}, {10, 0, 0}, {0, 10, 0}, {1, false});
  g.add_box({-1, -1, 4}, {1, 1, 6}, Mat4::identity(), {2, true});
  g.add_triangle({-1, -1, 2}, {1, -1, 2}, {0, 1, 2}, {3, false});
  const SceneAccel accel(std::move(g));
  // Down the z axis: triangle (z = 2), box (z = 4), sphere (z = 9), quad (z = 20).
  Ray r{{0, 0, 0}, {0, 0, 1}};
  Hit h;
  ASSERT_TRUE(accel.intersect(r, h));
  EXPECT_FLOAT_EQ(h.t, 2);
  EXPECT_EQ(accel.surface(r, h).tag.object, 3u);
  // Beside the triangle (x = 0.9, y = 0.9 is outside it) but inside the box.
  r = {{0.9f, 0.9f, 0}, {0, 0, 1}};
  ASSERT_TRUE(accel.intersect(r, h));
  EXPECT_FLOAT_EQ(h.t, 4);
  SurfacePoint sp = accel.surface(r, h);
  EXPECT_EQ(sp.tag.object, 2u);
  EXPECT_NEAR(sp.geometric_normal.z, -1, 1e-6f);
  EXPECT_FLOAT_EQ(sp.position.z, 4);
  // Start behind the box: the sphere at 9.
  r = {{0, 0, 7}, {0, 0, 1}};
  ASSERT_TRUE(accel.intersect(r, h));
  EXPECT_FLOAT_EQ(h.t, 2);
  sp = accel.surface(r, h);
  EXPECT_NEAR(sp.position.z, 9, 1e-6f);
  EXPECT_NEAR(sp.geometric_normal.z, -1, 1e-6f);
  // Shadow query bounded before the quad: only the quad would be there.
  EXPECT_FALSE(accel.occluded({{3, 3, 0}, {0, 0, 1}, 0, 19.9f}));
  EXPECT_TRUE(accel.occluded({{3, 3, 0}, {0, 0, 1}, 0, 20.1f}));
}

TEST(SceneAccel, EllipsoidAndRotatedBox) {
  SceneGeometry g;
  // The unit sphere scaled by (3, 1, 1): it reaches x = ±3.
  g.add_sphere({0, 0, 0}, 1, scale3d(3, 1, 1), {0, true});
  // The box [−1, 1]³ rotated 45° about z, moved to y = 10: a corner points down at y = 10 − √2.
  g.add_box({-1, -1, -1}, {1, 1, 1}, translate3d(0, 10, 0) * rotate_z(45), {1, true});
  const SceneAccel accel(std::move(g));
  Ray r{{-10, 0, 0}, {1, 0, 0}};
  Hit h;
  ASSERT_TRUE(accel.intersect(r, h));
  EXPECT_NEAR(h.t, 7, 1e-5f);
  SurfacePoint sp = accel.surface(r, h);
  EXPECT_NEAR(sp.position.x, -3, 1e-5f);
  EXPECT_NEAR(sp.geometric_normal.x, -1, 1e-5f);
  // Up the y axis from above the ellipsoid: the rotated box's lower corner.
  r = {{0, 2, 0}, {0, 1, 0}};
  ASSERT_TRUE(accel.intersect(r, h));
  EXPECT_NEAR(h.t, 8 - std::sqrt(2.0f), 1e-5f);
  // Off-centre the ray meets a face whose normal is (±1, −1, 0)/√2.
  r = {{0.3f, 2, 0}, {0, 1, 0}};
  ASSERT_TRUE(accel.intersect(r, h));
  sp = accel.surface(r, h);
  EXPECT_NEAR(sp.geometric_normal.x, std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(sp.geometric_normal.y, -std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(sp.position.y, 10 - std::sqrt(2.0f) + 0.3f, 1e-5f);
}

TEST(SceneAccel, CullingIgnoresOnlyBackFacesOfClosedObjects) {
  SceneGeometry g;
  g.add_sphere({0, 0, 0}, 1, Mat4::identity(), {0, true});
  g.add_quad({-2, -2, 3}, {4, 0, 0}, {0, 4, 0}, {1, false});  // faces +z; seen from its back
  const SceneAccel accel(std::move(g));
  Hit h;
  Ray r{{0, 0, 0}, {0, 0, 1}};  // from inside the sphere
  ASSERT_TRUE(accel.intersect(r, h, CullMode::Off));
  EXPECT_FLOAT_EQ(h.t, 1);
  r = {{0, 0, 0}, {0, 0, 1}};
  ASSERT_TRUE(accel.intersect(r, h, CullMode::Auto));
  EXPECT_FLOAT_EQ(h.t, 3) << "the sphere's inside is culled, the open quad's back is kept";
}

TEST(SceneAccel, NearestHitEqualsBruteForceOnTheTeapot) {
  // A real model: the Utah teapot's tessellation (thin spout, handle, lid knob: many rays graze
  // or pass close to thin features).
  SceneObject obj;
  obj.shape = TeapotShape{};
  obj.tessellation = 8;  // 8 × 8 quads per patch: 4k triangles, enough for the brute force
  const TriangleMesh tm = tessellate(obj);
  testing::TriangleSoup soup;
  soup.vertices = tm.positions;
  soup.faces = tm.triangles;
  SceneGeometry g;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto t = soup.triangle(f);
    g.add_triangle(t[0], t[1], t[2], PrimTag{0, false});
  }
  const SceneAccel accel(std::move(g));
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0;
  for (int k = 0; k < 1500; ++k) {
    const Vec3f org = Vec3f{u(rng), u(rng) + 1, u(rng)} * 5.0f;
    const Vec3f target = Vec3f{u(rng) * 3, u(rng) * 1.5f + 1.5f, u(rng) * 2};
    Ray r{org, target - org};
    const float expected = testing::brute_force_nearest(soup, r);
    Hit h;
    const bool hit = accel.intersect(r, h);
    ASSERT_EQ(hit, expected != kInfinity) << "ray " << k;
    if (hit) {
      ASSERT_EQ(h.t, expected) << "ray " << k;
    }
    ASSERT_EQ(accel.occluded({org, target - org}), hit) << "ray " << k;
    hits += hit;
  }
  EXPECT_GT(hits, 500);
}

TEST(SceneAccel, OffsetOriginNeverReHitsItsOwnSurface) {
  // Secondary rays from hits on a far-away, large-coordinate mesh leave it cleanly in both
  // directions (reflection side and transmission side) without a fixed epsilon.
  for (float scale : {1e-3f, 1.0f, 1e3f}) {
    const auto soup = testing::make_sphere(Vec3f{1, 2, 3} * scale, 1.0f * scale, 16, 32);
    SceneGeometry g;
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      const auto t = soup.triangle(f);
      g.add_triangle(t[0], t[1], t[2], PrimTag{0, true});
    }
    const SceneAccel accel(std::move(g));
    std::mt19937 rng(3);
    int self_hits = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec3f dir = testing::random_unit(rng);
      Ray r{Vec3f{1, 2, 3} * scale - dir * (3.0f * scale), dir};
      Hit h;
      if (!accel.intersect(r, h)) continue;
      const SurfacePoint sp = accel.surface(r, h);
      // Leave on the outside (a reflection) and on the inside (a refraction)
      const Vec3f n = sp.geometric_normal;
      const Vec3f out = offset_ray_origin(sp.position, n);
      Ray refl{out, n + testing::random_unit(rng) * 0.9f};
      Hit h2;
      if (accel.intersect(refl, h2) && accel.surface(refl, h2).position.x == sp.position.x) ++self_hits;
      Ray in{offset_ray_origin(sp.position, -n), dir};
      ASSERT_TRUE(accel.intersect(in, h2)) << "the inward ray must reach the far side";
      EXPECT_GT(h2.t, 0.1f * scale) << "the inward ray re-hit the surface it left, ray " << k;
    }
    EXPECT_EQ(self_hits, 0) << "scale " << scale;
  }
}

}  // namespace
}  // namespace softgfx::trace
