// softgfx surface bezier --size M,N --points "P00 P01 ..." (--at U,V | --samples N): a point (or an
// N × N grid of points) of the tensor-product Bezier patch of degree M in u and N in v, control
// points row-major P[i·(N+1) + j], i along u; --png FILE draws the patch (geometry/curve_picture.h;
// --svg FILE or --png FILE.svg as SVG).
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "cmd/cli.h"
#include "cmd/image_files.h"
#include "cmd/output_files.h"
#include "cmd/points_arg.h"

#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/curve_picture.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

constexpr double kMaxWork = 4e8;

// --samples N gives N × N points: N² at most kMaxSamples.
constexpr int kMaxGridSide = 1000;

struct SurfaceOptions {
  std::string size, points, at, samples, png;
  std::string svg;  // --svg: the picture as SVG (also --png FILE.svg)
  bool normal = false;
  bool json = false;
};

int parse_degree(double v, const char* which) {
  if (!(v >= 0) || v != std::floor(v) || v > 100000)
    fail(std::string("--size: the degree ") + which + " must be a whole number from 0 to 100000, got " + format_number(v));
  return static_cast<int>(v);
}

void run_bezier_surface(Io& io, const SurfaceOptions& o) {
  const auto mn = parse_number_tuple(o.size, 2, "--size");
  const int m = parse_degree(mn[0], "M"), n = parse_degree(mn[1], "N");
  const double count = (m + 1.0) * (n + 1.0);
  if (count * (m + n + 2.0) > kMaxWork) fail("--size: a patch of degree " + format_number(m) + "," + format_number(n) + " is too large");
  auto pts = parse_points_arg(o.points, 3, "--points");
  if (static_cast<double>(pts.size()) != count)
    fail("--points: degree " + std::to_string(m) + "," + std::to_string(n) + " needs (M+1)(N+1) = " + format_number(count) +
         " control points, got " + std::to_string(pts.size()));
  const bool has_at = !o.at.empty(), has_samples = !o.samples.empty();
  if (has_at == has_samples) fail("surface bezier: give exactly one of --at U,V or --samples N");
  // The parameters: (U, V), or the grid u_i = i/(N−1), v_j = j/(N−1) in the control points' order,
  // point i·N + j at (u_i, v_j).
  std::vector<std::pair<double, double>> params;
  if (has_at) {
    const auto uv = parse_number_tuple(o.at, 2, "--at");
    for (double t : uv)
      if (!(t >= 0 && t <= 1)) fail("--at: " + format_number(t) + " is outside [0, 1]");
    params.push_back({uv[0], uv[1]});
  } else {
    const long long side = parse_integer_or_fail(o.samples, "--samples");
    if (side < 1 || side > kMaxGridSide)
      fail("--samples: " + std::to_string(side) + " is outside 1.." + std::to_string(kMaxGridSide) + " (an N x N grid)");
    if (static_cast<double>(side) * side * count * (m + n + 2.0) > kMaxWork)
      fail("--samples: " + std::to_string(side) + " x " + std::to_string(side) + " points of a patch of degree " +
           std::to_string(m) + "," + std::to_string(n) + " are too much work for one request");
    const int k = static_cast<int>(side);
    auto at = [k](int i) { return k == 1 ? 0.0 : static_cast<double>(i) / (k - 1); };
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) params.push_back({at(i), at(j)});
  }
  const bool picture = !o.png.empty() || !o.svg.empty();
  if (picture) {
    check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
    if (2.0 * kPatchPictureLines * kPatchPictureSamples * count * (m + n + 2.0) > kMaxWork)
      fail(std::string(o.png.empty() ? "--svg" : "--png") + ": a patch of degree " + std::to_string(m) + "," + std::to_string(n) + " is too large to draw");
  }
  const BezierPatch patch(m, n, std::move(pts));
  std::vector<Vec3> points, normals;
  for (const auto& [u, v] : params) {
    points.push_back(patch.evaluate(u, v));
    if (o.normal) normals.push_back(patch.normal(u, v));
  }
  if (picture) {
    // The raster form to --png, the display list to --svg (or to --png FILE.svg).
    Diagram d = bezier_patch_diagram(patch, has_at ? std::optional(params[0]) : std::nullopt);
    write_picture(&d.canvas(), &d.picture(), o.png, o.svg);
  }
  if (o.json) {
    nlohmann::json j{{"points", points_json(points, 3)}};
    if (o.normal) j["normals"] = points_json(normals, 3);
    if (!o.png.empty()) j["png"] = o.png;
    if (!o.svg.empty()) j["svg"] = o.svg;
    print_json(io, j);
    return;
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    print_points_text(io.out, {points[k]}, 3);
    if (o.normal) {
      io.out << "normal ";
      print_points_text(io.out, {normals[k]}, 3);
    }
  }
}

}  // namespace

Action register_surface(CLI::App& app) {
  auto o = std::make_shared<SurfaceOptions>();
  CLI::App* surface = app.add_subcommand("surface", "Evaluate a surface patch");
  surface->require_subcommand(1);
  CLI::App* bez = surface->add_subcommand("bezier", "Tensor-product Bezier patch of degree M in u and N in v");
  bez->add_option("--size", o->size, "Degrees \"M,N\"")->required();
  bez->add_option("--points", o->points, "(M+1)(N+1) points \"x,y,z ...\", row-major P[i*(N+1)+j], i along u")->required();
  bez->add_option("--at", o->at, "Parameters \"U,V\" in [0,1]");
  bez->add_option("--samples", o->samples, "N x N points at u_i = i/(N-1), v_j = j/(N-1), point i*N + j at (u_i, v_j)");
  bez->add_option("--png", o->png, "Also draw the patch (iso-parameter lines, isometric view) and its control net to a PNG");
  bez->add_option("--svg", o->svg, "Also write the picture as SVG to this file (as does --png FILE.svg)");
  bez->add_flag("--normal", o->normal, "Also give the unit normal (P_u x P_v)");
  add_json_flag(*bez, o->json);
  return [o, bez](Io& io) {
    if (bez->parsed()) run_bezier_surface(io, *o);
  };
}

}  // namespace softgfx::cli
