// Reflection models against their formulas evaluated by hand at chosen points (the derivations
// are in the comments), plus properties: the float fast path equals the double one, nothing is
// negative, the light behind a surface contributes nothing.
#include <softgfx/shading/reflection.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

constexpr double kEps = 1e-12;

void expect_color(Color got, Color want, double eps, const std::string& what) {
  EXPECT_NEAR(got.r, want.r, eps) << what << " (red)";
  EXPECT_NEAR(got.g, want.g, eps) << what << " (green)";
  EXPECT_NEAR(got.b, want.b, eps) << what << " (blue)";
}

TEST(Reflection, LambertIsTheCosineClampedAtZero) {
  // n = z, l at 45° in xz: n·l = cos 45° = 1/√2.
  EXPECT_NEAR(lambert(Vec3{0, 0, 1}, normalize(Vec3{1, 0, 1})), std::sqrt(0.5), kEps);
  EXPECT_EQ(lambert(Vec3{0, 0, 1}, Vec3{0, 0, -1}), 0.0);
  EXPECT_EQ(lambert(Vec3{0, 0, 1}, Vec3{1, 0, 0}), 0.0);
}

TEST(Reflection, PhongAtTheMirrorDirectionAndOffIt) {
  const Vec3 n{0, 0, 1}, l{0, 0.6, 0.8};
  // r = 2(n·l)n − l = 2·0.8·(0,0,1) − (0,0.6,0.8) = (0,−0.6,0.8); with v = r, r·v = 1 for every n.
  EXPECT_NEAR(phong_specular(n, Vec3{0, -0.6, 0.8}, l, 32.0), 1.0, kEps);
  // v = n: r·v = 0.8, so 0.8² = 0.64 and 0.8¹⁰ = 0.1073741824.
  EXPECT_NEAR(phong_specular(n, n, l, 2.0), 0.64, kEps);
  EXPECT_NEAR(phong_specular(n, n, l, 10.0), 0.1073741824, kEps);
  // v on the far side of r: r·v = −0.6·0.6 + 0.8·0 < 0 → 0.
  EXPECT_EQ(phong_specular(n, Vec3{0, 1, 0}, l, 2.0), 0.0);
}

TEST(Reflection, BlinnUsesTheHalfwayVector) {
  // l = (0,0.6,0.8), v = (0,0,1): h = (0,0.6,1.8)/√3.6, n·h = 1.8/√3.6 = 3/√10, (n·h)² = 0.9.
  const Vec3 n{0, 0, 1}, l{0, 0.6, 0.8}, v{0, 0, 1};
  EXPECT_NEAR(blinn_specular(n, v, l, 2.0), 0.9, kEps);
  EXPECT_NEAR(blinn_specular(n, v, l, 4.0), 0.81, kEps);
  // At the mirror configuration h = n: 1.
  EXPECT_NEAR(blinn_specular(n, Vec3{0, -0.6, 0.8}, l, 50.0), 1.0, kEps);
}

TEST(Reflection, NoSpecularWhereTheLightIsBelowTheSurface) {
  // l just below the tangent plane (n·l = −0.1); the bare formulas would still give a highlight:
  // Phong: r = 2(n·l)n − l = (0, −0.99499, −0.1), r·v = 0.99 − 0.01 = 0.98 > 0 for v = (0, −0.99499, 0.1).
  const Vec3 n{0, 0, 1}, l{0, std::sqrt(0.99), -0.1};
  EXPECT_EQ(phong_specular(n, Vec3{0, -std::sqrt(0.99), 0.1}, l, 1.0), 0.0);
  // Blinn with v = n: h = normalize(l + v) has n·h > 0.
  EXPECT_EQ(blinn_specular(n, n, l, 1.0), 0.0);
  EXPECT_EQ(cook_torrance_specular(n, n, l, 0.3, 0.04), 0.0);
  // And in the whole sum: a material with only specular gets nothing from that light.
  Material m;
  m.kd = 0;
  m.ks = 1;
  m.shininess = 1;
  const LightSample s{l, 1.0, Color{1, 1, 1}};
  expect_color(reflect_light(m, m.color, s, n, n), Color{}, 0, "light below the surface");
}

