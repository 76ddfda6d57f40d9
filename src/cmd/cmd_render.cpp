// softgfx render [SCENE] [options]: renders a scene file or a built-in scene to an image (PNG,
// PPM or PFM by extension) with the raster pipeline, the ray tracer, radiosity or as a wireframe.
// The command only binds the library's options (pipeline/render_scene.h: one table of options) to
// flags, loads the scene (time_ms.load), calls render_scene (time_ms.build, time_ms.render: the
// median of --repeat) and writes the files, only after a successful render.  A huge image from a
// method that renders rows is rendered band by band while its PNG/PPM is written.  --stage NAME
// writes what one raster stage saw instead of the image (pipeline/render_stage.h).
#include "cmd/cli.h"
#include "cmd/flag_names.h"
#include "cmd/output_files.h"
#include "cmd/render_capture.h"
#include "cmd/render_distribute.h"
#include "cmd/render_json.h"
#include "cmd/trace_json.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <ostream>

#include <unistd.h>

#include <softgfx/image/exr_io.h>
#include <softgfx/image/image_io.h>
#include <softgfx/pipeline/render_scene.h>
#include <softgfx/pipeline/render_stage.h>
#include <softgfx/pipeline/render_vector.h>
#include <softgfx/pipeline/spectral_render.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/scene/view_turn.h>
#include <softgfx/util/atomic_file.h>
#include <softgfx/util/check.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>
#include <softgfx/util/progress.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx::cli {
namespace {

// The options as typed, by the library's field name (numbers as text, so that their errors read
// like the rest of softgfx's), and which of them were given (for "applies only to ..." warnings).
struct RenderArgs {
  std::string scene_file;
  std::string scene_name;
  std::string output = "softgfx.png";
  std::string depth_out;
  std::string stage;  // --stage NAME (render/stage_images.h): a stage's picture instead of the image
  std::map<std::string_view, std::string> text;
  std::map<std::string_view, CLI::Option*> given;
  bool ambient = false;
  bool progress = false, quiet = false, json = false, srgb = false;
  bool radiosity_trace = false;  // --radiosity-trace: the solution's iterations (radiosity/solver.h)
  CLI::Option *o_scene_file = nullptr, *o_scene = nullptr, *o_stage = nullptr;
  // --distribute MODE, --frames N, --orbit DEGREES (render_distribute.h): "" where not given.
  std::string distribute, frames, orbit;
  std::string view_turn;  // --view-turn AZ,EL,ZOOM,PAN_X,PAN_Y (scene/view_turn.h); "" where not given
};

// --view-turn: the scene's camera orbited, zoomed and panned about its target.
void apply_view_turn(const RenderArgs& a, Scene& scene) {
  if (a.view_turn.empty()) return;
  const std::vector<double> v = parse_number_tuple(a.view_turn, 5, "--view-turn");
  for (double x : v)
    if (!std::isfinite(x) || std::fabs(x) > 1e6) fail("--view-turn: every number must be finite and at most 10^6 in size");
  if (!(v[2] > 0)) fail("--view-turn: the zoom (the third number) must be positive");
  turn_scene_view(scene, ViewTurn{v[0], v[1], v[2], v[3], v[4]});
}

// The flag of a library field (max_depth → --max-depth): the render command's one list of them,
// the one its errors are renamed with (flag_names.cpp).
std::string flag_name(std::string_view field) {
  const std::string_view flag = flag_of(flag_names_of("render"), field);
  SOFTGFX_DCHECK(!flag.empty(), "a render option without a flag");
  return std::string(flag);
}

// The help line: the table's text with flags for the fields it names, its range when it shows
// it, and [default: note].
std::string help_line(const OptionDescriptor& d) {
  std::string h = render_option_help(d, flag_name);
  if (d.show_range) h += " (" + format_number(d.min) + " to " + format_number(d.max) + ")";
  if (!d.default_value.empty() && !d.default_note.empty())
    h += " [" + std::string(d.default_value) + ": " + std::string(d.default_note) + "]";
  else if (!d.default_value.empty() || !d.default_note.empty())
    h += " [" + std::string(d.default_value) + std::string(d.default_note) + "]";
  return h;
}

void bind(CLI::App& sub, RenderArgs& a, std::string_view field) {
  const OptionDescriptor& d = render_option(field);
  if (d.type == OptionType::Flag) {
    a.given[d.field] = sub.add_flag(flag_name(field), a.ambient, help_line(d));
    return;
  }
  std::string& text = a.text[d.field];
  text = std::string(d.default_value);
  a.given[d.field] = sub.add_option(flag_name(field), text, help_line(d));
}

// A library error about a field, under the field's flag.
template <typename F>
auto as_flag(std::string_view field, F&& parse) {
  try {
    return parse();
  } catch (const Error& e) {
    throw e.renamed(flag_name(field));
  }
}
int integer(const RenderArgs& a, std::string_view f) {
  return as_flag(f, [&] { return parse_option_integer(render_option(f), a.text.at(f)); });
}
double number(const RenderArgs& a, std::string_view f) {
  return as_flag(f, [&] { return parse_option_number(render_option(f), a.text.at(f)); });
}
std::string choice(const RenderArgs& a, std::string_view f) {
  return std::string(as_flag(f, [&] { return parse_option_choice(render_option(f), a.text.at(f)); }));
}

// The options after parsing and checking, in the order the checks have always run.
struct RenderSettings {
  RenderOptions options;
  std::string method_name;
  bool want_depth = false;
  bool exr_depth = false;  // -o FILE.exr: the depths go into its Z channel
  std::optional<RasterStage> stage;
  StageFormat stage_format = StageFormat::Image;
  bool vector = false;  // -o FILE.svg: the render as a vector drawing
  int spectral = 0;     // --spectral N: wavelength samples (pipeline/spectral_render.h); 0 = RGB
};

bool is_svg_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext.size() == 4 && (ext[1] | 0x20) == 's' && (ext[2] | 0x20) == 'v' && (ext[3] | 0x20) == 'g';
}

