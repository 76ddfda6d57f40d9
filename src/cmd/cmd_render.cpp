// softgfx render [SCENE] [options]: renders a scene file or a built-in scene to an image (PNG,
// PPM or PFM by extension) with the raster pipeline, the ray tracer, radiosity or as a wireframe.
// The command only parses options, times the library's stages and writes the files: the scene
// is loaded (time_ms.load), prepared (time_ms.build) and rendered --repeat times (time_ms.render,
// the median), and the output is written only after a successful render.
#include "cmd/cli.h"
#include "cmd/output_files.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <ostream>

#include <unistd.h>

#include <softgfx/image/image_io.h>
#include <softgfx/radiosity/display.h>
#include <softgfx/radiosity/solver.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/render/wireframe.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/trace/ray_tracer.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>
#include <softgfx/util/progress.h>

namespace softgfx::cli {
namespace {

// The options as typed (numbers as text, so that their errors read like the rest of softgfx's).
struct RenderArgs {
  std::string scene_file;
  std::string scene_name;
  std::string output = "softgfx.png";
  std::string width, height;
  std::string method = "raster";
  std::string visibility = "zbuffer";
  std::string shading = "phong";
  std::string projection = "perspective";
  std::string max_depth = "5";
  std::string shadows = "on";
  std::string samples = "1";
  std::string threads = "0";
  std::string depth_out;
  std::string repeat = "1";
  std::string cull = "auto";
  // Raster-only controls of what the library offers (RasterOptions).
  std::string depth_in, color_in;
  std::string depth_test = "less";
  std::string band_height = "0";
  std::string shadow_resolution = "2048";
  std::string shadow_bias = "1.5";
  std::string crease_angle = "5";
  // Radiosity-only controls (radiosity::RadiosityOptions).
  std::string patch_size = "auto";
  std::string solver = "full";
  std::string iterations = "0";
  std::string hemicube_resolution = "128";
  std::string exposure = "auto";
  bool ambient = false;
  bool progress = false, quiet = false, json = false, srgb = false;
  // Which options were given (for "applies only to ..." warnings).
  CLI::Option *o_scene_file = nullptr, *o_scene = nullptr, *o_width = nullptr, *o_height = nullptr,
              *o_visibility = nullptr, *o_shading = nullptr, *o_projection = nullptr, *o_max_depth = nullptr,
              *o_samples = nullptr, *o_cull = nullptr, *o_shadows = nullptr, *o_depth_in = nullptr,
              *o_color_in = nullptr, *o_depth_test = nullptr, *o_band_height = nullptr,
              *o_shadow_resolution = nullptr, *o_shadow_bias = nullptr, *o_crease_angle = nullptr,
              *o_patch_size = nullptr, *o_solver = nullptr, *o_iterations = nullptr, *o_hemicube_resolution = nullptr,
              *o_exposure = nullptr, *o_ambient = nullptr;
};

enum class Method { Raster, Raytrace, Radiosity, Wireframe };

// The options after parsing and checking.
struct RenderSettings {
  Method method = Method::Raster;
  std::string method_name;
  std::string visibility;
  ShadingMode shading = ShadingMode::Phong;
  CullMode cull = CullMode::Auto;
  ProjectionKind projection = ProjectionKind::Perspective;
  int max_depth = 5;
  bool shadows = true;
  int samples = 1;
  int threads = 0;
  int repeat = 1;
  bool want_depth = false;
  DepthTest depth_test = DepthTest::Less;
  int band_height = 0;
  int shadow_resolution = 2048;
  double shadow_bias = 1.5;
  double crease_angle_deg = 5;
  double patch_size = 0;  // 0 = automatic
  radiosity::Solver solver = radiosity::Solver::Full;
  int iterations = 0;
  int hemicube_resolution = 128;
  double exposure = 0;  // 0 = automatic
  bool ambient = false;
};

// An earlier result to draw into (--depth-in / --color-in), read before anything is rendered.
struct RenderInputs {
  std::vector<float> depth;
  int depth_width = 0, depth_height = 0;
  bool has_depth = false;
  Image color;
  bool has_color = false;
};

// What a renderer hands back to the command.
struct Rendered {
  Image color;
  std::vector<float> depth;  // view z_v per pixel, row 0 at the top, +inf where empty (want_depth)
  std::size_t triangles = 0;
  double build_ms = 0;
  std::vector<double> render_ms;  // one per repetition
  nlohmann::json extra = nlohmann::json::object();  // method-specific --json fields
};

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

int whole_number(const std::string& text, const char* what, int lo, int hi) {
  const std::optional<long long> v = parse_integer(text);
  if (!v || *v < lo || *v > hi)
    fail(std::string(what) + ": '" + text + "' is not a whole number from " + std::to_string(lo) + " to " +
         std::to_string(hi));
  return static_cast<int>(*v);
}

double real_number(const std::string& text, const char* what, double lo, double hi) {
  const std::optional<double> v = parse_double(text);
  if (!v || !(*v >= lo && *v <= hi))
    fail(std::string(what) + ": '" + text + "' is not a number from " + format_number(lo) + " to " + format_number(hi));
  return *v;
}

std::string one_of(const std::string& text, const char* what, std::initializer_list<const char*> choices) {
  std::string list;
  for (const char* c : choices) {
    if (text == c) return text;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  fail(std::string(what) + ": '" + text + "' is not one of " + list);
}

RenderSettings check_settings(const RenderArgs& a) {
  RenderSettings s;
  s.method_name = one_of(a.method, "--method", {"raster", "raytrace", "radiosity", "wireframe"});
  s.method = a.method == "raytrace" ? Method::Raytrace
             : a.method == "radiosity" ? Method::Radiosity
             : a.method == "wireframe" ? Method::Wireframe
                                       : Method::Raster;
  s.visibility = one_of(a.visibility, "--visibility", {"zbuffer", "abuffer", "painter", "bsp", "scanline", "warnock"});
  s.shading = parse_shading_mode(a.shading, "--shading");
  s.cull = parse_cull_mode(a.cull, "--cull");
  s.projection = parse_projection_kind(one_of(a.projection, "--projection",
                                              {"perspective", "parallel", "front", "top", "side", "isometric",
                                               "cavalier", "cabinet"}));
  s.max_depth = whole_number(a.max_depth, "--max-depth", 0, 64);
  s.shadows = one_of(a.shadows, "--shadows", {"on", "off"}) == "on";
  s.samples = whole_number(a.samples, "--samples", 1, 4096);
  s.threads = whole_number(a.threads, "--threads", 0, 1024);
  s.repeat = whole_number(a.repeat, "--repeat", 1, 10000);
  if (a.progress && a.quiet) fail("--progress and --quiet exclude each other");
  if (a.o_scene_file->count() > 0 && a.o_scene->count() > 0)
    fail("give the scene either as SCENE or with --scene, not both");
  // The output formats are known before anything is rendered.
  image_format_for(a.output);
  if (!a.depth_out.empty() && image_format_for(a.depth_out) != ImageFormat::Pfm)
    fail("--depth-out: '" + a.depth_out + "' must be a .pfm file (depths are floating point)");
  s.want_depth = !a.depth_out.empty();
  if (s.want_depth && s.method == Method::Wireframe) fail("--depth-out: a wireframe has no depths (use --method raster or raytrace)");
  s.depth_test = parse_depth_test(a.depth_test, "--depth-test");
  s.band_height = whole_number(a.band_height, "--band-height", 0, Image::kMaxSide);
  s.shadow_resolution = whole_number(a.shadow_resolution, "--shadow-resolution", 16, 16384);
  s.shadow_bias = real_number(a.shadow_bias, "--shadow-bias", 0, 1000);
  s.crease_angle_deg = real_number(a.crease_angle, "--crease-angle", 0, 180);
  if (!a.depth_in.empty() && image_format_for(a.depth_in) != ImageFormat::Pfm)
    fail("--depth-in: '" + a.depth_in + "' must be a .pfm file (as --depth-out writes it)");
  if (!a.color_in.empty()) image_format_for(a.color_in);
  s.patch_size = a.patch_size == "auto" ? 0.0 : real_number(a.patch_size, "--patch-size", 1e-6, 1e6);
  if (a.patch_size != "auto" && !(s.patch_size > 0)) fail("--patch-size: '" + a.patch_size + "' must be positive");
  s.solver = radiosity::parse_solver(a.solver, "--solver");
  s.iterations = whole_number(a.iterations, "--iterations", 0, 1000000);
  s.hemicube_resolution = whole_number(a.hemicube_resolution, "--hemicube-resolution", 2, 1024);
  s.exposure = a.exposure == "auto" ? 0.0 : real_number(a.exposure, "--exposure", 1e-300, 1e300);
  s.ambient = a.ambient;
  if (s.ambient && s.solver != radiosity::Solver::Progressive) fail("--ambient: the ambient term belongs to --solver progressive");
  if (s.want_depth && s.method == Method::Radiosity) fail("--depth-out: not available with --method radiosity");
  return s;
}

// Options that the chosen method does not use are accepted, with a warning.
void warn_unused(Io& io, const RenderArgs& a, const RenderSettings& s) {
  auto warn = [&](const CLI::Option* o, const char* name, const char* applies) {
    if (o->count() > 0) io.err << "softgfx: warning: " << name << " applies to " << applies << " only; ignored\n";
  };
  if (s.method != Method::Raster) {
    warn(a.o_visibility, "--visibility", "--method raster");
    warn(a.o_shading, "--shading", "--method raster");
    warn(a.o_depth_in, "--depth-in", "--method raster");
    warn(a.o_color_in, "--color-in", "--method raster");
    warn(a.o_depth_test, "--depth-test", "--method raster");
    warn(a.o_band_height, "--band-height", "--method raster");
    warn(a.o_shadow_resolution, "--shadow-resolution", "--method raster");
    warn(a.o_shadow_bias, "--shadow-bias", "--method raster");
    warn(a.o_crease_angle, "--crease-angle", "--method raster");
  } else if (s.shading != ShadingMode::Hybrid) {
    warn(a.o_crease_angle, "--crease-angle", "--shading hybrid");
  }
  if (s.method != Method::Raster && s.method != Method::Raytrace) warn(a.o_cull, "--cull", "--method raster and raytrace");
  if (s.method != Method::Raytrace) {
    warn(a.o_max_depth, "--max-depth", "--method raytrace");
    warn(a.o_samples, "--samples", "--method raytrace");
  }
  if (s.method == Method::Wireframe || s.method == Method::Radiosity) warn(a.o_shadows, "--shadows", "--method raster and raytrace");
  if (s.method != Method::Wireframe) warn(a.o_projection, "--projection", "--method wireframe");
  using Named = std::pair<const CLI::Option*, const char*>;
  if (s.method != Method::Radiosity)
    for (const Named& o : {Named{a.o_patch_size, "--patch-size"}, Named{a.o_solver, "--solver"},
                           Named{a.o_iterations, "--iterations"}, Named{a.o_hemicube_resolution, "--hemicube-resolution"},
                           Named{a.o_exposure, "--exposure"}, Named{a.o_ambient, "--ambient"}})
      warn(o.first, o.second, "--method radiosity");
}

// SCENE (a file, or else a built-in name), --scene NAME, or the default built-in scene.
SceneLoad load(const RenderArgs& a) {
  if (a.o_scene->count() > 0) return {builtin_scene(a.scene_name), {}};
  if (a.o_scene_file->count() == 0) return {builtin_scene(builtin_scenes().front().name), {}};
  std::error_code ec;
  if (!std::filesystem::exists(a.scene_file, ec) && is_builtin_scene(a.scene_file))
    return {builtin_scene(a.scene_file), {}};
  return load_scene(a.scene_file);
}

// --depth-in and --color-in (raster only).  Without --width/--height the image takes their size;
// with them, the sizes must agree.
RenderInputs read_inputs(const RenderArgs& a, const RenderSettings& s, Scene& scene) {
  RenderInputs in;
  if (s.method != Method::Raster) return in;
  const bool sized = a.o_width->count() > 0 || a.o_height->count() > 0;
  auto adopt = [&](const char* option, const std::string& file, int w, int h) {
    if (!sized) {
      scene.image.width = w;
      scene.image.height = h;
    } else if (w != scene.image.width || h != scene.image.height) {
      fail(std::string(option) + ": '" + file + "' is " + std::to_string(w) + "x" + std::to_string(h) +
           " but the image is " + std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height));
    }
  };
  if (!a.depth_in.empty()) {
    in.depth = read_pfm_gray(a.depth_in, in.depth_width, in.depth_height);
    in.has_depth = true;
    adopt("--depth-in", a.depth_in, in.depth_width, in.depth_height);
  }
  if (!a.color_in.empty()) {
    in.color = read_image(a.color_in);
    in.has_color = true;
    if (in.has_depth && (in.color.width() != in.depth_width || in.color.height() != in.depth_height))
      fail("--color-in: '" + a.color_in + "' is " + std::to_string(in.color.width()) + "x" +
           std::to_string(in.color.height()) + " but --depth-in '" + a.depth_in + "' is " +
           std::to_string(in.depth_width) + "x" + std::to_string(in.depth_height));
    adopt("--color-in", a.color_in, in.color.width(), in.color.height());
  }
  return in;
}

// Times `repeat` calls of render_once (the median is taken later).
template <typename F>
std::vector<double> timed_repeats(int repeat, F&& render_once) {
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const Clock::time_point t = Clock::now();
    render_once();
    ms.push_back(ms_since(t));
  }
  return ms;
}

Rendered render_raster_method(const Scene& scene, const RenderSettings& s, const RenderInputs& in,
                              ProgressBar& progress) {
  RasterOptions ro;
  ro.visibility = parse_visibility(s.visibility);
  ro.shading = s.shading;
  ro.cull = s.cull;
  ro.threads = s.threads;
  ro.shadows = s.shadows;
  ro.keep_depth = s.want_depth;
  ro.depth_test = s.depth_test;
  ro.band_height = s.band_height;
  ro.shadow_resolution = s.shadow_resolution;
  ro.shadow_bias = s.shadow_bias;
  ro.hybrid_crease_deg = s.crease_angle_deg;
  if (in.has_depth) ro.depth_in = &in.depth;
  if (in.has_color) ro.color_in = &in.color;
  Rendered out;
  const Clock::time_point t0 = Clock::now();
  RasterRenderer renderer(scene, ro);
  out.build_ms = ms_since(t0);
  out.triangles = renderer.triangle_count();
  RasterFrame frame;
  out.render_ms = timed_repeats(s.repeat, [&] {
    renderer.render(frame);
    progress.add();
  });
  out.color = std::move(frame.color);
  out.depth = std::move(frame.depth);
  // The visibility method's own figures (visibility.h), only those it fills.
  const VisibilityStats& v = renderer.stats().visibility;
  nlohmann::json vj = {{"method", s.visibility}};
  switch (ro.visibility) {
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
  }
  if (ro.visibility != Visibility::ZBuffer && ro.visibility != Visibility::ABuffer) vj["time_ms"] = renderer.stats().visibility_ms;
  out.extra["visibility"] = vj;
  // The shadow maps as the budget sized them (shadow_map.h): cube faces count six per light.
  out.extra["shadow_maps"] = {{"faces", renderer.stats().shadow_maps},
                              {"resolution", renderer.stats().shadow_resolution}};
  return out;
}

Rendered render_raytrace_method(const Scene& scene, const RenderSettings& s, ProgressBar& progress) {
  RayTraceOptions ro;
  ro.max_depth = s.max_depth;
  ro.shadows = s.shadows;
  ro.samples = s.samples;
  ro.threads = s.threads;
  ro.cull = s.cull;
  ro.keep_depth = s.want_depth;
  ro.progress = [&progress](std::size_t pixels) { progress.add(pixels); };
  Rendered out;
  const Clock::time_point t0 = Clock::now();
  RayTracer tracer(scene, ro);
  out.build_ms = ms_since(t0);
  out.triangles = tracer.stats().triangles;
  RayTraceFrame frame;
  out.render_ms = timed_repeats(s.repeat, [&] { tracer.render(frame); });
  const RayTraceStats& st = tracer.stats();
  out.extra["bvh"] = {{"build_ms", st.bvh_build_ms}, {"nodes", st.bvh_nodes}, {"leaves", st.bvh_leaves},
                      {"depth", st.bvh_depth}, {"primitives", st.primitives}};
  out.extra["rays"] = {{"primary", st.primary_rays}, {"shadow", st.shadow_rays}, {"secondary", st.secondary_rays}};
  out.extra["threads"] = st.threads;
  out.color = std::move(frame.color);
  out.depth = std::move(frame.depth);
  return out;
}

// The edges of every object's polygons: through the scene's own camera for --projection
// perspective, otherwise with the camera that frames the scene for that projection.
Rendered render_wireframe_method(const Scene& scene, const RenderSettings& s, ProgressBar& progress) {
  const int w = scene.image.width, h = scene.image.height;
  Rendered out;
  const Clock::time_point t0 = Clock::now();
  const Mesh mesh = world_mesh(scene);
  const Camera camera = s.projection == ProjectionKind::Perspective || mesh.positions.empty()
                            ? camera_for(scene, w, h)
                            : frame_points(s.projection, mesh.positions, w, h);
  out.build_ms = ms_since(t0);
  out.triangles = triangle_count(mesh);
  out.render_ms = timed_repeats(s.repeat, [&] {
    out.color = render_wireframe(mesh, camera, w, h);
    progress.add();
  });
  return out;
}

// Radiosity: patches, hemicube form factors and the solution (time_ms.build), then the patches with
// their vertex radiosities drawn by the raster pipeline with Gouraud interpolation (time_ms.render).
Rendered render_radiosity_method(const Scene& scene, const RenderSettings& s, ProgressBar& progress) {
  radiosity::RadiosityOptions opt;
  opt.patches.patch_size = s.patch_size;
  opt.solver = s.solver;
  opt.iterations = s.iterations;
  opt.hemicube_resolution = s.hemicube_resolution;
  opt.ambient = s.ambient;
  opt.threads = s.threads;
  const Clock::time_point t0 = Clock::now();
  const radiosity::RadiosityResult result = radiosity::solve_radiosity(scene, opt);
  const double exposure = s.exposure > 0 ? s.exposure : radiosity::automatic_exposure(result, scene.objects.size());
  const Scene display = radiosity::display_scene(scene, result, exposure);
  const double solve_ms = ms_since(t0);
  // The display is the raster method's z-buffer with Gouraud shading of the baked vertex radiance.
  RenderSettings raster = s;
  raster.method = Method::Raster;
  raster.visibility = "zbuffer";
  raster.shading = ShadingMode::Gouraud;
  raster.shadows = false;
  Rendered out = render_raster_method(display, raster, RenderInputs{}, progress);
  out.build_ms += solve_ms;
  out.extra["radiosity"] = {{"patches", result.patches.patches.size()},
                            {"patch_size", result.patches.patch_size},
                            {"solver", radiosity::to_string(result.solver)},
                            {"iterations", result.iterations},
                            {"converged", result.converged},
                            {"hemicube_resolution", s.hemicube_resolution},
                            {"exposure", exposure},
                            {"form_factor_ms", result.form_factor_ms},
                            {"solve_ms", result.solve_ms}};
  return out;
}

// The units the progress bar counts for a method: renders, or pixels for the ray tracer.
std::size_t progress_units(const Scene& scene, const RenderSettings& s) {
  const std::size_t frames = static_cast<std::size_t>(s.repeat);
  return s.method == Method::Raytrace
             ? frames * static_cast<std::size_t>(scene.image.width) * static_cast<std::size_t>(scene.image.height)
             : frames;
}

Rendered render_scene(const Scene& scene, const RenderSettings& s, const RenderInputs& in, ProgressBar& progress) {
  switch (s.method) {
    case Method::Raster: return render_raster_method(scene, s, in, progress);
    case Method::Raytrace: return render_raytrace_method(scene, s, progress);
    case Method::Wireframe: return render_wireframe_method(scene, s, progress);
    case Method::Radiosity:
    default: return render_radiosity_method(scene, s, progress);
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

void run_render(Io& io, const RenderArgs& a) {
  const RenderSettings s = check_settings(a);
  // Every output is known writable (and distinct) before anything is loaded or rendered.
  check_output_files({{"-o", a.output}, {"--depth-out", a.depth_out}});
  warn_unused(io, a, s);

  const Clock::time_point t_load = Clock::now();
  SceneLoad loaded = load(a);
  const double load_ms = ms_since(t_load);
  for (const std::string& w : loaded.warnings) io.err << "softgfx: warning: " << w << "\n";
  Scene& scene = loaded.scene;
  if (a.o_width->count() > 0) scene.image.width = whole_number(a.width, "--width", 1, Image::kMaxSide);
  if (a.o_height->count() > 0) scene.image.height = whole_number(a.height, "--height", 1, Image::kMaxSide);
  const RenderInputs inputs = read_inputs(a, s, scene);

  const bool terminal = &io.err == &std::cerr && isatty(STDERR_FILENO) == 1;
  ProgressBar progress(io.err, progress_units(scene, s),
                       a.quiet ? ProgressBar::Mode::Never : a.progress ? ProgressBar::Mode::Always : ProgressBar::Mode::Auto,
                       terminal);
  Rendered r = render_scene(scene, s, inputs, progress);
  progress.finish();
  const double render_ms = median(r.render_ms);

  // Only now, with the image in memory, are the files written (each all-or-nothing, and the
  // image removed again if the depths then fail).
  WriteOptions wo;
  wo.srgb = a.srgb;
  std::vector<OutputWriter> writers = {{a.output, [&] { write_image(r.color, a.output, wo); }}};
  if (s.want_depth)
    writers.push_back({a.depth_out, [&] { write_pfm_gray(r.depth, r.color.width(), r.color.height(), a.depth_out); }});
  write_output_files(writers);

  if (a.json) {
    nlohmann::json j = {{"output", a.output},
                        {"width", r.color.width()},
                        {"height", r.color.height()},
                        {"triangles", r.triangles},
                        {"time_ms", {{"load", load_ms}, {"build", r.build_ms}, {"render", render_ms}}},
                        {"scene", scene.name},
                        {"method", s.method_name},
                        {"repeat", s.repeat}};
    if (s.want_depth) j["depth_output"] = a.depth_out;
    if (!loaded.warnings.empty()) j["warnings"] = loaded.warnings;
    j.update(r.extra);
    print_json(io, j);
    return;
  }
  io.out << a.output << ": " << r.color.width() << "x" << r.color.height() << ", scene " << scene.name << ", "
         << s.method_name << ", " << r.triangles << " triangles\n";
  if (s.want_depth) io.out << a.depth_out << ": view depths z_v\n";
  io.out << "time: load " << format_number(std::round(load_ms * 100) / 100) << " ms, build "
         << format_number(std::round(r.build_ms * 100) / 100) << " ms, render "
         << format_number(std::round(render_ms * 100) / 100) << " ms"
         << (s.repeat > 1 ? " (median of " + std::to_string(s.repeat) + ")" : std::string()) << "\n";
}

}  // namespace

Action register_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Render a scene (a JSON file or a built-in scene) to an image");
  a->o_scene_file = sub->add_option("SCENE", a->scene_file, "Scene file (JSON); default: the built-in cornell scene");
  a->o_scene = sub->add_option("--scene", a->scene_name, "Built-in scene to render (softgfx scenes lists them)");
  sub->add_option("-o,--output", a->output, "Output image: .png, .ppm or .pfm [softgfx.png]");
  a->o_width = sub->add_option("--width", a->width, "Image width in pixels [the scene's]");
  a->o_height = sub->add_option("--height", a->height, "Image height in pixels [the scene's]");
  sub->add_option("--method", a->method, "raster, raytrace, radiosity or wireframe [raster]");
  a->o_visibility =
      sub->add_option("--visibility", a->visibility, "raster: zbuffer, abuffer, painter, bsp, scanline or warnock [zbuffer]");
  a->o_shading = sub->add_option("--shading", a->shading, "raster: flat, gouraud, phong or hybrid [phong]");
  a->o_projection = sub->add_option("--projection", a->projection,
                                    "wireframe: perspective, parallel, front, top, side, isometric, cavalier or cabinet "
                                    "[perspective]");
  a->o_max_depth = sub->add_option("--max-depth", a->max_depth, "raytrace: recursion depth, 0 = direct light only [5]");
  a->o_shadows = sub->add_option("--shadows", a->shadows, "on or off [on]");
  a->o_samples = sub->add_option("--samples", a->samples, "raytrace: samples per pixel [1]");
  sub->add_option("--threads", a->threads, "Worker threads, 0 = all cores [0]");
  sub->add_option("--depth-out", a->depth_out, "Also write the view depth z_v of every pixel to a .pfm (inf = nothing)");
  sub->add_flag("--progress", a->progress, "Show a progress bar on stderr even when it is not a terminal");
  sub->add_flag("--quiet", a->quiet, "Never show a progress bar");
  sub->add_option("--repeat", a->repeat, "Render N times after preparing the scene; time_ms.render is the median [1]");
  a->o_cull = sub->add_option("--cull", a->cull, "Back-face culling: auto (closed objects), on or off [auto]");
  a->o_depth_in = sub->add_option("--depth-in", a->depth_in,
                                  "raster: draw into the view depths of an earlier --depth-out (.pfm); the image "
                                  "takes its size");
  a->o_color_in = sub->add_option("--color-in", a->color_in,
                                  "raster: draw into this image instead of the background (with --depth-in: the "
                                  "image that depth belongs to)");
  a->o_depth_test = sub->add_option("--depth-test", a->depth_test,
                                    "raster: less, lequal, greater, gequal, equal, notequal, always or never [less]");
  a->o_band_height = sub->add_option("--band-height", a->band_height,
                                     "raster: render in horizontal bands of N rows (less memory), 0 = whole image [0]");
  a->o_shadow_resolution = sub->add_option("--shadow-resolution", a->shadow_resolution,
                                           "raster: texels per side of each shadow map (16 to 16384) [2048]");
  a->o_shadow_bias = sub->add_option("--shadow-bias", a->shadow_bias,
                                     "raster: shadow-map bias against acne, in texels [1.5]");
  a->o_crease_angle = sub->add_option("--crease-angle", a->crease_angle,
                                      "raster, --shading hybrid: degrees between vertex and face normals above "
                                      "which a triangle gets Phong [5]");
  a->o_patch_size = sub->add_option("--patch-size", a->patch_size,
                                    "radiosity: longest patch edge in scene units [auto: the scene's longest side / 24]");
  a->o_solver = sub->add_option("--solver", a->solver, "radiosity: full (Gauss-Seidel) or progressive (shooting) [full]");
  a->o_iterations = sub->add_option("--iterations", a->iterations,
                                    "radiosity: most Gauss-Seidel sweeps or shooting steps, 0 = until converged [0]");
  a->o_hemicube_resolution = sub->add_option("--hemicube-resolution", a->hemicube_resolution,
                                             "radiosity: cells per side of the hemicube's top face [128]");
  a->o_exposure = sub->add_option("--exposure", a->exposure,
                                  "radiosity: displayed colour = exposure x B [auto: the 95th percentile of the lit "
                                  "surfaces at 1]");
  a->o_ambient = sub->add_flag("--ambient", a->ambient, "radiosity, progressive: add the ambient term of the unshot light");
  sub->add_flag("--srgb", a->srgb, "Encode 8-bit outputs with the sRGB curve (default: linear, as OpenGL stores)");
  add_json_flag(*sub, a->json);
  sub->footer(
      "Without SCENE the built-in cornell scene is rendered to softgfx.png.  SCENE is a JSON scene file\n"
      "(docs/scenes.md); a name of a built-in scene works too when no such file exists.\n"
      "Output: the image, and one summary line (or with --json {\"output\", \"width\", \"height\", \"triangles\",\n"
      "\"time_ms\": {\"load\", \"build\", \"render\"}, ...}).  Warnings (unknown scene keys) go to stderr.");
  return [a](Io& io) { run_render(io, *a); };
}

}  // namespace softgfx::cli