TEST(Reflection, CookTorranceNearNormalIncidence) {
  // n = v = (0,0,1), l = (0,0.6,0.8), m = 0.5, ior 1.5.
  //   h = (0,0.6,1.8)/√3.6 → n·h = v·h = 3/√10, cos²α = 0.9, tan²α = 1/9
  //   D = exp(−tan²α/m²)/(m² cos⁴α) = exp(−4/9)/(0.25·0.81) = 3.166322905826937
  //   G = min(1, 2(n·h)(n·v)/(v·h) = 2, 2(n·h)(n·l)/(v·h) = 1.6) = 1
  //   F0 = (0.5/2.5)² = 0.04, F = 0.04 + 0.96(1 − 3/√10)⁵ = 0.040000341637015
  //   specular = F·D·G/(π·n·v) = 0.040315219677338
  const Vec3 n{0, 0, 1}, l{0, 0.6, 0.8}, v{0, 0, 1};
  EXPECT_NEAR(beckmann_d(3 / std::sqrt(10.0), 0.5), 3.166322905826937, 1e-12);
  EXPECT_NEAR(schlick_fresnel(0.04, 3 / std::sqrt(10.0)), 0.040000341637015, 1e-15);
  EXPECT_NEAR(fresnel_f0(1.5), 0.04, 1e-15);
  EXPECT_NEAR(cook_torrance_specular(n, v, l, 0.5, fresnel_f0(1.5)), 0.040315219677338, 1e-13);
}

TEST(Reflection, CookTorranceWithMaskingAtAGrazingView) {
  // l = n = (0,0,1), v = (0.96,0,0.28): h = (0.96,0,1.28)/1.6 = (0.6,0,0.8).
  //   n·h = 0.8, v·h = 0.576 + 0.224 = 0.8, n·v = 0.28, n·l = 1
  //   G = min(1, 2·0.8·0.28/0.8 = 0.56, 2·0.8·1/0.8 = 2) = 0.56 (masking)
  //   m = 0.3: tan²α = 0.36/0.64 = 0.5625, D = exp(−0.5625/0.09)/(0.09·0.8⁴) = exp(−6.25)/0.036864
  //     = 0.052366919928052
  //   F = 0.04 + 0.96·0.2⁵ = 0.0403072
  //   specular = F·D·G/(π·0.28) = 0.001343754043041
  const Vec3 n{0, 0, 1}, l{0, 0, 1}, v{0.96, 0, 0.28};
  EXPECT_NEAR(torrance_sparrow_g(0.8, 0.28, 1.0, 0.8), 0.56, 1e-15);
  EXPECT_NEAR(beckmann_d(0.8, 0.3), 0.052366919928052, 1e-14);
  EXPECT_NEAR(schlick_fresnel(0.04, 0.8), 0.0403072, 1e-15);
  EXPECT_NEAR(cook_torrance_specular(n, v, l, 0.3, 0.04), 0.001343754043041, 1e-15);
  // The view below the surface: nothing (and no division by a negative n·v).
  EXPECT_EQ(cook_torrance_specular(n, Vec3{0.96, 0, -0.28}, l, 0.3, 0.04), 0.0);
}

TEST(Reflection, SpecularDispatchFollowsTheMaterialModel) {
  const Vec3 n{0, 0, 1}, l{0, 0.6, 0.8}, v{0, 0, 1};
  Material m;
  m.shininess = 2;
  m.model = ReflectionModel::Phong;
  EXPECT_NEAR(specular(m, n, v, l), 0.64, kEps);
  m.model = ReflectionModel::Blinn;
  EXPECT_NEAR(specular(m, n, v, l), 0.9, kEps);
  m.model = ReflectionModel::CookTorrance;
  m.roughness = 0.5;
  EXPECT_NEAR(specular(m, n, v, l), 0.040315219677338, 1e-13);
}

