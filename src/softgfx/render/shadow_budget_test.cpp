// Many shadow-casting lights: no fixed-size per-light storage (69 or more lights once overran a
// 68-float array under Phong shading), and the shadow-map memory budget (shadow_map.h).
#include <softgfx/raster/shadow_map.h>

#include <string>

#include <gtest/gtest.h>

#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/scene.h>
#include <softgfx/util/error.h>
#include <softgfx/visibility/visibility.h>

namespace softgfx {
namespace {

// A 16 × 12 view of a floor with a block above it; `n` identical lights of total colour 1 above
// the block (point lights at one position, or area lights on one rectangle).
Scene many_lights(int n, LightType type) {
  Scene s;
  s.camera.eye = {0.5, 4.5, 4};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_deg = 45;
  s.camera.near = 0.1;
  s.camera.far = 50;
  s.image.width = 16;
  s.image.height = 12;
  s.ambient = {0.2, 0.2, 0.2};
  for (int i = 0; i < n; ++i) {
    Light l;
    l.type = type;
    l.position = {0, 3, 0};
    l.corner = {-0.1, 3, -0.1};
    l.edge1 = {0.2, 0, 0};
    l.edge2 = {0, 0, 0.2};
    l.color = Color{1, 1, 1} * (1.0 / n);
    s.lights.push_back(l);
  }
  Material m;
  m.name = "white";
  s.materials.push_back(m);
  SceneObject floor, block;
  floor.shape = QuadShape{{-2, 0, -2}, {0, 0, 4}, {4, 0, 0}};
  block.shape = QuadShape{{-0.5, 1, -0.5}, {0, 0, 1}, {1, 0, 0}};
  floor.name = "objects[0]";
  block.name = "objects[1]";
  s.objects = {floor, block};
  return s;
}

RasterFrame render(const Scene& s, ShadingMode mode, Visibility v, bool shadows = true, RasterStats* stats = nullptr) {
  RasterOptions o;
  o.shading = mode;
  o.visibility = v;
  o.shadows = shadows;
  o.threads = 2;
  RasterRenderer r(s, o);
  RasterFrame f = r.render();
  if (stats) *stats = r.stats();
  return f;
}

constexpr Visibility kMethods[] = {Visibility::ZBuffer, Visibility::ABuffer,  Visibility::Painter,
                                   Visibility::Bsp,     Visibility::ScanLine, Visibility::Warnock};

// Under Phong every light casts its shadow (no per-light attributes): n lights of colour 1/n at one
// place give the image of one light of colour 1, shadow included, for every visibility method.
TEST(ShadowBudget, ManyShadowedLightsUnderPhongGiveTheSingleLightsImage) {
  for (int n : {69, 100, 200})
    for (Visibility v : kMethods) {
      if (n == 100 && v != Visibility::ZBuffer) continue;  // (69 and 200 cover the methods)
      const std::string what = std::to_string(n) + " lights, " + to_string(v);
      const RasterFrame one = render(many_lights(1, LightType::Point), ShadingMode::Phong, v);
      RasterStats st;
      const RasterFrame many = render(many_lights(n, LightType::Point), ShadingMode::Phong, v, true, &st);
      EXPECT_EQ(st.shadow_maps, static_cast<std::size_t>(6 * n)) << what;
      int dark = 0;
      for (int j = 0; j < one.height(); ++j)
        for (int i = 0; i < one.width(); ++i) {
          EXPECT_NEAR(many.color.at(i, j).r, one.color.at(i, j).r, 1e-4f) << what << " pixel " << i << "," << j;
          dark += one.color.at(i, j).r < 0.21f && one.color.at(i, j).a > 0 ? 1 : 0;
        }
      EXPECT_GT(dark, 0) << what << ": the block's shadow is in the picture";
    }
}

// Flat, Gouraud and hybrid shading give maps to as many lights as their attributes carry; the
// others light without shadows.  Each pixel then lies between the fully shadowed image and the
// image without shadows.
TEST(ShadowBudget, ManyShadowedLightsUnderEveryShadingMode) {
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Hybrid})
    for (int n : {69, 200})
      for (Visibility v : kMethods) {
        const std::string what = std::string(to_string(mode)) + ", " + std::to_string(n) + " lights, " + to_string(v);
        const Scene s = many_lights(n, LightType::Point);
        const RasterFrame shadowed = render(many_lights(1, LightType::Point), mode, v);
        const RasterFrame lit = render(s, mode, v, false);
        const RasterFrame f = render(s, mode, v);
        for (int j = 0; j < f.height(); ++j)
          for (int i = 0; i < f.width(); ++i) {
            EXPECT_GE(f.color.at(i, j).r, shadowed.color.at(i, j).r - 1e-4f) << what << " pixel " << i << "," << j;
            EXPECT_LE(f.color.at(i, j).r, lit.color.at(i, j).r + 1e-4f) << what << " pixel " << i << "," << j;
          }
      }
}

