// The render options' one table (render_scene.h): every option's methods, range, default and help
// text, from which the library validates and a front end binds, documents and warns.
// Invariant: each default here is the default of its field in the options structs (a test checks).
#include <softgfx/pipeline/render_scene.h>

#include <stdexcept>
#include <string>

#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx {
namespace {

using M = RenderMethod;
using T = OptionType;
constexpr RenderMethodSet kRaster = render_methods(M::Raster);
constexpr RenderMethodSet kRaytrace = render_methods(M::Raytrace);
constexpr RenderMethodSet kRadiosity = render_methods(M::Radiosity);
constexpr RenderMethodSet kWireframe = render_methods(M::Wireframe);
constexpr RenderMethodSet kRasterRaytrace = render_methods(M::Raster, M::Raytrace);

// In the order a front end reports options that do not apply (the CLI's warnings).
constexpr OptionDescriptor kOptions[] = {
    {.field = "method", .type = T::Choice, .choices = "raster, raytrace, radiosity, wireframe", .default_value = "raster",
     .help = "raster, raytrace, radiosity or wireframe"},
    {.field = "width", .min = 1, .max = Image::kMaxSide, .default_note = "the scene's", .help = "Image width in pixels",
     .zero_is_automatic = true},
    {.field = "height", .min = 1, .max = Image::kMaxSide, .default_note = "the scene's", .help = "Image height in pixels",
     .zero_is_automatic = true},
    {.field = "threads", .min = 0, .max = 1024, .default_value = "0", .help = "Worker threads, 0 = all cores"},
    {.field = "repeat", .min = 1, .max = 10000, .default_value = "1",
     .help = "Render N times after preparing the scene; time_ms.render is the median"},
    {.field = "visibility", .methods = kRaster, .type = T::Choice,
     .choices = "zbuffer, abuffer, painter, bsp, scanline, warnock, weiler-atherton", .default_value = "zbuffer",
     .help = "raster: zbuffer, abuffer, painter, bsp, scanline, warnock or weiler-atherton"},
    {.field = "shading", .methods = kRaster, .type = T::Choice, .choices = "flat, gouraud, phong, hybrid",
     .default_value = "phong", .help = "raster: flat, gouraud, phong or hybrid"},
    {.field = "depth_in", .methods = kRaster, .type = T::File,
     .help = "raster: draw into the view depths of an earlier `keep_depth` (.pfm); the image takes its size"},
    {.field = "color_in", .methods = kRaster, .type = T::File,
     .help = "raster: draw into this image instead of the background (with `depth_in`: the image that depth belongs "
             "to)"},
    {.field = "depth_test", .methods = kRaster, .type = T::Choice,
     .choices = "less, lequal, greater, gequal, equal, notequal, always, never", .default_value = "less",
     .help = "raster: less, lequal, greater, gequal, equal, notequal, always or never"},
    {.field = "band_height", .methods = kRaster, .min = 0, .max = Image::kMaxSide, .default_value = "0",
     .help = "raster: render in horizontal bands of N rows (less memory), 0 = whole image"},
    {.field = "shadow_resolution", .methods = kRaster, .min = 16, .max = 16384, .default_value = "2048",
     .help = "raster: texels per side of each shadow map", .show_range = true},
    {.field = "shadow_bias", .methods = kRaster, .type = T::Number, .min = 0, .max = 1000, .default_value = "1.5",
     .help = "raster: shadow-map bias against acne, in texels"},
    {.field = "hybrid_crease_deg", .methods = kRaster, .type = T::Number, .min = 0, .max = 180, .default_value = "5",
     .help = "raster, `shading` hybrid: degrees between vertex and face normals above which a triangle gets Phong",
     .when_field = "shading", .when_value = "hybrid"},
    {.field = "cull", .methods = kRasterRaytrace, .type = T::Choice, .choices = "auto, on, off", .default_value = "auto",
     .help = "Back-face culling: auto (closed objects), on or off"},
    // The ray tracer's own options serve radiosity's ray-traced display too.
    {.field = "max_depth", .methods = kRaytrace, .min = 0, .max = 64, .default_value = "5",
     .help = "raytrace: recursion depth, 0 = direct light only", .when_field = "display", .when_value = "raytrace",
     .also_methods = kRadiosity},
    {.field = "samples", .methods = kRaytrace, .min = 1, .max = 4096, .default_value = "1",
     .help = "raytrace: samples per pixel", .when_field = "display", .when_value = "raytrace",
     .also_methods = kRadiosity},
    {.field = "shadows", .methods = kRasterRaytrace, .type = T::Choice, .choices = "on, off", .default_value = "on",
     .help = "on or off"},
    {.field = "projection", .methods = kWireframe, .type = T::Choice,
     .choices = "perspective, parallel, front, top, side, isometric, cavalier, cabinet", .default_value = "perspective",
     .help = "wireframe: perspective, parallel, front, top, side, isometric, cavalier or cabinet"},
    {.field = "hidden_lines", .methods = kWireframe, .type = T::Choice, .choices = "show, remove", .default_value = "show",
     .help = "wireframe: show, or remove the parts of edges that surfaces hide (PNG and SVG)"},
    {.field = "patch_size", .methods = kRadiosity, .type = T::Number, .min = 1e-6, .max = 1e6, .default_value = "auto",
     .default_note = "the scene's longest side / 24", .help = "radiosity: longest patch edge in scene units",
     .zero_is_automatic = true},
    {.field = "solver", .methods = kRadiosity, .type = T::Choice, .choices = "full, progressive", .default_value = "full",
     .help = "radiosity: full (Gauss-Seidel) or progressive (shooting)"},
    {.field = "iterations", .methods = kRadiosity, .min = 0, .max = 1000000, .default_value = "0",
     .help = "radiosity: most Gauss-Seidel sweeps or shooting steps, 0 = until converged"},
    {.field = "hemicube_resolution", .methods = kRadiosity, .min = 2, .max = 1024, .default_value = "128",
     .help = "radiosity: cells per side of the hemicube's top face"},
    {.field = "exposure", .methods = kRadiosity, .type = T::Number, .min = 1e-300, .max = 1e300, .default_value = "auto",
     .default_note = "the 95th percentile of the lit surfaces at 1", .help = "radiosity: displayed colour = exposure x B",
     .zero_is_automatic = true},
    {.field = "display", .methods = kRadiosity, .type = T::Choice, .choices = "raster, raytrace", .default_value = "raster",
     .help = "radiosity: show the solution by raster (Gouraud) or raytrace (unlit, with mirror and refracted rays)"},
    {.field = "spectral", .methods = kRasterRaytrace | kRadiosity, .min = 1, .max = 4096,
     .help = "Render spectrally with N wavelength samples stratified over 380-780 nm (default: RGB)"},
    {.field = "ambient", .methods = kRadiosity, .type = T::Flag,
     .help = "radiosity, progressive: add the ambient term of the unshot light"},
};

std::string range_detail(const OptionDescriptor& d, const std::string& text) {
  std::string detail = "'";
  detail.append(text);
  if (d.type == T::Integer)
    return detail.append("' is not a whole number from ")
        .append(std::to_string(static_cast<long long>(d.min)))
        .append(" to ")
        .append(std::to_string(static_cast<long long>(d.max)));
  return detail.append("' is not a number from ").append(format_number(d.min)).append(" to ").append(format_number(d.max));
}

bool automatic_text(const OptionDescriptor& d, std::string_view text) { return d.default_value == "auto" && text == "auto"; }

void check_value(std::string_view field, double v) {
  const OptionDescriptor& d = render_option(field);
  if (d.zero_is_automatic && v == 0) return;
  if (!(v >= d.min && v <= d.max)) fail_field(std::string(field), range_detail(d, format_number(v)));
}

}  // namespace

