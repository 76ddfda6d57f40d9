// One stage of the raster pipeline as a picture, for every front end (the CLI's render --stage):
// the scene rendered once by the raster method with the stage's records kept, and what the stage
// saw (render/stage_images.h) in place of the shaded image, with the frame's statistics.
// Invariants: the statistics are those of the same frame render_scene would render with the
// stage's options (stage_raster_options); a stage of a visibility method needs that method.
#pragma once

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/render/stage_images.h>

namespace softgfx {

struct StageRenderResult {
  RenderResult result;  // timings, triangles and statistics of the frame (no image: that is stage.image)
  StageImage stage;
};

// Errors: a method other than raster (fail_field_value("stage", name, "needs method raster")), a
// visibility method other than the stage's ("needs visibility warnock"), rows of the image, an
// SVG of a stage that has none, and every error render_scene reports.
StageRenderResult render_stage(const Scene& scene, const RenderOptions& options, RasterStage stage,
                               StageFormat format = StageFormat::Image);

}  // namespace softgfx