TEST(Reflection, AttenuationIsTheClampedInverseQuadratic) {
  // c = (1, 0.1, 0.01), d = 10: 1 + 1 + 1 = 3 → 1/3.
  EXPECT_NEAR(attenuation_factor(Vec3{1, 0.1, 0.01}, 10.0), 1.0 / 3, kEps);
  // d = 0: 1/c1 = 1.
  EXPECT_NEAR(attenuation_factor(Vec3{1, 0.1, 0.01}, 0.0), 1.0, kEps);
  // min(1, 1/0.25 = 4) = 1: attenuation never amplifies.
  EXPECT_EQ(attenuation_factor(Vec3{0.25, 0, 0}, 7.0), 1.0);
  // c = 0: no attenuation.
  EXPECT_EQ(attenuation_factor(Vec3{0, 0, 0}, 3.0), 1.0);
  // Pure inverse square, c3 = 1, d = 4: 1/16.
  EXPECT_NEAR(attenuation_factor(Vec3{0, 0, 1}, 4.0), 1.0 / 16, kEps);
}

TEST(Reflection, PointLightSampleCarriesDirectionDistanceAndAttenuation) {
  Light light;
  light.position = {0, 3, 4};
  light.color = {1, 0.5, 0.25};
  light.attenuation = {1, 0.2, 0};  // d = 5: 1 + 1 = 2 → f_at = 0.5
  const LightSample s = light_sample(light, Vec3{0, 0, 0});
  EXPECT_NEAR(s.distance, 5, kEps);
  EXPECT_NEAR(s.l.x, 0, kEps);
  EXPECT_NEAR(s.l.y, 0.6, kEps);
  EXPECT_NEAR(s.l.z, 0.8, kEps);
  expect_color(s.color, Color{0.5, 0.25, 0.125}, kEps, "attenuated colour");
}

TEST(Reflection, DirectionalLightHasNoAttenuation) {
  Light light;
  light.type = LightType::Directional;
  light.direction = {0, 0, -2};  // travels toward −z, so l = +z
  light.attenuation = {0, 0, 1};  // ignored
  const LightSample s = light_sample(light, Vec3{100, 100, 100});
  EXPECT_NEAR(s.l.z, 1, kEps);
  EXPECT_TRUE(std::isinf(s.distance));
  expect_color(s.color, Color{1, 1, 1}, 0, "directional");
}

TEST(Reflection, WarnSpotExponentAndCutoff) {
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 4, 0};
  spot.direction = {0, -1, 0};
  spot.exponent = 8;
  spot.cutoff_deg = 40;
  // Straight below: ŝ·(−l) = 1 → 1.
  expect_color(light_sample(spot, Vec3{0, 0, 0}).color, Color{1, 1, 1}, kEps, "on the axis");
  // p = (3,0,0): d = 5, −l = (0.6, −0.8, 0), ŝ·(−l) = 0.8 (36.87° off the axis) → 0.8⁸ = 0.16777216.
  expect_color(light_sample(spot, Vec3{3, 0, 0}).color, Color::gray(0.16777216), 1e-12, "inside the cone");
  // The same point outside a 30° cone: 0.
  spot.cutoff_deg = 30;
  expect_color(light_sample(spot, Vec3{3, 0, 0}).color, Color{}, 0, "outside the cone");
  // Just either side of the boundary, acos 0.8 = 36.8699°.
  spot.cutoff_deg = 36.87;
  EXPECT_GT(light_sample(spot, Vec3{3, 0, 0}).color.r, 0.16);
  spot.cutoff_deg = 36.86;
  EXPECT_EQ(light_sample(spot, Vec3{3, 0, 0}).color.r, 0.0);
  // Exponent 1, cutoff 90 (the defaults): the cosine itself, 0 above the light.
  spot.exponent = 1;
  spot.cutoff_deg = 90;
  expect_color(light_sample(spot, Vec3{3, 0, 0}).color, Color::gray(0.8), 1e-12, "cosine spot");
  expect_color(light_sample(spot, Vec3{0, 5, 0}).color, Color{}, 0, "behind the spot");
}

TEST(Reflection, AreaLightIsOneSidedAndSplitsItsColour) {
  Light area;
  area.type = LightType::Area;
  area.corner = {-1, 2, -1};
  area.edge1 = {2, 0, 0};
  area.edge2 = {0, 0, 2};  // edge1 × edge2 = (0, −4, 0): it shines downward
  area.color = {8, 8, 8};
  area.samples = 2;
  const LightSample below = light_sample(area, Vec3{0, 0, 0});
  EXPECT_NEAR(below.distance, 2, kEps);
  EXPECT_NEAR(below.l.y, 1, kEps);
  expect_color(below.color, Color{8, 8, 8}, 0, "centre, below");
  expect_color(light_sample(area, Vec3{0, 3, 0}).color, Color{}, 0, "above the light");
  // Cell (0, 0) of the 2×2 grid: corner + edge1/4 + edge2/4 = (−0.5, 2, −0.5), colour 8/4.
  const LightSample cell = area_light_sample(area, 0, 0, Vec3{-0.5, 0, -0.5});
  EXPECT_NEAR(cell.distance, 2, kEps);
  expect_color(cell.color, Color{2, 2, 2}, 0, "one cell");
  EXPECT_EQ(area_light_sample(area, 1, 1, Vec3{0, 5, 0}).color.r, 0.0);
}

