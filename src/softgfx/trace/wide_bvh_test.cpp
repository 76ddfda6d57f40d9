#include <softgfx/trace/wide_bvh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include <softgfx/trace/detail/testing.h>
#include <softgfx/trace/scene_accel.h>

namespace softgfx::trace {
namespace {

using testing::TriangleSoup;

struct Built {
  TriangleSoup soup;
  Bvh bvh;
  WideBvh wide;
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
  WideBvh wide(bvh);
  return {std::move(soup), std::move(bvh), std::move(wide)};
}

TriangleSoup random_triangles(int n, std::uint32_t seed, float extent = 10) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-extent, extent), size(0.05f, 1.5f);
  TriangleSoup s;
  for (int k = 0; k < n; ++k) {
    const Vec3f c{pos(rng), pos(rng), pos(rng)};
    const auto base = std::uint32_t(s.vertices.size());
    for (int v = 0; v < 3; ++v) s.vertices.push_back(c + testing::random_unit(rng) * size(rng));
    s.faces.push_back({base, base + 1, base + 2});
  }
  return s;
}

// A torus of `rings` × `segments` quads (two triangles each), vertices shared: closed.
TriangleSoup make_torus(float major, float minor, int rings, int segments) {
  TriangleSoup s;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double u = 2 * pi * i / rings, v = 2 * pi * j / segments;
      const double r = major + minor * std::cos(v);
      s.vertices.push_back({float(r * std::cos(u)), float(minor * std::sin(v)), float(r * std::sin(u))});
    }
  auto at = [&](int i, int j) { return std::uint32_t((i % rings) * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      s.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

// Overlapping random triangles all in the plane z = (x + y)/4 (their vertices rounded to float):
// a ray meets several of them at distances equal up to rounding, so which one the traversal
// reports depends on the order of the leaves.  (In an axis-aligned plane every box would be entered
// at the same distance, and both orders would fall back on the same tie-break.)
TriangleSoup coplanar_overlaps(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-3, 3), off(-1.5f, 1.5f);
  TriangleSoup s;
  for (int k = 0; k < n; ++k) {
    const float cx = pos(rng), cy = pos(rng);
    const auto base = std::uint32_t(s.vertices.size());
    for (int v = 0; v < 3; ++v) {
      const float x = cx + off(rng), y = cy + off(rng);
      s.vertices.push_back({x, y, 0.25f * (x + y)});
    }
    s.faces.push_back({base, base + 1, base + 2});
  }
  return s;
}

// What a traversal did: the leaves it visited in order, and the nearest hit with its triangle
// and barycentrics (the last accepted one wins a tie, as in SceneAccel's leaf test).
struct Trace {
  std::vector<std::uint32_t> leaves;
  float t = kInfinity;
  std::uint32_t slot = ~0u;
  float b1 = 0, b2 = 0;
  bool any = false;
};

template <typename Tree>
Trace nearest(const Built& b, const Tree& tree, Ray ray) {
  const TriangleRay pre(ray.dir);
  Trace tr;
  tree.intersect_nearest(ray, [&](std::uint32_t first, std::uint32_t count, Ray& r) {
    tr.leaves.push_back(first);
    bool hit = false;
    for (std::uint32_t s = first; s < first + count; ++s) {
      const auto t = b.soup.triangle(b.bvh.prim_indices[s]);
      TriangleHit h;
      if (intersect_triangle(r, pre, t[0], t[1], t[2], h)) {
        r.tmax = tr.t = h.t;
        tr.slot = s;
        tr.b1 = h.b1;
        tr.b2 = h.b2;
        hit = true;
      }
    }
    return hit;
  });
  return tr;
}

template <typename Tree>
Trace any(const Built& b, const Tree& tree, const Ray& ray, bool stop) {
  const TriangleRay pre(ray.dir);
  Trace tr;
  tr.any = tree.intersect_any(ray, [&](std::uint32_t first, std::uint32_t count, const Ray& r) {
    tr.leaves.push_back(first);
    for (std::uint32_t s = first; s < first + count; ++s) {
      const auto t = b.soup.triangle(b.bvh.prim_indices[s]);
      TriangleHit h;
      if (intersect_triangle(r, pre, t[0], t[1], t[2], h)) return stop;
    }
    return false;
  });
  return tr;
}

Ray random_ray(std::mt19937& rng, Vec3f focus, float spread, int k) {
  std::uniform_real_distribution<float> u(-1, 1);
  const Vec3f org = focus + Vec3f{u(rng), u(rng), u(rng)} * spread;
  const Vec3f target = focus + Vec3f{u(rng), u(rng), u(rng)} * (spread * 0.3f);
  Ray ray{org, target - org};
  if (k % 5 == 1) ray.dir.x = 0;  // axis-parallel directions: 1/0 replaced by ±FLT_MAX
  if (k % 7 == 2) ray.dir = {0, 0, ray.dir.z < 0 ? -1.0f : 1.0f};
  if (k % 3 == 0) ray.tmax = 0.7f * spread;
  if (k % 4 == 3) ray.tmin = 0.2f * spread;
  return ray;
}

// The wide traversal makes the binary one's decisions: the same leaves in the same order, hence
// the same hit, bit for bit, ties included.
void expect_same_traversal(const Built& b, std::uint32_t seed, int rays, Vec3f focus, float spread,
                           bool exact_brute_force = true, int min_hits = 0) {
  std::mt19937 rng(seed);
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    const Ray ray = random_ray(rng, focus, spread, k);
    const Trace bin = nearest(b, b.bvh, ray), wide = nearest(b, b.wide, ray);
    ASSERT_EQ(wide.leaves, bin.leaves) << "ray " << k;
    ASSERT_EQ(std::memcmp(&wide.t, &bin.t, sizeof(float)), 0) << "ray " << k;
    ASSERT_EQ(wide.slot, bin.slot) << "ray " << k;
    ASSERT_EQ(wide.b1, bin.b1) << "ray " << k;
    ASSERT_EQ(wide.b2, bin.b2) << "ray " << k;
    hits += bin.t != kInfinity;
    // Any-hit: the same leaves entered (the callback never stops it), in another order; and the
    // same answer when it stops at the first hit.
    for (bool stop : {false, true}) {
      Trace ab = any(b, b.bvh, ray, stop), aw = any(b, b.wide, ray, stop);
      ASSERT_EQ(aw.any, ab.any) << "any-hit, ray " << k;
      if (stop) continue;
      std::sort(ab.leaves.begin(), ab.leaves.end());
      std::sort(aw.leaves.begin(), aw.leaves.end());
      ASSERT_EQ(aw.leaves, ab.leaves) << "any-hit, ray " << k;
    }
    // The binary result is the brute-force nearest distance (so the comparison is not vacuous)
    const float brute = testing::brute_force_nearest(b.soup, ray);
    if (exact_brute_force) {
      ASSERT_EQ(bin.t, brute) << "ray " << k;
    } else if (brute != kInfinity) {
      ASSERT_NEAR(bin.t, brute, 1e-5f * brute) << "ray " << k;
    } else {
      ASSERT_EQ(bin.t, kInfinity) << "ray " << k;
    }
  }
  EXPECT_GE(hits, min_hits) << "too few rays hit for the test to mean much";
}

