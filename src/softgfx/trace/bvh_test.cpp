#include <softgfx/trace/bvh.h>

#include <gtest/gtest.h>

#include <random>

#include <softgfx/trace/detail/testing.h>

namespace softgfx::trace {
namespace {

using testing::TriangleSoup;

struct Built {
  TriangleSoup soup;
  Bvh bvh;
};

Built build(TriangleSoup soup, BvhConfig config = {}) {
  std::vector<Aabb> boxes;
  std::vector<Vec3f> centers;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    Aabb b;
    for (Vec3f v : soup.triangle(f)) b.extend(v);
    boxes.push_back(b);
    centers.push_back(b.center());
  }
  Bvh bvh = build_bvh(boxes, centers, config);
  return {std::move(soup), std::move(bvh)};
}

float bvh_nearest(const Built& b, Ray ray) {
  const TriangleRay pre(ray.dir);
  b.bvh.intersect_nearest(ray, [&](std::uint32_t first, std::uint32_t count, Ray& r) {
    bool hit = false;
    for (std::uint32_t s = first; s < first + count; ++s) {
      const auto t = b.soup.triangle(b.bvh.prim_indices[s]);
      TriangleHit h;
      if (intersect_triangle(r, pre, t[0], t[1], t[2], h)) {
        r.tmax = h.t;
        hit = true;
      }
    }
    return hit;
  });
  return ray.tmax;
}

bool bvh_any(const Built& b, const Ray& ray) {
  const TriangleRay pre(ray.dir);
  return b.bvh.intersect_any(ray, [&](std::uint32_t first, std::uint32_t count, const Ray& r) {
    for (std::uint32_t s = first; s < first + count; ++s) {
      const auto t = b.soup.triangle(b.bvh.prim_indices[s]);
      TriangleHit h;
      if (intersect_triangle(r, pre, t[0], t[1], t[2], h)) return true;
    }
    return false;
  });
}

TriangleSoup random_triangles(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-10, 10), size(0.05f, 1.5f);
  TriangleSoup s;
  for (int k = 0; k < n; ++k) {
    const Vec3f c{pos(rng), pos(rng), pos(rng)};
    const auto base = std::uint32_t(s.vertices.size());
    for (int v = 0; v < 3; ++v) s.vertices.push_back(c + testing::random_unit(rng) * size(rng));
    s.faces.push_back({base, base + 1, base + 2});
  }
  return s;
}

void check_structure(const Bvh& bvh, std::size_t prims) {
  ASSERT_FALSE(bvh.nodes.empty());
  std::vector<int> seen(prims, 0);
  std::size_t leaves = 0;
  for (const BvhNode& n : bvh.nodes) {
    if (n.is_leaf()) {
      ++leaves;
      for (std::uint32_t s = n.index; s < n.index + n.count; ++s) ++seen[bvh.prim_indices[s]];
      continue;
    }
    for (std::uint32_t c : {n.index, n.index + 1}) {
      ASSERT_LT(c, bvh.nodes.size());
      const Aabb& cb = bvh.nodes[c].bounds;
      EXPECT_TRUE(n.bounds.contains(cb.lo) && n.bounds.contains(cb.hi)) << "child " << c << " sticks out of its parent";
    }
  }
  for (std::size_t p = 0; p < prims; ++p) EXPECT_EQ(seen[p], 1) << "primitive " << p << " in " << seen[p] << " leaves";
  EXPECT_EQ(bvh.nodes.size(), 2 * leaves - 1) << "a binary tree with L leaves has 2L − 1 nodes";
  EXPECT_EQ(bvh.leaf_count(), leaves);
  EXPECT_LE(bvh.depth, Bvh::kMaxDepth);
}