TEST(ShadowBudget, AThousandAreaLights) {
  for (Visibility v : {Visibility::ZBuffer, Visibility::ABuffer, Visibility::Warnock}) {
    const RasterFrame one = render(many_lights(1, LightType::Area), ShadingMode::Phong, v);
    RasterStats st;
    const RasterFrame many = render(many_lights(1000, LightType::Area), ShadingMode::Phong, v, true, &st);
    EXPECT_EQ(st.shadow_maps, 6000u);
    // 6000 cube faces: 16 × 4 = 64 texels per side (the image's cap), 24.6 M texels in all.
    EXPECT_EQ(st.shadow_resolution, 64);
    for (int j = 0; j < one.height(); ++j)
      for (int i = 0; i < one.width(); ++i)
        EXPECT_NEAR(many.color.at(i, j).r, one.color.at(i, j).r, 1e-4f) << to_string(v) << " pixel " << i << "," << j;
  }
}

TEST(ShadowBudget, ResolutionFollowsTheImageAndTheBudget) {
  // The image's cap: 4 × its longer side, not below 64.
  EXPECT_EQ(budget_shadow_resolution(2048, 16, 12, 6), 64);
  EXPECT_EQ(budget_shadow_resolution(2048, 10, 5, 6), 64);
  EXPECT_EQ(budget_shadow_resolution(2048, 320, 240, 6), 1280);
  EXPECT_EQ(budget_shadow_resolution(2048, 640, 480, 6), 2048);
  EXPECT_EQ(budget_shadow_resolution(100, 640, 480, 6), 100);
  // The budget: faces · r² ≤ 2^26.  One directional map at 16384² would be 1 GiB: 8192² fits.
  EXPECT_EQ(budget_shadow_resolution(16384, 16384, 16384, 1), 8192);
  // A cube: ⌊√(2^26 / 6)⌋ = 3344.
  EXPECT_EQ(budget_shadow_resolution(16384, 16384, 16384, 6), 3344);
  // 100 point lights at 640 × 480: 600 faces of ⌊√(2^26 / 600)⌋ = 334 texels (was 2048: 9.4 GiB).
  EXPECT_EQ(budget_shadow_resolution(2048, 640, 480, 600), 334);
  const int r = budget_shadow_resolution(2048, 640, 480, 600);
  EXPECT_LE(600.0 * r * r, static_cast<double>(kShadowTexelBudget));
  EXPECT_GT(600.0 * (r + 1) * (r + 1), static_cast<double>(kShadowTexelBudget));
  // No faces: nothing to budget.
  EXPECT_EQ(budget_shadow_resolution(2048, 640, 480, 0), 2048);
  // 2^26 / 16² = 262144 faces of 16 × 16 texels fit; one more does not.
  EXPECT_EQ(budget_shadow_resolution(2048, 640, 480, 262144), 16);
  try {
    budget_shadow_resolution(2048, 640, 480, 262145);
    FAIL() << "expected the budget error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("shadow-map budget of 67108864 texels"), std::string::npos) << e.what();
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(ShadowBudget, FaceCounts) {
  Light l;
  l.type = LightType::Point;
  EXPECT_EQ(shadow_face_count(l), 6);
  l.type = LightType::Area;
  EXPECT_EQ(shadow_face_count(l), 6);
  l.type = LightType::Directional;
  EXPECT_EQ(shadow_face_count(l), 1);
  l.type = LightType::Spot;
  l.cutoff_deg = 60;
  EXPECT_EQ(shadow_face_count(l), 1);
  l.cutoff_deg = 61;
  EXPECT_EQ(shadow_face_count(l), 6);
}

}  // namespace
}  // namespace softgfx
