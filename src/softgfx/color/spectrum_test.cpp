// Colorimetry against published values: the chromaticities of CIE illuminants A and D65 (CIE
// 015:2004 Table T.3), points of the spectral locus (CIE 1931 chromaticity table, 4 decimals), the
// Planckian locus (against the cubic-spline fit of Kang et al. 2002, a second method, and the
// tabulated locus), equal-energy white at x = y = 1/3 up to the 5 nm table's integration error,
// Planck's law against Wien's approximation, and the sRGB matrix's D65 white.
#include <softgfx/color/spectrum.h>

#include <cmath>

#include <gtest/gtest.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

TEST(Spectrum, IlluminantChromaticities) {
  const Colorimetry a = colorimetry(Spectrum::illuminant_a());
  EXPECT_NEAR(a.cx, 0.44757, 5e-5);
  EXPECT_NEAR(a.cy, 0.40745, 5e-5);
  const Colorimetry d = colorimetry(Spectrum::d65());
  EXPECT_NEAR(d.cx, 0.31271, 5e-5);
  EXPECT_NEAR(d.cy, 0.32902, 5e-5);
  // D65's tristimulus values (Y = 1): X = 0.95047, Z = 1.08883 (CIE 015:2004, 5 nm).
  EXPECT_NEAR(d.xyz.x, 0.95047, 2e-4);
  EXPECT_NEAR(d.xyz.z, 1.08883, 2e-4);
  EXPECT_EQ(d.xyz.y, 1);
}

TEST(Spectrum, IlluminantAFollowsTheCieTable) {
  // CIE 015:2004 Table T.1: S_A(300) = 0.930483, S_A(560) = 100, S_A(780) = 241.675.
  EXPECT_NEAR(illuminant_a(300), 0.930483, 1e-6);
  EXPECT_NEAR(illuminant_a(560), 100, 1e-9);
  EXPECT_NEAR(illuminant_a(780), 241.675, 1e-3);
}

TEST(Spectrum, EqualEnergyWhiteIsAtOneThird) {
  // The observer is normalised so that ∫x̄ = ∫ȳ = ∫z̄; on the 5 nm table that holds to the
  // trapezoid rule's error, a few 1e-5 in the chromaticity.
  const Colorimetry e = colorimetry(Spectrum::equal_energy());
  EXPECT_NEAR(e.cx, 1.0 / 3, 1e-4);
  EXPECT_NEAR(e.cy, 1.0 / 3, 1e-4);
  // A constant table gives the same point as E (the scale drops out).
  const Colorimetry t = colorimetry(Spectrum::table({{300, 7}, {900, 7}}));
  EXPECT_NEAR(t.cx, e.cx, 1e-12);
  EXPECT_NEAR(t.cy, e.cy, 1e-12);
}

TEST(Spectrum, SpectralLocus) {
  struct Point {
    double nm, x, y;
  };
  // CIE 1931 chromaticity coordinates of the spectrum (published to four decimals).
  const Point locus[] = {{450, 0.1566, 0.0177}, {500, 0.0082, 0.5384}, {520, 0.0743, 0.8338},
                         {550, 0.3016, 0.6923}, {600, 0.6270, 0.3725}, {700, 0.7347, 0.2653}};
  for (const Point& p : locus) {
    const Colorimetry c = colorimetry(Spectrum::mono(p.nm));
    EXPECT_NEAR(c.cx, p.x, 1e-4) << p.nm;
    EXPECT_NEAR(c.cy, p.y, 1e-4) << p.nm;
  }
}

// Kang, Moon, Hong, Lee, Cho & Kim (2002), "Design of advanced color temperature control system
// for HDTV applications": x_c(T), y_c(x_c) cubic splines of the Planckian locus, 1667–25000 K.
void kang_planckian(double t, double& x, double& y) {
  if (t < 4000)
    x = -0.2661239e9 / (t * t * t) - 0.2343589e6 / (t * t) + 0.8776956e3 / t + 0.179910;
  else
    x = -3.0258469e9 / (t * t * t) + 2.1070379e6 / (t * t) + 0.2226347e3 / t + 0.240390;
  if (t < 2222)
    y = -1.1063814 * x * x * x - 1.34811020 * x * x + 2.18555832 * x - 0.20219683;
  else if (t < 4000)
    y = -0.9549476 * x * x * x - 1.37418593 * x * x + 2.09137015 * x - 0.16748867;
  else
    y = 3.0817580 * x * x * x - 5.87338670 * x * x + 3.75112997 * x - 0.37001483;
}

TEST(Spectrum, PlanckianLocus) {
  for (double t : {2000.0, 2856.0, 3000.0, 4000.0, 5000.0, 6500.0, 10000.0, 20000.0}) {
    double kx, ky;
    kang_planckian(t, kx, ky);
    const Colorimetry c = colorimetry(Spectrum::blackbody(t));
    EXPECT_NEAR(c.cx, kx, 5e-4) << t;
    EXPECT_NEAR(c.cy, ky, 5e-4) << t;
  }
  // The tabulated locus (CIE 1931 xy of a black body, c2 = 1.4388e-2 m·K).
  struct Point {
    double t, x, y;
  };
  const Point table[] = {{2000, 0.5267, 0.4133}, {3000, 0.4369, 0.4041}, {4000, 0.3805, 0.3768},
                         {5000, 0.3451, 0.3516}, {6500, 0.3135, 0.3236}, {10000, 0.2806, 0.2883}};
  for (const Point& p : table) {
    const Colorimetry c = colorimetry(Spectrum::blackbody(p.t));
    EXPECT_NEAR(c.cx, p.x, 2e-4) << p.t;
    EXPECT_NEAR(c.cy, p.y, 2e-4) << p.t;
  }
}

