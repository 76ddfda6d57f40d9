// Spectral power distributions and CIE 1931 colorimetry (see spectrum.h).
#include <softgfx/color/spectrum.h>

#include <algorithm>
#include <cmath>

#include <softgfx/color/cie_tables.h>
#include <softgfx/math/portable_pow.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx {
namespace {

// The second radiation constant c2 = h·c/k (CODATA 2018), in m·K.
constexpr double kC2 = 1.438776877e-2;
// The value the CIE fixed for illuminant A (CIE 015:2004 eq. 2.1).
constexpr double kC2IlluminantA = 1.435e-2;

constexpr std::size_t kMaxTablePoints = 100000;
constexpr double kMaxKelvin = 1e9;

// Linear interpolation in a table sampled at 360 + 5i nm; 0 outside.
template <class Get>
double table_at(double nm, Get get) {
  if (!(nm >= cie::kTableFirstNm && nm <= cie::kTableLastNm)) return 0;
  const double t = (nm - cie::kTableFirstNm) / cie::kTableStepNm;
  const std::size_t i = std::min(static_cast<std::size_t>(t), cie::kTableRows - 2);
  const double f = t - static_cast<double>(i);
  return get(i) * (1 - f) + get(i + 1) * f;
}

}  // namespace

Spectrum Spectrum::blackbody(double kelvin) {
  if (!(kelvin > 0 && kelvin <= kMaxKelvin))
    fail("blackbody: the temperature must lie in (0, 1e9] kelvin, got " + format_number(kelvin));
  return {Kind::Blackbody, kelvin};
}
Spectrum Spectrum::d65() { return {Kind::D65, 0}; }
Spectrum Spectrum::illuminant_a() { return {Kind::A, 0}; }
Spectrum Spectrum::equal_energy() { return {Kind::Equal, 0}; }
Spectrum Spectrum::mono(double nm) {
  if (!(nm >= cie::kTableFirstNm && nm <= cie::kTableLastNm))
    fail("mono: the wavelength must lie in the observer's range 360..830 nm, got " + format_number(nm));
  return {Kind::Mono, nm};
}
Spectrum Spectrum::table(std::vector<SpectralPoint> points) {
  if (points.empty()) fail("table: at least one point λ:v is needed");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!(points[i].nm > 0) || !std::isfinite(points[i].nm) || !std::isfinite(points[i].value))
      fail("table: point " + std::to_string(i + 1) + " needs a positive wavelength and a finite value");
    if (i > 0 && !(points[i].nm > points[i - 1].nm))
      fail("table: wavelengths must increase strictly (point " + std::to_string(i + 1) + ", " +
           format_number(points[i].nm) + " nm)");
  }
  Spectrum s{Kind::Table, 0};
  s.points_ = std::move(points);
  return s;
}

double planck_relative(double nm, double kelvin) {
  // B(λ,T)/B(830 nm,T) = (830/λ)^5 · e^{−(c2/T)(1/λ − 1/830)} · (1 − e^{−c2/(830T)})/(1 − e^{−c2/(λT)}),
  // Planck's (2hc²/λ⁵)/(e^{c2/(λT)} − 1) with numerator and denominator divided by e^{c2/(λT)}.
  const double l = nm * 1e-9, l0 = 830e-9;
  const double a = kC2 / (l * kelvin), a0 = kC2 / (l0 * kelvin);
  return portable_pow(l0 / l, 5.0) * portable_exp(a0 - a) * (-portable_expm1(-a0)) / (-portable_expm1(-a));
}

double illuminant_a(double nm) {
  const double l = nm * 1e-9, l560 = 560e-9, t = 2848;
  return 100 * portable_pow(l560 / l, 5.0) * portable_expm1(kC2IlluminantA / (t * l560)) / portable_expm1(kC2IlluminantA / (t * l));
}

double d65_at(double nm) {
  return table_at(nm, [](std::size_t i) { return cie::kD65[i]; });
}

Xyz cie1931_at(double nm) {
  return {table_at(nm, [](std::size_t i) { return cie::kCie1931[i].x; }),
          table_at(nm, [](std::size_t i) { return cie::kCie1931[i].y; }),
          table_at(nm, [](std::size_t i) { return cie::kCie1931[i].z; })};
}

double Spectrum::at(double nm) const {
  switch (kind_) {
    case Kind::Blackbody: return planck_relative(nm, param_);
    case Kind::D65: return d65_at(nm);
    case Kind::A: return softgfx::illuminant_a(nm);
    case Kind::Equal: return 1;
    case Kind::Mono: return 0;
    case Kind::Table: {
      if (nm < points_.front().nm || nm > points_.back().nm) return 0;
      if (points_.size() == 1) return points_.front().value;
      auto it = std::upper_bound(points_.begin(), points_.end(), nm,
                                 [](double v, const SpectralPoint& p) { return v < p.nm; });
      if (it == points_.end()) return points_.back().value;
      const SpectralPoint& b = *it;
      const SpectralPoint& a = *(it - 1);
      const double f = (nm - a.nm) / (b.nm - a.nm);
      return a.value * (1 - f) + b.value * f;
    }
  }
  return 0;
}

