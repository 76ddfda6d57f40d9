// The builder of bvh.cpp against the earlier builder (trace/detail/bvh_reference.h): the same tree
// node for node (so the same SAH cost and the same images), on 1, 2 and 3 threads; the structure
// (every primitive in exactly one leaf, boxes containing what lies below); the SAH cost by hand.
#include <softgfx/trace/bvh_build_cost.h>

#include <gtest/gtest.h>

#include <random>

#include <softgfx/trace/detail/bvh_reference.h>
#include <softgfx/trace/detail/testing.h>
#include <softgfx/trace/scene_accel.h>
#include <softgfx/util/parallel.h>

namespace softgfx::trace {
namespace {

struct Input {
  std::vector<Aabb> boxes;
  std::vector<Vec3f> centers;
};

Input input_of(const testing::TriangleSoup& soup) {
  Input in;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    Aabb b;
    for (Vec3f v : soup.triangle(f)) b.extend(v);
    in.boxes.push_back(b);
    in.centers.push_back(b.center());
  }
  return in;
}

// Clustered triangles of very different sizes (empty bins, uneven splits), some of them sharing
// one centroid (the halving fallback), some flat along an axis (a zero centroid extent).
testing::TriangleSoup clustered(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  testing::TriangleSoup s;
  for (int k = 0; k < n; ++k) {
    Vec3f c{std::floor(u(rng) * 4) * 10, u(rng) * u(rng) * 30, u(rng)};
    if (k % 97 < 12) c = {5, 5, 5};
    if (k % 13 == 0) c.z = 2;
    const float size = 0.01f + 3 * u(rng) * u(rng) * u(rng);
    const auto base = static_cast<std::uint32_t>(s.vertices.size());
    s.vertices.push_back(c + Vec3f{-size, -size, 0});
    s.vertices.push_back(c + Vec3f{size, -size, 0});
    s.vertices.push_back(c + Vec3f{0, size, 0});
    s.faces.push_back({base, base + 1, base + 2});
  }
  return s;
}

// Every primitive in exactly one leaf, a leaf's box contains its primitives' boxes, an inner
// node's box its children's; the nodes form one tree (each but the root is a child exactly once).
void check_structure(const Bvh& bvh, const Input& in) {
  ASSERT_FALSE(bvh.nodes.empty());
  ASSERT_EQ(bvh.prim_indices.size(), in.boxes.size());
  std::vector<int> seen(in.boxes.size(), 0), parents(bvh.nodes.size(), 0);
  auto inside = [](const Aabb& outer, const Aabb& inner) { return outer.contains(inner.lo) && outer.contains(inner.hi); };
  for (std::size_t k = 0; k < bvh.nodes.size(); ++k) {
    const BvhNode& n = bvh.nodes[k];
    if (n.is_leaf()) {
      ASSERT_LE(std::size_t{n.index} + n.count, bvh.prim_indices.size());
      for (std::uint32_t s = n.index; s < n.index + n.count; ++s) {
        const std::uint32_t p = bvh.prim_indices[s];
        ASSERT_LT(p, in.boxes.size());
        ++seen[p];
        EXPECT_TRUE(inside(n.bounds, in.boxes[p])) << "primitive " << p << " sticks out of leaf " << k;
      }
      continue;
    }
    for (std::uint32_t c : {n.index, n.index + 1}) {
      ASSERT_LT(c, bvh.nodes.size());
      ASSERT_GT(c, k) << "children come after their parent";
      ++parents[c];
      EXPECT_TRUE(inside(n.bounds, bvh.nodes[c].bounds)) << "child " << c << " sticks out of node " << k;
    }
  }
  for (std::size_t p = 0; p < seen.size(); ++p) EXPECT_EQ(seen[p], 1) << "primitive " << p;
  EXPECT_EQ(parents[0], 0);
  for (std::size_t k = 1; k < parents.size(); ++k) EXPECT_EQ(parents[k], 1) << "node " << k;
}

TEST(BvhBuild, SameTreeAsTheEarlierBuilderAndSoNoWorseSah) {
  BvhConfig leafy;
  leafy.max_leaf_size = 1;
  leafy.bins = 4;
  BvhConfig fine;
  fine.bins = 64;
  fine.traversal_cost = 0.3f;
  const std::vector<testing::TriangleSoup> meshes = {
      testing::make_sphere({1, 2, 3}, 2, 40, 80, 0.2f, 3), clustered(3000, 7), clustered(20000, 8),
      clustered(1, 9), clustered(2, 10)};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Input in = input_of(meshes[m]);
    for (const BvhConfig& config : {BvhConfig{}, leafy, fine}) {
      SCOPED_TRACE(::testing::Message() << "mesh " << m << ", bins " << config.bins);
      const Bvh reference = testing::build_bvh_reference(in.boxes, in.centers, config);
      const Bvh bvh = build_bvh(in.boxes, in.centers, config);
      check_structure(bvh, in);
      testing::expect_same_bvh(bvh, reference);
      EXPECT_LE(sah_cost(bvh, config), sah_cost(reference, config));
    }
  }
}