// --stage: the stage, its format (.svg: the BSP tree's diagram) and the visibility method it
// belongs to, chosen when --visibility is not given and an error when another one is.
void check_stage(const RenderArgs& a, RenderSettings& s) {
  if (a.o_stage->count() == 0) return;
  const RasterStage stage = as_flag("stage", [&] { return parse_raster_stage(a.stage); });
  const std::string name = to_string(stage);
  RenderOptions& o = s.options;
  if (o.method != RenderMethod::Raster) fail("--stage " + name + " needs --method raster");
  if (const std::optional<Visibility> need = stage_visibility(stage)) {
    if (a.given.at("visibility")->count() == 0)
      o.raster.visibility = *need;
    else if (o.raster.visibility != *need)
      fail("--stage " + name + " needs --visibility " + to_string(*need));
  }
  if (is_svg_path(a.output)) {
    if (!stage_supports(stage, StageFormat::Svg))
      fail("--stage " + name + ": '" + a.output + "' must be a .png, .ppm or .pfm file (only --stage bsp draws an .svg)");
    s.stage_format = StageFormat::Svg;
  }
  if (!a.depth_out.empty()) fail("--depth-out: not with --stage (--stage depth is the depth picture)");
  if (o.repeat != 1) fail("--repeat: not with --stage (a stage picture is one frame)");
  s.stage = stage;
}

