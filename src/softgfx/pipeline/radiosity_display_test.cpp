// Radiosity shown by the ray tracer (RadiosityRenderOptions::display): it agrees with the raster
// display of the same solution, a single patch of known radiance shows exposure × B, and a mirror
// material adds its reflected ray to the baked radiance.
#include <softgfx/pipeline/render_scene.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include <softgfx/radiosity/display.h>
#include <softgfx/scene/builtin_scenes.h>

namespace softgfx {
namespace {

Scene small_radiosity_scene(const char* name, int w, int h) {
  Scene s = builtin_scene(name);
  s.image.width = w;
  s.image.height = h;
  return s;
}

int level(float v) { return static_cast<int>(std::lround(255.0 * std::clamp(double(v), 0.0, 1.0))); }

// Both displays draw the same patch mesh through the same camera and sample it at the pixel
// centres; the interpolation of vertex radiance agrees (the rasterizer's perspective-correct
// planes and the ray tracer's barycentric weights are both linear over the world-space
// triangle), up to float rounding: within 1 level of 255.  Pixels whose centre lies within
// rounding of a silhouette edge may see different surfaces (the rasterizer's top-left rule, the
// ray tracer's watertight test), so a few can differ by more: at most 1% of them.
TEST(RadiosityDisplay, RaytracedAgreesWithRasterWithinOneLevel) {
  const Scene scene = small_radiosity_scene("cornell", 64, 64);
  RenderOptions o;
  o.method = RenderMethod::Radiosity;
  o.radiosity.solve.patches.patch_size = 80;
  const RenderResult raster = render_scene(scene, o);
  o.radiosity.display = RadiosityDisplay::Raytrace;
  const RenderResult traced = render_scene(scene, o);
  ASSERT_EQ(traced.color.width(), raster.color.width());
  ASSERT_EQ(traced.color.height(), raster.color.height());
  ASSERT_TRUE(traced.radiosity && raster.radiosity);
  EXPECT_EQ(traced.radiosity->exposure, raster.radiosity->exposure);
  EXPECT_EQ(traced.raytrace.primary_rays, 64u * 64u);
  EXPECT_EQ(traced.raytrace.shadow_rays, 0u);  // unlit
  int far_off = 0, lit = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const Rgba a = raster.color.at(i, j), b = traced.color.at(i, j);
      const int d = std::max({std::abs(level(a.r) - level(b.r)), std::abs(level(a.g) - level(b.g)),
                              std::abs(level(a.b) - level(b.b))});
      if (d > 1) ++far_off;
      if (level(b.r) + level(b.g) + level(b.b) > 0) ++lit;
    }
  EXPECT_LE(far_off, 64 * 64 / 100) << "pixels more than 1 level apart";
  EXPECT_GT(lit, 64 * 64 / 2);  // the picture is not black
}

// One area light alone: its patches emit E = colour / area and reflect nothing, so B = E at every
// patch and every vertex; seen head-on, every pixel it covers is exposure × E, up to the float
// rounding of the interpolation.
TEST(RadiosityDisplay, ASinglePatchShowsExposureTimesItsRadiance) {
  Scene s;
  s.name = "one patch";
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.image = {16, 16, Color{0, 0, 0}};
  Light l;
  l.type = LightType::Area;
  l.corner = {-1, -1, 0};
  l.edge1 = {2, 0, 0};
  l.edge2 = {0, 2, 0};  // normal +z: toward the eye
  l.color = {8, 4, 2};  // area 4: E = (2, 1, 0.5)
  s.lights.push_back(l);
  for (const RadiosityDisplay display : {RadiosityDisplay::Raster, RadiosityDisplay::Raytrace}) {
    RenderOptions o;
    o.method = RenderMethod::Radiosity;
    o.radiosity.exposure = 0.25;
    o.radiosity.display = display;
    o.radiosity.solve.patches.patch_size = 1;
    const RenderResult r = render_scene(s, o);
    // The light spans ±1 at distance 5 against a half-height of 5·tan 22.5° ≈ 2.07: the middle
    // 6 × 6 pixels (±0.78) lie well inside it.
    for (int j = 5; j < 11; ++j)
      for (int i = 5; i < 11; ++i) {
        const Rgba p = r.color.at(i, j);
        // (1e-6: the float rounding of the interpolation weights, whose sum is 1 only to rounding)
        EXPECT_NEAR(p.r, 0.5f, 1e-6) << static_cast<int>(display) << " pixel " << i << "," << j;
        EXPECT_NEAR(p.g, 0.25f, 1e-6) << static_cast<int>(display) << " pixel " << i << "," << j;
        EXPECT_NEAR(p.b, 0.125f, 1e-6) << static_cast<int>(display) << " pixel " << i << "," << j;
      }
    EXPECT_EQ(r.color.at(0, 0).r, 0.0f);  // the corner sees the background
  }
}

// A mirror between the eye and the light: the ray-traced display shows the mirror's own baked
// radiance (here 0: it reflects nothing diffusely) plus reflect × the radiance its mirror ray
// finds, the light's exposure × E; the raster display shows only the baked radiance.
TEST(RadiosityDisplay, AMirrorAddsItsReflectedRay) {
  Scene s;
  s.name = "mirror";
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.image = {16, 16, Color{0, 0, 0}};
  Material mirror;
  mirror.name = "mirror";
  mirror.kd = 0;  // ρ = 0: a perfect specular surface has no radiosity of its own
  mirror.reflect = 0.5;
  const std::uint32_t mi = s.add_material(mirror);
  SceneObject quad;
  quad.name = "mirror quad";
  quad.shape = QuadShape{{-3, -3, 0}, {6, 0, 0}, {0, 6, 0}};  // facing +z, the eye
  quad.material = mi;
  s.objects.push_back(quad);
  Light l;
  l.type = LightType::Area;
  l.corner = {-4, -4, 8};
  l.edge1 = {0, 8, 0};
  l.edge2 = {8, 0, 0};  // normal −z: toward the mirror; behind the eye, which it does not hide
  l.color = {64, 64, 64};  // area 64: E = 1
  s.lights.push_back(l);
  RenderOptions o;
  o.method = RenderMethod::Radiosity;
  o.radiosity.exposure = 0.5;
  o.radiosity.solve.patches.patch_size = 2;
  const RenderResult raster = render_scene(s, o);
  o.radiosity.display = RadiosityDisplay::Raytrace;
  o.raytrace.max_depth = 1;
  const RenderResult traced = render_scene(s, o);
  // The centre pixel's mirror ray goes back along the axis and meets the light at z = 8.
  const Rgba a = raster.color.at(8, 8), b = traced.color.at(8, 8);
  EXPECT_EQ(a.r, 0.0f);
  EXPECT_NEAR(b.r, 0.5f * 0.5f, 1e-6);  // reflect × exposure × E
  EXPECT_EQ(traced.raytrace.secondary_rays, 16u * 16u);
  o.raytrace.max_depth = 0;  // no mirror rays: the baked radiance alone
  EXPECT_EQ(render_scene(s, o).color.at(8, 8).r, 0.0f);
}

// The specular display scene has the same patches and vertex radiance as the unlit one, one
// object per source object with patches (and one for the light patches).
TEST(RadiosityDisplay, TheSpecularDisplaySceneSplitsThePatchMeshByObject) {
  const Scene scene = small_radiosity_scene("glass", 8, 8);
  radiosity::RadiosityOptions ro;
  ro.patches.patch_size = 1.5;
  ro.solver = radiosity::Solver::Progressive;
  ro.iterations = 20;
  const radiosity::RadiosityResult result = radiosity::solve_radiosity(scene, ro);
  const Scene unlit = radiosity::display_scene(scene, result, 2, radiosity::DisplayMaterials::Unlit);
  const Scene split = radiosity::display_scene(scene, result, 2, radiosity::DisplayMaterials::Specular);
  ASSERT_EQ(unlit.objects.size(), 1u);
  std::size_t faces = 0, vertices = 0;
  for (const SceneObject& o : split.objects) {
    const auto& m = *std::get<MeshShape>(o.shape).mesh;
    faces += m.face_count();
    vertices += m.positions.size();
    EXPECT_EQ(m.colors.size(), m.positions.size());
    const Material& mat = split.materials.at(o.material);
    EXPECT_EQ(mat.ka + mat.kd + mat.ks, 0.0) << o.name;
  }
  const auto& all = *std::get<MeshShape>(unlit.objects[0].shape).mesh;
  EXPECT_EQ(faces, all.face_count());
  EXPECT_EQ(vertices, all.positions.size());  // no vertex is shared between objects
  // The mirror and the glass sphere keep their specular weights.
  int specular = 0;
  for (const Material& m : split.materials) specular += m.reflect > 0 || m.transmit > 0;
  EXPECT_EQ(specular, 2);
}

TEST(RadiosityDisplay, TheOptionIsInTheTable) {
  const OptionDescriptor& d = render_option("display");
  EXPECT_EQ(d.choices, enum_choices(kRadiosityDisplayNames, ", "));
  EXPECT_EQ(d.default_value, enum_name<RadiosityDisplay>(kRadiosityDisplayNames, RadiosityRenderOptions{}.display));
  EXPECT_EQ(render_method_list(d.methods), "radiosity");
  // The ray tracer's samples are checked for the ray-traced display, not for the raster one.
  RenderOptions o;
  o.method = RenderMethod::Radiosity;
  o.raytrace.samples = 0;
  EXPECT_NO_THROW(validate_render_options(o));
  o.radiosity.display = RadiosityDisplay::Raytrace;
  try {
    validate_render_options(o);
    ADD_FAILURE() << "samples 0 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "samples");
  }
}

}  // namespace
}  // namespace softgfx
