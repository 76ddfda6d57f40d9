// RGB colours as smooth reflectance spectra (Jakob & Hanika 2019, "A Low-Dimensional Function
// Space for Efficient Spectral Upsampling"): ρ(λ) = S(c0 t² + c1 t + c2), S(x) = ½ + x/(2√(1 + x²)),
// t = (λ − 360)/(830 − 360), the three coefficients fitted by the project (Gauss–Newton on the
// linear-sRGB residual, continued from the grey of equal luminance toward the colour) so that the
// spectrum lit by D65 and seen through the CIE 1931 observer is the colour again.
// Invariants: 0 < ρ(λ) < 1 for a fitted spectrum (a grey is a constant, exact, also 0 and 1);
// spectral_to_rgb maps D65 itself to (1, 1, 1) exactly (see spectral_rgb_weights).
#pragma once

#include <array>
#include <functional>

#include <softgfx/color/color.h>
#include <softgfx/color/spectrum.h>

namespace softgfx {

struct SigmoidSpectrum {
  std::array<double, 3> c{0, 0, 0};  // c0 t² + c1 t + c2
  bool constant = false;             // a grey: ρ(λ) = value
  double value = 0;
  double at(double nm) const;
};

// The smooth spectrum of a reflectance colour (components in [0, 1]; outside, or out of gamut, the
// nearest the fit reaches).  The round trip rgb → spectrum → rgb is within 1e-3 inside the gamut.
SigmoidSpectrum rgb_to_spectrum(Color rgb);

// The linear sRGB of reflectance `reflectance` lit by D65: Σ over the observer's 5 nm rows of
// ρ·D65·(M·x̄ȳz̄), normalised so that ρ = 1 gives (1, 1, 1).
Color reflectance_to_rgb(const std::function<double(double)>& reflectance);

// Per wavelength, the weights w(λ) with rgb = ∫ L(λ) w(λ) dλ for a radiance L relative to D65
// (L = D65 gives (1, 1, 1)): w = diag(1/rgb_D65) · M · (x̄, ȳ, z̄)(λ) / Y_D65, M the sRGB matrix.
Color spectral_rgb_weight(double nm);

}  // namespace softgfx
