// Displaying a radiosity solution through the raster pipeline: the patches become one mesh whose
// vertex colours are the vertex radiosities (the mean of the adjacent patches, solver.h) times an
// exposure, marked as baked radiance so that the rasterizer's Gouraud shading interpolates them
// along edges and spans instead of lighting the surface (render/raster_renderer.h).  The view is
// independent of the solution: one solve serves any camera.
// Invariant: a displayed pixel is exposure × B interpolated, clamped only when stored in 8 bits.
#pragma once

#include <softgfx/radiosity/solver.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/scene/scene.h>

namespace softgfx::radiosity {

// The exposure that shows the 95th percentile (by area) of the reflecting patches' largest
// channel at 1 (1 where nothing is lit).
inline constexpr double kExposurePercentile = 0.95;
double automatic_exposure(const RadiosityResult& result, std::size_t object_count);

// The scene the rasterizer draws: `scene`'s camera and image, no lights, one unlit material and
// the patch mesh with baked vertex radiance exposure · B.
Scene display_scene(const Scene& scene, const RadiosityResult& result, double exposure);

}  // namespace softgfx::radiosity
