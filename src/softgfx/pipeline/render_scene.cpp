// render_scene: the method dispatch and the stages each method composes (render_scene.h).
// Radiosity = solve → exposure → display scene → the raster pipeline with Gouraud shading and no
// shadows, the only set-up under which the display scene's baked radiance shows; or, with
// radiosity.display = Raytrace, → the ray tracer, which shows baked radiance unlit.
// Invariant: the image is the one the method's renderer gives for the same options.
#include <softgfx/pipeline/render_scene.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <utility>

#include <softgfx/pipeline/radiosity_render.h>
#include <softgfx/radiosity/display.h>
#include <softgfx/render/vector_drawing.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/error.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx {
namespace {


double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

template <typename F>
std::vector<double> timed_repeats(int repeat, F&& render_once) {
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const SteadyClock::time_point t = SteadyClock::now();
    render_once();
    ms.push_back(ms_since(t));
  }
  return ms;
}

// The method's options with the shared fields of RenderOptions applied (RasterOptions and
// RayTraceOptions name them alike).
template <typename MethodOptions>
MethodOptions with_shared_fields(MethodOptions mo, const RenderOptions& o) {
  if (o.width > 0) mo.width = o.width;
  if (o.height > 0) mo.height = o.height;
  mo.threads = o.threads;
  mo.keep_depth = o.keep_depth;
  mo.rows = o.rows;
  return mo;
}

RasterOptions raster_options(const RenderOptions& o) { return with_shared_fields(o.raster, o); }

RayTraceOptions raytrace_options(const RenderOptions& o, const RenderProgress& progress) {
  RayTraceOptions ro = with_shared_fields(o.raytrace, o);
  if (progress) ro.progress = progress;
  return ro;
}

RadiosityFigures figures(const radiosity::RadiosityResult& r, int hemicube_resolution, double exposure) {
  return {r.patches.patches.size(), r.patches.patch_size, r.solver, r.iterations, r.converged, hemicube_resolution,
          exposure, r.form_factor_ms, r.solve_ms, r.log};
}

RenderResult render_raster_method(const Scene& scene, const RasterOptions& ro, int repeat, const RenderProgress& progress) {
  RenderResult out;
  const SteadyClock::time_point t0 = SteadyClock::now();
  RasterRenderer renderer(scene, ro);
  out.build_ms = ms_since(t0);
  out.triangles = renderer.triangle_count();
  RasterFrame frame;
  out.render_ms = timed_repeats(repeat, [&] {
    renderer.render(frame);
    if (progress) progress(1);
  });
  out.color = std::move(frame.color);
  out.depth = std::move(frame.depth);
  out.raster = renderer.stats();
  out.visibility = ro.visibility;
  out.first_row = ro.rows.begin;
  out.image_width = renderer.width();
  out.image_height = renderer.height();
  return out;
}

// `frame_progress`: called once a frame (the ray tracer's own progress counts pixels).
RenderResult render_raytrace_frames(const Scene& scene, const RayTraceOptions& ro, int repeat,
                                    const RenderProgress& frame_progress) {
  RenderResult out;
  const SteadyClock::time_point t0 = SteadyClock::now();
  RayTracer tracer(scene, ro);
  out.build_ms = ms_since(t0);
  RayTraceFrame frame;
  out.render_ms = timed_repeats(repeat, [&] {
    tracer.render(frame);
    if (frame_progress) frame_progress(1);
  });
  out.raytrace = tracer.stats();
  out.triangles = out.raytrace.triangles;
  out.color = std::move(frame.color);
  out.depth = std::move(frame.depth);
  out.first_row = frame.first_row;
  out.image_width = tracer.width();
  out.image_height = tracer.height();
  return out;
}

RenderResult render_raytrace_method(const Scene& scene, const RenderOptions& o, const RenderProgress& progress) {
  return render_raytrace_frames(scene, raytrace_options(o, progress), o.repeat, {});
}

