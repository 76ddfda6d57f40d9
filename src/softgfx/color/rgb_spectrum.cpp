// Smooth spectra of RGB colours, Jakob & Hanika 2019 (see rgb_spectrum.h).
#include <softgfx/color/rgb_spectrum.h>

#include <algorithm>
#include <cmath>

#include <softgfx/color/cie_tables.h>

namespace softgfx {
namespace {

double sigmoid(double x) { return 0.5 + x / (2 * std::sqrt(1 + x * x)); }

// D65's tristimulus values on the table, and its linear sRGB, computed once.
struct D65White {
  Xyz xyz;
  Color rgb;
};
const D65White& d65_white() {
  static const D65White w = [] {
    D65White r;
    r.xyz = tristimulus(Spectrum::d65());
    r.rgb = xyz_to_linear_srgb({r.xyz.x / r.xyz.y, 1, r.xyz.z / r.xyz.y});
    return r;
  }();
  return w;
}

double trapezoid_weight(std::size_t i) {
  return (i == 0 || i + 1 == cie::kTableRows ? 0.5 : 1.0) * cie::kTableStepNm;
}

Color to_rgb_of(const std::array<double, 3>& c) {
  return reflectance_to_rgb([&](double nm) {
    const double t = (nm - cie::kTableFirstNm) / (cie::kTableLastNm - cie::kTableFirstNm);
    return sigmoid((c[0] * t + c[1]) * t + c[2]);
  });
}

// Solves the 3×3 system a·x = b by Cramer's rule; false when singular.
bool solve3(const double a[3][3], const double b[3], double x[3]) {
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(a);
  if (!(std::abs(d) > 1e-300)) return false;
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == k ? b[i] : a[i][j];
    x[k] = det3(m) / d;
  }
  return true;
}

double residual2(Color a, Color b) {
  const Color d = a - b;
  return d.r * d.r + d.g * d.g + d.b * d.b;
}

// Gauss–Newton with a central-difference Jacobian and step halving, from `c` toward `target`.
void fit(std::array<double, 3>& c, Color target, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    const Color f = to_rgb_of(c);
    const double r2 = residual2(f, target);
    if (r2 < 1e-20) return;
    double jac[3][3];
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-5 * (1 + std::abs(c[k]));
      auto cp = c, cm = c;
      cp[k] += h;
      cm[k] -= h;
      const Color d = (to_rgb_of(cp) - to_rgb_of(cm)) / (2 * h);
      jac[0][k] = d.r;
      jac[1][k] = d.g;
      jac[2][k] = d.b;
    }
    const double rhs[3] = {target.r - f.r, target.g - f.g, target.b - f.b};
    double step[3];
    if (!solve3(jac, rhs, step)) return;
    double scale = 1;
    for (int tries = 0; tries < 30; ++tries, scale *= 0.5) {
      const std::array<double, 3> next{c[0] + scale * step[0], c[1] + scale * step[1], c[2] + scale * step[2]};
      if (residual2(to_rgb_of(next), target) < r2) {
        c = next;
        break;
      }
    }
  }
}

}  // namespace

double SigmoidSpectrum::at(double nm) const {
  if (constant) return value;
  const double t = (nm - cie::kTableFirstNm) / (cie::kTableLastNm - cie::kTableFirstNm);
  return sigmoid((c[0] * t + c[1]) * t + c[2]);
}

Color reflectance_to_rgb(const std::function<double(double)>& reflectance) {
  Color sum;
  for (std::size_t i = 0; i < cie::kTableRows; ++i) {
    const double nm = cie::kCie1931[i].nm;
    sum += spectral_rgb_weight(nm) * (reflectance(nm) * cie::kD65[i] * trapezoid_weight(i));
  }
  return sum;
}

Color spectral_rgb_weight(double nm) {
  const D65White& w = d65_white();
  const Color m = xyz_to_linear_srgb(cie1931_at(nm));
  return Color{m.r / w.rgb.r, m.g / w.rgb.g, m.b / w.rgb.b} / w.xyz.y;
}

SigmoidSpectrum rgb_to_spectrum(Color rgb) {
  SigmoidSpectrum s;
  if (rgb.r == rgb.g && rgb.g == rgb.b) {
    s.constant = true;
    s.value = rgb.r;
    return s;
  }
  // Continuation from the grey of the colour's mean toward the colour: each step starts from the
  // previous solution, so the fit never leaves the basin of the smooth solution.
  const double mean = (rgb.r + rgb.g + rgb.b) / 3;
  const double g = std::clamp(mean, 1e-3, 1 - 1e-3);
  s.c = {0, 0, (2 * g - 1) / std::sqrt(1 - (2 * g - 1) * (2 * g - 1))};  // S(c2) = g
  constexpr int kSteps = 8;
  for (int k = 1; k <= kSteps; ++k) {
    const double f = double(k) / kSteps;
    fit(s.c, Color::gray(g) * (1 - f) + rgb * f, k == kSteps ? 60 : 15);
  }
  return s;
}

}  // namespace softgfx