TEST(Spectrum, PlanckMatchesWienWhereHcOverLambdaKtIsLarge) {
  // For c2/(λT) ≫ 1 Planck's law tends to Wien's λ⁻⁵ e^{−c2/(λT)}; the ratio of two wavelengths
  // is then (λ2/λ1)^5 e^{−c2/T (1/λ1 − 1/λ2)}.
  const double c2 = 1.438776877e-2, t = 300;
  const double l1 = 400e-9, l2 = 600e-9;
  const double wien = std::pow(l2 / l1, 5) * std::exp(-c2 / t * (1 / l1 - 1 / l2));
  EXPECT_NEAR(planck_relative(400, t) / planck_relative(600, t) / wien, 1, 1e-12);
  // And it never overflows: a cold body is the red end of the locus, a hot one finite.
  EXPECT_NEAR(colorimetry(Spectrum::blackbody(1)).cx, colorimetry(Spectrum::mono(830)).cx, 1e-3);
  EXPECT_TRUE(std::isfinite(colorimetry(Spectrum::blackbody(1e9)).cx));
}

TEST(Spectrum, SrgbMatrixMapsD65ToWhite) {
  // The sRGB primaries' white is D65: its XYZ (0.9505, 1, 1.089) gives r = g = b = 1 to the
  // matrix's four decimals.
  const Color w = xyz_to_linear_srgb({0.9505, 1.0, 1.089});
  EXPECT_NEAR(w.r, 1, 2e-4);
  EXPECT_NEAR(w.g, 1, 2e-4);
  EXPECT_NEAR(w.b, 1, 2e-4);
  const Color c{0.2, 0.5, 0.9};
  const Color back = xyz_to_linear_srgb(linear_srgb_to_xyz(c));
  EXPECT_NEAR(back.r, c.r, 1e-12);
  EXPECT_NEAR(back.g, c.g, 1e-12);
  EXPECT_NEAR(back.b, c.b, 1e-12);
  // The inverse is IEC 61966-2-1's RGB → XYZ matrix to its four decimals: Y of red is 0.2126.
  const Xyz red = linear_srgb_to_xyz({1, 0, 0});
  EXPECT_NEAR(red.x, 0.4124, 2e-4);
  EXPECT_NEAR(red.y, 0.2126, 2e-4);
  EXPECT_NEAR(red.z, 0.0193, 2e-4);
}

TEST(Spectrum, TablesInterpolateLinearly) {
  const Spectrum s = Spectrum::table({{400, 0}, {500, 1}, {600, 0.5}});
  EXPECT_EQ(s.at(399.9), 0);
  EXPECT_NEAR(s.at(450), 0.5, 1e-15);
  EXPECT_NEAR(s.at(550), 0.75, 1e-15);
  EXPECT_EQ(s.at(600), 0.5);
  EXPECT_EQ(s.at(600.1), 0);
  EXPECT_NEAR(d65_at(562.5), (100.0 + 98.1671) / 2, 1e-12);
}

TEST(Spectrum, ParsesEverySpecForm) {
  EXPECT_EQ(parse_spectrum_spec("blackbody:5000", "SPEC").kind(), Spectrum::Kind::Blackbody);
  EXPECT_EQ(parse_spectrum_spec("illuminant:D65", "SPEC").kind(), Spectrum::Kind::D65);
  EXPECT_EQ(parse_spectrum_spec("illuminant:A", "SPEC").kind(), Spectrum::Kind::A);
  EXPECT_EQ(parse_spectrum_spec("illuminant:E", "SPEC").kind(), Spectrum::Kind::Equal);
  EXPECT_EQ(parse_spectrum_spec("mono:555", "SPEC").mono_nm(), 555);
  const Spectrum t = parse_spectrum_spec("table:\"400:0.5 500:1\"", "SPEC");
  ASSERT_EQ(t.points().size(), 2u);
  EXPECT_EQ(t.points()[1].nm, 500);
  EXPECT_EQ(parse_spectrum_spec("table:400:0.5 500:1", "SPEC").points().size(), 2u);
}

TEST(Spectrum, RejectsBadSpecs) {
  for (const char* bad : {"", "blackbody", "blackbody:-5", "blackbody:0", "blackbody:nan", "blackbody:1e10",
                          "illuminant:D50", "mono:200", "mono:900", "mono:x", "table:", "table:\"\"",
                          "table:500:1 400:1", "table:400", "table:400:1:2", "laser:500"}) {
    EXPECT_THROW(parse_spectrum_spec(bad, "argument SPEC"), Error) << bad;
  }
  // Parsed but without luminance: a table that lies outside the observer's range.
  EXPECT_THROW(colorimetry(parse_spectrum_spec("table:900:1 1000:1", "SPEC")), Error);
}

}  // namespace
}  // namespace softgfx