TEST(WideBvh, SameLeavesAndHitsAsTheBinaryTraversalOnMeshes) {
  expect_same_traversal(build(testing::make_sphere({0, 0, 0}, 2, 40, 60, 0.05f, 3)), 21, 3000, {0, 0, 0}, 6, true, 600);
  expect_same_traversal(build(make_torus(3, 1, 48, 24)), 22, 3000, {0, 0, 0}, 8, true, 600);
  expect_same_traversal(build(random_triangles(3000, 5)), 23, 2000, {0, 0, 0}, 14, true, 400);
  // Small leaves make deep trees with leaf children at every level (lanes repeated)
  expect_same_traversal(build(random_triangles(700, 6), {16, 1, 1, 1}), 24, 2000, {0, 0, 0}, 14, true, 200);
  expect_same_traversal(build(random_triangles(3, 7)), 25, 500, {0, 0, 0}, 14);
}

TEST(WideBvh, TiesAreDecidedAsByTheBinaryTraversal) {
  const Built b = build(coplanar_overlaps(600, 31), {16, 2, 1, 1});
  expect_same_traversal(b, 32, 3000, {0, 0, 0}, 5, false, 300);
  // The ties are real: many rays meet several triangles, which lie in different leaves.
  std::mt19937 rng(33);
  std::uniform_real_distribution<float> u(-2.5f, 2.5f);
  int several = 0, other_order = 0;
  for (int k = 0; k < 500; ++k) {
    const Ray ray{{u(rng), u(rng), 4}, {0.3f * u(rng), 0.3f * u(rng), -1}};
    const TriangleRay pre(ray.dir);
    int n = 0;
    for (std::size_t f = 0; f < b.soup.faces.size(); ++f) {
      const auto t = b.soup.triangle(f);
      TriangleHit h;
      n += intersect_triangle(ray, pre, t[0], t[1], t[2], h);
    }
    several += n >= 2;
    ASSERT_EQ(nearest(b, b.wide, ray).slot, nearest(b, b.bvh, ray).slot);
    // The wide tree's own order (intersect_sorted, last accepted wins) decides some of them
    // otherwise: why SceneAccel::intersect falls back to the binary order on near ties.
    Ray rs = ray;
    std::uint32_t slot = ~0u;
    b.wide.intersect_sorted(rs, [&](std::uint32_t first, std::uint32_t count, Ray& r) {
      for (std::uint32_t sl = first; sl < first + count; ++sl) {
        const auto t = b.soup.triangle(b.bvh.prim_indices[sl]);
        TriangleHit h;
        if (intersect_triangle(r, pre, t[0], t[1], t[2], h)) {
          r.tmax = h.t;
          slot = sl;
        }
      }
      return false;
    });
    other_order += slot != nearest(b, b.bvh, ray).slot;
  }
  EXPECT_GT(several, 250);
  EXPECT_GT(other_order, 0);
}

