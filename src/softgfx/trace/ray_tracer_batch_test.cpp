// The ray tracer's batched shading of primary hits (trace/batch_shading.h) in whole frames: the
// image where it shades the hits of diffuse materials lit by directional and point lights (and
// the per-hit path the rest: a specular, textured or mirror material, a sphere, a quad) against
// the per-pixel path (RayTraceOptions::reference_primary_rays, which never batches), colour,
// alpha and depth bit for bit; and which frames batch at all.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>

#include <softgfx/math/transform3d.h>
#include <softgfx/scene/detail/scene_test_util.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/ray_tracer.h>

namespace softgfx {
namespace {

Material batch_test_material(const std::string& name, Color color, double ks = 0) {
  Material m;
  m.name = name;
  m.color = color;
  m.ka = 0.6;
  m.kd = 0.8;
  m.ks = ks;
  return m;
}

// Two teapots (one of each of two diffuse materials), a sphere and a floor quad, under a
// directional and a point light, the camera close enough that the teapots fill much of the view.
Scene batch_scene(bool one_material) {
  Scene s;
  s.camera.eye = {0.5, 2.2, 5.5};
  s.camera.target = {0, 0.8, 0};
  s.camera.fov_y_deg = 40;
  s.image.width = 83;  // (not a multiple of 4: the last tile of a row is traced from copied rays)
  s.image.height = 61;
  s.image.background = {0.1, -0.0, 0.2};
  s.ambient = {0.2, 0.2, 0.25};
  const std::uint32_t warm = s.add_material(batch_test_material("warm", {0.9, 0.5, -0.0}));
  const std::uint32_t cool = one_material ? warm : s.add_material(batch_test_material("cool", {0.3, 0.6, 0.9}));
  add_test_object(s, TeapotShape{}, warm, translate3d(-1.2, 0, 0) * scale3d(0.5, 0.5, 0.5));
  add_test_object(s, TeapotShape{}, cool, translate3d(1.0, 0, 0.5) * scale3d(0.6, 0.6, 0.6));
  add_test_object(s, SphereShape{{0, 0.5, -1.5}, 0.5}, cool);
  add_test_object(s, QuadShape{{-4, 0, -4}, {0, 0, 8}, {8, 0, 0}}, warm);
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {-0.4, -1, -0.6};
  sun.color = {0.8, 0.8, 0.7};
  Light lamp;
  lamp.position = {2, 3, 2};
  lamp.color = {4, 3.5, 3};
  lamp.attenuation = {0.5, 0.2, 0.1};
  s.lights = {sun, lamp};
  return s;
}

// The frame with the default path and with the per-pixel reference, compared bit for bit; returns
// the default frame's statistics.
RayTraceStats expect_reference_image(const Scene& scene, RayTraceOptions o, const std::string& what) {
  o.keep_depth = true;
  RayTraceStats fast_stats, ref_stats;
  const RayTraceFrame fast = render_raytrace(scene, o, &fast_stats);
  o.reference_primary_rays = true;
  const RayTraceFrame ref = render_raytrace(scene, o, &ref_stats);
  EXPECT_EQ(ref_stats.batched_hits, 0u) << what;
  EXPECT_EQ(fast_stats.shadow_rays, ref_stats.shadow_rays) << what;
  EXPECT_EQ(fast_stats.secondary_rays, ref_stats.secondary_rays) << what;
  EXPECT_EQ(fast.color.pixels().size(), ref.color.pixels().size()) << what;
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ref.color.pixels().size() && k < fast.color.pixels().size(); ++k) {
    const Rgba a = fast.color.pixels()[k], b = ref.color.pixels()[k];
    const float fa[5] = {a.r, a.g, a.b, a.a, fast.depth[k]}, fb[5] = {b.r, b.g, b.b, b.a, ref.depth[k]};
    bool same = true;
    for (int c = 0; c < 5; ++c) same &= std::bit_cast<std::uint32_t>(fa[c]) == std::bit_cast<std::uint32_t>(fb[c]);
    if (!same && differ++ < 3)
      ADD_FAILURE() << what << ": pixel " << k % std::size_t(fast.color.width()) << ","
                    << k / std::size_t(fast.color.width()) << ": " << a.r << "," << a.g << "," << a.b << " vs " << b.r
                    << "," << b.g << "," << b.b;
  }
  EXPECT_EQ(differ, 0u) << what;
  return fast_stats;
}

TEST(RayTracerBatch, BatchedHitsGiveThePerPixelImage) {
  RayTraceOptions o;
  o.shadows = false;
  o.threads = 2;
  for (const int depth : {0, 5})
    for (const bool one_material : {false, true}) {
      o.max_depth = depth;
      const std::string what = std::string(one_material ? "one material" : "two materials") + ", max depth " +
                               std::to_string(depth);
      const RayTraceStats st = expect_reference_image(batch_scene(one_material), o, what);
      // Most hits are the teapots' (batched); the sphere's and the quad's go one by one
      EXPECT_GT(st.batched_hits, st.primary_rays / 5) << what;
      EXPECT_LT(st.batched_hits, st.primary_rays) << what;
    }
  // Materials the batch does not take, beside ones it does: specular, textured, a mirror below
  // max depth; and rows of the image only.
  Scene s = batch_scene(false);
  s.materials[0].ks = 0.4;
  o.max_depth = 5;
  const RayTraceStats specular = expect_reference_image(s, o, "specular warm teapot");
  EXPECT_GT(specular.batched_hits, 0u);
  s = batch_scene(false);
  s.materials[1].reflect = 0.5;
  const RayTraceStats mirror = expect_reference_image(s, o, "mirror cool teapot");
  EXPECT_GT(mirror.batched_hits, 0u);
  s = batch_scene(false);
  Image checker(4, 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) checker.row(j)[i] = (i + j) % 2 ? Rgba{1, 1, 1, 1} : Rgba{0.2f, 0.3f, 0.4f, 1};
  s.textures.push_back({"checker", checker});
  s.materials[0].texture = 0;
  const RayTraceStats textured = expect_reference_image(s, o, "textured warm teapot");
  EXPECT_GT(textured.batched_hits, 0u);
  o.rows = {7, 50};
  expect_reference_image(batch_scene(true), o, "rows 7..50");
}

TEST(RayTracerBatch, OnlyFramesWithoutShadowRaysOfSupportedLightsBatch) {
  RayTraceOptions o;
  o.threads = 1;
  o.max_depth = 0;
  o.shadows = true;
  EXPECT_EQ(expect_reference_image(batch_scene(true), o, "shadows").batched_hits, 0u);
  o.shadows = false;
  Scene spot = batch_scene(true);
  spot.lights[1].type = LightType::Spot;
  spot.lights[1].direction = {-0.5, -1, -0.5};
  spot.lights[1].cutoff_deg = 40;
  EXPECT_EQ(expect_reference_image(spot, o, "spot light").batched_hits, 0u);
  o.samples = 4;
  EXPECT_EQ(expect_reference_image(batch_scene(true), o, "4 samples").batched_hits, 0u);
  o.samples = 1;
  EXPECT_GT(expect_reference_image(batch_scene(true), o, "one sample").batched_hits, 0u);
}

}  // namespace
}  // namespace softgfx
