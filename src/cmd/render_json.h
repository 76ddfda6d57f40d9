// The method-specific fields of `softgfx render --json`, read from a RenderResult's statistics.
#pragma once

#include <nlohmann/json.hpp>

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/render/stage_images.h>

namespace softgfx::cli {

// {"visibility": ..., "shadow_maps": ...} for raster, {"bvh", "rays", "threads"} for raytrace,
// nothing for wireframe; for radiosity its "radiosity" object and the figures of the renderer
// that displayed the solution, `display` (the raster pipeline's, or with --display raytrace the
// ray tracer's).
nlohmann::json render_stats_json(const RenderResult& r, RadiosityDisplay display = RadiosityDisplay::Raster);

// The "stage" object of render --stage: {"name", "legend", "min", "max", "items", "marked"} and,
// for warnock, "windows".
nlohmann::json stage_json(const StageImage& stage);

}  // namespace softgfx::cli