RenderSettings check_settings(const RenderArgs& a) {
  RenderSettings s;
  RenderOptions& o = s.options;
  o.method = parse_enum<RenderMethod>(kRenderMethodNames, a.text.at("method"), "--method");
  s.method_name = std::string(enum_name<RenderMethod>(kRenderMethodNames, o.method));
  o.raster.visibility = parse_visibility(choice(a, "visibility"));
  o.raster.shading = parse_shading_mode(a.text.at("shading"), "--shading");
  o.raster.cull = o.raytrace.cull = parse_cull_mode(a.text.at("cull"), "--cull");
  o.wireframe.projection = parse_projection_kind(choice(a, "projection"));
  o.wireframe.hidden_lines = choice(a, "hidden_lines") == "remove";
  o.raytrace.max_depth = integer(a, "max_depth");
  o.raster.shadows = o.raytrace.shadows = choice(a, "shadows") == "on";
  o.raytrace.samples = integer(a, "samples");
  o.threads = integer(a, "threads");
  o.repeat = integer(a, "repeat");
  if (a.given.at("spectral")->count() > 0 && o.method != RenderMethod::Wireframe) s.spectral = integer(a, "spectral");
  if (a.progress && a.quiet) fail("--progress and --quiet exclude each other");
  if (a.o_scene_file->count() > 0 && a.o_scene->count() > 0)
    fail("give the scene either as SCENE or with --scene, not both");
  check_stage(a, s);
  // -o FILE.svg without --stage: the vector drawing (pipeline/render_vector.h).
  s.vector = !s.stage && is_svg_path(a.output);
  if (s.spectral > 0 && (s.stage || s.vector)) fail("--spectral: not with --stage or an .svg output");
  if (s.vector) {
    if (o.method != RenderMethod::Raster && o.method != RenderMethod::Wireframe)
      fail("-o '" + a.output + "': an .svg drawing needs --method raster or wireframe");
    if (!a.depth_out.empty()) fail("--depth-out: not with an .svg output");
    if (o.repeat != 1) fail("--repeat: not with an .svg output (it is one frame)");
  }
  // The output formats are known before anything is rendered.
  if (s.stage_format != StageFormat::Svg && !s.vector && !is_exr_path(a.output)) image_format_for(a.output);
  if (!a.depth_out.empty() && image_format_for(a.depth_out) != ImageFormat::Pfm)
    fail("--depth-out: '" + a.depth_out + "' must be a .pfm file (depths are floating point)");
  s.want_depth = o.keep_depth = !a.depth_out.empty();
  // An EXR image carries the depths as its Z channel (a wireframe has none: RGB only).
  s.exr_depth = !s.stage && is_exr_path(a.output) && o.method != RenderMethod::Wireframe;
  o.keep_depth = o.keep_depth || s.exr_depth;
  if (s.want_depth && o.method == RenderMethod::Wireframe)
    fail("--depth-out: a wireframe has no depths (use --method raster or raytrace)");
  o.raster.depth_test = as_flag("depth_test", [&] { return parse_depth_test(a.text.at("depth_test")); });
  o.raster.band_height = integer(a, "band_height");
  o.raster.shadow_resolution = integer(a, "shadow_resolution");
  o.raster.shadow_bias = number(a, "shadow_bias");
  o.raster.hybrid_crease_deg = number(a, "hybrid_crease_deg");
  const std::string &depth_in = a.text.at("depth_in"), &color_in = a.text.at("color_in");
  if (!depth_in.empty() && image_format_for(depth_in) != ImageFormat::Pfm)
    fail("--depth-in: '" + depth_in + "' must be a .pfm file (as --depth-out writes it)");
  if (!color_in.empty()) image_format_for(color_in);
  o.radiosity.solve.patches.patch_size = number(a, "patch_size");
  o.radiosity.solve.solver = radiosity::parse_solver(a.text.at("solver"), "--solver");
  o.radiosity.solve.iterations = integer(a, "iterations");
  o.radiosity.solve.hemicube_resolution = integer(a, "hemicube_resolution");
  o.radiosity.exposure = number(a, "exposure");
  o.radiosity.display = parse_enum<RadiosityDisplay>(kRadiosityDisplayNames, choice(a, "display"), "display");
  o.radiosity.solve.ambient = a.ambient;
  o.radiosity.solve.keep_log = a.radiosity_trace;
  if (a.ambient && o.radiosity.solve.solver != radiosity::Solver::Progressive)
    fail("--ambient: the ambient term belongs to --solver progressive");
  if (s.want_depth && o.method == RenderMethod::Radiosity) fail("--depth-out: not available with --method radiosity");
  return s;
}

