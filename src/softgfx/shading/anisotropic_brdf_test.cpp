// The anisotropic BRDFs as the references test them, and more: reciprocity f(l, v) = f(v, l) to
// 1e-6 relative over random directions (pbrt-v4 keeps its own reciprocity test disabled), energy
// (the white furnace: the directional-hemispherical reflectance ∫ f cosθ dω ≤ 1 over many incident
// angles, by numerical integration), the published formulas at hand-computed points, and the
// anisotropy itself (rotating the tangent by 90° swaps αx and αy).
#include <softgfx/shading/anisotropic_brdf.h>

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>  // kPi

namespace softgfx {
namespace {


Vec3 random_unit_upper(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double z = u(rng), phi = 2 * kPi * u(rng), s = std::sqrt(1 - z * z);
  return {s * std::cos(phi), s * std::sin(phi), z};
}

TEST(AnisotropicBrdf, ReciprocityOverRandomDirections) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int i = 0; i < 20000; ++i) {
    // A random frame: n random, t random in n's plane.
    const Vec3 n = normalize(Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) + Vec3(0, 0, 0.01));
    const Vec3 t = surface_tangent(n, Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    const Vec3 b = cross(n, t);
    auto world = [&](Vec3 local) { return t * local.x + b * local.y + n * local.z; };
    const Vec3 l = world(random_unit_upper(rng)), v = world(random_unit_upper(rng));
    const double ax = 0.02 + 0.5 * u(rng), ay = 0.02 + 0.5 * u(rng);
    const double nu = 1 + 2000 * u(rng), nv = 1 + 2000 * u(rng), f0 = u(rng);
    const double w1 = ward_brdf(n, t, l, v, ax, ay), w2 = ward_brdf(n, t, v, l, ax, ay);
    const double a1 = ashikhmin_shirley_brdf(n, t, l, v, nu, nv, f0), a2 = ashikhmin_shirley_brdf(n, t, v, l, nu, nv, f0);
    ASSERT_TRUE(std::isfinite(w1) && std::isfinite(a1));
    EXPECT_LE(std::abs(w1 - w2), 1e-6 * std::max(std::abs(w1), 1e-300)) << i;
    EXPECT_LE(std::abs(a1 - a2), 1e-6 * std::max(std::abs(a1), 1e-300)) << i;
    if (w1 > 1e-6 && a1 > 1e-6) ++compared;
  }
  EXPECT_GT(compared, 1000);  // the comparisons were not all between zeros
}

// ∫ f(l, v) cosθ_l dω_l over the hemisphere, midpoint rule in (cosθ, φ) (dω = d cosθ dφ).
template <class F> double albedo(F f, Vec3 v, int n_mu = 250, int n_phi = 500) {
  double sum = 0;
  for (int i = 0; i < n_mu; ++i) {
    const double mu = (i + 0.5) / n_mu, s = std::sqrt(1 - mu * mu);
    for (int j = 0; j < n_phi; ++j) {
      const double phi = 2 * kPi * (j + 0.5) / n_phi;
      const Vec3 l(s * std::cos(phi), s * std::sin(phi), mu);
      sum += f(l, v) * mu;
    }
  }
  return sum * (1.0 / n_mu) * (2 * kPi / n_phi);
}