std::span<const OptionDescriptor> render_option_descriptors() { return kOptions; }

std::string render_option_help(const OptionDescriptor& d, const std::function<std::string(std::string_view)>& name_of) {
  std::string out;
  std::string_view rest = d.help;
  for (std::size_t open; (open = rest.find('`')) != std::string_view::npos;) {
    const std::size_t close = rest.find('`', open + 1);
    if (close == std::string_view::npos) break;
    out.append(rest.substr(0, open)).append(name_of(rest.substr(open + 1, close - open - 1)));
    rest = rest.substr(close + 1);
  }
  return out.append(rest);
}

const OptionDescriptor& render_option(std::string_view field) {
  for (const OptionDescriptor& d : kOptions)
    if (d.field == field) return d;
  throw std::out_of_range("no render option '" + std::string(field) + "'");
}

std::string render_method_list(RenderMethodSet methods) {
  std::string out;
  std::size_t listed = 0, count = 0;
  for (const EnumName<RenderMethod>& row : kRenderMethodNames)
    if (methods & render_methods(row.value)) ++count;
  for (const EnumName<RenderMethod>& row : kRenderMethodNames) {
    if (!(methods & render_methods(row.value))) continue;
    if (listed > 0) out += listed + 1 == count ? " and " : ", ";
    out += row.name;
    ++listed;
  }
  return out;
}

