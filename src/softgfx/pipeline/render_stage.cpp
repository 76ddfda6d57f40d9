// render_stage (render_stage.h): the raster method's preparation and one frame, with the stage's
// picture taken from it.
#include <softgfx/pipeline/render_stage.h>

#include <chrono>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {

StageRenderResult render_stage(const Scene& scene, const RenderOptions& options, RasterStage stage, StageFormat format) {
  validate_render_options(options);
  const std::string name = to_string(stage);
  if (options.method != RenderMethod::Raster) fail_field_value("stage", name, "needs method raster");
  if (!options.rows.whole()) fail_field("rows", "a stage picture shows the whole image");
  using StageClock = std::chrono::steady_clock;
  auto ms = [](StageClock::time_point a) { return std::chrono::duration<double, std::milli>(StageClock::now() - a).count(); };
  const RasterOptions ro = stage_raster_options(render_raster_options(options), stage);
  // (Checked again by the renderer; here before anything is prepared.)
  const int w = ro.width > 0 ? ro.width : scene.image.width, h = ro.height > 0 ? ro.height : scene.image.height;
  if (static_cast<long long>(w) * h > kMaxStagePixels)
    fail_field_value("stage", name, "a stage picture has at most 4096 x 4096 pixels (the image is " + std::to_string(w) + "x" +
                                        std::to_string(h) + ")");
  StageRenderResult out;
  RenderResult& r = out.result;
  const StageClock::time_point t0 = StageClock::now();
  RasterRenderer renderer(scene, ro);
  r.build_ms = ms(t0);
  const StageClock::time_point t1 = StageClock::now();
  out.stage = renderer.render_stage(stage, format);
  r.render_ms = {ms(t1)};
  r.median_render_ms = r.render_ms.front();
  r.method = RenderMethod::Raster;
  r.triangles = renderer.triangle_count();
  r.raster = renderer.stats();
  r.visibility = ro.visibility;
  r.image_width = renderer.width();
  r.image_height = renderer.height();
  return out;
}

}  // namespace softgfx
