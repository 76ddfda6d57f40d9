#include <softgfx/color/spectral_sampling.h>

#include <gtest/gtest.h>

#include <cmath>

#include <softgfx/color/rgb_spectrum.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The largest channel difference.
double max_diff(Color a, Color b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

Color sampled_rgb(const WavelengthSamples& w, const SigmoidSpectrum& s) {
  Color sum;
  for (std::size_t k = 0; k < w.nm.size(); ++k) sum += w.weight[k] * s.at(w.nm[k]);
  return sum;
}

TEST(SpectralSampling, StrataCentresAndWeightsThatSumToWhite) {
  const WavelengthSamples w = stratified_wavelengths(4);
  ASSERT_EQ(w.nm.size(), 4u);
  // 400 nm split in four strata of 100 nm: centres 430, 530, 630, 730.
  EXPECT_DOUBLE_EQ(w.nm[0], 430);
  EXPECT_DOUBLE_EQ(w.nm[3], 730);
  for (int n : {1, 3, 7, 40}) {
    const WavelengthSamples s = stratified_wavelengths(n);
    Color total;
    for (const Color& c : s.weight) total += c;
    EXPECT_LT(max_diff(total, Color::gray(1)), 1e-12) << n;
  }
  // The blue stratum weighs mostly in blue, the red one in red (the observer's lobes).
  EXPECT_GT(w.weight[0].b, w.weight[0].r);
  EXPECT_GT(w.weight[2].r, w.weight[2].b);
}

TEST(SpectralSampling, SmoothSpectraConvergeToTheirColourAsOneOverNSquared) {
  for (const Color c : {Color{0.8, 0.2, 0.1}, Color{0.1, 0.6, 0.3}, Color{0.2, 0.3, 0.9}}) {
    const SigmoidSpectrum s = rgb_to_spectrum(c);
    const Color exact = reflectance_to_rgb([&](double nm) { return s.at(nm); });
    const double e8 = max_diff(sampled_rgb(stratified_wavelengths(8), s), exact);
    const double e16 = max_diff(sampled_rgb(stratified_wavelengths(16), s), exact);
    const double e400 = max_diff(sampled_rgb(stratified_wavelengths(400), s), exact);
    // The midpoint rule: halving the strata quarters the error (here at least a factor 3).
    EXPECT_GT(e8, 3 * e16);
    // What is left at fine strata is the observer table's 360-380 and 780-830 nm.
    EXPECT_LT(e400, 1e-3);
    EXPECT_LT(e16, 4e-3);
  }
}

TEST(SpectralSampling, D65IsWhiteAndUnitLuminance) {
  EXPECT_NEAR(relative_luminance(Spectrum::d65()), 1.0, 1e-12);
  EXPECT_LT(max_diff(radiance_to_rgb(Spectrum::d65()), Color::gray(1)), 1e-9);
  // Equal energy at D65's luminance is near white, a little pink (x = y = 1/3 is redder than D65).
  const Color e = radiance_to_rgb(Spectrum::equal_energy()) / relative_luminance(Spectrum::equal_energy());
  EXPECT_GT(e.r, e.b);
  EXPECT_NEAR(0.2126 * e.r + 0.7152 * e.g + 0.0722 * e.b, 1.0, 1e-3);
}

TEST(SpectralSampling, TheSampleCountIsChecked) {
  EXPECT_THROW(stratified_wavelengths(0), Error);
  EXPECT_THROW(stratified_wavelengths(kMaxSpectralSamples + 1), Error);
  try {
    stratified_wavelengths(0);
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "spectral");
  }
}

}  // namespace
}  // namespace softgfx