int parse_option_integer(const OptionDescriptor& d, std::string_view text) {
  if (automatic_text(d, text)) return 0;
  const std::optional<long long> v = parse_integer(std::string(text));
  if (!v || *v < static_cast<long long>(d.min) || *v > static_cast<long long>(d.max))
    fail_field(std::string(d.field), range_detail(d, std::string(text)));
  return static_cast<int>(*v);
}

double parse_option_number(const OptionDescriptor& d, std::string_view text) {
  if (automatic_text(d, text)) return 0;
  const std::optional<double> v = parse_double(std::string(text));
  if (!v || !(*v >= d.min && *v <= d.max)) fail_field(std::string(d.field), range_detail(d, std::string(text)));
  return *v;
}

std::string_view parse_option_choice(const OptionDescriptor& d, std::string_view text) {
  std::string_view rest = d.choices;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(", ");
    const std::string_view choice = rest.substr(0, comma);
    if (choice == text) return choice;
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 2);
  }
  std::string detail = "'";  // appended piecewise: GCC 12's -Wrestrict misfires on "'" + std::string
  detail.append(text).append("' is not one of ").append(d.choices);
  fail_field(std::string(d.field), detail);
}

void validate_render_options(const RenderOptions& o) {
  const RenderMethodSet method = render_methods(o.method);
  auto check = [&](std::string_view field, double v) {
    if (render_option(field).methods & method) check_value(field, v);
  };
  check("width", o.width);
  check("height", o.height);
  check("threads", o.threads);
  check("repeat", o.repeat);
  // Radiosity's display is the raster pipeline with options.raster.
  const RenderMethodSet raster_used = render_methods(RenderMethod::Raster, RenderMethod::Radiosity);
  if (method & raster_used) {
    check_value("band_height", o.raster.band_height);
    check_value("shadow_resolution", o.raster.shadow_resolution);
    check_value("shadow_bias", o.raster.shadow_bias);
    check_value("hybrid_crease_deg", o.raster.hybrid_crease_deg);
  }
  const bool traced = o.method == RenderMethod::Raytrace ||
                      (o.method == RenderMethod::Radiosity && o.radiosity.display == RadiosityDisplay::Raytrace);
  if (traced) {
    check_value("max_depth", o.raytrace.max_depth);
    check_value("samples", o.raytrace.samples);
  }
  check("patch_size", o.radiosity.solve.patches.patch_size);
  check("iterations", o.radiosity.solve.iterations);
  check("hemicube_resolution", o.radiosity.solve.hemicube_resolution);
  check("exposure", o.radiosity.exposure);
  if (o.method == RenderMethod::Radiosity && o.radiosity.solve.ambient &&
      o.radiosity.solve.solver != radiosity::Solver::Progressive)
    fail_field("ambient", "the ambient term belongs to the progressive solver");
}

}  // namespace softgfx
