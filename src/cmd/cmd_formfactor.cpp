// softgfx formfactor --from QUAD --to QUAD [--method analytic|hemicube|raycast] [--point]
// [--resolution N] [--samples S] [--trace]: the form factor from one quad patch to another
// (radiosity/); --trace gives the hemicube's five faces' shares.
#include "cmd/cli.h"

#include <optional>
#include <ostream>

#include "cmd/points_arg.h"
#include "cmd/trace_json.h"

#include <softgfx/radiosity/form_factor.h>
#include <softgfx/radiosity/hemicube.h>
#include <softgfx/radiosity/ray_form_factor.h>
#include <softgfx/util/enum_names.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

struct FormFactorOptions {
  std::string from, to;
  std::string method = "analytic";
  std::string resolution, samples = "16";
  bool point = false;
  bool json = false;
  bool trace = false;
  CLI::Option *o_resolution = nullptr, *o_samples = nullptr;
};

// The three ways of computing a form factor (radiosity/form_factor.h, hemicube.h, ray_form_factor.h).
enum class FormFactorMethod { Analytic, Hemicube, Raycast };
inline constexpr EnumName<FormFactorMethod> kFormFactorMethodNames[] = {
    {FormFactorMethod::Analytic, "analytic"}, {FormFactorMethod::Hemicube, "hemicube"}, {FormFactorMethod::Raycast, "raycast"}};

inline constexpr int kDefaultHemicubeResolution = 256;
inline constexpr int kDefaultRayResolution = 64;
// Work budgets (docs/radiosity.md): the options multiply, so each alone in range can still ask for
// hours (--method raycast --resolution 1024 --samples 64 is 4.3·10⁹ rays).  Beyond them the
// command refuses, naming the budget, instead of running for minutes.
inline constexpr double kRayBudget = 67108864.0;           // 2^26 rays: resolution² · samples²
inline constexpr double kHemicubeCellBudget = 536870912.0; // 2^29 top-face cells: resolution² · samples²

void check_budget(const char* method, int resolution, int samples, bool point, double budget, const char* unit) {
  const double points = point ? 1.0 : static_cast<double>(samples) * samples;
  const double work = static_cast<double>(resolution) * resolution * points;
  if (work > budget)
    fail("--method " + std::string(method) + ": --resolution " + std::to_string(resolution) +
         (point ? std::string() : " at --samples " + std::to_string(samples)) + " is " + format_number(work) + " " +
         unit + ", over the budget of " + format_number(budget) + " (lower --resolution or --samples)");
}

radiosity::Quad parse_quad(const std::string& text, const char* what) {
  const std::vector<Vec3> pts = parse_points_arg(text, 3, what);
  if (pts.size() != 4)
    fail(std::string(what) + ": a quad is four points \"x,y,z x,y,z x,y,z x,y,z\", got " + std::to_string(pts.size()));
  const radiosity::Quad q{pts[0], pts[1], pts[2], pts[3]};
  radiosity::check_quad(q, what);
  return q;
}

int whole_in(const std::string& text, const char* what, int lo, int hi) {
  const long long v = parse_integer_or_fail(text, what);
  if (v < lo || v > hi)
    fail(std::string(what) + ": " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v);
}