TEST(Reflection, FullSumWithColouredLights) {
  // Material O_d = (0.5, 0.25, 1), ka 0.2, kd 0.8, ks 0.5, n = 2 (Phong), emission (0.01, 0.02, 0.03);
  // ambient (0.1, 0.2, 0.3); p = 0, n = v = +z.
  //   ambient: 0.2·(0.1·0.5, 0.2·0.25, 0.3·1) = (0.01, 0.01, 0.06)
  //   point light at (0,3,4), colour (1, 0.5, 0.25), f_at = 1/(1 + 0.2·5) = 0.5:
  //     n·l = 0.8, r·v = 0.8, spec = 0.64; kd·O_d·n·l = 0.64·O_d = (0.32, 0.16, 0.64); + ks·spec 0.32
  //     → (0.64, 0.48, 0.96) × 0.5·(1, 0.5, 0.25) = (0.32, 0.12, 0.12)
  //   directional light along −z, colour 0.2: n·l = 1, spec = 1; (0.4, 0.2, 0.8) + 0.5 = (0.9, 0.7, 1.3)
  //     × 0.2 = (0.18, 0.14, 0.26)
  //   a point light behind the surface adds nothing.
  //   total = (0.01 + 0.32 + 0.18 + 0.01, 0.01 + 0.12 + 0.14 + 0.02, 0.06 + 0.12 + 0.26 + 0.03)
  //         = (0.52, 0.29, 0.47)
  Scene scene;
  scene.ambient = {0.1, 0.2, 0.3};
  Light p;
  p.position = {0, 3, 4};
  p.color = {1, 0.5, 0.25};
  p.attenuation = {1, 0.2, 0};
  Light d;
  d.type = LightType::Directional;
  d.direction = {0, 0, -1};
  d.color = Color::gray(0.2);
  Light behind;
  behind.position = {0, 0, -5};
  scene.lights = {p, d, behind};
  Material m;
  m.color = {0.5, 0.25, 1};
  m.ka = 0.2;
  m.kd = 0.8;
  m.ks = 0.5;
  m.shininess = 2;
  m.emission = {0.01, 0.02, 0.03};
  const Vec3 n{0, 0, 1};
  expect_color(shade(scene, m, m.color, Vec3{0, 0, 0}, n, n), Color{0.52, 0.29, 0.47}, 1e-12, "full sum");
  // The same through the explicit light-sample form.
  const LightSample samples[] = {light_sample(p, {0, 0, 0}), light_sample(d, {0, 0, 0}), light_sample(behind, {0, 0, 0})};
  expect_color(shade(m, m.color, scene.ambient, samples, n, n), Color{0.52, 0.29, 0.47}, 1e-12, "samples");
  // A texel halves the surface colour: ambient and diffuse halve, specular and emission stay.
  //   ambient (0.005, 0.005, 0.03)
  //   point: ((0.16 + 0.32)·0.5, (0.08 + 0.32)·0.25, (0.32 + 0.32)·0.125) = (0.24, 0.1, 0.08)
  //   directional: ((0.2 + 0.5), (0.1 + 0.5), (0.4 + 0.5))·0.2 = (0.14, 0.12, 0.18)
  //   total = (0.005 + 0.24 + 0.14 + 0.01, 0.005 + 0.1 + 0.12 + 0.02, 0.03 + 0.08 + 0.18 + 0.03)
  expect_color(shade(scene, m, m.color * 0.5, Vec3{0, 0, 0}, n, n), Color{0.395, 0.245, 0.32}, 1e-12, "texel");
}

