// softgfx transform EXPR [--apply POINTS] [--json]: evaluates a transform expression and
// optionally applies it to points (with the homogeneous division).
#include "cmd/cli.h"
#include "cmd/digits_option.h"

#include <cmath>
#include <ostream>

#include <softgfx/math/transform_expr.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/format_digits.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

struct TransformOptions {
  std::string expr;
  std::string apply;
  bool apply_given = false;
  bool json = false;
  DigitsOption digits;  // --digits
};

template <std::size_t N>
nlohmann::json matrix_json(const Mat<N>& m, const DigitsOption& shown) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : m.m) {
    std::vector<double> r;
    for (double v : row) r.push_back(shown(v));
    rows.push_back(nlohmann::json(r));
  }
  return rows;
}

template <std::size_t N>
std::vector<std::vector<double>> apply_all(const Mat<N>& m, const std::vector<std::vector<double>>& pts) {
  std::vector<std::vector<double>> out;
  for (const auto& p : pts) {
    std::array<double, N> h{};
    for (std::size_t i = 0; i + 1 < N; ++i) h[i] = p[i];
    h[N - 1] = 1;
    std::array<double, N> r{};
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t k = 0; k < N; ++k) r[i] += m.m[i][k] * h[k];
    // Homogeneous division; w = 0 means the point went to infinity (e.g. onto a vanishing line).
    if (r[N - 1] == 0)
      fail("--apply: point " + std::to_string(out.size() + 1) + " maps to a point at infinity (w = 0)");
    std::vector<double> q;
    for (std::size_t i = 0; i + 1 < N; ++i) q.push_back(r[i] / r[N - 1]);
    // A product or quotient beyond the doubles (1e200 · 1e200) is an overflow, not a point.
    for (double v : q)
      if (!std::isfinite(v))
        fail("--apply: point " + std::to_string(out.size() + 1) + " overflows: its image is beyond the range of numbers");
    out.push_back(q);
  }
  return out;
}

void run_transform(Io& io, const TransformOptions& o) {
  o.digits.check();
  const DigitsOption& shown = o.digits;
  const TransformExpr e = parse_transform(o.expr);
  // The composed matrix itself may overflow (scale(1e200) scale(1e200)); JSON has no infinity.
  auto check_finite = [](const auto& m) {
    for (const auto& row : m.m)
      for (double v : row)
        if (!std::isfinite(v)) fail("EXPR: the transform overflows: its matrix has an entry beyond the range of numbers");
  };
  if (e.dim == 2)
    check_finite(e.m3);
  else
    check_finite(e.m4);
  std::vector<std::vector<double>> points;
  if (o.apply_given) {
    const auto pts = parse_point_list(o.apply, e.dim, "--apply");
    points = e.dim == 2 ? apply_all(e.m3, pts) : apply_all(e.m4, pts);
  }
  if (o.json) {
    nlohmann::json j;
    j["dim"] = e.dim;
    j["matrix"] = e.dim == 2 ? matrix_json(e.m3, shown) : matrix_json(e.m4, shown);
    if (o.apply_given) {
      nlohmann::json pj = nlohmann::json::array();
      for (const auto& p : points) {
        std::vector<double> q;
        for (double v : p) q.push_back(shown(v));
        pj.push_back(q);
      }
      j["points"] = pj;
    }
    print_json(io, j);
    return;
  }
  io.out << e.dim << "D transform (" << (e.dim == 2 ? "3x3" : "4x4") << ", p' = M p):\n";
  auto print_row = [&](const auto& row) {
    io.out << "  [";
    for (std::size_t k = 0; k < row.size(); ++k) io.out << (k ? ", " : "") << format_number(shown(row[k]));
    io.out << "]\n";
  };
  if (e.dim == 2)
    for (const auto& row : e.m3.m) print_row(row);
  else
    for (const auto& row : e.m4.m) print_row(row);
  if (o.apply_given) {
    io.out << "points:\n";
    for (const auto& p : points) {
      io.out << "  (";
      for (std::size_t k = 0; k < p.size(); ++k) io.out << (k ? ", " : "") << format_number(shown(p[k]));
      io.out << ")\n";
    }
  }
}

}  // namespace

Action register_transform(CLI::App& app) {
  auto o = std::make_shared<TransformOptions>();
  CLI::App* sub = app.add_subcommand("transform", "Evaluate a transform expression such as \"rotate(30,1,1) scale(2,2)\"");
  sub->add_option("EXPR", o->expr, "Product of terms, left to right (\"A B C\" = A·B·C, C applied first)")->required();
  sub->add_option("--apply", o->apply, "Points to transform: \"x,y x,y ...\" or \"x,y,z ...\"")
      ->each([o](const std::string&) { o->apply_given = true; });
  add_digits_option(*sub, o->digits, "rotate(90)'s 6.1e-17 shows as 0");
  add_json_flag(*sub, o->json);
  sub->footer(
      "2D terms: translate(tx,ty) rotate(t) rotate(t,cx,cy) scale(sx,sy) shear_x(a) shear_y(b) reflect_x reflect_y\n"
      "  reflect_origin reflect_line(x0,y0,x1,y1) window_viewport(8 args) window_viewport_uniform(8 args)\n"
      "3D terms: translate(tx,ty,tz) scale(sx,sy,sz) rotate_x(t) rotate_y(t) rotate_z(t) rotate_axis(x1,y1,z1,x2,y2,z2,t)\n"
      "  shear_xy shear_yz shear_xz reflect_xy (rh_to_lh) reflect_yz reflect_xz reflect_plane(x0,y0,z0,nx,ny,nz)\n"
      "  look_at(cx,cy,cz,fx,fy,fz[,twist[,ux,uy,uz]]) perspective(d) perspective_center(xc,yc,zc) view_plane(d)\n"
      "  parallel(a,b,c) cavalier(a) cabinet(a) isometric orthographic_front orthographic_top orthographic_side\n"
      "Angles in degrees, counterclockwise.");
  return [o](Io& io) { run_transform(io, *o); };
}

}  // namespace softgfx::cli