RenderResult render_wireframe_method(const Scene& scene, const RenderOptions& o, const RenderProgress& progress) {
  const int w = o.width > 0 ? o.width : scene.image.width, h = o.height > 0 ? o.height : scene.image.height;
  RenderResult out;
  const SteadyClock::time_point t0 = SteadyClock::now();
  const Mesh mesh = world_mesh(scene);
  const Camera camera = scene_wireframe_camera(scene, mesh, o.wireframe.projection, w, h);
  out.build_ms = ms_since(t0);
  out.triangles = triangle_count(mesh);
  out.render_ms = timed_repeats(o.repeat, [&] {
    out.color = o.wireframe.hidden_lines
                    ? draw_segments(wireframe_segments(scene, mesh, camera, w, h, o.wireframe, raster_options(o)), camera, w,
                                    h, o.wireframe.background)
                    : render_wireframe(mesh, camera, w, h, o.wireframe);
    if (progress) progress(1);
  });
  out.image_width = w;
  out.image_height = h;
  return out;
}

}  // namespace

RenderResult render_radiosity_display(const Scene& scene, const radiosity::RadiosityResult& result, double exposure,
                                      const RenderOptions& o, const RenderProgress& progress) {
  const bool traced = o.radiosity.display == RadiosityDisplay::Raytrace;
  const Scene display = radiosity::display_scene(
      scene, result, exposure, traced ? radiosity::DisplayMaterials::Specular : radiosity::DisplayMaterials::Unlit);
  if (traced) {
    // The ray tracer shows baked radiance unlit (trace/ray_tracer.h): its options as given.
    RayTraceOptions rt = with_shared_fields(o.raytrace, o);
    rt.rows = {};  // cut out of the whole display, as the raster display's
    RenderResult out = render_raytrace_frames(display, rt, o.repeat, progress);
    out.radiosity = figures(result, o.radiosity.solve.hemicube_resolution, exposure);
    return out;
  }
  // The display scene's vertex colours are radiance: interpolated (Gouraud), never lit or shadowed.
  RasterOptions ro = raster_options(o);
  ro.visibility = Visibility::ZBuffer;
  ro.shading = ShadingMode::Gouraud;
  ro.shadows = false;
  ro.depth_in = nullptr;
  ro.color_in = nullptr;
  ro.rows = {};  // radiosity's rows are cut out of the whole display (render_method_supports_rows)
  RenderResult out = render_raster_method(display, ro, o.repeat, progress);
  out.radiosity = figures(result, o.radiosity.solve.hemicube_resolution, exposure);
  return out;
}

namespace {

RenderResult render_radiosity_method(const Scene& scene, const RenderOptions& o, const RenderProgress& progress) {
  radiosity::RadiosityOptions opt = o.radiosity.solve;
  opt.threads = o.threads;
  const SteadyClock::time_point t0 = SteadyClock::now();
  const radiosity::RadiosityResult result = radiosity::solve_radiosity(scene, opt);
  const double exposure =
      o.radiosity.exposure > 0 ? o.radiosity.exposure : radiosity::automatic_exposure(result, scene.objects.size());
  const double solve_ms = ms_since(t0);
  // (The display scene's preparation counts as the build, as it always has.)
  const SteadyClock::time_point t1 = SteadyClock::now();
  RenderResult out = render_radiosity_display(scene, result, exposure, o, progress);
  out.build_ms = solve_ms + (ms_since(t1) - std::accumulate(out.render_ms.begin(), out.render_ms.end(), 0.0));
  return out;
}

// The rows resolved (end 0: the bottom), or fail_field("rows").
RowRange checked_rows(RowRange rows, int height) {
  const int begin = rows.begin, end = rows.last(height);
  if (begin < 0 || begin >= end || end > height)
    fail_field("rows", std::to_string(begin) + ".." + std::to_string(end) + " is not a range of rows of an image " +
                           std::to_string(height) + " high");
  return {begin, end};
}

Image copy_rows(const Image& whole, RowRange rows) {
  Image part(whole.width(), rows.end - rows.begin);
  for (int j = rows.begin; j < rows.end; ++j)
    std::copy(whole.row(j), whole.row(j) + whole.width(), part.row(j - rows.begin));
  return part;
}

}  // namespace

std::size_t render_progress_units(const Scene& scene, const RenderOptions& options) {
  const std::size_t frames = static_cast<std::size_t>(options.repeat);
  if (options.method != RenderMethod::Raytrace) return frames;
  const int w = options.width > 0 ? options.width : options.raytrace.width > 0 ? options.raytrace.width : scene.image.width;
  const int h = options.height > 0 ? options.height : options.raytrace.height > 0 ? options.raytrace.height : scene.image.height;
  const int rows = options.rows.last(h) - options.rows.begin;
  return frames * static_cast<std::size_t>(std::max(w, 0)) * static_cast<std::size_t>(std::max(rows, 0));
}

