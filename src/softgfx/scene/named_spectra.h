// The spectra a scene names, held by its Scene (Scene::spectra; the scene's colours are their RGB
// values, for RGB renders): lights' "spectrum", materials' "reflectance", dispersive "ior":
// {"cauchy": [A, B]}, and the emission spectra of built-in scenes.  Spectral renders read them
// (scene/spectral_scene.h).
// Invariants: lights[i] belongs to Scene::lights[i] (fewer entries: the rest have none); materials
// are found by name; every spectrum held is valid, a radiance spectrum has luminance > 0.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/color/color.h>
#include <softgfx/color/spectrum.h>

namespace softgfx {

struct RadianceSpectrum {
  std::shared_ptr<const Spectrum> spectrum = nullptr;  // null: none (the colour's smooth spectrum)
  double scale = 1;  // the radiance is scale · S(λ): D65's luminance times the colour's
};

struct MaterialSpectra {
  std::shared_ptr<const Spectrum> reflectance = nullptr;  // replaces the colour
  RadianceSpectrum emission;
  bool cauchy = false;  // n(λ) = cauchy_a + cauchy_b / λ², λ in µm
  double cauchy_a = 1.5, cauchy_b = 0;
};

struct SceneSpectra {
  std::vector<RadianceSpectrum> lights;
  std::map<std::string, MaterialSpectra, std::less<>> materials;
  const RadianceSpectrum* light(std::size_t i) const {
    return i < lights.size() && lights[i].spectrum ? &lights[i] : nullptr;
  }
  const MaterialSpectra* material(std::string_view name) const {
    const auto it = materials.find(name);
    return it == materials.end() ? nullptr : &it->second;
  }
};

// A radiance spectrum S for a light (or an emission) whose colour was `c`: scaled so that its
// luminance is D65's times c's (Y of its linear sRGB); `c` becomes S's linear sRGB at that scale
// (for RGB renders).  Errors (no field): S without luminance, a single wavelength.
RadianceSpectrum scaled_radiance_spectrum(Spectrum s, Color& c);

// n_d = A + B/0.58756²: the index a dispersive material has in RGB renders.
double cauchy_ior_d(double a, double b);

}  // namespace softgfx
