// The ray tracer's image with the default traversal (4-wide BVH, nearest lane first, triangles
// four at a time) against the scalar twin (RayTraceOptions::reference_traversal: the binary BVH,
// one triangle at a time): every built-in scene with shadows, area lights and mirror / glass
// bounces, colour, alpha and depth equal bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx {
namespace {

TEST(RayTracerTraversal, BuiltinScenesRenderTheReferenceTraversalsImage) {
  RayTraceOptions o;
  o.width = 80;
  o.height = 60;
  o.keep_depth = true;
  o.threads = 2;
  o.shadows = true;
  o.max_depth = 3;
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    const Scene scene = builtin_scene(info.name);
    RayTraceStats fast_stats, ref_stats;
    o.reference_traversal = false;
    const RayTraceFrame fast = render_raytrace(scene, o, &fast_stats);
    o.reference_traversal = true;
    const RayTraceFrame ref = render_raytrace(scene, o, &ref_stats);
    ASSERT_EQ(fast.color.pixels().size(), ref.color.pixels().size()) << info.name;
    EXPECT_EQ(fast_stats.shadow_rays, ref_stats.shadow_rays) << info.name;
    EXPECT_EQ(fast_stats.secondary_rays, ref_stats.secondary_rays) << info.name;
    std::size_t differ = 0, hits = 0;
    for (std::size_t k = 0; k < ref.color.pixels().size(); ++k) {
      const Rgba a = fast.color.pixels()[k], b = ref.color.pixels()[k];
      const float fa[5] = {a.r, a.g, a.b, a.a, fast.depth[k]}, fb[5] = {b.r, b.g, b.b, b.a, ref.depth[k]};
      bool same = true;
      for (int c = 0; c < 5; ++c) same &= std::bit_cast<std::uint32_t>(fa[c]) == std::bit_cast<std::uint32_t>(fb[c]);
      if (!same && differ++ < 3)
        ADD_FAILURE() << info.name << ": pixel " << k % std::size_t(o.width) << "," << k / std::size_t(o.width);
      hits += std::isfinite(ref.depth[k]);
    }
    EXPECT_EQ(differ, 0u) << info.name;
    EXPECT_GT(hits, 0u) << info.name;
  }
}

}  // namespace
}  // namespace softgfx