RasterOptions render_raster_options(const RenderOptions& options) { return raster_options(options); }

RenderResult render_scene(const Scene& scene, const RenderOptions& options, const RenderProgress& progress) {
  validate_render_options(options);
  RenderResult out;
  switch (options.method) {
    case RenderMethod::Raster: out = render_raster_method(scene, raster_options(options), options.repeat, progress); break;
    case RenderMethod::Raytrace: out = render_raytrace_method(scene, options, progress); break;
    case RenderMethod::Wireframe: out = render_wireframe_method(scene, options, progress); break;
    case RenderMethod::Radiosity: out = render_radiosity_method(scene, options, progress); break;
  }
  out.method = options.method;
  out.median_render_ms = median(out.render_ms);
  // A method that does not render rows rendered the whole image: the rows are cut out of it.
  if (!options.rows.whole() && !render_method_supports_rows(options.method)) {
    const RowRange rows = checked_rows(options.rows, out.color.height());
    out.color = copy_rows(out.color, rows);
    if (!out.depth.empty())
      out.depth = std::vector<float>(out.depth.begin() + std::ptrdiff_t(rows.begin) * out.color.width(),
                                     out.depth.begin() + std::ptrdiff_t(rows.end) * out.color.width());
    out.first_row = rows.begin;
  }
  return out;
}

Camera scene_wireframe_camera(const Scene& scene, const Mesh& world, ProjectionKind kind, int width, int height) {
  // camera_for only where its camera is used, as the wireframe has always done.
  if (kind != ProjectionKind::Perspective && !world.positions.empty())
    return wireframe_camera(kind, world.positions, width, height);
  const Camera own = camera_for(scene, width, height);
  return wireframe_camera(kind, world.positions, width, height, &own);
}

// ---- Rows ------------------------------------------------------------------------------------

bool render_method_supports_rows(RenderMethod method) {
  return method == RenderMethod::Raster || method == RenderMethod::Raytrace;
}

struct SceneRowRenderer::Impl {
  RenderResult result;
  std::optional<RasterRenderer> raster;  // the methods with rows: prepared once, any rows
  std::optional<RayTracer> tracer;
  Image whole;                      // the others: the whole image
  std::vector<float> whole_depth;   //   and its depths (keep_depth)
  int width = 0, height = 0;
};

SceneRowRenderer::SceneRowRenderer(const Scene& scene, const RenderOptions& options, const RenderProgress& progress)
    : impl_(std::make_unique<Impl>()) {
  validate_render_options(options);
  RenderOptions one = options;
  one.repeat = 1;
  one.rows = {};
  Impl& m = *impl_;
  if (options.method == RenderMethod::Raster) {
    const SteadyClock::time_point t0 = SteadyClock::now();
    const RasterOptions ro = raster_options(one);
    m.raster.emplace(scene, ro);
    m.result.method = options.method;
    m.result.build_ms = ms_since(t0);
    m.result.triangles = m.raster->triangle_count();
    m.result.visibility = ro.visibility;
    m.result.render_ms = {0.0};
    m.width = m.result.image_width = m.raster->width();
    m.height = m.result.image_height = m.raster->height();
  } else if (options.method == RenderMethod::Raytrace) {
    const SteadyClock::time_point t0 = SteadyClock::now();
    m.tracer.emplace(scene, raytrace_options(one, progress));
    m.result.method = options.method;
    m.result.build_ms = ms_since(t0);
    m.result.raytrace = m.tracer->stats();
    m.result.triangles = m.result.raytrace.triangles;
    m.result.render_ms = {0.0};
    m.width = m.result.image_width = m.tracer->width();
    m.height = m.result.image_height = m.tracer->height();
  } else {
    m.result = render_scene(scene, one, progress);
    m.whole = std::move(m.result.color);
    m.whole_depth = std::move(m.result.depth);
    m.result.color = Image();
    m.result.depth.clear();
    m.width = m.whole.width();
    m.height = m.whole.height();
  }
}

