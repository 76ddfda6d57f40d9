// softgfx render2d FILE.svg -o OUT.png [--width W --height H]: draws an SVG drawing with the 2D
// raster algorithms (aliased), as the library's render_svg does.
#include "cmd/cli.h"
#include "cmd/output_files.h"

#include <chrono>
#include <ostream>

#include "cmd/image_files.h"
#include <softgfx/raster2d/svg.h>
#include <softgfx/raster2d/svg_color.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

struct Render2dOptions {
  std::string input, output, width, height, background = "none";
  bool json = false;
};

int size_arg(const std::string& text, const char* what) {
  if (text.empty()) return 0;
  const long long v = parse_integer_or_fail(text, what);
  if (v < 1 || v > Image::kMaxSide) fail(std::string(what) + ": " + text + " is out of range (1..16384)");
  return static_cast<int>(v);
}

void run_render2d(Io& io, const Render2dOptions& o) {
  check_output_files({{"-o", o.output}});
  using clock = std::chrono::steady_clock;
  SvgRenderOptions ro;
  ro.width = size_arg(o.width, "--width");
  ro.height = size_arg(o.height, "--height");
  if (o.background != "none") {
    const auto c = parse_svg_color(o.background);
    if (!c) fail("--background: '" + o.background + "' is not a colour (a name, #rgb, #rrggbb, rgb(r,g,b) or none)");
    ro.background = *c;
  }
  const auto t0 = clock::now();
  const SvgDocument doc = load_svg(o.input);
  const auto t1 = clock::now();
  const Canvas canvas = render_svg(doc, ro);
  const auto t2 = clock::now();
  save_canvas_file(canvas, o.output);
  for (const std::string& w : doc.warnings) io.err << "softgfx: warning: " << w << "\n";
  const double load_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double render_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  if (o.json) {
    print_json(io, {{"output", o.output},
                    {"width", canvas.width()},
                    {"height", canvas.height()},
                    {"elements", doc.elements},
                    {"warnings", doc.warnings.size()},
                    {"time_ms", {{"load", load_ms}, {"render", render_ms}}}});
    return;
  }
  io.out << o.input << ": " << doc.elements << (doc.elements == 1 ? " element" : " elements") << " -> " << o.output << " ("
         << canvas.width() << "x" << canvas.height() << "), load " << format_number(std::round(load_ms * 1000) / 1000)
         << " ms, render " << format_number(std::round(render_ms * 1000) / 1000) << " ms\n";
}

}  // namespace

Action register_render2d(CLI::App& app) {
  auto o = std::make_shared<Render2dOptions>();
  CLI::App* sub = app.add_subcommand("render2d", "Draw an SVG drawing with the 2D raster algorithms (aliased)");
  sub->add_option("FILE", o->input, "The SVG file")->required();
  sub->add_option("-o,--output", o->output, "Output image (PNG)")->required();
  sub->add_option("--width", o->width, "Output width in pixels (default: the drawing's; alone, keeps the aspect ratio)");
  sub->add_option("--height", o->height, "Output height in pixels");
  sub->add_option("--background", o->background, "Background colour, or none for transparent (default)");
  add_json_flag(*sub, o->json);
  sub->footer(
      "Elements: svg g a line polyline polygon rect circle ellipse path (M L H V C S Q T A Z).\n"
      "Attributes: viewBox preserveAspectRatio transform fill stroke stroke-width fill-rule stroke-linecap\n"
      "  stroke-linejoin stroke-miterlimit opacity fill-opacity stroke-opacity color display visibility style.\n"
      "Unsupported elements are skipped with a warning.");
  return [o](Io& io) { run_render2d(io, *o); };
}

}  // namespace softgfx::cli
