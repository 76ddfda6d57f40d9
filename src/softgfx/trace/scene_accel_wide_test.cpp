// The renderer's queries through the 4-wide BVH against the binary traversal on whole scenes:
// every built-in scene's primary rays (the renderer's own, from PrimaryRays, back faces culled as
// the renderer culls them), shadow rays from their hits to the scene's lights and mirror rays.
// The image is a function of these hits, so equal hits make the image the binary path's.  The
// reference is the binary traversal with its leaves' triangles tested one at a time (the path
// before the 4-wide BVH and the 4-wide triangle test).
#include <gtest/gtest.h>

#include <bit>

#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/primary_rays.h>
#include <softgfx/trace/scene_accel.h>

namespace softgfx::trace {
namespace {

void expect_same_hit(const SceneAccel& accel, const SceneAccel& ref, const Ray& ray, CullMode cull,
                     const std::string& what, std::size_t& hits) {
  Ray rw = ray, rb = ray;
  Hit hw, hb;
  const bool w = accel.intersect(rw, hw, cull), b = ref.intersect_binary(rb, hb, cull);
  ASSERT_EQ(w, b) << what;
  ASSERT_EQ(std::bit_cast<std::uint32_t>(rw.tmax), std::bit_cast<std::uint32_t>(rb.tmax)) << what;
  if (!b) return;
  ++hits;
  ASSERT_EQ(hw.slot, hb.slot) << what;
  ASSERT_EQ(std::bit_cast<std::uint32_t>(hw.t), std::bit_cast<std::uint32_t>(hb.t)) << what;
  ASSERT_EQ(std::bit_cast<std::uint32_t>(hw.u), std::bit_cast<std::uint32_t>(hb.u)) << what;
  ASSERT_EQ(std::bit_cast<std::uint32_t>(hw.v), std::bit_cast<std::uint32_t>(hb.v)) << what;
  ASSERT_EQ(hw.front, hb.front) << what;
  ASSERT_EQ(hw.box_axis, hb.box_axis) << what;
  ASSERT_EQ(hw.box_sign, hb.box_sign) << what;
}

TEST(SceneAccelWide, BuiltinScenesHitWhatTheBinaryTraversalHits) {
  const int w = 128, h = 96;
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    const Scene scene = builtin_scene(info.name);
    const SceneAccel accel(scene_geometry(scene));
    SceneAccel ref(scene_geometry(scene));
    ref.use_four_wide_leaves(false);
    const PrimaryRays primary(camera_for(scene, w, h), w, h);
    std::vector<Ray> row(static_cast<std::size_t>(w));
    std::size_t hits = 0, shadow = 0;
    for (int j = 0; j < h; ++j) {
      primary.row(j, 0, w, row.data());
      for (int i = 0; i < w; ++i) {
        const std::string what = info.name + " pixel " + std::to_string(i) + "," + std::to_string(j);
        Ray ray = row[std::size_t(i)];
        expect_same_hit(accel, ref, ray, CullMode::Auto, what, hits);
        Hit hit;
        if (!ref.intersect_binary(ray, hit, CullMode::Auto)) continue;
        const SurfacePoint sp = accel.surface(ray, hit);
        const Vec3f n = sp.front ? sp.geometric_normal : -sp.geometric_normal;
        const Vec3f p = offset_ray_origin(sp.position, n);
        // Shadow rays to every light's position (a point, or an area light's centre)
        for (const Light& l : scene.lights) {
          const Vec3f to = to_float(l.type == LightType::Area ? l.area_center() : l.position);
          const Ray s{p, to - p, 0.0f, 1.0f - 1e-4f};
          ASSERT_EQ(accel.occluded(s), ref.occluded_binary(s)) << what << " shadow";
          ++shadow;
        }
        // The mirror ray (a secondary ray, no culling)
        const Vec3f d = ray.dir - n * (2.0f * dot(ray.dir, n));
        expect_same_hit(accel, ref, {p, d, 0.0f, kInfinity}, CullMode::Off, what + " mirror", hits);
      }
    }
    EXPECT_GT(hits, 0u) << info.name;
    if (!scene.lights.empty()) {
      EXPECT_GT(shadow, 0u) << info.name;
    }
  }
}

}  // namespace
}  // namespace softgfx::trace