SceneRowRenderer::~SceneRowRenderer() = default;
SceneRowRenderer::SceneRowRenderer(SceneRowRenderer&&) noexcept = default;
SceneRowRenderer& SceneRowRenderer::operator=(SceneRowRenderer&&) noexcept = default;
int SceneRowRenderer::width() const { return impl_->width; }
int SceneRowRenderer::height() const { return impl_->height; }
const RenderResult& SceneRowRenderer::result() const { return impl_->result; }

Image SceneRowRenderer::render(RowRange rows) {
  std::vector<float> depth;
  return render(rows, depth);
}

Image SceneRowRenderer::render(RowRange rows, std::vector<float>& depth) {
  Impl& m = *impl_;
  depth.clear();
  if (m.raster) {
    const SteadyClock::time_point t0 = SteadyClock::now();
    RasterFrame frame;
    m.raster->render_rows(frame, rows);
    m.result.render_ms[0] += ms_since(t0);
    m.result.median_render_ms = m.result.render_ms[0];
    // The frame's figures are the last band's; the fragments add up over the bands.
    const std::size_t fragments = m.result.raster.fragments + m.raster->stats().fragments;
    m.result.raster = m.raster->stats();
    m.result.raster.fragments = fragments;
    depth = std::move(frame.depth);
    return std::move(frame.color);
  }
  if (m.tracer) {
    const SteadyClock::time_point t0 = SteadyClock::now();
    RayTraceFrame frame;
    m.tracer->render_rows(frame, rows);
    m.result.render_ms[0] += ms_since(t0);
    m.result.median_render_ms = m.result.render_ms[0];
    // The rays of every band so far (the tracer counts those of its last call).
    const RayTraceStats& st = m.tracer->stats();
    m.result.raytrace.primary_rays += st.primary_rays;
    m.result.raytrace.shadow_rays += st.shadow_rays;
    m.result.raytrace.secondary_rays += st.secondary_rays;
    m.result.raytrace.tiles += st.tiles;
    depth = std::move(frame.depth);
    return std::move(frame.color);
  }
  const RowRange r = checked_rows(rows, m.height);
  if (!m.whole_depth.empty()) {
    const std::size_t w = static_cast<std::size_t>(m.width);
    depth.assign(m.whole_depth.begin() + static_cast<std::ptrdiff_t>(w * static_cast<std::size_t>(r.begin)),
                 m.whole_depth.begin() + static_cast<std::ptrdiff_t>(w * static_cast<std::size_t>(r.end)));
  }
  return copy_rows(m.whole, r);
}

RenderResult render_scene_rows(const Scene& scene, const RenderOptions& options, int band_rows, const RenderRowSink& sink,
                               const RenderProgress& progress) {
  if (band_rows < 1) fail_field("band_rows", std::to_string(band_rows) + " is not a whole number of rows from 1");
  SceneRowRenderer renderer(scene, options, progress);
  for (int j = 0; j < renderer.height(); j += band_rows) {
    const Image band = renderer.render({j, std::min(renderer.height(), j + band_rows)});
    sink(j, band);
  }
  return renderer.result();
}

void write_rendered_rows(SceneRowRenderer& renderer, const std::string& path, const WriteOptions& options,
                         int band_rows) {
  if (band_rows < 1) fail_field("band_rows", std::to_string(band_rows) + " is not a whole number of rows from 1");
  if (image_format_for(path) == ImageFormat::Pfm) fail("cannot write '" + path + "' in bands: a PFM stores floats");
  Image band;
  int first = 0;
  const int h = renderer.height();
  // The rows come top first (PNG, PPM); each band is rendered when its first row is asked for.
  write_image_rgba8(renderer.width(), h, [&](int j, unsigned char* out) {
    if (band.empty() || j < first || j >= first + band.height()) {
      first = j - j % band_rows;
      band = renderer.render({first, std::min(h, first + band_rows)});
    }
    const Rgba* p = band.row(j - first);
    for (int i = 0; i < band.width(); ++i, out += 4) {
      out[0] = encode_8bit(p[i].r, options.srgb);
      out[1] = encode_8bit(p[i].g, options.srgb);
      out[2] = encode_8bit(p[i].b, options.srgb);
      out[3] = to_8bit(p[i].a);
    }
  }, path, options);
}

}  // namespace softgfx
