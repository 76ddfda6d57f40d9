// The BVH build working in memory lent by its caller (the same tree, the records really written
// there), the leaf blocks written over them (trace/leaf_blocks.h): a copy holds the same blocks,
// and scenes of triangles and of mixed primitives built on a pool (records and subtree nodes in
// the lent memory, the blocks over them) find the hits of the one-thread build and of brute force.
#include <softgfx/trace/leaf_blocks.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <softgfx/trace/detail/bvh_reference.h>
#include <softgfx/trace/detail/testing.h>
#include <softgfx/trace/scene_accel.h>
#include <softgfx/util/parallel.h>

namespace softgfx::trace {
namespace {

std::vector<Aabb> leaf_blocks_test_boxes(const testing::TriangleSoup& soup) {
  std::vector<Aabb> boxes;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    Aabb b;
    for (Vec3f v : soup.triangle(f)) b.extend(v);
    boxes.push_back(b);
  }
  return boxes;
}

TEST(LeafBlocks, BuilderInLentMemoryGivesTheEarlierBuildersTreeAndWritesThere) {
  const testing::TriangleSoup soup = testing::make_sphere({0, 0, 0}, 2, 40, 80, 0.3f, 7);
  const std::vector<Aabb> boxes = leaf_blocks_test_boxes(soup);
  std::vector<Vec3f> centers;
  for (const Aabb& b : boxes) centers.push_back(b.center());
  const Bvh reference = testing::build_bvh_reference(boxes, centers);
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    ThreadPool pool(threads);
    const std::size_t bytes = bvh_build_scratch_bytes(boxes.size(), threads > 1);
    // Lent memory filled with a pattern: the build must not depend on its contents.
    LeafBlocks memory(bytes, 0);
    ASSERT_GE(memory.memory().size(), bytes);
    std::memset(memory.memory().data(), 0x5a, memory.memory().size());
    testing::expect_same_bvh(build_bvh_at_box_centers(boxes, {}, &pool, memory.memory()), reference);
#if defined(__AVX2__)
    // The builder's records went there (48 bytes each, so the pattern is gone from the start),
    // and on several threads its subtrees' nodes after them.
    ASSERT_GT(bytes, 48 * boxes.size() - 1);
    EXPECT_NE(memory.memory()[0], std::byte{0x5a});
    if (threads > 1) {
      std::size_t changed = 0;
      for (std::size_t k = 48 * boxes.size() + 64; k < bytes; ++k) changed += memory.memory()[k] != std::byte{0x5a};
      EXPECT_GT(changed, 32 * boxes.size() / 2);
    }
#endif
  }
  // Too little memory lent: the builder uses its own, the same tree.
  std::vector<std::byte> tiny(64);
  testing::expect_same_bvh(build_bvh_at_box_centers(boxes, {}, nullptr, tiny), reference);
}

TEST(LeafBlocks, CopiesHoldTheSameBlocksAndMovesLeaveNone) {
  LeafBlocks blocks(0, 3);
  ASSERT_GE(blocks.memory().size(), 3 * sizeof(Triangle4));
  for (std::size_t b = 0; b < 3; ++b)
    for (int k = 0; k < 36; ++k) (&blocks.blocks()[b].v[0][0][0])[k] = static_cast<float>(100 * b + k);
  blocks.set_size(3);
  const LeafBlocks copy = blocks;
  ASSERT_EQ(copy.size(), 3u);
  EXPECT_NE(copy.blocks(), blocks.blocks());
  for (std::size_t b = 0; b < 3; ++b)
    for (int k = 0; k < 36; ++k) EXPECT_EQ((&copy[b].v[0][0][0])[k], static_cast<float>(100 * b + k));
  LeafBlocks moved = std::move(blocks);
  EXPECT_EQ(moved.size(), 3u);
  EXPECT_EQ(moved[2].v[2][2][3], 235.0f);
  EXPECT_EQ(blocks.size(), 0u);  // NOLINT: the moved-from state is specified (empty)
}

// Nearest hits of one accel against another and against brute force over the triangles.
void leaf_blocks_same_hits(const SceneAccel& a, const SceneAccel& b, const testing::TriangleSoup* soup, float reach) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    const Vec3f org = Vec3f{u(rng), u(rng), u(rng)} * reach;
    const Vec3f dir = Vec3f{u(rng), u(rng), u(rng)} * 1.5f - org;
    Ray r1{org, dir}, r2{org, dir};
    Hit h1, h2;
    const bool ha = a.intersect(r1, h1), hb = b.intersect(r2, h2);
    ASSERT_EQ(ha, hb);
    if (soup != nullptr) {
      const float expected = testing::brute_force_nearest(*soup, {org, dir});
      ASSERT_EQ(ha, expected != kInfinity);
      if (ha) {
        EXPECT_EQ(h1.t, expected);
      }
    }
    if (!ha) continue;
    ++hits;
    EXPECT_EQ(h1.t, h2.t);
    EXPECT_EQ(a.surface(r1, h1).tag.object, b.surface(r2, h2).tag.object);
  }
  EXPECT_GT(hits, 60);
}

TEST(LeafBlocks, SceneOnAPoolAndItsCopyFindTheOneThreadHits) {
  // 2 · 100 · 100 = 20000 triangles, subtrees built in parallel.
  const testing::TriangleSoup soup = testing::make_sphere({0, 0, 0}, 2, 100, 100, 0.3f, 9);
  auto geometry = [&] {
    SceneGeometry g;
    testing::add_soup_triangles(g, soup, true);
    return g;
  };
  ThreadPool pool(2);
  const SceneAccel one(geometry()), two(geometry(), {}, pool);
  testing::expect_same_bvh(one.bvh(), two.bvh());
  leaf_blocks_same_hits(one, two, &soup, 6);
  const SceneAccel copy = two;  // NOLINT: the copy is the point
  leaf_blocks_same_hits(one, copy, &soup, 6);
}

TEST(LeafBlocks, MixedPrimitivesOnAPoolFindTheOneThreadHits) {
  // Leaves with a sphere or a quad among triangles get no blocks; the rest do.
  const testing::TriangleSoup soup = testing::make_sphere({0, 0, 0}, 2, 30, 60, 0.3f, 4);
  auto geometry = [&] {
    SceneGeometry g;
    testing::add_soup_triangles(g, soup, true);
    for (int k = 0; k < 40; ++k) {
      const double a = 0.157 * k;
      g.add_sphere({2.2 * std::cos(a), 2.2 * std::sin(a), 0.1 * k - 2}, 0.3, Mat4::identity(), {100000u + static_cast<std::uint32_t>(k), true});
    }
    g.add_quad({-4, -4, -3}, {8, 0, 0}, {0, 8, 0}, {200000u, false});
    return g;
  };
  ThreadPool pool(2);
  const SceneAccel one(geometry()), two(geometry(), {}, pool);
  testing::expect_same_bvh(one.bvh(), two.bvh());
  leaf_blocks_same_hits(one, two, nullptr, 6);
}

}  // namespace
}  // namespace softgfx::trace