TEST(Bvh, StructureInvariants) {
  for (int n : {1, 2, 7, 100, 5000}) {
    const Built b = build(random_triangles(n, 11u + std::uint32_t(n)));
    SCOPED_TRACE(n);
    check_structure(b.bvh, b.soup.faces.size());
  }
  // All centroids in one point: no SAH plane separates them, the builder halves the range.
  TriangleSoup same;
  for (std::uint32_t k = 0; k < 40; ++k) {
    same.vertices.insert(same.vertices.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    same.faces.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  const Built b = build(same);
  check_structure(b.bvh, 40);
  for (const BvhNode& n : b.bvh.nodes) {
    if (n.is_leaf()) {
      EXPECT_LE(n.count, 8u);
    }
  }
}

TEST(Bvh, EmptyInputGivesAnEmptyTreeThatNothingHits) {
  const Bvh bvh = build_bvh({}, {});
  EXPECT_TRUE(bvh.empty());
  Ray r{{0, 0, 0}, {0, 0, 1}};
  EXPECT_FALSE(bvh.intersect_nearest(r, [](std::uint32_t, std::uint32_t, Ray&) { return true; }));
}

// The BVH must find exactly the hit that testing every triangle finds (same test, same float
// arithmetic, so the nearest distances are equal, not just close).
void expect_same_as_brute_force(const Built& b, std::uint32_t seed, int rays, Vec3f focus, float spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    const Vec3f org = focus + Vec3f{u(rng), u(rng), u(rng)} * spread;
    const Vec3f target = focus + Vec3f{u(rng), u(rng), u(rng)} * (spread * 0.3f);
    Ray ray{org, target - org};
    if (k % 3 == 0) ray.tmax = 0.7f;  // a shortened ray must still see only hits before tmax
    const float expected = testing::brute_force_nearest(b.soup, ray);
    const float got = bvh_nearest(b, ray);
    ASSERT_EQ(got, expected == kInfinity ? ray.tmax : expected) << "ray " << k;
    ASSERT_EQ(bvh_any(b, ray), expected != kInfinity) << "any-hit, ray " << k;
    hits += expected != kInfinity;
  }
  EXPECT_GT(hits, rays / 10) << "the test rays should mostly hit";
}

TEST(Bvh, NearestHitEqualsBruteForceOnRandomTriangles) {
  const Built b = build(random_triangles(2000, 5));
  expect_same_as_brute_force(b, 99, 2500, {0, 0, 0}, 15);
}

TEST(Bvh, NearestHitEqualsBruteForceOnAClosedMesh) {
  const Built b = build(testing::make_sphere({1, 2, 3}, 2, 24, 48, 0.2f, 3));
  expect_same_as_brute_force(b, 17, 2500, {1, 2, 3}, 4);
  BvhConfig leafy;
  leafy.max_leaf_size = 1;
  leafy.bins = 4;
  const Built c = build(testing::make_sphere({1, 2, 3}, 2, 24, 48, 0.2f, 3), leafy);
  check_structure(c.bvh, c.soup.faces.size());
  expect_same_as_brute_force(c, 18, 1000, {1, 2, 3}, 4);
}

TEST(Bvh, WatertightFromInsideAClosedSphere) {
  // Rays from inside a closed tessellated (and perturbed) sphere aimed exactly at its vertices
  // and at points of its edges always hit: nothing slips through a shared edge or vertex.
  for (float jitter : {0.0f, 0.15f}) {
    const Built b = build(testing::make_sphere({0.3f, -0.2f, 0.1f}, 1.7f, 24, 48, jitter, 21));
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-0.8f, 0.8f), w(0, 1);
    int misses = 0, rays = 0;
    for (std::size_t f = 0; f < b.soup.faces.size(); ++f) {
      const auto t = b.soup.triangle(f);
      for (int k = 0; k < 3; ++k) {
        const Vec3f org = Vec3f{0.3f, -0.2f, 0.1f} + Vec3f{u(rng), u(rng), u(rng)};
        const float s = w(rng);
        for (Vec3f target : {t[std::size_t(k)], t[std::size_t(k)] * s + t[std::size_t((k + 1) % 3)] * (1 - s)}) {
          ++rays;
          if (bvh_nearest(b, {org, target - org}) == kInfinity) ++misses;
        }
      }
    }
    EXPECT_EQ(misses, 0) << misses << " of " << rays << " rays escaped (jitter " << jitter << ")";
  }
}

}  // namespace
}  // namespace softgfx::trace