TEST(WideBvh, SingleLeafAndEmptyTrees) {
  const Built one = build(random_triangles(1, 8));
  EXPECT_TRUE(one.wide.nodes.empty());
  expect_same_traversal(one, 26, 300, {0, 0, 0}, 14);
  const WideBvh empty{Bvh{}};
  EXPECT_TRUE(empty.empty());
  Ray r{{0, 0, 0}, {0, 0, 1}};
  EXPECT_FALSE(empty.intersect_nearest(r, [](std::uint32_t, std::uint32_t, Ray&) { return true; }));
  EXPECT_FALSE(empty.intersect_any(r, [](std::uint32_t, std::uint32_t, const Ray&) { return true; }));
}

// Walks the wide tree beside the binary one: every wide node stands for a binary inner node N,
// its halves for N's children, its lanes for their children (or the leaf child itself).
void check_node(const Built& b, std::uint32_t w, std::uint32_t n, std::mt19937& rng, int& checked) {
  const WideBvhNode& node = b.wide.nodes[w];
  const BvhNode& bn = b.bvh.nodes[n];
  ASSERT_FALSE(bn.is_leaf());
  for (int r = 0; r < 4; ++r) {
    Ray ray = random_ray(rng, bn.bounds.center(), 2 * length(bn.bounds.extent()) + 1e-3f, r + checked);
    const Vec3f inv = safe_inverse(ray.dir);
    WideSlabs fast, twin;
    WideBvh::slabs(node, ray.org, inv, ray.tmin, fast);
    WideBvh::slabs_scalar(node, ray.org, inv, ray.tmin, twin);
    ASSERT_EQ(std::memcmp(&fast, &twin, sizeof(WideSlabs)), 0) << "AVX2 and scalar slabs differ";
    // Against the binary slab test of each child's and grandchild's own box
    for (int half = 0; half < 2; ++half) {
      const std::uint32_t c = bn.index + std::uint32_t(half);
      const BvhNode& child = b.bvh.nodes[c];
      auto expect_box = [&](const Aabb& box, float near, float far) {
        const float expected = slab_entry(box, ray.org, inv, ray.tmin, ray.tmax);
        const bool enters = near <= std::min(far, ray.tmax) * kSlabFarScale;
        ASSERT_EQ(enters, expected != kInfinity);
        if (enters) {
          ASSERT_EQ(near, expected);
        }
      };
      expect_box(child.bounds, twin.half_near[half], twin.half_far[half]);
      for (int k = 0; k < 2; ++k) {
        const int l = 2 * half + k;
        const BvhNode& g = child.is_leaf() ? child : b.bvh.nodes[child.index + std::uint32_t(k)];
        expect_box(g.bounds, twin.lane_near[l], twin.lane_far[l]);
      }
    }
  }
  ++checked;
  for (int half = 0; half < 2; ++half) {
    const BvhNode& child = b.bvh.nodes[bn.index + std::uint32_t(half)];
    EXPECT_EQ(node.expanded(half), !child.is_leaf());
    for (int k = 0; k < 2; ++k) {
      const int l = 2 * half + k;
      const std::uint32_t gi = child.is_leaf() ? bn.index + std::uint32_t(half) : child.index + std::uint32_t(k);
      const BvhNode& g = b.bvh.nodes[gi];
      ASSERT_EQ(node.count[l], g.count);
      if (g.is_leaf()) {
        ASSERT_EQ(node.ref[l], g.index);
      } else {
        check_node(b, node.ref[l], gi, rng, checked);
      }
    }
  }
}

