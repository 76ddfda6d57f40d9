// Tiles and depth shares with K = 1 … 5 ranks as threads against the one-process render_scene,
// bit for bit, on a scene with exact depth ties across shares and empty tiles
// (docs/scenes/depth-ties.json); the geometry each rank keeps falls with K.
#include <softgfx/distribute/distributed_render.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include <softgfx/distribute/thread_world.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/util/error.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::distribute {
namespace {

Scene ties_scene() { return load_scene(std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes/depth-ties.json").scene; }

bool same_image(const Image& a, const Image& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.row(0), b.row(0), sizeof(Rgba) * static_cast<std::size_t>(a.width()) * static_cast<std::size_t>(a.height())) == 0;
}
bool same_floats(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

DistributedResult on_ranks(int k, const Scene& scene, const RenderOptions& o, DistributeMode mode) {
  DistributedResult out;
  run_ranks(k, [&](Communicator& c) {
    DistributedResult r = render_distributed(c, scene, o, mode);
    if (c.rank() == 0) out = std::move(r);
  });
  return out;
}

TEST(DistributedRender, TheSceneHasTiesAndEmptyRows) {
  // The red quad (first object) and the green one (last) lie in one plane, and so do the blue one
  // and a green one after it: one z-buffer keeps the first drawn.  Independently of any
  // distributed code: above the box, the left pixel is red and the right one blue; the top row
  // is all background.
  RenderOptions o;
  o.keep_depth = true;
  const RenderResult r = render_scene(ties_scene(), o);
  const Rgba left = r.color.at(6, 15), right = r.color.at(40, 15);
  EXPECT_GT(left.r, 2 * left.g) << "the earlier, red quad wins the tie";
  EXPECT_GT(right.b, 2 * right.g) << "the earlier, blue quad wins the tie";
  for (int x = 0; x < r.color.width(); ++x) EXPECT_TRUE(std::isinf(r.depth[static_cast<std::size_t>(x)]));
}

TEST(DistributedRender, TilesAndDepthSharesEqualOneProcessForOneToFiveRanks) {
  const Scene scene = ties_scene();
  for (const bool shadows : {true, false}) {
    RenderOptions o;
    o.keep_depth = true;
    o.raster.shadows = shadows;
    o.threads = 1;
    const RenderResult one = render_scene(scene, o);
    for (int k = 1; k <= 5; ++k)
      for (const DistributeMode mode : {DistributeMode::Tiles, DistributeMode::Depth}) {
        const DistributedResult d = on_ranks(k, scene, o, mode);
        const char* name = enum_c_name(kDistributeModeNames, mode);
        EXPECT_TRUE(same_image(d.result.color, one.color)) << name << ", " << k << " ranks, shadows " << shadows;
        EXPECT_TRUE(same_floats(d.result.depth, one.depth)) << name << ", " << k << " ranks";
        EXPECT_EQ(d.result.triangles, one.triangles);
        ASSERT_EQ(d.ranks.size(), static_cast<std::size_t>(k));
        if (mode == DistributeMode::Depth) {
          std::uint64_t triangles = 0;
          for (const RankFigures& f : d.ranks) triangles += f.triangles;
          EXPECT_EQ(triangles, one.triangles) << "the shares cover the scene once";
        } else {
          int tiles = 0;
          for (const RankFigures& f : d.ranks) tiles += f.items;
          EXPECT_EQ(tiles, (40 + tile_rows_for(40, k) - 1) / tile_rows_for(40, k));
        }
      }
  }
}

// Shares cut through meshes whose vertex normals are computed from the faces around each vertex
// (a smooth one and one with a crease angle), and two lights cast shadows (a cube map and a
// directional map), so a share's pixels depend on other shares' faces and occluders.
TEST(DistributedRender, DepthSharesWithSmoothNormalsAndShadowsEqualOneProcess) {
  const Scene scene = load_scene(std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes/depth-shares.json").scene;
  for (const ShadingMode shading : {ShadingMode::Phong, ShadingMode::Gouraud, ShadingMode::Hybrid}) {
    RenderOptions o;
    o.keep_depth = true;
    o.threads = 1;
    o.raster.shading = shading;
    const RenderResult one = render_scene(scene, o);
    ASSERT_EQ(one.raster.shadow_maps, 7u) << "a cube and a directional map";
    // Every K for one mode (powers of two and folds), two for the others (kept short for CI).
    for (const int k : shading == ShadingMode::Phong ? std::vector<int>{2, 3, 4, 5} : std::vector<int>{3, 4}) {
      const DistributedResult d = on_ranks(k, scene, o, DistributeMode::Depth);
      EXPECT_TRUE(same_image(d.result.color, one.color)) << to_string(shading) << ", " << k << " ranks";
      EXPECT_TRUE(same_floats(d.result.depth, one.depth)) << to_string(shading) << ", " << k << " ranks";
    }
  }
}

// Without its shadow maps' merge, a share alone misses the other shares' shadows: the merge is
// what makes the shares' colours right (a check that the test above can fail).
TEST(DistributedRender, AShareAloneCastsOnlyItsOwnShadows) {
  const Scene scene = load_scene(std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes/depth-shares.json").scene;
  RasterOptions whole;
  whole.threads = 1;
  // Share 0 of 4 holds the floor and the first hill; the sphere, whose shadow falls on the floor,
  // is in the last share.
  RasterOptions last = whole;
  last.share = 0;
  last.shares = 4;
  last.merge_shadow_keys = [](std::span<float>) {};  // no other shares: its own occluders only
  RasterOptions merged = last;
  merged.merge_shadow_keys = nullptr;  // the maps from the whole scene
  const RasterFrame alone = render_raster(scene, last), right = render_raster(scene, merged);
  EXPECT_FALSE(same_image(alone.color, right.color));
  // Where the first share drew, with the whole scene's maps, its colours are the whole frame's.
  const RasterFrame one = render_raster(scene, whole);
  int drawn = 0, equal = 0;
  for (int y = 0; y < one.height(); ++y)
    for (int x = 0; x < one.width(); ++x)
      if (right.color.at(x, y).a > 0) {
        ++drawn;
        const Rgba a = right.color.at(x, y), b = one.color.at(x, y);
        equal += a.r == b.r && a.g == b.g && a.b == b.b;
      }
  EXPECT_GT(drawn, 0);
  EXPECT_GT(equal, 0);
}

TEST(DistributedRender, TilesServeTheOtherMethods) {
  const Scene scene = ties_scene();
  for (const RenderMethod m : {RenderMethod::Raytrace, RenderMethod::Wireframe}) {
    RenderOptions o;
    o.method = m;
    o.keep_depth = m == RenderMethod::Raytrace;
    const RenderResult one = render_scene(scene, o);
    const DistributedResult d = on_ranks(3, scene, o, DistributeMode::Tiles);
    EXPECT_TRUE(same_image(d.result.color, one.color)) << enum_c_name(kRenderMethodNames, m);
    EXPECT_TRUE(same_floats(d.result.depth, one.depth));
  }
}

TEST(DistributedRender, EachRankKeepsLessGeometryAsRanksGrow) {
  const Scene scene = ties_scene();
  RenderOptions o;
  std::uint64_t previous = 0;
  for (const int k : {1, 2, 4}) {
    const DistributedResult d = on_ranks(k, scene, o, DistributeMode::Depth);
    std::uint64_t most = 0, total_triangles = 0;
    for (const RankFigures& f : d.ranks) most = std::max(most, f.geometry_bytes), total_triangles += f.triangles;
    // Each share holds about T/K of the triangles (the sphere's are most of them): its bytes fall
    // to well under the previous count.
    if (previous > 0) {
      EXPECT_LT(most, previous * 3 / 4) << k << " ranks";
    }
    EXPECT_EQ(total_triangles, d.result.triangles);
    previous = most;
  }
}

TEST(DistributedRender, DepthCompositingNamesWhatItCannotDo) {
  const Scene scene = ties_scene();
  RenderOptions o;
  o.method = RenderMethod::Raytrace;
  try {
    check_distribute_options(DistributeMode::Depth, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "method");
  }
  o.method = RenderMethod::Raster;
  o.raster.visibility = Visibility::Painter;
  EXPECT_THROW(check_distribute_options(DistributeMode::Depth, o), Error);
  o.raster.visibility = Visibility::ZBuffer;
  o.raster.depth_test = DepthTest::LessEqual;
  EXPECT_THROW(check_distribute_options(DistributeMode::Depth, o), Error);
  o.raster.depth_test = DepthTest::Less;
  o.repeat = 2;
  EXPECT_THROW(check_distribute_options(DistributeMode::Tiles, o), Error);
}

TEST(DistributedRender, TileRowsGiveAboutFourTilesPerRank) {
  EXPECT_EQ(tile_rows_for(40, 1), 10);
  EXPECT_EQ(tile_rows_for(40, 5), 2);
  EXPECT_EQ(tile_rows_for(4096, 2), 64);
  EXPECT_EQ(tile_rows_for(3, 4), 1);
}

}  // namespace
}  // namespace softgfx::distribute
