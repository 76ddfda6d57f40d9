// A scene seen at a few wavelengths: every colour of the scene (lights, ambient, background,
// materials' reflectance and emission, textures) replaced by its spectrum's value at up to three
// wavelengths, one per colour channel, so that the RGB renderers render three wavelength samples
// at once.  Radiance values are relative to D65 (an RGB light colour c is the smooth spectrum of c
// times D65, so (1, 1, 1) is D65 and reads 1 at every wavelength); reflectances are absolute.
// Invariants: the geometry, camera and every non-colour field are those of the scene; a scene
// without dispersive materials gives the same scene at every wavelength where its colours are grey.
#pragma once

#include <span>
#include <vector>

#include <softgfx/color/rgb_spectrum.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/scene_spectra.h>

namespace softgfx {

// One colour of a scene as a function of wavelength.
struct SpectralColor {
  enum class Kind { Smooth, Radiance, Reflectance };
  Kind kind = Kind::Smooth;
  SigmoidSpectrum smooth;  // Smooth: scale · smooth(λ) (Jakob–Hanika, rgb_spectrum.h)
  double scale = 1;        // Radiance: scale · S(λ) / D65(λ); Reflectance: S(λ)
  std::shared_ptr<const Spectrum> spectrum = nullptr;
  double at(double nm) const;
};

// An RGB colour (components ≥ 0) as a smooth spectrum: the fitted spectrum of c / max(c) times
// max(c) when a component exceeds 1 (a light brighter than white), else that of c.
SpectralColor smooth_spectral_color(Color c);

// The index of refraction at `nm`: Cauchy's A + B/λ² (λ in µm) where `spectra` says so, else m.ior.
double ior_at(const Material& m, const MaterialSpectra* spectra, double nm);

class SpectralScene {
 public:
  // Fits every colour of `scene` once (the fits take most of the time), with the spectra the
  // scene names (Scene::spectra; a colour without one: its smooth spectrum).  `scene` must
  // outlive this.
  explicit SpectralScene(const Scene& scene) : SpectralScene(scene, scene.spectra) {}
  // The same with the spectra given apart (SceneWithSpectra::spectra; empty: every colour's
  // smooth spectrum), which are read instead of scene.spectra.  Both must outlive this.
  SpectralScene(const Scene& scene, const SceneSpectra& spectra);
  // The scene at 1 to 3 wavelengths: channel k holds wavelength nm[k]; with one wavelength all
  // three channels hold it, with two the blue channel is 0.  Dispersive materials take the index of
  // refraction of nm[0].
  Scene at(std::span<const double> nm) const;
  // Whether a material refracts by Cauchy's law (then each wavelength wants its own rays).
  bool disperses() const { return disperses_; }

 private:
  const Scene* scene_;
  std::vector<const MaterialSpectra*> material_spectra_;
  SpectralColor ambient_, background_;
  std::vector<SpectralColor> lights_;
  std::vector<SpectralColor> reflectance_, emission_;
  std::array<SigmoidSpectrum, 3> primaries_;  // textures: r·ρ_R + g·ρ_G + b·ρ_B
  bool disperses_ = false;
};

}  // namespace softgfx
