// BatchShading: pixels of hand-made hits against the diffuse model written out by hand, and the
// AVX2 path against its scalar twin (the library's light_sample and reflect_light) bit for bit
// on random hits, lights and materials.
#include <softgfx/trace/batch_shading.h>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

namespace softgfx::trace {
namespace {

Material batch_diffuse_material(Color color, double ka, double kd, Color emission = {}) {
  Material m;
  m.color = color;
  m.ka = ka;
  m.kd = kd;
  m.ks = 0;
  m.emission = emission;
  return m;
}

// Lane k of a batch: the ray's direction and the surface's normals and position.
void set_batch_lane(Ray* rays, TriangleSurfaces8& s, int k, Vec3f dir, Vec3f ng, Vec3f ns, Vec3f p = {}) {
  rays[k] = {{0, 0, 0}, dir};
  const Vec3f v[3] = {p, ng, ns};
  float (*out[3])[8] = {s.position, s.geometric_normal, s.shading_normal};
  for (int q = 0; q < 3; ++q) {
    out[q][0][k] = v[q].x;
    out[q][1][k] = v[q].y;
    out[q][2][k] = v[q].z;
  }
}

TEST(BatchShading, DiffuseModelByHand) {
  // I = ka·I_a·O_d + emission + Σ I_p·f_at·kd·O_d·max(0, n·l), the normals turned toward the eye.
  const Color od{0.8, 0.5, 0.25}, ia{0.1, 0.2, 0.3}, emission{0.01, 0.02, 0.03};
  const double ka = 0.5, kd = 0.9;
  BatchShading b;
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {0, 0, 1};  // travelling along +z: toward the light is −z
  sun.color = {1, 0.5, 2};
  Light lamp;  // a point light 2 in front of the surface point (0, 0, 0), attenuated 1/(1 + 0.5·2 + 0.25·4)
  lamp.position = {0, 0, -2};
  lamp.color = {3, 3, 3};
  lamp.attenuation = {1, 0.5, 0.25};
  b.add_light(light_params<double>(sun));
  b.add_light(light_params<double>(lamp));
  EXPECT_TRUE(b.needs_positions());
  const std::uint32_t m = b.add_material(surface_params<double>(batch_diffuse_material(od, ka, kd, emission), ia));
  Ray rays[8];
  TriangleSurfaces8 s;
  const Vec3f eye_dir{0, 0, 1}, toward{0, 0, -1};
  const float c = std::sqrt(0.5f);
  set_batch_lane(rays, s, 0, eye_dir, toward, toward);                // facing the eye and both lights
  set_batch_lane(rays, s, 1, eye_dir, -toward, -toward);              // its back: turned toward the eye
  set_batch_lane(rays, s, 2, eye_dir, toward, {c, 0, c});             // shading normal into the surface: n_g
  set_batch_lane(rays, s, 3, eye_dir, toward, {c, 0, -c});            // n·l = cos 45° for both lights
  set_batch_lane(rays, s, 4, eye_dir, {0, 1, 0}, {0, 1, 0}, {0, -1, 0});  // edge on: n·l = 0 for the sun
  set_batch_lane(rays, s, 5, eye_dir * 3.0f, toward, toward);         // any length of direction
  Rgba out[8];
  const unsigned mask = 0x3fu;
  b.shade8(rays, s, nullptr, m, mask, out, out + 4);
  const double f = 1.0 / (1 + 0.5 * 2 + 0.25 * 4);
  auto expected = [&](double cos_sun, double cos_lamp, double lamp_f) {
    const Color base = od * ia * ka + emission;
    return base + sun.color * od * (kd * cos_sun) + lamp.color * od * (kd * cos_lamp * lamp_f);
  };
  // Lane 4 at (0, −1, 0) with n = +y: the sun grazes it (n·l = 0); toward the lamp at (0, 0, −2)
  // l = (0, 1, −2)/√5, so n·l = 1/√5 at the distance √5
  const double lamp4 = 1 / std::sqrt(5.0), f4 = 1.0 / (1 + 0.5 * std::sqrt(5.0) + 0.25 * 5);
  const Color want[6] = {expected(1, 1, f),      expected(1, 1, f), expected(1, 1, f),
                         expected(c, c, f), expected(0, lamp4, f4), expected(1, 1, f)};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(out[k].r, want[k].r, 1e-6) << "lane " << k;
    EXPECT_NEAR(out[k].g, want[k].g, 1e-6) << "lane " << k;
    EXPECT_NEAR(out[k].b, want[k].b, 1e-6) << "lane " << k;
    EXPECT_EQ(out[k].a, 1.0f);
  }
  Rgba twin[8];
  b.shade8_scalar(rays, s, nullptr, m, mask, twin, twin + 4);
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(out[k] == twin[k]) << "lane " << k;
  EXPECT_TRUE(BatchShading::supports(surface_params<double>(batch_diffuse_material(od, ka, kd), ia)));
  Material shiny = batch_diffuse_material(od, ka, kd);
  shiny.ks = 0.5;
  EXPECT_FALSE(BatchShading::supports(surface_params<double>(shiny, ia)));
  Light spot;
  spot.type = LightType::Spot;
  EXPECT_FALSE(BatchShading::supports(light_params<double>(spot)));
  EXPECT_TRUE(BatchShading::supports(light_params<double>(lamp)));
}

bool same_batch_pixel(const Rgba& a, const Rgba& b) {
  const float fa[4] = {a.r, a.g, a.b, a.a}, fb[4] = {b.r, b.g, b.b, b.a};
  for (int c = 0; c < 4; ++c)
    if (std::bit_cast<std::uint32_t>(fa[c]) != std::bit_cast<std::uint32_t>(fb[c])) return false;
  return true;
}

TEST(BatchShading, Shade8IsItsScalarTwinBitForBit) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1, 1);
  std::uniform_real_distribution<double> w(0, 1);
  BatchShading b;
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {0.3, -1, 0.5};
  sun.color = {0.9, 0.8, 0.7};
  Light dark = sun;  // a light of colour 0 reaches nothing
  dark.color = {0, 0, 0};
  Light lamp;
  lamp.position = {0.5, 2, -1};
  lamp.color = {2, 1.5, 1};
  lamp.attenuation = {0.2, 0.3, 0.05};  // f_at = 1 near the lamp, below 1 farther off
  Light unattenuated;
  unattenuated.position = {-1, -1, -2};
  unattenuated.attenuation = {0, 0, 0};
  for (const Light& l : {sun, dark, lamp, unattenuated}) b.add_light(light_params<double>(l));
  std::uint32_t materials[3];
  materials[0] = b.add_material(surface_params<double>(batch_diffuse_material({0.8, 0.6, 0.4}, 0.3, 0.7), {0.1, 0.1, 0.1}));
  materials[1] = b.add_material(
      surface_params<double>(batch_diffuse_material({1, -0.0, 0.5}, 1, 0.5, {0.05, 0, 0.1}), {0.2, 0.1, 0.05}));
  Material aniso = batch_diffuse_material({0.3, 0.9, 0.6}, 0, 1);
  aniso.model = ReflectionModel::Ward;  // (no specular lobe: the model does not matter)
  materials[2] = b.add_material(surface_params<double>(aniso, {0.1, 0.2, 0.3}));
  std::size_t differ = 0, lanes = 0;
  for (int round = 0; round < 4000; ++round) {
    Ray rays[8];
    TriangleSurfaces8 s;
    std::uint32_t material[8];
    for (int k = 0; k < 8; ++k) {
      Vec3f ng = normalize(Vec3f{u(rng), u(rng), u(rng)});
      Vec3f ns = k == 3 && round % 5 == 0 ? -ng : normalize(ng + Vec3f{u(rng), u(rng), u(rng)} * 0.5f);
      if (round % 11 == 0 && k == 5) ns = ng = {0, 0, 0};  // a degenerate triangle's zero normal
      // (lane 6 now and then at the lamp itself: no direction toward it)
      const Vec3f p = k == 6 && round % 3 == 0 ? to_float(lamp.position) : Vec3f{u(rng) * 3, u(rng) * 3, u(rng) * 3};
      set_batch_lane(rays, s, k, Vec3f{u(rng), u(rng), 1.0f} * float(0.5 + w(rng)), ng, ns, p);
      material[k] = materials[rng() % 3];
    }
    const unsigned mask = round % 4 == 0 ? 0xffu : unsigned(rng()) & 0xffu;
    const bool per_lane = round % 2 == 0;
    Rgba a[8], c[8];
    b.shade8(rays, s, per_lane ? material : nullptr, materials[round % 3], mask, a, a + 4);
    b.shade8_scalar(rays, s, per_lane ? material : nullptr, materials[round % 3], mask, c, c + 4);
    for (int k = 0; k < 8; ++k)
      if (mask >> k & 1u) {
        ++lanes;
        if (!same_batch_pixel(a[k], c[k]) && differ++ < 5)
          ADD_FAILURE() << "round " << round << " lane " << k << ": " << a[k].r << "," << a[k].g << "," << a[k].b
                        << " vs " << c[k].r << "," << c[k].g << "," << c[k].b;
      }
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(lanes, 15000u);
}

}  // namespace
}  // namespace softgfx::trace
