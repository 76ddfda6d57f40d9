// The BRDF interface (brdf.h): f and the lighting sum's form π·f·(n·l) agree for every model, the
// interface gives the published formulas, Lambert's lobe reflects its albedo (white furnace), and
// the tangent hint of a point is used only where the material names none.
#include <softgfx/shading/brdf.h>

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>  // kPi

namespace softgfx {
namespace {


double brdf_channel(Color c, int k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }

SurfaceParams<double> any_surface(ReflectionModel model) {
  SurfaceParams<double> s;
  s.model = model;
  s.diffuse = Color{0.6, 0.3, 0.1};
  s.ks = 0.4;
  s.shininess = 25;
  s.roughness = 0.35;
  s.alpha_x = 0.2;
  s.alpha_y = 0.05;
  s.nu = 5;
  s.nv = 300;
  s.f0 = 0.3;
  return s;
}

Vec3 random_upper(std::mt19937_64& rng, Vec3 n) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (;;) {
    const Vec3 d(u(rng), u(rng), u(rng));
    const double len = length(d);
    if (len > 0.1 && len <= 1 && dot(d, n) > 0.05 * len) return d / len;
  }
}

template <ReflectionModel M> void expect_f_matches_cos_weighted() {
  const SurfaceParams<double> s = any_surface(M);
  const Brdf<M, double> brdf(s);
  std::mt19937_64 rng(7);
  const Vec3 n = normalize(Vec3(0.2, 1, 0.1));
  const ShadingFrame<double> fr = brdf.frame(n);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 l = random_upper(rng, n), v = random_upper(rng, n);
    const Color cw = brdf.cos_weighted(fr, l, v), f = brdf.f(fr, l, v);
    const Color again = f * (kPi * dot(n, l));
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(brdf_channel(again, k), brdf_channel(cw, k), 1e-12 * (1 + brdf_channel(cw, k)));
    // The pieces: ρd·(n·l) + ks·specular
    const double spec = s.ks * brdf.specular(fr, l, v);
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(brdf_channel(cw, k), brdf_channel(s.diffuse, k) * dot(n, l) + spec, 1e-12);
  }
  // Below the horizon nothing is reflected.
  EXPECT_EQ(brdf.f(fr, -n, n), Color{});
  EXPECT_EQ(brdf.cos_weighted(fr, -n, n), Color{});
}

TEST(Brdf, FAndTheLightingSumAgreeForEveryModel) {
  expect_f_matches_cos_weighted<ReflectionModel::Phong>();
  expect_f_matches_cos_weighted<ReflectionModel::Blinn>();
  expect_f_matches_cos_weighted<ReflectionModel::CookTorrance>();
  expect_f_matches_cos_weighted<ReflectionModel::Ward>();
  expect_f_matches_cos_weighted<ReflectionModel::AshikhminShirley>();
}

// The interface evaluates the published formulas: Phong (r·v)^n, Blinn (n·h)^n at hand-computed
// directions, and the anisotropic lobes' f itself.
TEST(Brdf, SpecularTermsAreThePublishedFormulas) {
  const Vec3 n(0, 0, 1);
  const Vec3 l = normalize(Vec3(1, 0, 1)), v = normalize(Vec3(-1, 0, 2));
  // r = 2(n·l)n − l = (−1, 0, 1)/√2; r·v = (1 + 2)/(√2·√5)
  const double rv = 3 / (std::sqrt(2.0) * std::sqrt(5.0));
  using PhongBrdf = Brdf<ReflectionModel::Phong, double>;
  using BlinnBrdf = Brdf<ReflectionModel::Blinn, double>;
  using WardBrdf = Brdf<ReflectionModel::Ward, double>;
  using AsBrdf = Brdf<ReflectionModel::AshikhminShirley, double>;
  SurfaceParams<double> s = any_surface(ReflectionModel::Phong);
  const ShadingFrame<double> plain{n, Vec3{}};
  EXPECT_NEAR(PhongBrdf(s).specular(plain, l, v), std::pow(rv, 25), 1e-12);
  const Vec3 h = normalize(l + v);
  EXPECT_NEAR(BlinnBrdf(s).specular(plain, l, v), std::pow(h.z, 25), 1e-12);
  s.tangent = Vec3(1, 1, 0);
  const ShadingFrame<double> fr{n, s.tangent};
  const Vec3 t = normalize(Vec3(1, 1, 0));
  EXPECT_NEAR(WardBrdf(s).specular_f(fr, l, v), ward_brdf(n, t, l, v, 0.2, 0.05), 1e-12);
  EXPECT_NEAR(AsBrdf(s).specular_f(fr, l, v),
              ashikhmin_shirley_brdf(n, t, l, v, 5.0, 300.0, 0.3), 1e-12);
}

// White furnace for the diffuse lobe: ∫ f cos θ dω = ρd per channel (midpoint rule in
// (cos θ, φ), exact for a constant f up to rounding).
TEST(Brdf, LambertLobeReflectsItsAlbedo) {
  SurfaceParams<double> s = any_surface(ReflectionModel::Phong);
  s.ks = 0;
  const Brdf<ReflectionModel::Phong, double> brdf(s);
  const Vec3 n(0, 0, 1);
  const ShadingFrame<double> fr{n, Vec3{}};
  const Vec3 v = normalize(Vec3(0.3, 0, 1));
  Color sum;
  const int steps = 200;
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < steps; ++j) {
      const double z = (i + 0.5) / steps, phi = 2 * kPi * (j + 0.5) / steps, r = std::sqrt(1 - z * z);
      const Vec3 l(r * std::cos(phi), r * std::sin(phi), z);
      sum += brdf.f(fr, l, v) * (z * (1.0 / steps) * (2 * kPi / steps));
    }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(brdf_channel(sum, k), brdf_channel(s.diffuse, k), 1e-4);
  EXPECT_EQ(brdf.diffuse_albedo(), s.diffuse);
}

// A point's tangent (a mesh's u direction) is the frame's hint only where the material has none.
TEST(Brdf, PointTangentOnlyWhereTheMaterialNamesNone) {
  SurfaceParams<double> s = any_surface(ReflectionModel::Ward);
  EXPECT_EQ(s.with_point_tangent(Vec3(0, 0, 1)).tangent, Vec3(0, 0, 1));
  s.tangent = Vec3(1, 0, 0);
  EXPECT_EQ(s.with_point_tangent(Vec3(0, 0, 1)).tangent, Vec3(1, 0, 0));
  // The frame: t is the hint projected onto n's plane, b = n × t.
  const ShadingFrame<double> fr{Vec3(0, 1, 0), Vec3(1, 1, 0)};
  EXPECT_NEAR(length(fr.tangent() - Vec3(1, 0, 0)), 0, 1e-12);
  EXPECT_NEAR(length(fr.bitangent() - Vec3(0, 0, -1)), 0, 1e-12);
  EXPECT_NEAR(length(fr.to_world(Vec3(0, 0, 1)) - Vec3(0, 1, 0)), 0, 1e-12);
}

}  // namespace
}  // namespace softgfx
