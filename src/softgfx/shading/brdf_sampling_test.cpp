// Chi-square goodness-of-fit tests of the BRDF sampling routines, as pbrt and Mitsuba test theirs:
// 300 000 directions from fixed seeds binned over (cos θ, φ) of the whole sphere, the expected
// count of each bin N·∫_bin p dω by composite Simpson integration of the pdf in (cos θ, φ)
// (dω = d cos θ dφ), bins expected below 5 pooled, and Pearson's statistic's p-value from the
// χ² distribution, rejected below 0.01 after Šidák's correction for the number of tests.  Also:
// each sample's pdf equals pdf(l), the pdfs integrate to ≤ 1 (= 1 where no sample is dropped),
// and a deliberately wrong pdf is rejected (the test can fail).
#include <softgfx/shading/brdf_sampling.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>  // kPi

namespace softgfx {
namespace {

constexpr int kThetaBins = 20, kPhiBins = 40, kSubdiv = 12;  // Simpson: kSubdiv (even) steps per bin side
constexpr int kSamples = 300000;
constexpr int kTests = 12;  // the chi-square tests of this file (Šidák's correction)

// The regularised upper incomplete gamma function Q(a, x) (Numerical Recipes §6.2: the series for
// x < a + 1, Lentz's continued fraction otherwise): the χ² survival function is Q(k/2, x/2).
double gamma_q(double a, double x) {
  if (x <= 0) return 1;
  const double gln = std::lgamma(a);
  if (x < a + 1) {
    double sum = 1 / a, del = sum, ap = a;
    for (int n = 0; n < 10000; ++n) {
      ap += 1;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return 1 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

double bin_cos(int i) { return -1 + 2.0 * i / kThetaBins; }
double bin_phi(int j) { return 2 * kPi * j / kPhiBins; }

using Sampler = std::function<DirectionSample<double>(Vec2)>;
using Pdf = std::function<double(Vec3)>;

// ∫ p dω over each (cos θ, φ) bin about the frame's (t, b, n), by composite Simpson.
std::vector<double> bin_integrals(const ShadingFrame<double>& fr, const Pdf& pdf) {
  const Vec3 t = fr.tangent(), b = fr.bitangent();
  std::vector<double> out(kThetaBins * kPhiBins);
  const double hc = 2.0 / kThetaBins / kSubdiv, hp = 2 * kPi / kPhiBins / kSubdiv;
  auto w = [](int k) { return k == 0 || k == kSubdiv ? 1.0 : (k % 2 ? 4.0 : 2.0); };
  for (int i = 0; i < kThetaBins; ++i)
    for (int j = 0; j < kPhiBins; ++j) {
      double sum = 0;
      for (int a = 0; a <= kSubdiv; ++a)
        for (int c = 0; c <= kSubdiv; ++c) {
          // (Inside the bin by 1e-12: the pdfs jump at the horizon cos θ = 0, a bin edge, and an
          // edge's value must be the limit from the bin's own side.)
          const double z = std::clamp(bin_cos(i) + a * hc, bin_cos(i) + 1e-12, bin_cos(i + 1) - 1e-12);
          const double phi = bin_phi(j) + c * hp;
          sum += w(a) * w(c) * pdf(direction_about(t, b, fr.n, z, phi));
        }
      out[static_cast<std::size_t>(i * kPhiBins + j)] = sum * hc * hp / 9;
    }
  return out;
}

struct ChiSquare {
  double p_value = 0;
  int dropped = 0;         // samples without a direction (pdf 0)
  double max_pdf_error = 0;  // relative, |sample pdf − pdf(l)|
  double total = 0;        // ∫ p dω over the sphere
};

ChiSquare chi_square(const ShadingFrame<double>& fr, const Sampler& sample, const Pdf& pdf, std::uint64_t seed) {
  ChiSquare r;
  const Vec3 t = fr.tangent(), b = fr.bitangent();
  std::vector<double> observed(kThetaBins * kPhiBins, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < kSamples; ++k) {
    const DirectionSample<double> s = sample(Vec2(u(rng), u(rng)));
    if (!(s.pdf > 0)) {
      ++r.dropped;
      continue;
    }
    const double ref = pdf(s.l);
    if (ref > 1e-9) r.max_pdf_error = std::max(r.max_pdf_error, std::abs(s.pdf - ref) / ref);
    const double z = std::clamp(dot(s.l, fr.n), -1.0, 1.0);
    double phi = std::atan2(dot(s.l, b), dot(s.l, t));
    if (phi < 0) phi += 2 * kPi;
    const int i = std::min(kThetaBins - 1, int((z + 1) / 2 * kThetaBins));
    const int j = std::min(kPhiBins - 1, int(phi / (2 * kPi) * kPhiBins));
    observed[static_cast<std::size_t>(i * kPhiBins + j)] += 1;
  }
  const std::vector<double> integrals = bin_integrals(fr, pdf);
  std::vector<std::size_t> order(integrals.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return integrals[a] < integrals[c]; });
  double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
  int dof = 0;
  for (std::size_t k : order) {
    r.total += integrals[k];
    const double expected = integrals[k] * kSamples;
    if (expected <= 0) {
      if (observed[k] > 0) return r;  // samples where the pdf says none can be: p = 0
      continue;
    }
    if (expected < 5) {  // pbrt's pooling of the rare bins
      pooled_obs += observed[k];
      pooled_exp += expected;
      continue;
    }
    chi2 += (observed[k] - expected) * (observed[k] - expected) / expected;
    ++dof;
  }
  if (pooled_exp > 0) {
    chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++dof;
  }
  r.p_value = gamma_q((dof - 1) / 2.0, chi2 / 2);
  return r;
}

// Šidák: the per-test level for a family-wise level of 0.01 over kTests tests.
const double kThreshold = 1 - std::pow(1 - 0.01, 1.0 / kTests);

// A frame that is not the axes: tests of the world-space code paths.
ShadingFrame<double> test_frame() {
  return {normalize(Vec3(0.3, 0.9, -0.2)), Vec3(1, 0.2, 0.4)};
}
// The view at polar angle θv and azimuth φv in the frame.
Vec3 view_at(const ShadingFrame<double>& fr, double theta_deg, double phi_deg) {
  return direction_about(fr.tangent(), fr.bitangent(), fr.n, std::cos(theta_deg * kPi / 180), phi_deg * kPi / 180);
}

SurfaceParams<double> params(ReflectionModel model) {
  SurfaceParams<double> s;
  s.model = model;
  s.diffuse = Color{0.5, 0.4, 0.3};
  s.ks = 0.5;
  s.shininess = 20;
  s.roughness = 0.3;
  s.alpha_x = 0.15;
  s.alpha_y = 0.45;
  s.nu = 10;
  s.nv = 100;
  s.f0 = 0.9;
  s.tangent = Vec3(1, 0.2, 0.4);
  return s;
}

template <ReflectionModel M> void expect_specular_fits(double theta_v, std::uint64_t seed) {
  const SurfaceParams<double> s = params(M);
  const Brdf<M, double> brdf(s);
  const ShadingFrame<double> fr = test_frame();
  const Vec3 v = view_at(fr, theta_v, 35);
  const ChiSquare r = chi_square(
      fr, [&](Vec2 u) { return sample_specular(brdf, fr, v, u); },
      [&](Vec3 l) { return specular_pdf(brdf, fr, l, v); }, seed);
  EXPECT_GT(r.p_value, kThreshold) << "theta_v " << theta_v << " total " << r.total << " kept "
                                    << 1 - double(r.dropped) / kSamples;
  EXPECT_LT(r.max_pdf_error, 1e-9);
  // The density of the kept samples: ∫p = 1 − (the dropped fraction), to the quadrature's accuracy.
  EXPECT_NEAR(r.total, 1 - double(r.dropped) / kSamples, 3e-3) << "theta_v " << theta_v;
}

TEST(BrdfSampling, CosineHemisphereFits) {
  const ShadingFrame<double> fr = test_frame();
  const ChiSquare r = chi_square(
      fr, [&](Vec2 u) { return sample_cosine_hemisphere(fr, u); },
      [&](Vec3 l) { return cosine_hemisphere_pdf(fr, l); }, 1);
  EXPECT_GT(r.p_value, kThreshold);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_LT(r.max_pdf_error, 1e-9);
  EXPECT_NEAR(r.total, 1, 1e-4);  // ∫ cos θ/π dω = 1
}

// The Phong lobe about r, cut at the surface (at 75° a good part of it lies below).
TEST(BrdfSampling, PhongLobeFits) {
  expect_specular_fits<ReflectionModel::Phong>(30, 2);
  expect_specular_fits<ReflectionModel::Phong>(75, 3);
}
TEST(BrdfSampling, BlinnHalfVectorFits) {
  expect_specular_fits<ReflectionModel::Blinn>(30, 4);
  expect_specular_fits<ReflectionModel::Blinn>(75, 5);
}
TEST(BrdfSampling, BeckmannForCookTorranceFits) {
  expect_specular_fits<ReflectionModel::CookTorrance>(30, 6);
  expect_specular_fits<ReflectionModel::CookTorrance>(75, 7);
}
TEST(BrdfSampling, WardFits) {
  expect_specular_fits<ReflectionModel::Ward>(30, 8);
  expect_specular_fits<ReflectionModel::Ward>(75, 9);
}
TEST(BrdfSampling, AshikhminShirleyFits) {
  expect_specular_fits<ReflectionModel::AshikhminShirley>(30, 10);
  expect_specular_fits<ReflectionModel::AshikhminShirley>(75, 11);
}

// The mixture of the lobes, as a renderer would draw it.
TEST(BrdfSampling, MixtureOfLobesFits) {
  const SurfaceParams<double> s = params(ReflectionModel::Ward);
  const Brdf<ReflectionModel::Ward, double> brdf(s);
  const ShadingFrame<double> fr = test_frame();
  const Vec3 v = view_at(fr, 50, 120);
  std::mt19937_64 choose(99);
  std::uniform_real_distribution<double> u01(0, 1);
  const ChiSquare r = chi_square(
      fr, [&](Vec2 u) { return sample_brdf(brdf, fr, v, Vec3(u.x, u.y, u01(choose))); },
      [&](Vec3 l) { return brdf_pdf(brdf, fr, l, v); }, 12);
  EXPECT_GT(r.p_value, kThreshold);
  EXPECT_LT(r.max_pdf_error, 1e-9);
  // w_d = mean(ρd)/(mean(ρd) + ks) = 0.4/0.9
  EXPECT_NEAR(diffuse_lobe_weight(brdf), 0.4 / 0.9, 1e-12);
}

// The test has power: Ward's pdf with its two slopes exchanged, and Phong's with the exponent off
// by 2, are rejected against the true samplers.
TEST(BrdfSampling, WrongPdfsAreRejected) {
  const ShadingFrame<double> fr = test_frame();
  const Vec3 v = view_at(fr, 30, 35);
  const SurfaceParams<double> s = params(ReflectionModel::Ward);
  SurfaceParams<double> swapped = s;
  std::swap(swapped.alpha_x, swapped.alpha_y);
  const Brdf<ReflectionModel::Ward, double> ward(s), ward_swapped(swapped);
  const ChiSquare a = chi_square(
      fr, [&](Vec2 u) { return sample_specular(ward, fr, v, u); },
      [&](Vec3 l) { return specular_pdf(ward_swapped, fr, l, v); }, 13);
  EXPECT_LT(a.p_value, 1e-6);
  const SurfaceParams<double> p = params(ReflectionModel::Phong);
  SurfaceParams<double> off = p;
  off.shininess += 2;
  const Brdf<ReflectionModel::Phong, double> phong(p), phong_off(off);
  const ChiSquare b = chi_square(
      fr, [&](Vec2 u) { return sample_specular(phong, fr, v, u); },
      [&](Vec3 l) { return specular_pdf(phong_off, fr, l, v); }, 14);
  EXPECT_LT(b.p_value, 1e-6);
}

// Q(k/2, x/2) at published points of the χ² distribution: the 0.05 critical values 3.841 (k = 1)
// and 18.307 (k = 10), and Q(1, x) = e^−x.
TEST(BrdfSampling, ChiSquareSurvivalFunction) {
  EXPECT_NEAR(gamma_q(0.5, 3.841 / 2), 0.05, 1e-4);
  EXPECT_NEAR(gamma_q(5, 18.307 / 2), 0.05, 1e-4);
  EXPECT_NEAR(gamma_q(1, 0.3), std::exp(-0.3), 1e-12);
  EXPECT_NEAR(gamma_q(1, 7), std::exp(-7.0), 1e-12);
}

// The estimator's weight f_s·(n·l)/p for Cook–Torrance sampled by Beckmann's D(h)(n·h): with
// f_s = F·D·G/(π²(n·v)(n·l)) (the project's term F·D·G/(π(n·v)) is π·f_s·(n·l)) and
// p = (D/π)(n·h)/(4(v·h)), D cancels: weight = 4·F·G·(v·h)/(π·(n·v)·(n·h)).
TEST(BrdfSampling, CookTorranceWeightIsFresnelTimesMasking) {
  const SurfaceParams<double> s = params(ReflectionModel::CookTorrance);
  const Brdf<ReflectionModel::CookTorrance, double> brdf(s);
  const ShadingFrame<double> fr = test_frame();
  const Vec3 v = view_at(fr, 40, 10);
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (int k = 0; k < 10000; ++k) {
    const DirectionSample<double> smp = sample_specular(brdf, fr, v, Vec2(u(rng), u(rng)));
    const double nl = dot(fr.n, smp.l);
    if (!(smp.pdf > 0) || nl <= 0) continue;
    const Vec3 h = normalize(smp.l + v);
    const double nv = dot(fr.n, v), nh = dot(fr.n, h), vh = dot(v, h);
    const double f = s.f0 + (1 - s.f0) * std::pow(1 - vh, 5);
    const double g = std::min({1.0, 2 * nh * nv / vh, 2 * nh * nl / vh});
    const double expected = 4 * f * g * vh / (kPi * nv * nh);
    ASSERT_NEAR(brdf.specular_f(fr, smp.l, v) * nl / smp.pdf, expected, 1e-9 * expected);
    ++checked;
  }
  EXPECT_GT(checked, 8000);
}

}  // namespace
}  // namespace softgfx
