// render_scene_svg (render_vector.h): the raster frame's visible polygons or the wireframe's edges
// as SVG.
#include <softgfx/pipeline/render_vector.h>

#include <chrono>

#include <softgfx/render/vector_drawing.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/error.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx {
namespace {
}  // namespace

VectorRenderResult render_scene_svg(const Scene& scene, const RenderOptions& options, bool srgb) {
  validate_render_options(options);
  VectorRenderResult out;
  RenderResult& r = out.result;
  r.method = options.method;
  const SteadyClock::time_point t0 = SteadyClock::now();
  if (options.method == RenderMethod::Raster) {
    const RasterOptions ro = render_raster_options(options);
    RasterRenderer renderer(scene, ro);
    r.build_ms = ms_since(t0);
    r.triangles = renderer.triangle_count();
    const SteadyClock::time_point t1 = SteadyClock::now();
    renderer.render();
    const std::vector<VectorPolygon> polygons = renderer.vector_polygons();
    r.render_ms = {ms_since(t1)};
    r.raster = renderer.stats();
    r.visibility = ro.visibility;
    r.image_width = renderer.width();
    r.image_height = renderer.height();
    out.svg = polygons_svg(polygons, r.image_width, r.image_height, Rgba{static_cast<float>(scene.image.background.r),
                                                                          static_cast<float>(scene.image.background.g),
                                                                          static_cast<float>(scene.image.background.b), 1},
                           srgb);
  } else if (options.method == RenderMethod::Wireframe) {
    const int w = options.width > 0 ? options.width : scene.image.width, h = options.height > 0 ? options.height : scene.image.height;
    const Mesh mesh = world_mesh(scene);
    const Camera camera = scene_wireframe_camera(scene, mesh, options.wireframe.projection, w, h);
    r.build_ms = ms_since(t0);
    r.triangles = triangle_count(mesh);
    const SteadyClock::time_point t1 = SteadyClock::now();
    const std::vector<ProjectedSegment> segments =
        wireframe_segments(scene, mesh, camera, w, h, options.wireframe, render_raster_options(options));
    r.render_ms = {ms_since(t1)};
    r.image_width = w;
    r.image_height = h;
    out.svg = segments_svg(segments, w, h, options.wireframe.background, srgb);
  } else {
    fail_field("method", "an .svg output needs --method raster or wireframe (a vector drawing of polygons or edges)");
  }
  r.median_render_ms = r.render_ms.front();
  return out;
}

}  // namespace softgfx
