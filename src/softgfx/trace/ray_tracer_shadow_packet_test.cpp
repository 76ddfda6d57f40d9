// The one-sample renderer's shadow rays traced in packets (a packet's hits towards one light
// sample at a time, SceneAccel::occluded8) against the single-ray path (the per-pixel loop of
// RayTraceOptions::reference_primary_rays, whose shade traces each shadow ray alone through
// SceneAccel::occluded): every built-in scene with point and area lights, colour, alpha and depth
// equal bit for bit, and the same number of shadow rays.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx {
namespace {

std::size_t shadow_packet_frame_differences(const RayTraceFrame& a, const RayTraceFrame& b, const char* scene, int width) {
  std::size_t differ = 0;
  for (std::size_t k = 0; k < b.color.pixels().size(); ++k) {
    const Rgba pa = a.color.pixels()[k], pb = b.color.pixels()[k];
    const float fa[5] = {pa.r, pa.g, pa.b, pa.a, a.depth[k]}, fb[5] = {pb.r, pb.g, pb.b, pb.a, b.depth[k]};
    bool same = true;
    for (int c = 0; c < 5; ++c) same &= std::bit_cast<std::uint32_t>(fa[c]) == std::bit_cast<std::uint32_t>(fb[c]);
    if (!same && differ++ < 3)
      ADD_FAILURE() << scene << ": pixel " << k % std::size_t(width) << "," << k / std::size_t(width);
  }
  return differ;
}

TEST(RayTracerShadowPackets, ShadowPacketsGiveTheSingleShadowRaysImage) {
  RayTraceOptions o;
  o.width = 53;  // not a multiple of the 4 × 2 packets nor of the 16 × 16 tiles: partial packets
  o.height = 37;
  o.keep_depth = true;
  o.threads = 2;
  o.shadows = true;
  std::size_t shadowed_scenes = 0;
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    const Scene scene = builtin_scene(info.name);
    for (const int depth : {0, 2}) {
      for (const int area : {0, 3}) {  // an area light's own samples, and 3 (not a packet's multiple)
        o.max_depth = depth;
        o.area_samples = area;
        o.shadows = true;
        o.reference_primary_rays = false;
        RayTraceStats packet_stats, single_stats;
        const RayTraceFrame packets = render_raytrace(scene, o, &packet_stats);
        o.reference_primary_rays = true;
        const RayTraceFrame single = render_raytrace(scene, o, &single_stats);
        ASSERT_EQ(packets.color.pixels().size(), single.color.pixels().size()) << info.name;
        EXPECT_EQ(packet_stats.shadow_rays, single_stats.shadow_rays) << info.name;
        EXPECT_GT(single_stats.shadow_rays, 0u) << info.name;
        EXPECT_EQ(packet_stats.secondary_rays, single_stats.secondary_rays) << info.name;
        EXPECT_EQ(shadow_packet_frame_differences(packets, single, info.name.c_str(), o.width), 0u)
            << info.name << " max depth " << depth << " area samples " << area;
        // The comparison means something only where shadows change the image.
        o.shadows = false;
        o.reference_primary_rays = false;
        const RayTraceFrame unshadowed = render_raytrace(scene, o);
        std::size_t darker = 0;
        for (std::size_t k = 0; k < single.color.pixels().size(); ++k) {
          const Rgba a = single.color.pixels()[k], b = unshadowed.color.pixels()[k];
          darker += a.r + a.g + a.b < b.r + b.g + b.b;
        }
        if (depth == 0 && area == 0 && darker > 0) ++shadowed_scenes;
      }
    }
  }
  EXPECT_GE(shadowed_scenes, 2u);
}

}  // namespace
}  // namespace softgfx