TEST(Reflection, AmbientTermIsKaTimesAmbientTimesColour) {
  Material m;
  m.ka = 0.5;
  expect_color(ambient_term(m, Color{0.2, 0.4, 0.8}, Color{1, 0.5, 0.25}), Color{0.1, 0.1, 0.1}, kEps, "ambient");
}

TEST(Reflection, QuadFacingALightAtDistanceD) {
  // A surface facing a point light straight on at distance d = 10, viewed along its normal:
  // n·l = 1, r = v so (r·v)^n = 1; f_at = 1/(1 + 0.05·10 + 0.005·100) = 1/2.
  //   I = ka·I_a·O_d + f_at·I_p·(kd·O_d + ks) = 1·0.1·0.6 + 0.5·1·(0.9·0.6 + 0.2) = 0.06 + 0.37 = 0.43
  Scene scene;
  scene.ambient = Color::gray(0.1);
  Light light;
  light.position = {0, 0, 10};
  light.attenuation = {1, 0.05, 0.005};
  scene.lights = {light};
  Material m;
  m.color = Color::gray(0.6);
  m.kd = 0.9;
  m.ks = 0.2;
  m.shininess = 17;
  for (ReflectionModel model : {ReflectionModel::Phong, ReflectionModel::Blinn}) {
    m.model = model;
    expect_color(shade(scene, m, m.color, Vec3{0, 0, 0}, Vec3{0, 0, 1}, Vec3{0, 0, 1}), Color::gray(0.43), 1e-12,
                 "facing quad");
  }
}

TEST(Reflection, FloatPathMatchesDoublePath) {
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> u(-1, 1);
  auto unit = [&] {
    for (;;) {
      const Vec3 v{u(rng), u(rng), u(rng)};
      if (length_squared(v) > 0.01 && length_squared(v) <= 1) return normalize(v);
    }
  };
  Scene scene;
  scene.ambient = {0.05, 0.1, 0.15};
  Light a;
  a.position = {1, 2, 3};
  a.attenuation = {1, 0.1, 0.02};
  a.color = {0.9, 0.8, 0.7};
  Light b;
  b.type = LightType::Spot;
  b.position = {-2, 3, 1};
  b.direction = {0.5, -1, 0};
  b.exponent = 4;
  b.cutoff_deg = 60;
  Light c;
  c.type = LightType::Directional;
  c.direction = {-1, -1, -1};
  c.color = Color::gray(0.5);
  scene.lights = {a, b, c};
  std::vector<LightParams<float>> lights_f;
  for (const Light& l : scene.lights) lights_f.push_back(light_params<float>(l));
  for (ReflectionModel model : {ReflectionModel::Phong, ReflectionModel::Blinn, ReflectionModel::CookTorrance}) {
    Material m;
    m.color = {0.7, 0.5, 0.3};
    m.ks = 0.6;
    m.shininess = 20;
    m.roughness = 0.25;
    m.model = model;
    const SurfaceParams<float> sf = surface_params<float>(m, scene.ambient);
    for (int k = 0; k < 500; ++k) {
      const Vec3 p{u(rng), u(rng), u(rng)}, n = unit(), v = face_forward(unit(), n);
      const Color want = shade(scene, m, m.color, p, n, v);
      const Rgb<float> got = with_reflection_model(sf.model, [&](auto mm) {
        return shade<mm.value, float>(sf, lights_f, to_float(p), to_float(n), to_float(v));
      });
      const double tol = 1e-4 * (1 + want.max_component());
      EXPECT_NEAR(got.x, want.r, tol) << "model " << int(model) << " sample " << k;
      EXPECT_NEAR(got.y, want.g, tol) << "model " << int(model) << " sample " << k;
      EXPECT_NEAR(got.z, want.b, tol) << "model " << int(model) << " sample " << k;
      EXPECT_GE(want.min_component(), 0) << "sample " << k;
    }
  }
}

TEST(Reflection, FaceForwardTurnsTheNormalToTheViewer) {
  EXPECT_EQ(face_forward(Vec3{0, 0, 1}, Vec3{0, 0.1, -1}), (Vec3{0, 0, -1}));
  EXPECT_EQ(face_forward(Vec3{0, 0, 1}, Vec3{0, 0.1, 1}), (Vec3{0, 0, 1}));
}

}  // namespace
}  // namespace softgfx
