// The one entry point that renders a scene, for every front end (the CLI; later a Python module,
// a WebAssembly playground, an MPI driver): the method, its options, the composition of the
// stages (radiosity: solve → exposure → display scene → raster Gouraud without shadows, or the
// ray tracer showing the baked radiance unlit), the
// timings and the statistics as data.  Every option's default, range and help text is in one table
// (render_option_descriptors) that front ends bind to their own names.
// Invariants: render_scene's image equals the method's own renderer called with the same options;
// rendered in rows (RenderOptions::rows, render_scene_rows) the rows equal those of the whole image.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/image/image_io.h>
#include <softgfx/radiosity/solver.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/render/wireframe.h>
#include <softgfx/scene/scene.h>
#include <softgfx/trace/ray_tracer.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

enum class RenderMethod { Raster, Raytrace, Radiosity, Wireframe };
inline constexpr EnumName<RenderMethod> kRenderMethodNames[] = {{RenderMethod::Raster, "raster"},
                                                                 {RenderMethod::Raytrace, "raytrace"},
                                                                 {RenderMethod::Radiosity, "radiosity"},
                                                                 {RenderMethod::Wireframe, "wireframe"}};

// Which renderer shows a radiosity solution (radiosity/display.h): the raster pipeline (Gouraud
// over the patch mesh) or the ray tracer (primary rays take the patch mesh's interpolated vertex
// radiance, unlit; materials with reflect / transmit add their mirror and refracted rays).
enum class RadiosityDisplay { Raster, Raytrace };
inline constexpr EnumName<RadiosityDisplay> kRadiosityDisplayNames[] = {{RadiosityDisplay::Raster, "raster"},
                                                                         {RadiosityDisplay::Raytrace, "raytrace"}};

// Radiosity as a render method: the solution and how it is shown.
struct RadiosityRenderOptions {
  radiosity::RadiosityOptions solve;
  double exposure = 0;  // displayed colour = exposure × B; 0 = automatic (radiosity/display.h)
  // raster: with RenderOptions::raster (below); raytrace: with RenderOptions::raytrace (its
  // samples, max_depth, cull, bvh; shadows and area samples have nothing to do: no lights).
  RadiosityDisplay display = RadiosityDisplay::Raster;
};

struct RenderOptions {
  RenderMethod method = RenderMethod::Raster;
  int width = 0, height = 0;  // 0 = the scene's
  int threads = 0;            // 0 = all hardware threads (every method)
  int repeat = 1;             // frames rendered after one preparation; render_ms holds each
  bool keep_depth = false;    // raster, raytrace and radiosity: the view depth z_v per pixel
  // Only these rows: rendered alone by the methods that render rows (render_method_supports_rows),
  // cut out of the whole image by the others.
  RowRange rows;
  // Each method's own options.  The fields above override theirs (size, threads, keep_depth,
  // rows).  Radiosity is displayed by the raster pipeline with `raster`, except that the display
  // is always the z-buffer with Gouraud shading, no shadows and no depth_in / color_in; or, with
  // radiosity.display = Raytrace, by the ray tracer with `raytrace`.
  RasterOptions raster;
  RayTraceOptions raytrace;
  RadiosityRenderOptions radiosity;
  WireframeOptions wireframe;
};

// What the radiosity method computed (radiosity/solver.h's RadiosityResult, without the patches).
struct RadiosityFigures {
  std::size_t patches = 0;
  double patch_size = 0;
  radiosity::Solver solver = radiosity::Solver::Full;
  int iterations = 0;
  bool converged = false;
  int hemicube_resolution = 0;
  double exposure = 0;  // the one used (the automatic one when 0 was asked)
  double form_factor_ms = 0, solve_ms = 0;
  std::vector<radiosity::RadiosityIteration> log;  // with solve.keep_log: the solution's iterations
};

struct RenderResult {
  RenderMethod method = RenderMethod::Raster;
  Image color;               // linear RGBA; with rows, only those rows
  std::vector<float> depth;  // keep_depth: z_v per pixel of `color`, row 0 at the top, +inf where empty
  int first_row = 0;         // the image row of color's row 0
  int image_width = 0, image_height = 0;  // of the whole image
  std::size_t triangles = 0;
  double build_ms = 0;            // preparation (radiosity: with the solution)
  std::vector<double> render_ms;  // one per repetition
  double median_render_ms = 0;
  // The statistics of the method that ran: raster (also radiosity's display), raytrace, radiosity.
  RasterStats raster;
  Visibility visibility = Visibility::ZBuffer;  // the raster method's (radiosity's display: the z-buffer)
  RayTraceStats raytrace;
  std::optional<RadiosityFigures> radiosity;
};

// Called with the units just done: one per frame, pixels for the ray tracer (render_progress_units
// in all); from worker threads for the ray tracer, so it must be thread-safe.
using RenderProgress = std::function<void(std::size_t units)>;
std::size_t render_progress_units(const Scene& scene, const RenderOptions& options);

// The raster renderer's options of `options`: options.raster with the shared fields applied (what
// render_scene gives the raster method).
RasterOptions render_raster_options(const RenderOptions& options);

// Validates the options (validate_render_options), prepares and renders.  Errors are softgfx::Error;
// those about one option name its field (Error::field, e.g. "max_depth").
RenderResult render_scene(const Scene& scene, const RenderOptions& options, const RenderProgress& progress = {});