// Options that the chosen method does not use are accepted, with a warning (the table says
// which methods use which option).
void warn_unused(Io& io, const RenderArgs& a, RenderMethod method) {
  for (const OptionDescriptor& d : render_option_descriptors()) {
    const auto given = a.given.find(d.field);
    if (given == a.given.end() || given->second->count() == 0) continue;
    std::string applies;
    const bool own = d.methods & render_methods(method), also = d.also_methods & render_methods(method);
    if (!own && !also)
      applies = "--method " + render_method_list(d.methods);
    else if (!d.when_field.empty() && (also || d.also_methods == 0) && a.text.at(d.when_field) != d.when_value)
      applies = flag_name(d.when_field) + " " + std::string(d.when_value);
    if (!applies.empty())
      io.err << "softgfx: warning: " << flag_name(d.field) << " applies to " << applies << " only; ignored\n";
  }
}

// An earlier result to draw into (--depth-in / --color-in), read before anything is rendered.
struct RenderInputs {
  std::vector<float> depth;
  int depth_width = 0, depth_height = 0;
  bool has_depth = false;
  Image color;
  bool has_color = false;
};

// SCENE (a file, or else a built-in name), --scene NAME, or the default built-in scene, with the
// spectra it names (Scene::spectra).
// With `mesh_shares` (--distribute depth), mesh files are only counted (load_scene_for_shares).
SceneLoad load(Io& io, const RenderArgs& a, bool mesh_shares = false) {
  std::vector<std::string> warnings;  // shown also when the load fails: a typo is often the cause
  auto builtin = [&](const std::string& name) { return SceneLoad{builtin_scene(name), {}, {}}; };
  if (const RenderCapture* capture = render_capture_of(io.out); capture && capture->scene_text) {
    try {
      return parse_scene(*capture->scene_text, capture->scene_name, capture->scene_base_dir, &warnings);
    } catch (const Error&) {
      for (const std::string& w : warnings) io.err << "softgfx: warning: " << w << "\n";
      throw;
    }
  }
  if (a.o_scene->count() > 0) return builtin(a.scene_name);
  if (a.o_scene_file->count() == 0) return builtin(builtin_scenes().front().name);
  std::error_code ec;
  if (!std::filesystem::exists(a.scene_file, ec) && is_builtin_scene(a.scene_file)) return builtin(a.scene_file);
  try {
    return mesh_shares ? load_scene_for_shares(a.scene_file, &warnings) : load_scene(a.scene_file, &warnings);
  } catch (const Error&) {
    for (const std::string& w : warnings) io.err << "softgfx: warning: " << w << "\n";
    throw;
  }
}

// --depth-in and --color-in (raster only).  Without --width/--height the image takes their size;
// with them, the sizes must agree.
RenderInputs read_inputs(const RenderArgs& a, RenderMethod method, Scene& scene) {
  RenderInputs in;
  if (method != RenderMethod::Raster) return in;
  const bool sized = a.given.at("width")->count() > 0 || a.given.at("height")->count() > 0;
  auto adopt = [&](const char* option, const std::string& file, int w, int h) {
    if (!sized) {
      scene.image.width = w;
      scene.image.height = h;
    } else if (w != scene.image.width || h != scene.image.height) {
      fail(std::string(option) + ": '" + file + "' is " + std::to_string(w) + "x" + std::to_string(h) +
           " but the image is " + std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height));
    }
  };
  if (!a.text.at("depth_in").empty()) {
    in.depth = read_pfm_gray(a.text.at("depth_in"), in.depth_width, in.depth_height);
    in.has_depth = true;
    adopt("--depth-in", a.text.at("depth_in"), in.depth_width, in.depth_height);
  }
  if (!a.text.at("color_in").empty()) {
    in.color = read_image(a.text.at("color_in"));
    in.has_color = true;
    if (in.has_depth && (in.color.width() != in.depth_width || in.color.height() != in.depth_height))
      fail("--color-in: '" + a.text.at("color_in") + "' is " + std::to_string(in.color.width()) + "x" +
           std::to_string(in.color.height()) + " but --depth-in '" + a.text.at("depth_in") + "' is " +
           std::to_string(in.depth_width) + "x" + std::to_string(in.depth_height));
    adopt("--color-in", a.text.at("color_in"), in.color.width(), in.color.height());
  }
  return in;
}