TEST(AnisotropicBrdf, WhiteFurnaceWard) {
  const Vec3 n(0, 0, 1), t(1, 0, 0);
  for (auto [ax, ay] : {std::pair{0.1, 0.1}, {0.1, 0.3}, {0.3, 0.1}, {0.2, 0.5}, {0.5, 0.5}}) {
    for (double theta_deg : {0.0, 30.0, 60.0, 75.0, 85.0, 88.0}) {
      for (double phi_deg : {0.0, 90.0}) {
        const double th = theta_deg * kPi / 180, ph = phi_deg * kPi / 180;
        const Vec3 v(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        const double a = albedo([&](Vec3 l, Vec3 vv) { return ward_brdf(n, t, l, vv, ax, ay); }, v);
        // kd + ks ≤ 1 with a diffuse albedo kd: kd + ks·a ≤ 1 iff a ≤ 1 (1e-3: the quadrature's error).
        EXPECT_LE(a, 1 + 1e-3) << ax << "," << ay << " at " << theta_deg << "°, φ " << phi_deg;
        if (theta_deg == 0) {
          EXPECT_GT(a, 0.5) << ax << "," << ay;  // and the lobe is not lost
        }
      }
    }
  }
}

TEST(AnisotropicBrdf, WhiteFurnaceAshikhminShirley) {
  const Vec3 n(0, 0, 1), t(1, 0, 0);
  for (auto [nu, nv] : {std::pair{10.0, 10.0}, {10.0, 100.0}, {100.0, 10.0}, {1.0, 50.0}, {200.0, 200.0}}) {
    for (double theta_deg : {0.0, 30.0, 60.0, 75.0, 85.0, 88.0}) {
      for (double phi_deg : {0.0, 90.0}) {
        const double th = theta_deg * kPi / 180, ph = phi_deg * kPi / 180;
        const Vec3 v(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        // F = 1 everywhere (f0 = 1), the most energy the lobe can carry.
        const double a = albedo([&](Vec3 l, Vec3 vv) { return ashikhmin_shirley_brdf(n, t, l, vv, nu, nv, 1.0); }, v);
        EXPECT_LE(a, 1 + 1e-3) << nu << "," << nv << " at " << theta_deg << "°, φ " << phi_deg;
        if (theta_deg == 0) {
          EXPECT_GT(a, 0.4) << nu << "," << nv;
        }
      }
    }
  }
}

TEST(AnisotropicBrdf, PublishedFormulasAtHandComputedPoints) {
  const Vec3 n(0, 0, 1), t(1, 0, 0);
  // Mirror configuration: h = n, so δ = 0 and Ward's f = 1/(4π αx αy cosθ).
  const double th = 30 * kPi / 180;
  const Vec3 l(std::sin(th), 0, std::cos(th)), v(-std::sin(th), 0, std::cos(th));
  EXPECT_NEAR(ward_brdf(n, t, l, v, 0.2, 0.1), 1 / (4 * kPi * 0.2 * 0.1 * std::cos(th)), 1e-12);
  // Ashikhmin–Shirley at h = n: √((nu+1)(nv+1))/(8π) / ((h·l) cosθ) · F(cosθ).
  const double f0 = 0.04, c = std::cos(th);
  const double fres = f0 + (1 - f0) * std::pow(1 - c, 5);
  EXPECT_NEAR(ashikhmin_shirley_brdf(n, t, l, v, 20.0, 80.0, f0), std::sqrt(21.0 * 81.0) / (8 * kPi) / (c * c) * fres,
              1e-12);
  // Off the mirror direction, in the t–n plane: h = normalize(l + v) tilted by δ toward t.
  const Vec3 l2(std::sin(0.5), 0, std::cos(0.5)), v2(0, 0, 1);
  const Vec3 h = normalize(l2 + v2);
  const double tan2 = (h.x * h.x) / (h.z * h.z);
  EXPECT_NEAR(ward_brdf(n, t, l2, v2, 0.3, 0.1),
              std::exp(-tan2 / (0.3 * 0.3)) / (4 * kPi * 0.3 * 0.1 * std::sqrt(std::cos(0.5))), 1e-12);
  // Ashikhmin–Shirley's exponent there is nu: (h·n)^nu.
  const double hk = dot(h, l2);
  EXPECT_NEAR(ashikhmin_shirley_brdf(n, t, l2, v2, 30.0, 5.0, 1.0),
              std::sqrt(31.0 * 6.0) / (8 * kPi) * std::pow(h.z, 30.0) / (hk * 1.0), 1e-12);
}

TEST(AnisotropicBrdf, RotatingTheTangentSwapsTheAxes) {
  const Vec3 n(0, 0, 1);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Vec3 l = random_unit_upper(rng), v = random_unit_upper(rng);
    EXPECT_NEAR(ward_brdf(n, Vec3(1, 0, 0), l, v, 0.1, 0.4), ward_brdf(n, Vec3(0, 1, 0), l, v, 0.4, 0.1),
                1e-9 * (1 + ward_brdf(n, Vec3(1, 0, 0), l, v, 0.1, 0.4)));
    EXPECT_NEAR(ashikhmin_shirley_brdf(n, Vec3(1, 0, 0), l, v, 10.0, 300.0, 0.5),
                ashikhmin_shirley_brdf(n, Vec3(0, 1, 0), l, v, 300.0, 10.0, 0.5),
                1e-9 * (1 + ashikhmin_shirley_brdf(n, Vec3(1, 0, 0), l, v, 10.0, 300.0, 0.5)));
  }
  // Isotropic parameters make the lobe circularly symmetric: any tangent gives the same value.
  const Vec3 l(0.3, 0.2, 0.93), v(-0.4, 0.1, 0.91);
  EXPECT_NEAR(ward_brdf(n, Vec3(1, 0, 0), normalize(l), normalize(v), 0.2, 0.2),
              ward_brdf(n, normalize(Vec3(1, 1, 0)), normalize(l), normalize(v), 0.2, 0.2), 1e-12);
}

TEST(AnisotropicBrdf, TangentFrame) {
  const Vec3 n = normalize(Vec3(0.3, 0.4, 0.5));
  const Vec3 t = surface_tangent(n, Vec3(1, 0, 0));
  EXPECT_NEAR(length(t), 1, 1e-12);
  EXPECT_NEAR(dot(t, n), 0, 1e-12);
  EXPECT_GT(dot(t, Vec3(1, 0, 0)), 0);
  // No hint: a sphere's u direction ŷ × n, here at the equator point +x: the direction −z.
  const Vec3 u = surface_tangent(Vec3(1, 0, 0), Vec3(0, 0, 0));
  EXPECT_NEAR(u.z, -1, 1e-12);
  // A hint along n, and the pole, still give a unit tangent in the plane.
  const Vec3 p = surface_tangent(Vec3(0, 1, 0), Vec3(0, 5, 0));
  EXPECT_NEAR(length(p), 1, 1e-12);
  EXPECT_NEAR(p.y, 0, 1e-12);
}

}  // namespace
}  // namespace softgfx