// The non-empty bins are found eight counts at a time: bin counts that are not a multiple of 8
// (a partial last group of lanes, the next axis' counts beside it) and the extremes 2 and 64.
TEST(BvhBuild, SameTreeAsTheEarlierBuilderForBinCountsOffTheVectorWidth) {
  const std::vector<testing::TriangleSoup> meshes = {clustered(5000, 11), testing::make_sphere({0, 0, 0}, 1, 24, 48, 0.1f, 5)};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Input in = input_of(meshes[m]);
    for (int bins : {2, 3, 7, 9, 13, 31, 33, 63, 64}) {
      SCOPED_TRACE(::testing::Message() << "mesh " << m << ", bins " << bins);
      BvhConfig config;
      config.bins = bins;
      const Bvh reference = testing::build_bvh_reference(in.boxes, in.centers, config);
      const Bvh bvh = build_bvh(in.boxes, in.centers, config);
      check_structure(bvh, in);
      testing::expect_same_bvh(bvh, reference);
    }
  }
}

TEST(BvhBuild, SameTreeOnAnyNumberOfThreads) {
  // 30000 primitives: on 2 threads the top levels (above 1875 primitives) are split level by
  // level, the rest as separate subtrees.
  const Input in = input_of(clustered(30000, 21));
  const Bvh one = build_bvh(in.boxes, in.centers);
  check_structure(one, in);
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    ThreadPool pool(threads);
    const Bvh bvh = build_bvh(in.boxes, in.centers, {}, pool);
    check_structure(bvh, in);
    testing::expect_same_bvh(bvh, one);
  }
  ThreadPool pool(2);
  const Input small = input_of(clustered(5, 22));
  testing::expect_same_bvh(build_bvh(small.boxes, small.centers, {}, pool), build_bvh(small.boxes, small.centers));
  EXPECT_TRUE(build_bvh({}, {}, {}, pool).empty());
}

// The centroids taken as the boxes' centres inside the builder: the tree of the same boxes with
// the array of Aabb::center() given, on one thread and on a pool.
TEST(BvhBuild, AtBoxCentersIsTheTreeOfTheBoxesCentres) {
  const Input in = input_of(clustered(3000, 31));
  const Bvh given = testing::build_bvh_reference(in.boxes, in.centers);
  check_structure(given, in);
  testing::expect_same_bvh(build_bvh_at_box_centers(in.boxes), given);
  ThreadPool pool(2);
  testing::expect_same_bvh(build_bvh_at_box_centers(in.boxes, {}, pool), given);
  EXPECT_TRUE(build_bvh_at_box_centers({}).empty());
}

// Trees of 1–12 primitives: every node is one of the small nodes that search their split without
// the bin arrays (up to four primitives) or just above them, against the earlier builder's bins.
// Centroids on a coarse grid (shared bins, equal coordinates, flat axes), boxes of random sizes.
TEST(BvhBuild, SmallNodesSplitAsTheBinsDo) {
  std::mt19937 rng(44);
  std::uniform_int_distribution<int> grid(0, 3);
  std::uniform_real_distribution<float> size(0.01f, 2.0f);
  for (int n = 1; n <= 12; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      SCOPED_TRACE(::testing::Message() << n << " primitives, trial " << trial);
      Input in;
      for (int k = 0; k < n; ++k) {
        const Vec3f c{float(grid(rng)), float(grid(rng)) * 0.5f, trial % 4 == 0 ? 1.0f : float(grid(rng))};
        const Vec3f e{size(rng), size(rng), size(rng)};
        in.boxes.push_back({c - e, c + e});
        in.centers.push_back(in.boxes.back().center());
      }
      for (const BvhConfig& config : {BvhConfig{}, BvhConfig{4, 1, 0.5f, 1.0f}, BvhConfig{64, 2, 0.1f, 2.0f}}) {
        const Bvh bvh = build_bvh(in.boxes, in.centers, config);
        check_structure(bvh, in);
        testing::expect_same_bvh(bvh, testing::build_bvh_reference(in.boxes, in.centers, config));
      }
    }
  }
}

