// Spectral power distributions and their colorimetry with the CIE 1931 2° standard observer:
// Planck's law, CIE illuminants D65, A and E, single wavelengths and piecewise-linear tables;
// tristimulus values X, Y, Z by the trapezoid rule over the observer table's own wavelengths
// (360–830 nm every 5 nm) after linear interpolation of the distribution; chromaticity (x, y);
// linear sRGB by the IEC 61966-2-1 matrix (D65 white).
// Invariants: evaluating a distribution never fails (0 outside its support); a Spectrum is valid
// once constructed (tables sorted by strictly increasing wavelength, finite values).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <softgfx/color/color.h>

namespace softgfx {

struct SpectralPoint {
  double nm = 0, value = 0;
};

struct Xyz {
  double x = 0, y = 0, z = 0;
};

class Spectrum {
 public:
  enum class Kind { Blackbody, D65, A, Equal, Mono, Table };

  static Spectrum blackbody(double kelvin);
  static Spectrum d65();
  static Spectrum illuminant_a();
  static Spectrum equal_energy();
  static Spectrum mono(double nm);
  // Piecewise linear between the points (sorted by strictly increasing wavelength), 0 outside.
  static Spectrum table(std::vector<SpectralPoint> points);

  Kind kind() const { return kind_; }
  // The distribution at `nm` (for Mono: 0; its colour is the observer's value at that wavelength).
  double at(double nm) const;
  double mono_nm() const { return param_; }
  const std::vector<SpectralPoint>& points() const { return points_; }

 private:
  Spectrum(Kind k, double p) : kind_(k), param_(p) {}
  Kind kind_;
  double param_ = 0;
  std::vector<SpectralPoint> points_;
};

// Planck's law: the spectral radiance of a black body at `kelvin`, relative to its value at 830 nm
// (the ratio form cannot overflow for any T > 0; colorimetry needs only relative values).
double planck_relative(double nm, double kelvin);
// CIE standard illuminant A, S_A(λ) = 100 (560/λ)^5 (e^{c2/(2848·560e-9)} − 1)/(e^{c2/(2848·λ)} − 1).
double illuminant_a(double nm);
// The CIE table values, linearly interpolated, 0 outside 360–830 nm.
double d65_at(double nm);
Xyz cie1931_at(double nm);

// X, Y, Z = Σ trapezoid over the observer's wavelengths of S(λ)·x̄(λ) etc. (for Mono, the observer
// at that wavelength), not normalised.
Xyz tristimulus(const Spectrum& s);
// XYZ → linear sRGB, IEC 61966-2-1 (not clamped), and its inverse.
Color xyz_to_linear_srgb(Xyz v);
Xyz linear_srgb_to_xyz(Color c);

// `softgfx spectrum`'s result: XYZ scaled so that Y = 1, its chromaticity, its linear sRGB.
struct Colorimetry {
  Xyz xyz;
  double cx = 0, cy = 0;
  Color rgb;
};
// Throws an Error when the distribution has no luminance (Y = 0) or negative Y.
Colorimetry colorimetry(const Spectrum& s);

// SPEC: "blackbody:T", "illuminant:D65|A|E", "mono:λ", "table:λ:v λ:v ..." (the list optionally in
// double quotes).  `what` names the text in errors ("argument SPEC", "lights[0].spectrum").
Spectrum parse_spectrum_spec(std::string_view text, std::string_view what);

}  // namespace softgfx
