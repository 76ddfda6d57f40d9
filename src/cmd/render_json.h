// The method-specific fields of `softgfx render --json`, read from a RenderResult's statistics.
#pragma once

#include <nlohmann/json.hpp>

#include <softgfx/pipeline/render_scene.h>

namespace softgfx::cli {

// {"visibility": ..., "shadow_maps": ...} for raster (and radiosity's display), {"bvh", "rays",
// "threads"} for raytrace, "radiosity" for radiosity, nothing for wireframe.
nlohmann::json render_stats_json(const RenderResult& r);

}  // namespace softgfx::cli
