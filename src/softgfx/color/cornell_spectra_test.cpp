// The Cornell box's measured spectra: the tables as published (spot values), held constant
// outside 400–700 nm, and the colours they give under D65 are those of the box's walls.
#include <softgfx/color/cornell_spectra.h>

#include <gtest/gtest.h>

#include <softgfx/color/rgb_spectrum.h>

namespace softgfx {
namespace {

Color under_d65(const Spectrum& s) {
  return reflectance_to_rgb([&](double nm) { return s.at(nm); });
}

TEST(CornellSpectra, TablesAndTheirExtension) {
  const Spectrum white = cornell::reflectance(cornell::kWhite);
  EXPECT_EQ(white.at(400), 0.343);
  EXPECT_EQ(white.at(404), 0.445);
  EXPECT_NEAR(white.at(402), (0.343 + 0.445) / 2, 1e-15);
  EXPECT_EQ(white.at(700), 0.737);
  EXPECT_NEAR(white.at(380), 0.343, 1e-15);  // held below 400 nm (a constant segment)
  EXPECT_NEAR(white.at(780), 0.737, 1e-15);  // and above 700 nm
  EXPECT_EQ(cornell::reflectance(cornell::kRed).at(600), 0.287);
  EXPECT_EQ(cornell::reflectance(cornell::kGreen).at(528), 0.481);
  const Spectrum light = cornell::light();
  EXPECT_EQ(light.at(400), 0);
  EXPECT_NEAR(light.at(550), 11.8, 1e-12);
  EXPECT_NEAR(light.at(800), 18.4, 1e-13);
}

TEST(CornellSpectra, WallColours) {
  const Color red = under_d65(cornell::reflectance(cornell::kRed));
  const Color green = under_d65(cornell::reflectance(cornell::kGreen));
  const Color white = under_d65(cornell::reflectance(cornell::kWhite));
  EXPECT_GT(red.r, 5 * red.g);
  EXPECT_GT(red.r, 5 * red.b);
  EXPECT_GT(green.g, 3 * green.r);
  EXPECT_GT(green.g, 3 * green.b);
  // The white paint reflects about three quarters of the light (its table lies near 0.73 over
  // the wavelengths where ȳ is large).
  EXPECT_NEAR(white.g, 0.73, 0.02);
  // The light is warm: a chromaticity near the Planckian locus around 3000 K, x > D65's.
  const Colorimetry c = colorimetry(cornell::light());
  EXPECT_GT(c.cx, 0.40);
  EXPECT_GT(c.rgb.r, c.rgb.g);
  EXPECT_GT(c.rgb.g, c.rgb.b);
}

}  // namespace
}  // namespace softgfx