// Half of the triangles on one centroid: a top node of 20000 coincident centroids (no plane
// separates them: the halving fallback) taken from the workers' queue.
testing::TriangleSoup half_on_one_point(int n, std::uint32_t seed) {
  testing::TriangleSoup s = clustered(n, seed);
  for (std::size_t f = 0; f < s.faces.size(); f += 2) {
    const std::uint32_t base = s.faces[f][0];
    s.vertices[base] = Vec3f{49.5f, 49.5f, 50};
    s.vertices[base + 1] = Vec3f{50.5f, 49.5f, 50};
    s.vertices[base + 2] = Vec3f{50, 50.5f, 50};
  }
  return s;
}

// On a pool the top nodes are a queue that the workers take in whatever order the timing gives,
// the rest whole subtrees in slices of one buffer: the earlier builder's tree (one thread, nodes
// laid out depth first) on 2–4 threads, whatever the order was.
TEST(BvhBuild, QueuedTopNodesGiveTheEarlierBuildersTreeOnAnyPool) {
  for (const testing::TriangleSoup& soup : {clustered(60000, 31), half_on_one_point(40000, 32)}) {
    const Input in = input_of(soup);
    const Bvh reference = testing::build_bvh_reference(in.boxes, in.centers);
    for (int threads : {2, 3, 4}) {
      SCOPED_TRACE(::testing::Message() << soup.faces.size() << " triangles, " << threads << " threads");
      ThreadPool pool(threads);
      const Bvh bvh = build_bvh(in.boxes, in.centers, {}, pool);
      check_structure(bvh, in);
      testing::expect_same_bvh(bvh, reference);
    }
  }
}

TEST(BvhBuild, SceneAccelOnTwoThreadsFindsTheSameHits) {
  const testing::TriangleSoup soup = testing::make_sphere({0, 0, 0}, 2, 60, 120, 0.3f, 5);
  auto geometry = [&] {
    SceneGeometry g;
    testing::add_soup_triangles(g, soup, true);
    return g;
  };
  ThreadPool pool(2);
  const SceneAccel one(geometry()), two(geometry(), {}, pool);
  testing::expect_same_bvh(one.bvh(), two.bvh());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3f org = Vec3f{u(rng), u(rng), u(rng)} * 6.0f;
    const Vec3f dir = Vec3f{u(rng), u(rng), u(rng)} * 1.5f - org;
    Ray r1{org, dir}, r2{org, dir};
    Hit h1, h2;
    const bool a = one.intersect(r1, h1), b = two.intersect(r2, h2);
    ASSERT_EQ(a, b);
    const float expected = testing::brute_force_nearest(soup, {org, dir});
    ASSERT_EQ(a, expected != kInfinity);
    if (!a) continue;
    ++hits;
    EXPECT_EQ(h1.t, expected);
    EXPECT_EQ(h1.t, h2.t);
    EXPECT_EQ(one.surface(r1, h1).tag.object, two.surface(r2, h2).tag.object);
  }
  EXPECT_GT(hits, 500);
}

TEST(BvhBuild, SahCostOfTwoSeparatedBoxesByHand) {
  // Unit cubes at x ∈ [0, 1] and [2, 3]: the root's half area is 3·1 + 1·1 + 1·3 = 7, each
  // child's 3.  Splitting costs C_t + (3·1 + 3·1)/7 = 13/7 < 2 = C_i·N, so the root splits, and
  // the tree's cost is (C_t·7 + 3·1 + 3·1)/7 = 13/7.
  const std::vector<Aabb> boxes = {{{0, 0, 0}, {1, 1, 1}}, {{2, 0, 0}, {3, 1, 1}}};
  const std::vector<Vec3f> centers = {boxes[0].center(), boxes[1].center()};
  const Bvh bvh = build_bvh(boxes, centers);
  ASSERT_EQ(bvh.nodes.size(), 3u);
  EXPECT_NEAR(sah_cost(bvh), 13.0 / 7.0, 1e-12);
  // With C_t = 2 the split would cost 2 + 6/7 > 2: one leaf of both, cost C_i·2 = 2.
  BvhConfig costly;
  costly.traversal_cost = 2;
  const Bvh leaf = build_bvh(boxes, centers, costly);
  ASSERT_EQ(leaf.nodes.size(), 1u);
  EXPECT_NEAR(sah_cost(leaf, costly), 2.0, 1e-12);
  EXPECT_EQ(sah_cost(Bvh{}), 0.0);
}

}  // namespace
}  // namespace softgfx::trace
