// `render -o FILE.svg`: a render as a vector drawing (render/vector_drawing.h).  The raster method
// gives its frame's visible polygons (Weiler–Atherton: the exact visible pieces; the other
// visibility methods: every polygon, whole, farthest first), the wireframe method its projected
// edges (with options.wireframe.hidden_lines only their visible parts).
// Invariant: the statistics and timings are those of the same render to an image.
#pragma once

#include <string>

#include <softgfx/pipeline/render_scene.h>

namespace softgfx {

struct VectorRenderResult {
  RenderResult result;  // no image: color stays empty
  std::string svg;
};

// An Error naming "method" for the methods that make no vector drawing (raytrace, radiosity).
VectorRenderResult render_scene_svg(const Scene& scene, const RenderOptions& options, bool srgb = false);

}  // namespace softgfx
