// RGB → smooth spectrum → RGB round trips (Jakob & Hanika's sigmoid-quadratic spectra): within
// 1e-3 over random colours of the sRGB cube and its corners; the spectra are reflectances
// (0 ≤ ρ ≤ 1) and smooth (one sigmoid of a quadratic: at most one interior extremum); greys are
// constants; and the weights map D65 to (1, 1, 1).
#include <softgfx/color/rgb_spectrum.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

double max_error(Color a, Color b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

Color round_trip(Color c) {
  const SigmoidSpectrum s = rgb_to_spectrum(c);
  return reflectance_to_rgb([&](double nm) { return s.at(nm); });
}

TEST(RgbSpectrum, RoundTripInsideTheGamut) {
  std::mt19937_64 rng(2019);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 300; ++i) {
    const Color c{u(rng), u(rng), u(rng)};
    EXPECT_LT(max_error(round_trip(c), c), 1e-3) << c.r << "," << c.g << "," << c.b;
  }
  for (Color c : {Color{1, 0, 0}, Color{0, 1, 0}, Color{0, 0, 1}, Color{1, 1, 0}, Color{0, 1, 1}, Color{1, 0, 1},
                  Color{0.63, 0.065, 0.05}, Color{0.14, 0.45, 0.091}})
    EXPECT_LT(max_error(round_trip(c), c), 1e-3) << c.r << "," << c.g << "," << c.b;
}

TEST(RgbSpectrum, SpectraAreSmoothReflectances) {
  for (Color c : {Color{0.9, 0.1, 0.1}, Color{0.2, 0.7, 0.3}, Color{0.1, 0.2, 0.8}, Color{0.5, 0.4, 0.3}}) {
    const SigmoidSpectrum s = rgb_to_spectrum(c);
    int turns = 0;
    double prev = s.at(360), prev_d = 0;
    for (double nm = 361; nm <= 830; nm += 1) {
      const double v = s.at(nm);
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 1);
      const double d = v - prev;
      if (prev_d != 0 && d * prev_d < 0) ++turns;
      if (d != 0) prev_d = d;
      prev = v;
    }
    EXPECT_LE(turns, 1) << c.r << "," << c.g << "," << c.b;  // a quadratic through a monotone sigmoid
  }
}

TEST(RgbSpectrum, GreysAreConstantAndD65IsWhite) {
  const SigmoidSpectrum g = rgb_to_spectrum(Color::gray(0.3));
  EXPECT_TRUE(g.constant);
  EXPECT_EQ(g.at(400), 0.3);
  EXPECT_EQ(g.at(700), 0.3);
  const Color w = reflectance_to_rgb([](double) { return 1.0; });
  EXPECT_NEAR(w.r, 1, 1e-12);
  EXPECT_NEAR(w.g, 1, 1e-12);
  EXPECT_NEAR(w.b, 1, 1e-12);
  // The weights integrate a radiance relative to D65: D65 itself is (1, 1, 1), and so the
  // unnormalised observer row sums equal the sRGB matrix applied to D65's XYZ over its Y.
  const Colorimetry d = colorimetry(Spectrum::d65());
  EXPECT_NEAR(d.rgb.r, 1, 2e-4);  // what the normalisation removes: the table's rounding
}

}  // namespace
}  // namespace softgfx
