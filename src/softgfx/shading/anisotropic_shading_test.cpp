// The anisotropic models in scenes and in the shared lighting sum: the scene keys "model": "ward" /
// "ashikhmin-shirley", "alpha", "exponents", "tangent" reach the material, bad values are errors,
// and the sum's specular term is π·f(l, v)·(n·l) of the published BRDF (anisotropic_brdf.h).
#include <numbers>

#include <gtest/gtest.h>

#include <softgfx/scene/scene_json.h>
#include <softgfx/shading/anisotropic_brdf.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

const Material& only_material(const Scene& s) {
  for (const Material& m : s.materials)
    if (m.name == "m") return m;
  ADD_FAILURE() << "no material m";
  return s.materials.at(0);
}

TEST(AnisotropicShading, SceneKeysReachTheMaterial) {
  const SceneLoad w = parse_scene(R"({"materials": {"m": {"model": "ward", "alpha": [0.3, 0.05], "tangent": [0, 0, 2]}}})",
                                  "scene.json");
  const Material& m = only_material(w.scene);
  EXPECT_EQ(m.model, ReflectionModel::Ward);
  EXPECT_EQ(m.alpha_x, 0.3);
  EXPECT_EQ(m.alpha_y, 0.05);
  EXPECT_EQ(m.tangent.z, 2);
  const SceneLoad a = parse_scene(R"({"materials": {"m": {"model": "ashikhmin-shirley", "exponents": [10, 1000]}}})",
                                  "scene.json");
  EXPECT_EQ(only_material(a.scene).model, ReflectionModel::AshikhminShirley);
  EXPECT_EQ(only_material(a.scene).nu, 10);
  EXPECT_EQ(only_material(a.scene).nv, 1000);
  for (const char* bad : {R"({"materials": {"m": {"alpha": [0, 0.1]}}})", R"({"materials": {"m": {"alpha": [0.1]}}})",
                          R"({"materials": {"m": {"exponents": [-1, 5]}}})", R"({"materials": {"m": {"tangent": [0, 0, 0]}}})",
                          R"({"materials": {"m": {"model": "ward2"}}})"})
    EXPECT_THROW(parse_scene(bad, "scene.json"), Error) << bad;
}

TEST(AnisotropicShading, TheSumUsesPiTimesTheBrdfTimesCosine) {
  Material m;
  m.kd = 0.25;
  m.ks = 0.75;
  m.color = {0.5, 0.5, 0.5};
  m.tangent = {1, 0, 0};
  const Vec3 n(0, 1, 0);
  const Vec3 l = normalize(Vec3(0.3, 1, 0.2)), v = normalize(Vec3(-0.2, 1, -0.4));
  LightSample light;
  light.l = l;
  light.distance = 1;
  light.color = {1, 1, 1};
  const double nl = dot(n, l);
  const Vec3 t = surface_tangent(n, Vec3(1, 0, 0));
  for (ReflectionModel model : {ReflectionModel::Ward, ReflectionModel::AshikhminShirley}) {
    m.model = model;
    m.alpha_x = 0.2;
    m.alpha_y = 0.5;
    m.nu = 30;
    m.nv = 4;
    const double f = model == ReflectionModel::Ward
                         ? ward_brdf(n, t, l, v, 0.2, 0.5)
                         : ashikhmin_shirley_brdf(n, t, l, v, 30.0, 4.0, fresnel_f0(m.ior));
    const Color got = reflect_light(m, m.color, light, n, v);
    EXPECT_NEAR(got.r, 0.25 * 0.5 * nl + 0.75 * std::numbers::pi * f * nl, 1e-12);
  }
  // A light below the surface adds nothing, as for the other models.
  light.l = normalize(Vec3(0.3, -1, 0.2));
  m.model = ReflectionModel::Ward;
  EXPECT_EQ(reflect_light(m, m.color, light, n, v).r, 0);
}

}  // namespace
}  // namespace softgfx
