// softgfx spectrum SPEC [--json]: the CIE 1931 colorimetry of a spectral power distribution
// (XYZ with Y = 1, chromaticity x, y, linear sRGB).
#include "cmd/cli.h"

#include <ostream>

#include <softgfx/color/spectrum.h>
#include <softgfx/util/format.h>

namespace softgfx::cli {
namespace {

struct SpectrumOptions {
  std::string spec;
  bool json = false;
};

void run_spectrum(Io& io, const SpectrumOptions& o) {
  const Colorimetry c = colorimetry(parse_spectrum_spec(o.spec, "argument SPEC"));
  if (o.json) {
    nlohmann::json j;
    j["xyz"] = {c.xyz.x, c.xyz.y, c.xyz.z};
    j["xy"] = {c.cx, c.cy};
    j["rgb"] = {c.rgb.r, c.rgb.g, c.rgb.b};
    print_json(io, j);
    return;
  }
  io.out << "XYZ " << format_number(c.xyz.x) << " " << format_number(c.xyz.y) << " " << format_number(c.xyz.z) << "\n"
         << "xy " << format_number(c.cx) << " " << format_number(c.cy) << "\n"
         << "rgb " << format_number(c.rgb.r) << " " << format_number(c.rgb.g) << " " << format_number(c.rgb.b)
         << "\n";
}

}  // namespace

Action register_spectrum(CLI::App& app) {
  auto o = std::make_shared<SpectrumOptions>();
  CLI::App* sub = app.add_subcommand("spectrum", "CIE 1931 colorimetry of a spectrum: XYZ (Y = 1), xy, linear sRGB");
  sub->add_option("SPEC", o->spec, "blackbody:T, illuminant:D65|A|E, mono:NM or table:\"NM:V NM:V ...\"")->required();
  add_json_flag(*sub, o->json);
  sub->footer(
      "The 2° observer's tables (360..830 nm every 5 nm), integrated by the trapezoid rule after linear\n"
      "  interpolation of SPEC; rgb is linear sRGB (IEC 61966-2-1, D65 white), not clamped.\n"
      "Output: three lines 'XYZ X Y Z', 'xy x y', 'rgb r g b', or with --json {\"xyz\": [..], \"xy\": [..], \"rgb\": [..]}.");
  return [o](Io& io) { run_spectrum(io, *o); };
}

}  // namespace softgfx::cli
