// Displaying a radiosity solution through the raster pipeline or the ray tracer (both draw a mesh
// with baked radiance unlit, trace/ray_tracer.h): the patches become one mesh whose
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

// The materials of the display scene.  Unlit: one unlit material and one mesh of every patch (what
// the rasterizer draws).  Specular: one mesh per source object (and one of the light patches),
// whose material is unlit too but keeps the source material's reflect, transmit and ior, so that
// the ray tracer adds the mirror and refracted rays of the materials that have them.  The vertex
// radiance is the same either way: patches weld only within one object, so no vertex is shared.
enum class DisplayMaterials { Unlit, Specular };

// The scene a renderer draws: `scene`'s camera and image, no lights, no ambient light, unlit
// materials and the patch mesh with baked vertex radiance exposure · B.
Scene display_scene(const Scene& scene, const RadiosityResult& result, double exposure,
                    DisplayMaterials materials = DisplayMaterials::Unlit);

}  // namespace softgfx::radiosity