// Images larger than this are rendered in bands of kBandRows rows while the file is written, when
// the method renders rows and the file stores 8-bit codes (PNG, PPM): the same bytes either way.
constexpr long long kStreamPixels = 4096LL * 4096LL;
constexpr int kBandRows = 256;

// The image rendered band by band while it is written (pipeline/render_scene.h).
RenderResult render_streamed(const Scene& scene, const RenderOptions& options, const RenderProgress& progress,
                             const std::string& output, const WriteOptions& wo, std::vector<OutputWriter>& writers) {
  auto renderer = std::make_shared<SceneRowRenderer>(scene, options, progress);
  writers.push_back({output, [renderer, &output, wo] { write_rendered_rows(*renderer, output, wo, kBandRows); }});
  write_output_files(writers);
  return renderer->result();
}

// The BSP tree's diagram (--stage bsp -o FILE.svg) is no image: checked as check_output_files
// checks an image (not a directory, writable, with nothing written).
void check_svg_output(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail_io("-o: cannot write '" + path + "': it is a directory");
  try {
    AtomicFile probe(path);  // removed again when it goes out of scope
  } catch (const Error& e) {
    throw Error("-o: " + std::string(e.what()), e.kind());
  }
}

RenderJob prepare_job(Io& io, const RenderArgs& a, bool writes);