// Rendering an image a few rows at a time, for huge images in bounded memory: prepared once (the
// build), then any rows on request.  Methods that render rows (render_method_supports_rows:
// raster, raytrace) hold one band at a time; the others render the whole image at construction and hand
// out its rows.  options.repeat is not used (one frame); options.rows bounds nothing here.
bool render_method_supports_rows(RenderMethod method);
class SceneRowRenderer {
 public:
  SceneRowRenderer(const Scene& scene, const RenderOptions& options, const RenderProgress& progress = {});
  ~SceneRowRenderer();
  SceneRowRenderer(SceneRowRenderer&&) noexcept;
  SceneRowRenderer& operator=(SceneRowRenderer&&) noexcept;
  int width() const;
  int height() const;
  // The rows [begin, end) of the image (end 0: the bottom); its render time adds to result()'s.
  Image render(RowRange rows);
  // The same rows and, with options.keep_depth, their view depths z_v into `depth` (else emptied).
  Image render(RowRange rows, std::vector<float>& depth);
  // Timings (render_ms: one entry, the rows rendered so far), triangles and statistics; no image.
  const RenderResult& result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole image in bands of `band_rows` rows, each band handed to `sink` in order, top first
// (first_row: the image row of the band's row 0).  The result: SceneRowRenderer::result().
using RenderRowSink = std::function<void(int first_row, const Image& band)>;
RenderResult render_scene_rows(const Scene& scene, const RenderOptions& options, int band_rows, const RenderRowSink& sink,
                               const RenderProgress& progress = {});

// The image of `renderer` written to a PNG or PPM (not PFM: its floats are not 8-bit codes) band
// by band through write_image_rgba8, holding one band of `band_rows` rows: the same bytes as
// write_image of the whole image with the same options.
void write_rendered_rows(SceneRowRenderer& renderer, const std::string& path, const WriteOptions& options,
                         int band_rows);

// The camera of a wireframe of `scene` (its world mesh `world`): the scene's own camera for the
// perspective projection (or an empty mesh), else the camera that frames the mesh for `kind`.
Camera scene_wireframe_camera(const Scene& scene, const Mesh& world, ProjectionKind kind, int width, int height);

// ---- The options' one table ----------------------------------------------------------------

using RenderMethodSet = unsigned;
constexpr RenderMethodSet render_methods(RenderMethod m) { return 1u << static_cast<unsigned>(m); }
template <typename... M>
constexpr RenderMethodSet render_methods(RenderMethod m, M... more) {
  return render_methods(m) | render_methods(more...);
}
inline constexpr RenderMethodSet kAllRenderMethods = 0xfu;

enum class OptionType { Integer, Number, Choice, Flag, File };

// One option: its field (as named in the options structs), the methods that use it, its range
// or choices, its default (as text, the way a front end accepts it) and one line of help.
struct OptionDescriptor {
  std::string_view field = {};
  RenderMethodSet methods = kAllRenderMethods;
  OptionType type = OptionType::Integer;
  double min = 0, max = 0;        // Integer, Number: the accepted values
  std::string_view choices = {};  // Choice: the values, ", "-separated
  std::string_view default_value = {};  // "5", "phong", "auto" (= 0, automatic), "" (none)
  std::string_view default_note = {};   // what the default means, if it needs saying ("the scene's")
  // One line; "raytrace: " etc. names the methods.  Other options are named by field between
  // backquotes (`depth_in`): a front end puts its own name for them there (render_option_help).
  std::string_view help = {};
  // Applies only when the option `when_field` has the value `when_value` (crease angle: hybrid).
  std::string_view when_field = {}, when_value = {};
  // Also these methods, when `when_field` has the value `when_value` (the ray tracer's samples:
  // radiosity with display raytrace).  With none, the condition restricts `methods` instead.
  RenderMethodSet also_methods = 0;
  bool show_range = false;        // the help states the range
  bool zero_is_automatic = false; // the library also takes 0 (automatic / the scene's)
};

std::span<const OptionDescriptor> render_option_descriptors();
// The descriptor of a field; a missing field is a programming error (std::out_of_range).
const OptionDescriptor& render_option(std::string_view field);
// The help line of `d` with each `field` in it replaced by name_of(field) (a CLI's flags, a
// binding's keyword arguments); a backquote without its pair is left as it is.
std::string render_option_help(const OptionDescriptor& d, const std::function<std::string(std::string_view)>& name_of);
// "raster", "raster and raytrace", ...: the methods of a set, in enum order.
std::string render_method_list(RenderMethodSet methods);

// A typed value checked against its descriptor: fail_field(field, "'<text>' is not a whole number
// from <min> to <max>") (Integer) or "... is not a number from ..." (Number); for a Choice,
// "'<text>' is not one of <choices>".  "auto" reads as 0 where the default is "auto".
int parse_option_integer(const OptionDescriptor& d, std::string_view text);
double parse_option_number(const OptionDescriptor& d, std::string_view text);
std::string_view parse_option_choice(const OptionDescriptor& d, std::string_view text);

// Every numeric option of the chosen method against its range: fail_field(field, "'<value>' is not a
// ... from ..."); the ambient term only with the progressive solver (fail_field("ambient", ...)).
void validate_render_options(const RenderOptions& options);

}  // namespace softgfx