Xyz tristimulus(const Spectrum& s) {
  if (s.kind() == Spectrum::Kind::Mono) return cie1931_at(s.mono_nm());
  // Trapezoid rule on the observer's 5 nm grid: interior rows weigh Δλ, the two ends Δλ/2.
  Xyz sum;
  for (std::size_t i = 0; i < cie::kTableRows; ++i) {
    const cie::CmfRow& r = cie::kCie1931[i];
    const double w = (i == 0 || i + 1 == cie::kTableRows ? 0.5 : 1.0) * cie::kTableStepNm;
    const double v = s.at(r.nm) * w;
    sum.x += v * r.x;
    sum.y += v * r.y;
    sum.z += v * r.z;
  }
  return sum;
}

Color xyz_to_linear_srgb(Xyz v) {
  // IEC 61966-2-1:1999, §5.2 (the matrix of the standard, to four decimals).
  return {3.2406 * v.x - 1.5372 * v.y - 0.4986 * v.z, -0.9689 * v.x + 1.8758 * v.y + 0.0415 * v.z,
          0.0557 * v.x - 0.2040 * v.y + 1.0570 * v.z};
}

Xyz linear_srgb_to_xyz(Color c) {
  // The exact inverse of the matrix above (so that RGB → XYZ → RGB is the identity), by the
  // adjugate: M⁻¹ = adj(M)/det(M).
  const double m[3][3] = {{3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  auto cof = [&](int row, int col) {
    const int r0 = (row + 1) % 3, r1 = (row + 2) % 3, c0 = (col + 1) % 3, c1 = (col + 2) % 3;
    return m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
  };
  // inverse[i][j] = cof(j, i) / det
  const double in[3] = {c.r, c.g, c.b};
  double out[3];
  for (int i = 0; i < 3; ++i) out[i] = (cof(0, i) * in[0] + cof(1, i) * in[1] + cof(2, i) * in[2]) / det;
  return {out[0], out[1], out[2]};
}

Colorimetry colorimetry(const Spectrum& s) {
  const Xyz t = tristimulus(s);
  if (!(t.y > 0) || !std::isfinite(t.y))
    fail("the spectrum has no luminance (Y = " + format_number(t.y) + ") over 360..830 nm, so it cannot be scaled to Y = 1");
  Colorimetry c;
  c.xyz = {t.x / t.y, 1, t.z / t.y};
  const double sum = c.xyz.x + c.xyz.y + c.xyz.z;
  c.cx = c.xyz.x / sum;
  c.cy = c.xyz.y / sum;
  c.rgb = xyz_to_linear_srgb(c.xyz);
  return c;
}

Spectrum parse_spectrum_spec(std::string_view text, std::string_view what) {
  const std::string w(what);
  const auto colon = text.find(':');
  if (colon == std::string_view::npos)
    fail(w + ": '" + std::string(text.substr(0, 80)) +
         "' is not a spectrum (expected blackbody:T, illuminant:D65|A|E, mono:λ or table:\"λ:v λ:v ...\")");
  const std::string_view kind = text.substr(0, colon);
  std::string_view rest = text.substr(colon + 1);
  if (kind == "blackbody" || kind == "mono") {
    const double v = parse_double_or_fail(rest, w + " " + std::string(kind));
    try {
      return kind == "mono" ? Spectrum::mono(v) : Spectrum::blackbody(v);
    } catch (const Error& e) {
      fail(w + " " + e.what());
    }
  }
  if (kind == "illuminant") {
    if (rest == "D65") return Spectrum::d65();
    if (rest == "A") return Spectrum::illuminant_a();
    if (rest == "E") return Spectrum::equal_energy();
    fail(w + ": unknown illuminant '" + std::string(rest.substr(0, 40)) + "' (expected D65, A or E)");
  }
  if (kind == "table") {
    if (rest.size() >= 2 && rest.front() == '"' && rest.back() == '"') rest = rest.substr(1, rest.size() - 2);
    std::vector<SpectralPoint> points;
    std::size_t i = 0;
    while (i < rest.size()) {
      while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t' || rest[i] == '\n' || rest[i] == ',')) ++i;
      if (i >= rest.size()) break;
      std::size_t end = i;
      while (end < rest.size() && rest[end] != ' ' && rest[end] != '\t' && rest[end] != '\n' && rest[end] != ',') ++end;
      const std::string_view word = rest.substr(i, end - i);
      const auto sep = word.find(':');
      const std::string where = w + " table point " + std::to_string(points.size() + 1);
      if (sep == std::string_view::npos) fail(where + ": '" + std::string(word.substr(0, 40)) + "' is not λ:v");
      if (points.size() >= kMaxTablePoints) fail(w + ": a table has at most 100000 points");
      points.push_back({parse_double_or_fail(word.substr(0, sep), where + " wavelength"),
                        parse_double_or_fail(word.substr(sep + 1), where + " value")});
      i = end;
    }
    try {
      return Spectrum::table(std::move(points));
    } catch (const Error& e) {
      fail(w + " " + e.what());
    }
  }
  fail(w + ": unknown spectrum kind '" + std::string(kind.substr(0, 40)) +
       "' (expected blackbody, illuminant, mono or table)");
}

}  // namespace softgfx