TEST(WideBvh, BoxTestAgreesWithItsScalarTwinAndTheBinarySlabTest) {
  for (const Built& b : {build(random_triangles(3000, 9)), build(make_torus(3, 1, 32, 16), {16, 1, 1, 1})}) {
    std::mt19937 rng(41);
    int checked = 0;
    check_node(b, 0, 0, rng, checked);
    EXPECT_EQ(std::size_t(checked), b.wide.nodes.size()) << "every wide node is reached exactly once";
    EXPECT_LT(b.wide.nodes.size(), b.bvh.nodes.size() / 2);
  }
}

TEST(WideBvh, SceneAccelGivesTheBinaryTraversalsHits) {
  // Meshes, analytic shapes, culling: intersect (wide) against intersect_binary, field by field.
  SceneGeometry geo;
  const TriangleSoup torus = make_torus(2, 0.7f, 40, 20), soup = random_triangles(500, 12, 4);
  for (const TriangleSoup* s : {&torus, &soup})
    for (std::size_t f = 0; f < s->faces.size(); ++f) {
      const auto t = s->triangle(f);
      geo.add_triangle(t[0], t[1], t[2], {s == &torus ? 0u : 1u, s == &torus});
    }
  // Overlapping coplanar triangles (near ties: intersect falls back to the binary order there)
  const TriangleSoup flat = coplanar_overlaps(300, 13);
  for (std::size_t f = 0; f < flat.faces.size(); ++f) {
    const auto t = flat.triangle(f);
    geo.add_triangle(t[0] + Vec3f{0, 0, 5}, t[1] + Vec3f{0, 0, 5}, t[2] + Vec3f{0, 0, 5}, {5, false});
  }
  geo.add_sphere({0, 0, 0}, 1.0, Mat4::identity(), {2, true});
  geo.add_box({-1, -1, -4}, {1, 0.5, -3}, Mat4::identity(), {3, true});
  geo.add_quad({-5, -2, -5}, {10, 0, 0}, {0, 0, 10}, {4, false});
  const SceneAccel accel(std::move(geo));
  std::mt19937 rng(51);
  int hits = 0;
  for (int k = 0; k < 4000; ++k) {
    Ray ray = random_ray(rng, {0, 0, 0}, 8, k);
    if (k % 4 == 0) ray = {{0.5f * ray.org.x, 0.5f * ray.org.y, 9}, {0.05f * ray.dir.x, 0.05f * ray.dir.y, -1}};
    const CullMode cull = k % 2 ? CullMode::Auto : CullMode::Off;
    Ray rw = ray, rb = ray;
    Hit hw, hb;
    const bool w = accel.intersect(rw, hw, cull), b = accel.intersect_binary(rb, hb, cull);
    ASSERT_EQ(w, b) << "ray " << k;
    ASSERT_EQ(rw.tmax, rb.tmax);
    ASSERT_EQ(hw.t, hb.t);
    ASSERT_EQ(hw.slot, hb.slot);
    ASSERT_EQ(hw.u, hb.u);
    ASSERT_EQ(hw.v, hb.v);
    ASSERT_EQ(hw.front, hb.front);
    ASSERT_EQ(hw.box_axis, hb.box_axis);
    ASSERT_EQ(accel.occluded(ray), accel.occluded_binary(ray)) << "ray " << k;
    Ray re = ray;
    Hit he;
    ASSERT_EQ(accel.intersect_exact_order(re, he, cull), b);
    ASSERT_EQ(he.slot, hb.slot);
    ASSERT_EQ(he.t, hb.t);
    hits += w;
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace softgfx::trace
