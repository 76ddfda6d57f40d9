// Wavelength sampling for spectral rendering: N strata over 380–780 nm, one sample at the centre
// of each, and per stratum the weight that turns radiance samples (relative to D65) into linear
// sRGB — the CIE 1931 observer times D65 integrated over the stratum, then the sRGB matrix.
// Invariants: the weights sum to (1, 1, 1) exactly (D65 on a perfect white is white for every N);
// a spectrum that is smooth relative to D65 is integrated with an error falling as 1/N².
#pragma once

#include <vector>

#include <softgfx/color/color.h>
#include <softgfx/color/spectrum.h>

namespace softgfx {

inline constexpr double kSpectralFirstNm = 380, kSpectralLastNm = 780;
inline constexpr int kMaxSpectralSamples = 4096;

struct WavelengthSamples {
  std::vector<double> nm;     // the strata's centres, increasing
  std::vector<Color> weight;  // rgb = Σ_k weight_k · L(nm_k) / D65(nm_k)
};

// N stratified samples (1 ≤ n ≤ kMaxSpectralSamples, else an Error).
WavelengthSamples stratified_wavelengths(int n);

// Y of a radiance S relative to D65's: Σ ȳ S Δλ / Σ ȳ D65 Δλ over the observer's table (trapezoid).
double relative_luminance(const Spectrum& s);
// The linear sRGB of radiance S (D65 gives (1, 1, 1)): Σ w(λ_i) S(λ_i) Δλ_i, w = spectral_rgb_weight.
Color radiance_to_rgb(const Spectrum& s);

}  // namespace softgfx
