// Radiosity's display as a step of its own: a solution shown by the raster pipeline (Gouraud over
// the patch mesh, no shadows) or by the ray tracer, at a given exposure.  render_scene's radiosity
// method is solve → automatic exposure → this; the spectral renderer solves per wavelength and
// shows each solution at one exposure.
#pragma once

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/radiosity/solver.h>

namespace softgfx {

// The image of `result` (solved for `scene`) at `exposure`; build_ms is the display's preparation.
RenderResult render_radiosity_display(const Scene& scene, const radiosity::RadiosityResult& result, double exposure,
                                      const RenderOptions& options, const RenderProgress& progress = {});

}  // namespace softgfx
