#include <softgfx/trace/triangle.h>

#include <gtest/gtest.h>

#include <random>

#include <softgfx/trace/detail/testing.h>

namespace softgfx::trace {
namespace {

// The triangle (0,0,0), (1,0,0), (0,1,0) in the plane z = 0; its normal (v1−v0)×(v2−v0) = +z.
const Vec3f kV0{0, 0, 0}, kV1{1, 0, 0}, kV2{0, 1, 0};

bool shoot(Vec3f org, Vec3f dir, TriangleHit& h, float tmin = 0, float tmax = kInfinity) {
  const Ray r{org, dir, tmin, tmax};
  return intersect_triangle(r, TriangleRay(dir), kV0, kV1, kV2, h);
}

TEST(Triangle, HitsInteriorWithDistanceAndBarycentrics) {
  TriangleHit h;
  // From z = 2 straight down onto (0.25, 0.5): t = 2, weights (0.25, 0.25, 0.5) by hand.
  ASSERT_TRUE(shoot({0.25f, 0.5f, 2}, {0, 0, -1}, h));
  EXPECT_FLOAT_EQ(h.t, 2.0f);
  EXPECT_NEAR(h.b0, 0.25f, 1e-7f);
  EXPECT_NEAR(h.b1, 0.25f, 1e-7f);
  EXPECT_NEAR(h.b2, 0.5f, 1e-7f);
  EXPECT_TRUE(h.front) << "the ray runs against the normal +z";
  // An unnormalised direction: t is in units of |dir|.
  ASSERT_TRUE(shoot({0.25f, 0.5f, 2}, {0, 0, -4}, h));
  EXPECT_FLOAT_EQ(h.t, 0.5f);
}

TEST(Triangle, BackFaceIsReported) {
  TriangleHit h;
  ASSERT_TRUE(shoot({0.2f, 0.2f, -3}, {0, 0, 1}, h));
  EXPECT_FLOAT_EQ(h.t, 3.0f);
  EXPECT_FALSE(h.front);
}

TEST(Triangle, EdgesAndVerticesBelongToTheTriangle) {
  TriangleHit h;
  // Every vertex and edge midpoint, hit straight on and obliquely.
  const Vec3f targets[] = {kV0, kV1, kV2, {0.5f, 0, 0}, {0, 0.5f, 0}, {0.5f, 0.5f, 0}};
  for (const Vec3f dir : {Vec3f{0, 0, -1}, Vec3f{0.3f, -0.2f, -1}, Vec3f{-1, 0.5f, -0.25f}}) {
    for (const Vec3f p : targets) {
      const Vec3f org = p - dir * 2.0f;
      ASSERT_TRUE(shoot(org, dir, h)) << "target " << p.x << "," << p.y << " dir " << dir.x << "," << dir.y << "," << dir.z;
      EXPECT_NEAR(h.t, 2.0f, 1e-6f);
    }
  }
}

TEST(Triangle, MissesJustOutsideAndBehind) {
  TriangleHit h;
  EXPECT_FALSE(shoot({0.5001f, 0.5001f, 1}, {0, 0, -1}, h)) << "beyond the hypotenuse";
  EXPECT_FALSE(shoot({-1e-6f, 0.5f, 1}, {0, 0, -1}, h)) << "left of the edge x = 0";
  EXPECT_FALSE(shoot({0.2f, 0.2f, 1}, {0, 0, 1}, h)) << "the triangle is behind the origin";
  EXPECT_FALSE(shoot({0.2f, 0.2f, 1}, {0, 0, -1}, h, 0, 0.99f)) << "beyond tmax";
  EXPECT_FALSE(shoot({0.2f, 0.2f, 1}, {0, 0, -1}, h, 1.01f)) << "before tmin";
  EXPECT_TRUE(shoot({0.2f, 0.2f, 1}, {0, 0, -1}, h, 1.0f, 1.0f)) << "the interval [tmin, tmax] is closed";
}

TEST(Triangle, GrazingRayInThePlaneMisses) {
  TriangleHit h;
  // Along the plane z = 0 through the interior: det = 0, no single hit point.
  EXPECT_FALSE(shoot({-1, 0.25f, 0}, {1, 0, 0}, h));
  // A degenerate (collinear) triangle never hits.
  const Ray r{{0.5f, 0, 1}, {0, 0, -1}};
  EXPECT_FALSE(intersect_triangle(r, TriangleRay(r.dir), {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, h));
}

TEST(Triangle, SharedEdgeIsNeverSlippedThrough) {
  // Two triangles sharing the diagonal (0,0)–(1,1) of the unit square: rays through points of
  // that diagonal in many directions hit at least one of them.
  const Vec3f a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0}, d{0, 1, 0};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  for (int k = 0; k < 20000; ++k) {
    const float s = u(rng);
    const Vec3f p{s, s, 0};
    Vec3f dir = testing::random_unit(rng);
    if (std::fabs(dir.z) < 1e-3f) continue;
    const Ray r{p - dir * 3.0f, dir};
    const TriangleRay pre(dir);
    TriangleHit h;
    const bool hit = intersect_triangle(r, pre, a, b, c, h) || intersect_triangle(r, pre, a, c, d, h);
    ASSERT_TRUE(hit) << "ray " << k << " through (" << s << "," << s << ") slipped through the shared edge";
  }
}

}  // namespace
}  // namespace softgfx::trace