void run_render(Io& io, const RenderArgs& a) {
  if (!a.distribute.empty() || !a.frames.empty() || !a.orbit.empty()) {
    RenderJobPlan plan = parse_render_job_plan(a.distribute, a.frames, a.orbit);
    // The same on every rank started with the same arguments (FNV-1a over them).
    std::string all = a.scene_file + '\n' + a.scene_name + '\n' + a.output + '\n' + a.depth_out + '\n' + a.distribute +
                      '\n' + a.frames + '\n' + a.orbit + '\n' + (a.srgb ? "srgb" : "") + (a.ambient ? "ambient" : "");
    for (const auto& [field, text] : a.text) all += std::string(field) + '=' + text + '\n';
    plan.fingerprint = 1469598103934665603ull;
    for (const char c : all) plan.fingerprint = (plan.fingerprint ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    run_render_job(io, plan, [&](Io& rank_io, bool writes) { return prepare_job(rank_io, a, writes); });
    return;
  }
  RenderSettings s = check_settings(a);
  RenderOptions& options = s.options;
  // Every output is known writable (and distinct) before anything is loaded or rendered.  A
  // binding's render writes none: it keeps the image, and its depths where the method has them.
  RenderCapture* const capture = render_capture_of(io.out);
  if (capture) {
    capture->has_depth = !s.stage && (options.method == RenderMethod::Raster || options.method == RenderMethod::Raytrace);
    s.want_depth = options.keep_depth = s.want_depth || capture->has_depth;
    // The depths an EXR file takes as its Z channel are kept as for -o FILE.exr (radiosity too).
    capture->exr_depth = !s.stage && options.method != RenderMethod::Wireframe;
    options.keep_depth = options.keep_depth || capture->exr_depth;
  } else if (s.stage_format == StageFormat::Svg || s.vector)
    check_svg_output(a.output);
  else
    check_output_files({{"-o", a.output}, {"--depth-out", a.depth_out}});
  warn_unused(io, a, options.method);
  if (a.radiosity_trace && options.method != RenderMethod::Radiosity)
    io.err << "softgfx: warning: --radiosity-trace applies to --method radiosity only; ignored\n";

  const SteadyClock::time_point t_load = SteadyClock::now();
  SceneLoad loaded = load(io, a);
  const double load_ms = ms_since(t_load);
  // The black-render warning concerns the shading methods only: a wireframe needs no light.
  if (!loaded.unlit_warning.empty() && options.method != RenderMethod::Wireframe)
    loaded.warnings.push_back(loaded.unlit_warning);
  for (const std::string& w : loaded.warnings) io.err << "softgfx: warning: " << w << "\n";
  Scene& scene = loaded.scene;
  apply_view_turn(a, scene);
  if (a.given.at("width")->count() > 0) scene.image.width = integer(a, "width");
  if (a.given.at("height")->count() > 0) scene.image.height = integer(a, "height");
  const RenderInputs inputs = read_inputs(a, options.method, scene);
  if (inputs.has_depth) options.raster.depth_in = &inputs.depth;
  if (inputs.has_color) options.raster.color_in = &inputs.color;

  const bool terminal = &io.err == &std::cerr && isatty(STDERR_FILENO) == 1;
  ProgressBar progress(io.err, render_progress_units(scene, options),
                       a.quiet ? ProgressBar::Mode::Never : a.progress ? ProgressBar::Mode::Always : ProgressBar::Mode::Auto,
                       terminal);
  const RenderProgress on_progress = [&progress](std::size_t units) { progress.add(units); };
  WriteOptions wo;
  wo.srgb = a.srgb;
  std::vector<OutputWriter> writers;
  RenderResult rendered;
  RenderResult& r = capture ? capture->result : rendered;  // (a binding's render keeps it)
  std::optional<StageRenderResult> staged;
  const bool streamed = !capture && !s.stage && !s.vector && s.spectral == 0 && render_method_supports_rows(options.method) && options.repeat == 1 && !s.want_depth &&
                        !is_exr_path(a.output) && image_format_for(a.output) != ImageFormat::Pfm &&
                        static_cast<long long>(scene.image.width) * scene.image.height > kStreamPixels;
  if (s.stage) {
    // A stage's picture instead of the image (pipeline/render_stage.h).
    try {
      staged = render_stage(scene, options, *s.stage, s.stage_format);
    } catch (const Error& e) {
      if (e.field() != "stage") throw;  // (the others are named as in any render)
      throw e.renamed("--stage");
    }
    progress.add(render_progress_units(scene, options));
    progress.finish();
    r = staged->result;
    if (capture)
      r.color = staged->stage.image;
    else if (s.stage_format == StageFormat::Svg)
      writers.push_back({a.output, [&] {
                           AtomicFile f(a.output);
                           f.write(staged->stage.svg);
                           f.commit();
                         }});
    else
      writers.push_back({a.output, [&] { write_image(staged->stage.image, a.output, wo); }});
    write_output_files(writers);
  } else if (s.vector) {
    VectorRenderResult v = render_scene_svg(scene, options, a.srgb);
    progress.add(render_progress_units(scene, options));
    progress.finish();
    r = std::move(v.result);
    writers.push_back({a.output, [&] {
                         AtomicFile f(a.output);
                         f.write(v.svg);
                         f.commit();
                       }});
    write_output_files(writers);
  } else if (streamed) {
    r = render_streamed(scene, options, on_progress, a.output, wo, writers);
    progress.finish();
  } else {
    try {
      r = s.spectral > 0 ? render_spectral(scene, scene.spectra, options, s.spectral, on_progress)
                         : render_scene(scene, options, on_progress);
    } catch (const Error& e) {
      if (e.field() != "spectral") throw;
      throw e.renamed("--spectral");
    }
    progress.finish();
    // Only now, with the image in memory, are the files written (each all-or-nothing, and the
    // image removed again if the depths then fail).
    if (!capture) {
      if (s.exr_depth) writers.push_back({a.output, [&] { write_exr(r.color, a.output, &r.depth); }});
      else writers.push_back({a.output, [&] { write_image(r.color, a.output, wo); }});
      if (s.want_depth)
        writers.push_back({a.depth_out, [&] { write_pfm_gray(r.depth, r.color.width(), r.color.height(), a.depth_out); }});
      write_output_files(writers);
    }
  }
  const double render_ms = r.median_render_ms;

  if (a.json) {
    nlohmann::json j = {{"output", a.output},
                        {"width", r.image_width},
                        {"height", r.image_height},
                        {"triangles", r.triangles},
                        {"time_ms", {{"load", load_ms}, {"build", r.build_ms}, {"render", render_ms}}},
                        {"scene", scene.name},
                        {"method", s.method_name},
                        {"repeat", options.repeat}};
    if (s.want_depth) j["depth_output"] = a.depth_out;
    if (s.spectral > 0) j["spectral"] = s.spectral;
    if (!loaded.warnings.empty()) j["warnings"] = loaded.warnings;
    j.update(render_stats_json(r, options.radiosity.display));
    if (a.radiosity_trace && r.radiosity)
      j["radiosity_trace"] =
          trace_rows_json(radiosity::radiosity_log_table(r.radiosity->log, r.radiosity->solver, options.radiosity.solve.tolerance),
                          [](const TraceColumn&, double v) { return nlohmann::json(v); });
    if (staged) j["stage"] = stage_json(staged->stage);
    print_json(io, j);
    return;
  }
  if (staged) {
    // (No timings: the line is the picture's, the same on every run; --json has them.)
    io.out << a.output << ": " << to_string(*s.stage) << " stage of scene " << scene.name << ", " << r.image_width << "x"
           << r.image_height << ", raster " << to_string(r.visibility) << ": " << staged->stage.legend << "\n";
    return;
  }
  io.out << a.output << ": " << r.image_width << "x" << r.image_height << ", scene " << scene.name << ", "
         << s.method_name << ", " << r.triangles << " triangles\n";
  if (s.want_depth) io.out << a.depth_out << ": view depths z_v\n";
  io.out << "time: load " << format_number(std::round(load_ms * 100) / 100) << " ms, build "
         << format_number(std::round(r.build_ms * 100) / 100) << " ms, render "
         << format_number(std::round(render_ms * 100) / 100) << " ms"
         << (options.repeat > 1 ? " (median of " + std::to_string(options.repeat) + ")" : std::string()) << "\n";
  if (a.radiosity_trace && r.radiosity) {
    const TraceTable t = radiosity::radiosity_log_table(r.radiosity->log, r.radiosity->solver, options.radiosity.solve.tolerance);
    io.out << "radiosity trace (" << t.algorithm << ", tolerance " << format_number(options.radiosity.solve.tolerance) << "):\n"
           << trace_table_text(t);
  }
}

// A distributed render's or an animation's job on one rank: the same checks and loading as one
// render (only rank 0 checks the outputs it will write; an animation's are its frames' files).
RenderJob prepare_job(Io& io, const RenderArgs& a, bool writes) {
  RenderSettings s = check_settings(a);
  if (s.stage) fail("--stage: not with --distribute, --frames or --orbit");
  if (s.spectral > 0) fail("--spectral: not with --distribute, --frames or --orbit");
  if (writes && a.frames.empty()) check_output_files({{"-o", a.output}, {"--depth-out", a.depth_out}});
  if (writes && !a.frames.empty()) {
    const int n = parse_render_job_plan("", a.frames, "").frames;
    const std::vector<std::string> out = frame_paths(a.output, n, "-o");
    const std::vector<std::string> depth = a.depth_out.empty() ? std::vector<std::string>() : frame_paths(a.depth_out, n, "--depth-out");
    for (int i = 0; i < n; ++i)
      check_output_files({{"-o", out[static_cast<std::size_t>(i)]}, {"--depth-out", depth.empty() ? "" : depth[static_cast<std::size_t>(i)]}});
  }
  warn_unused(io, a, s.options.method);
  RenderJob job;
  const SteadyClock::time_point t_load = SteadyClock::now();
  SceneLoad loaded = load(io, a, a.distribute == "depth");
  job.load_ms = ms_since(t_load);
  if (!loaded.unlit_warning.empty() && s.options.method != RenderMethod::Wireframe) loaded.warnings.push_back(loaded.unlit_warning);
  for (const std::string& w : loaded.warnings) io.err << "softgfx: warning: " << w << "\n";
  job.scene = std::move(loaded.scene);
  apply_view_turn(a, job.scene);
  if (a.given.at("width")->count() > 0) job.scene.image.width = integer(a, "width");
  if (a.given.at("height")->count() > 0) job.scene.image.height = integer(a, "height");
  RenderInputs inputs = read_inputs(a, s.options.method, job.scene);
  job.depth_in = std::move(inputs.depth);
  job.color_in = std::move(inputs.color);
  job.has_depth_in = inputs.has_depth;
  job.has_color_in = inputs.has_color;
  job.options = s.options;
  job.method_name = s.method_name;
  job.output = a.output;
  job.depth_out = a.depth_out;
  job.write.srgb = a.srgb;
  job.json = a.json;
  job.warnings = std::move(loaded.warnings);
  return job;
}

}  // namespace

