// Scenes at given wavelengths (spectral_scene.h).
#include <softgfx/scene/spectral_scene.h>

#include <algorithm>
#include <cmath>

#include <softgfx/color/spectral_sampling.h>
#include <softgfx/util/error.h>

namespace softgfx {

double SpectralColor::at(double nm) const {
  switch (kind) {
    case Kind::Smooth: return scale * smooth.at(nm);
    case Kind::Radiance: {
      const double d = d65_at(nm);
      return d > 0 ? scale * spectrum->at(nm) / d : 0.0;
    }
    case Kind::Reflectance: return spectrum->at(nm);
  }
  return 0;
}

SpectralColor smooth_spectral_color(Color c) {
  SpectralColor s;
  const double m = std::max({c.r, c.g, c.b});
  if (m > 1) {
    s.scale = m;
    c = c / m;
  }
  s.smooth = rgb_to_spectrum(c);
  return s;
}

RadianceSpectrum scaled_radiance_spectrum(Spectrum s, Color& c) {
  if (s.kind() == Spectrum::Kind::Mono)
    fail("a single wavelength cannot be sampled by a spectral render (use table:\"λ:v ...\")");
  const double y = relative_luminance(s);
  if (!(y > 0) || !std::isfinite(y)) fail("the spectrum has no luminance over 360-830 nm");
  RadianceSpectrum out;
  out.scale = (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / y;  // IEC 61966-2-1's Y row
  c = radiance_to_rgb(s) * out.scale;
  out.spectrum = std::make_shared<const Spectrum>(std::move(s));
  return out;
}

double cauchy_ior_d(double a, double b) { return a + b / (0.58756 * 0.58756); }

double ior_at(const Material& m, const MaterialSpectra* spectra, double nm) {
  if (!spectra || !spectra->cauchy) return m.ior;
  const double um = nm * 1e-3;
  return spectra->cauchy_a + spectra->cauchy_b / (um * um);  // Cauchy: n(λ) = A + B/λ², λ in µm
}

SpectralScene::SpectralScene(const Scene& scene, const SceneSpectra& spectra) : scene_(&scene) {
  ambient_ = smooth_spectral_color(scene.ambient);
  background_ = smooth_spectral_color(scene.image.background);
  auto radiance = [](const RadianceSpectrum& r) {
    SpectralColor s;
    s.kind = SpectralColor::Kind::Radiance;
    s.spectrum = r.spectrum;
    s.scale = r.scale;
    return s;
  };
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const RadianceSpectrum* r = spectra.light(i);
    lights_.push_back(r ? radiance(*r) : smooth_spectral_color(scene.lights[i].color));
  }
  for (const Material& m : scene.materials) {
    const MaterialSpectra* ms = spectra.material(m.name);
    material_spectra_.push_back(ms);
    if (ms && ms->reflectance) {
      SpectralColor s;
      s.kind = SpectralColor::Kind::Reflectance;
      s.spectrum = ms->reflectance;
      reflectance_.push_back(s);
    } else {
      reflectance_.push_back(smooth_spectral_color(m.color));
    }
    emission_.push_back(ms && ms->emission.spectrum ? radiance(ms->emission) : smooth_spectral_color(m.emission));
    disperses_ = disperses_ || (ms && ms->cauchy && m.transmit > 0);
  }
  primaries_ = {rgb_to_spectrum({1, 0, 0}), rgb_to_spectrum({0, 1, 0}), rgb_to_spectrum({0, 0, 1})};
}

namespace {

// The colour whose channels are `c` at the wavelengths (see SpectralScene::at).
template <typename F>
Color at_wavelengths(std::span<const double> nm, F&& value) {
  if (nm.size() == 1) return Color::gray(value(nm[0]));
  return {value(nm[0]), value(nm[1]), nm.size() > 2 ? value(nm[2]) : 0.0};
}

Color color_at_wavelengths(const SpectralColor& c, std::span<const double> nm) {
  return at_wavelengths(nm, [&](double l) { return c.at(l); });
}

}  // namespace

Scene SpectralScene::at(std::span<const double> nm) const {
  Scene out = *scene_;
  out.ambient = color_at_wavelengths(ambient_, nm);
  out.image.background = color_at_wavelengths(background_, nm);
  for (std::size_t i = 0; i < out.lights.size(); ++i) out.lights[i].color = color_at_wavelengths(lights_[i], nm);
  for (std::size_t i = 0; i < out.materials.size(); ++i) {
    Material& m = out.materials[i];
    m.color = color_at_wavelengths(reflectance_[i], nm);
    m.emission = color_at_wavelengths(emission_[i], nm);
    m.ior = ior_at(m, material_spectra_[i], nm[0]);
  }
  // Textures filter the material's reflectance: each texel a combination of the primaries' smooth
  // spectra (linear, so a texel's sRGB under D65 is the texel again within the primaries' fit).
  for (Texture& t : out.textures) {
    std::array<Color, 3> p;
    for (int c = 0; c < 3; ++c) p[c] = at_wavelengths(nm, [&](double l) { return primaries_[c].at(l); });
    for (Rgba& px : t.image.pixels()) {
      const Color v = p[0] * px.r + p[1] * px.g + p[2] * px.b;
      px = {static_cast<float>(v.r), static_cast<float>(v.g), static_cast<float>(v.b), px.a};
    }
  }
  return out;
}

}  // namespace softgfx
