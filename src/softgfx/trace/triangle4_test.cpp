// The 4-wide triangle test against its scalar twin and against the one-triangle test: the same
// lanes hit, and every float of every lane the same, bit for bit.
#include <softgfx/trace/triangle4.h>

#include <gtest/gtest.h>

#include <bit>
#include <random>

#include <softgfx/trace/detail/testing.h>

namespace softgfx::trace {
namespace {

void put(Triangle4& q, int lane, Vec3f v0, Vec3f v1, Vec3f v2) {
  for (std::size_t a = 0; a < 3; ++a) {
    q.v[0][a][lane] = v0[a];
    q.v[1][a][lane] = v1[a];
    q.v[2][a][lane] = v2[a];
  }
}

Vec3f vertex(const Triangle4& q, int k, int lane) { return {q.v[k][0][lane], q.v[k][1][lane], q.v[k][2][lane]}; }

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// Compares intersect4 with intersect4_scalar and, lane by lane, with intersect_triangle; returns
// the number of lanes hit.
int check_block(const Ray& ray, const Triangle4& q, unsigned lanes, const std::string& what) {
  const TriangleRay pre(ray.dir);
  Triangle4Hits fast, twin;
  const unsigned mf = intersect4(ray, pre, q, lanes, fast), ms = intersect4_scalar(ray, pre, q, lanes, twin);
  EXPECT_EQ(mf, ms) << what;
  EXPECT_EQ(mf & ~lanes, 0u) << what << ": a lane not in use was reported";
  int hits = 0;
  for (int l = 0; l < 4; ++l) {
    TriangleHit one;
    const bool hit1 = (lanes >> l & 1u) && intersect_triangle(ray, pre, vertex(q, 0, l), vertex(q, 1, l), vertex(q, 2, l), one);
    EXPECT_EQ(bool(mf >> l & 1u), hit1) << what << " lane " << l;
    if (!(mf >> l & 1u) || !(ms >> l & 1u)) continue;
    ++hits;
    const TriangleEdges a = fast.lane(l), b = twin.lane(l);
    EXPECT_EQ(bits(a.u), bits(b.u)) << what;
    EXPECT_EQ(bits(a.v), bits(b.v)) << what;
    EXPECT_EQ(bits(a.w), bits(b.w)) << what;
    EXPECT_EQ(bits(a.det), bits(b.det)) << what;
    EXPECT_EQ(bits(a.t_scaled), bits(b.t_scaled)) << what;
    if (!hit1) continue;
    TriangleHit h;
    triangle_hit(a, h);
    EXPECT_EQ(bits(h.t), bits(one.t)) << what;
    EXPECT_EQ(bits(h.b1), bits(one.b1)) << what;
    EXPECT_EQ(bits(h.b2), bits(one.b2)) << what;
    EXPECT_EQ(h.front, one.front) << what;
  }
  return hits;
}

TEST(Triangle4, HandCaseHitsOnlyTheLaneInTheRaysPath) {
  // Lane 2 is the unit right triangle in z = 0; the others are shifted off the ray's path.  From
  // z = 2 straight down onto (0.25, 0.5): t = 2, weights (0.25, 0.25, 0.5), front face (by hand).
  Triangle4 q;
  for (int l = 0; l < 4; ++l) {
    const Vec3f shift{l == 2 ? 0.0f : 5.0f + float(l), 0, 0};
    put(q, l, Vec3f{0, 0, 0} + shift, Vec3f{1, 0, 0} + shift, Vec3f{0, 1, 0} + shift);
  }
  const Ray ray{{0.25f, 0.5f, 2}, {0, 0, -1}, 0, kInfinity};
  Triangle4Hits out;
  ASSERT_EQ(intersect4(ray, TriangleRay(ray.dir), q, 0xfu, out), 1u << 2);
  TriangleHit h;
  triangle_hit(out.lane(2), h);
  EXPECT_FLOAT_EQ(h.t, 2.0f);
  EXPECT_NEAR(h.b1, 0.25f, 1e-7f);
  EXPECT_NEAR(h.b2, 0.5f, 1e-7f);
  EXPECT_TRUE(h.front);
  // Masked off, the lane is not reported; an interval that ends before t = 2 rejects it.
  EXPECT_EQ(intersect4(ray, TriangleRay(ray.dir), q, 0xbu, out), 0u);
  EXPECT_EQ(intersect4({ray.org, ray.dir, 0, 1.5f}, TriangleRay(ray.dir), q, 0xfu, out), 0u);
  EXPECT_EQ(check_block(ray, q, 0xfu, "hand case"), 1);
}

TEST(Triangle4, RandomBlocksAreTheScalarTestsBitForBit) {
  // Random triangles around the origin and rays aimed into them from every side, with intervals
  // that cut some hits off: every lane as the one-triangle test decides it.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0;
  for (int n = 0; n < 20000; ++n) {
    Triangle4 q;
    for (int l = 0; l < 4; ++l) put(q, l, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
    const Vec3f org = testing::random_unit(rng) * (2.0f + 3.0f * (u(rng) + 1));
    const Vec3f target{0.5f * u(rng), 0.5f * u(rng), 0.5f * u(rng)};
    const float tmax = n % 3 == 0 ? kInfinity : 1.0f + 0.2f * u(rng);
    const float tmin = n % 5 == 0 ? 0.8f : 0.0f;
    const unsigned lanes = n % 7 == 0 ? 0x5u : 0xfu;
    hits += check_block({org, target - org, tmin, tmax}, q, lanes, "random block " + std::to_string(n));
  }
  EXPECT_GT(hits, 5000);
}

TEST(Triangle4, SharedEdgesAndVerticesOfAClosedMeshAreNeverSlippedThrough) {
  // A closed sphere's triangles four at a time (neighbours side by side), rays through its
  // vertices and the midpoints of its edges, where the edge functions are 0 or decided by their
  // sign alone; each ray from outside towards the centre hits at least one triangle.
  const testing::TriangleSoup s = testing::make_sphere({0.1f, -0.2f, 0.3f}, 1.5f, 12, 20, 0.1f, 7);
  std::mt19937 rng(5);
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const auto tri = s.triangle(f);
    for (int target = 0; target < 4; ++target) {
      const Vec3f p = target < 3 ? tri[std::size_t(target)] : (tri[0] + tri[1]) * 0.5f;
      const Vec3f org = p + testing::random_unit(rng) * 0.01f + (p - Vec3f{0.1f, -0.2f, 0.3f}) * 2.0f;
      const Ray ray{org, p - org, 0, kInfinity};
      int any = 0;
      for (std::size_t first = 0; first < s.faces.size(); first += 4) {
        Triangle4 q;
        unsigned lanes = 0;
        for (int l = 0; l < 4 && first + std::size_t(l) < s.faces.size(); ++l) {
          const auto t = s.triangle(first + std::size_t(l));
          put(q, l, t[0], t[1], t[2]);
          lanes |= 1u << l;
        }
        any += check_block(ray, q, lanes, "sphere face " + std::to_string(f));
      }
      EXPECT_GT(any, 0) << "face " << f << " target " << target;
    }
  }
}

}  // namespace
}  // namespace softgfx::trace