Action register_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Render a scene (a JSON file or a built-in scene) to an image");
  a->o_scene_file = sub->add_option("SCENE", a->scene_file, "Scene file (JSON); default: the built-in cornell scene");
  a->o_scene = sub->add_option("--scene", a->scene_name, "Built-in scene to render (softgfx scenes lists them)");
  sub->add_option("-o,--output", a->output, "Output image: .png, .ppm or .pfm, or .svg (raster, wireframe: a vector drawing) [softgfx.png]");
  for (const char* f : {"width", "height", "method", "visibility", "shading", "projection", "hidden_lines", "max_depth",
                        "shadows", "samples", "threads", "spectral"})
    bind(*sub, *a, f);
  a->o_stage = sub->add_option("--stage", a->stage,
                               "Write what one pipeline stage sees instead of the image: " +
                                   enum_choices(kRasterStageNames, " or ") + " (raster; docs/visibility.md)");
  sub->add_option("--depth-out", a->depth_out, "Also write the view depth z_v of every pixel to a .pfm (inf = nothing)");
  sub->add_flag("--progress", a->progress, "Show a progress bar on stderr even when it is not a terminal");
  sub->add_flag("--quiet", a->quiet, "Never show a progress bar");
  for (const char* f : {"repeat", "cull", "depth_in", "color_in", "depth_test", "band_height", "shadow_resolution",
                        "shadow_bias", "hybrid_crease_deg", "patch_size", "solver", "iterations", "hemicube_resolution",
                        "exposure", "display", "ambient"})
    bind(*sub, *a, f);
  sub->add_flag("--radiosity-trace", a->radiosity_trace,
                "radiosity: print each iteration (sweep: change, residual; shooting step: patch, power shot, unshot)");
  sub->add_option("--distribute", a->distribute,
                  "Render with the processes mpirun started: tiles (sort-first, every method), depth (sort-last "
                  "depth compositing, raster z-buffer) or frames (with --frames); docs/distributed.md");
  sub->add_option("--frames", a->frames, "Render an animation of N frames turning the camera (-o and --depth-out hold %04d)");
  sub->add_option("--orbit", a->orbit, "With --frames: the turn about the vertical axis through the target, degrees [360]");
  sub->add_option("--view-turn", a->view_turn,
                  "Turn the scene's camera about its target: \"AZ,EL,ZOOM,PAN_X,PAN_Y\" (degrees about y, degrees up, "
                  "distance factor, pans in tenths of the distance) [0,0,1,0,0]");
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
