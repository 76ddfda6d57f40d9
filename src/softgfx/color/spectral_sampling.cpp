// Stratified wavelength samples and their sRGB weights (spectral_sampling.h).
#include <softgfx/color/spectral_sampling.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <softgfx/color/cie_tables.h>
#include <softgfx/color/rgb_spectrum.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

double table_trapezoid_weight(std::size_t i) {
  return (i == 0 || i + 1 == cie::kTableRows ? 0.5 : 1.0) * cie::kTableStepNm;
}

}  // namespace

WavelengthSamples stratified_wavelengths(int n) {
  if (n < 1 || n > kMaxSpectralSamples) {
    // Built by appending: GCC 12's -Wrestrict misfires on "'" + std::to_string(n) here.
    std::string message(1, '\'');
    message += std::to_string(n);
    message += "' is not a whole number from 1 to ";
    message += std::to_string(kMaxSpectralSamples);
    fail_field("spectral", message);
  }
  WavelengthSamples s;
  const double width = (kSpectralLastNm - kSpectralFirstNm) / n;
  // Each stratum's weight ∫ D65(λ) w(λ) dλ by the midpoint rule at ≤ 0.25 nm (the tables are
  // piecewise linear at 5 nm, so this is their integral to well below 1e-6).
  const int steps = std::max(1, static_cast<int>(std::ceil(width / 0.25)));
  const double h = width / steps;
  Color total;
  for (int k = 0; k < n; ++k) {
    const double lo = kSpectralFirstNm + width * k;
    s.nm.push_back(lo + width / 2);
    Color w;
    for (int i = 0; i < steps; ++i) {
      const double nm = lo + h * (i + 0.5);
      w += spectral_rgb_weight(nm) * (d65_at(nm) * h);
    }
    s.weight.push_back(w);
    total += w;
  }
  // Normalised per channel so that D65 (the value 1 at every sample) is (1, 1, 1): the strata
  // leave out 360–380 and 780–830 nm, where the observer weighs below 1e-4 of its peak.
  for (Color& w : s.weight) w = Color{w.r / total.r, w.g / total.g, w.b / total.b};
  return s;
}

double relative_luminance(const Spectrum& s) {
  double ys = 0, yd = 0;
  for (std::size_t i = 0; i < cie::kTableRows; ++i) {
    const double nm = cie::kCie1931[i].nm, w = table_trapezoid_weight(i) * cie::kCie1931[i].y;
    ys += w * (s.kind() == Spectrum::Kind::Mono ? 0.0 : s.at(nm));
    yd += w * cie::kD65[i];
  }
  if (s.kind() == Spectrum::Kind::Mono) ys = cie1931_at(s.mono_nm()).y;
  return ys / yd;
}

Color radiance_to_rgb(const Spectrum& s) {
  if (s.kind() == Spectrum::Kind::Mono) return spectral_rgb_weight(s.mono_nm());  // a unit impulse
  Color sum;
  for (std::size_t i = 0; i < cie::kTableRows; ++i) {
    const double nm = cie::kCie1931[i].nm;
    sum += spectral_rgb_weight(nm) * (s.at(nm) * table_trapezoid_weight(i));
  }
  return sum;
}

}  // namespace softgfx
