// Spectral rendering (render --spectral N): the scene rendered at N wavelengths stratified over
// 380–780 nm (one at each stratum's centre), three wavelengths per RGB render — one per colour
// channel, each colour of the scene replaced by its spectrum's value there (scene/spectral_scene.h)
// — or one per render where a dispersive material (Cauchy's ior) makes each wavelength's refracted
// rays its own; each pixel's samples are then integrated with the CIE 1931 observer to XYZ and
// linear sRGB (color/spectral_sampling.h).  Radiosity solves each wavelength and shows every
// solution at one exposure, the automatic one of the solutions' sRGB.
// Invariants: the same wavelengths for every pixel (no colour noise); a grey scene under lights of
// colour (1, 1, 1) renders the RGB image (the weights sum to white); the alpha and depths are
// the first render's.
#pragma once

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/scene/scene_spectra.h>

namespace softgfx {

// render_scene at `samples` wavelengths (1 … kMaxSpectralSamples, else fail_field("spectral")), for
// raster, raytrace and radiosity (the wireframe has no light: its image as render_scene gives it).
// `spectra`: the spectra the scene names (scene_spectra.h).  Errors as render_scene's, and
// fail_field("spectral") for an earlier image to draw into (color_in, depth_in hold RGB).
RenderResult render_spectral(const Scene& scene, const SceneSpectra& spectra, const RenderOptions& options, int samples,
                             const RenderProgress& progress = {});

}  // namespace softgfx
