// The method-specific fields of `softgfx render --json`, read from a RenderResult's statistics.
#pragma once

#include <nlohmann/json.hpp>

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/render/stage_images.h>

namespace softgfx::cli {

// {"visibility": ..., "shadow_maps": ...} for raster (and radiosity's display), {"bvh", "rays",
// "threads"} for raytrace, "radiosity" for radiosity, nothing for wireframe.
nlohmann::json render_stats_json(const RenderResult& r);

// The "stage" object of render --stage: {"name", "legend", "min", "max", "items", "marked"} and,
// for warnock, "windows".
nlohmann::json stage_json(const StageImage& stage);

}  // namespace softgfx::cli