void run_formfactor(Io& io, const FormFactorOptions& o) {
  const FormFactorMethod method = parse_enum(kFormFactorMethodNames, o.method, "--method");
  const radiosity::Quad from = parse_quad(o.from, "--from");
  const radiosity::Quad to = parse_quad(o.to, "--to");
  if (o.trace && method != FormFactorMethod::Hemicube)
    fail("--trace: the per-face trace belongs to --method hemicube");
  const bool given_resolution = o.o_resolution->count() > 0;
  const bool given_samples = o.o_samples->count() > 0;
  if (method == FormFactorMethod::Analytic && (given_resolution || given_samples))
    io.err << "softgfx: warning: --resolution and --samples apply to --method hemicube and raycast only; ignored\n";
  if (o.point && given_samples) io.err << "softgfx: warning: --samples does not apply with --point; ignored\n";
  int resolution = 0, samples = 0;
  double f = 0;
  std::optional<TraceTable> trace;
  if (method == FormFactorMethod::Analytic) {
    f = o.point ? radiosity::point_form_factor(from, to) : radiosity::analytic_form_factor(from, to);
  } else if (method == FormFactorMethod::Hemicube) {
    resolution = given_resolution ? whole_in(o.resolution, "--resolution", 2, 2048) : kDefaultHemicubeResolution;
    samples = whole_in(o.samples, "--samples", 1, 64);
    check_budget("hemicube", resolution, samples, o.point, kHemicubeCellBudget, "hemicube cells");
    radiosity::HemicubeFaces faces;
    f = radiosity::hemicube_form_factor(from, to, resolution, samples, o.point, o.trace ? &faces : nullptr);
    if (o.trace) trace = radiosity::hemicube_face_table(faces, resolution, o.point ? 1 : samples * samples, f);
  } else {
    resolution = given_resolution ? whole_in(o.resolution, "--resolution", 1, 1024) : kDefaultRayResolution;
    samples = whole_in(o.samples, "--samples", 1, 64);
    check_budget("raycast", resolution, samples, o.point, kRayBudget, "rays");
    f = radiosity::ray_form_factor(from, to, resolution, samples, o.point);
  }
  const double area_from = radiosity::polygon_area(from), area_to = radiosity::polygon_area(to);
  if (o.json) {
    nlohmann::json j{{"F", f}, {"method", o.method}, {"point", o.point}, {"area_from", area_from}, {"area_to", area_to}};
    if (method != FormFactorMethod::Analytic) {
      j["resolution"] = resolution;
      if (!o.point) j["samples"] = samples;
    }
    if (trace) j["trace"] = trace_rows_json(*trace, [](const TraceColumn&, double v) { return nlohmann::json(v); });
    print_json(io, j);
    return;
  }
  io.out << "F = " << format_number(f) << "  (" << o.method << ", "
         << (o.point ? "from the differential area at the centre of --from" : "area to area");
  if (method == FormFactorMethod::Hemicube) io.out << ", " << resolution << "x" << resolution << " cells";
  if (method == FormFactorMethod::Raycast) io.out << ", " << resolution << "x" << resolution << " rays";
  if (method != FormFactorMethod::Analytic && !o.point) io.out << " at " << samples << "x" << samples << " points";
  io.out << ")\n";
  if (trace)
    io.out << "hemicube faces (covered: cells won by --to, summed over the " << as_integer(*trace->result("points"))
           << (o.point ? " point" : " points") << "; F: their delta form factors, averaged as F is):\n"
           << trace_table_text(*trace) << "  total F = " << format_number(f) << "\n";
}

}  // namespace

Action register_formfactor(CLI::App& app) {
  auto o = std::make_shared<FormFactorOptions>();
  CLI::App* sub = app.add_subcommand("formfactor", "Form factor from one quad patch to another (radiosity)");
  sub->add_option("--from", o->from, "Source quad \"x,y,z x,y,z x,y,z x,y,z\", counterclockwise seen from its front")
      ->required();
  sub->add_option("--to", o->to, "Receiving quad, same form")->required();
  sub->add_option("--method", o->method,
                  enum_choices(kFormFactorMethodNames) + " [" +
                      std::string(enum_name(kFormFactorMethodNames, FormFactorMethod::Analytic)) + "]");
  sub->add_flag("--point", o->point, "From the differential area at the centre of --from instead of area to area");
  o->o_resolution = sub->add_option("--resolution", o->resolution,
                                    "hemicube: N x N cells on the top face [256]; raycast: N x N rays per point [64]");
  o->o_samples = sub->add_option("--samples", o->samples, "hemicube, raycast: S x S points spread over --from [16]");
  sub->add_flag("--trace", o->trace, "hemicube: per face, the cells covered and their delta form factors summed");
  add_json_flag(*sub, o->json);
  sub->footer(
      "Output: F = the fraction of the energy leaving --from that reaches the front of --to\n"
      "(--json: {\"F\": .., \"method\": .., \"point\": .., \"area_from\": .., \"area_to\": ..}).");
  return [o](Io& io) { run_formfactor(io, *o); };
}

}  // namespace softgfx::cli
