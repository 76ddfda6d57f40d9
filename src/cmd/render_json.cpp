// The --json statistics of `softgfx render` (render_json.h): formatting only, the figures are the
// library's (pipeline/render_scene.h).
#include "cmd/render_json.h"

namespace softgfx::cli {
namespace {

// The visibility method's own figures (visibility.h), only those it fills.
nlohmann::json visibility_json(const RasterStats& st, Visibility visibility) {
  const VisibilityStats& v = st.visibility;
  nlohmann::json vj = {{"method", to_string(visibility)}};
  switch (visibility) {
    case Visibility::ZBuffer: break;
    case Visibility::ABuffer:
      vj.update({{"polygons", v.polygons}, {"fragments", v.fragments}, {"max_fragments_per_pixel", v.max_fragments},
                 {"dropped", v.dropped}, {"translucent_pixels", v.translucent}});
      break;
    case Visibility::Painter:
      vj.update({{"polygons", v.polygons}, {"painted", v.pieces}, {"splits", v.splits}, {"reorders", v.reorders},
                 {"unresolved", v.unresolved}});
      break;
    case Visibility::Bsp:
      vj.update({{"polygons", v.polygons}, {"fragments", v.pieces}, {"splits", v.splits}, {"nodes", v.nodes}, {"depth", v.depth}});
      break;
    case Visibility::ScanLine:
      vj.update({{"polygons", v.polygons}, {"spans", v.spans}, {"depth_spans", v.depth_spans}});
      break;
    case Visibility::Warnock:
      vj.update({{"polygons", v.polygons}, {"windows", v.windows}, {"empty", v.empty}, {"surrounded", v.surrounded},
                 {"single", v.single}, {"pixels", v.pixels}});
      break;
    case Visibility::WeilerAtherton:
      vj.update({{"polygons", v.polygons}, {"pieces", v.pieces}, {"clips", v.clips}, {"depth", v.depth},
                 {"edge_pixels", v.edge_pixels}});
      break;
  }
  if (visibility != Visibility::ZBuffer && visibility != Visibility::ABuffer) vj["time_ms"] = st.visibility_ms;
  return vj;
}

}  // namespace

nlohmann::json render_stats_json(const RenderResult& r, RadiosityDisplay display) {
  nlohmann::json j = nlohmann::json::object();
  // Radiosity shows its solution through another renderer: after its own object, that renderer's.
  const RenderMethod shown = r.method != RenderMethod::Radiosity ? r.method
                             : display == RadiosityDisplay::Raytrace ? RenderMethod::Raytrace
                                                                     : RenderMethod::Raster;
  if (r.method == RenderMethod::Radiosity) {
    const RadiosityFigures& f = *r.radiosity;
    j["radiosity"] = {{"patches", f.patches},
                      {"patch_size", f.patch_size},
                      {"solver", radiosity::to_string(f.solver)},
                      {"iterations", f.iterations},
                      {"converged", f.converged},
                      {"hemicube_resolution", f.hemicube_resolution},
                      {"exposure", f.exposure},
                      {"form_factor_ms", f.form_factor_ms},
                      {"solve_ms", f.solve_ms}};
  }
  switch (shown) {
    case RenderMethod::Raster:
      j["visibility"] = visibility_json(r.raster, r.visibility);
      // The shadow maps as the budget sized them (shadow_map.h): cube faces count six per light.
      j["shadow_maps"] = {{"faces", r.raster.shadow_maps}, {"resolution", r.raster.shadow_resolution}};
      // The geometry stage's triangle counts (geometry_stage.h): back faces culled, wholly outside
      // the view volume, crossing a plane and clipped, and the polygons it passed on (visible).
      j["geometry"] = {{"triangles", r.raster.triangles}, {"culled", r.raster.culled},   {"outside", r.raster.outside},
                       {"clipped", r.raster.clipped},     {"visible", r.raster.polygons}, {"rasterized", r.raster.rasterized}};
      break;
    case RenderMethod::Raytrace: {
      const RayTraceStats& st = r.raytrace;
      j["bvh"] = {{"build_ms", st.bvh_build_ms}, {"nodes", st.bvh_nodes}, {"leaves", st.bvh_leaves},
                  {"depth", st.bvh_depth}, {"primitives", st.primitives}};
      j["rays"] = {{"primary", st.primary_rays}, {"shadow", st.shadow_rays}, {"secondary", st.secondary_rays}};
      j["threads"] = st.threads;
      break;
    }
    case RenderMethod::Radiosity:  // never shown: `shown` is its display
    case RenderMethod::Wireframe: break;
  }
  return j;
}

nlohmann::json stage_json(const StageImage& stage) {
  nlohmann::json j = {{"name", to_string(stage.stage)}, {"legend", stage.legend}, {"min", stage.min},
                      {"max", stage.max},               {"items", stage.items},   {"marked", stage.marked}};
  if (stage.stage == RasterStage::Warnock) j["windows"] = stage.windows.size();
  return j;
}

}  // namespace softgfx::cli
