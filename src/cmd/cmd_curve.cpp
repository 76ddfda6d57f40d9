// softgfx curve bezier|bspline|hermite|lagrange: evaluates a curve of the notes at one parameter
// (--at T) or at N evenly spaced ones (--samples N, T = i/(N − 1)); lagrange gives y at --at X or
// the points (x, y(x)) at N abscissae spread over the nodes.  --trace prints the construction at
// --at (de Casteljau's, de Boor's levels: geometry/curve_trace.h), --png FILE draws the curve
// (geometry/curve_picture.h; --svg FILE or --png FILE.svg as SVG), --digits N rounds what is shown.
// bspline --joints adds the continuity at each interior knot (geometry/bspline_joints.h).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "cmd/cli.h"
#include "cmd/digits_option.h"
#include "cmd/image_files.h"
#include "cmd/output_files.h"
#include "cmd/points_arg.h"
#include "cmd/trace_json.h"

#include <softgfx/geometry/bezier.h>
#include <softgfx/geometry/bspline.h>
#include <softgfx/geometry/bspline_joints.h>
#include <softgfx/geometry/curve_picture.h>
#include <softgfx/geometry/curve_trace.h>
#include <softgfx/geometry/hermite.h>
#include <softgfx/geometry/lagrange.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

// Evaluations cost about (degree + 1)² steps each; beyond this many in all the request is refused
// (a couple of seconds of work), so no input can make the command hang.
constexpr double kMaxWork = 4e8;
// A construction trace prints one row per point of de Casteljau's triangle (or de Boor's); beyond
// this many rows it is refused rather than printed.
constexpr double kMaxTraceRows = 1e5;

struct CurveOptions {
  std::string points, tangents, knots, at, samples, degree, png;
  std::string svg;  // --svg: the picture as SVG (also --png FILE.svg)
  bool json = false, trace = false;
  bool joints = false;  // bspline --joints
  DigitsOption digits;

  bool picture() const { return !png.empty() || !svg.empty(); }
};

// The picture's raster form to --png, its display list to --svg (or to --png FILE.svg).
void write_curve_picture(const CurveOptions& o, Diagram d) {
  write_picture(&d.canvas(), &d.picture(), o.png, o.svg);
}

// The picture's files in the JSON summary, as draw gives them.
void picture_json(const CurveOptions& o, nlohmann::json& j) {
  if (!o.png.empty()) j["png"] = o.png;
  if (!o.svg.empty()) j["svg"] = o.svg;
}

// The points as shown (--digits).
std::vector<Vec3> shown_points(const std::vector<Vec3>& pts, const DigitsOption& shown) {
  if (shown.digits < 0) return pts;
  std::vector<Vec3> out;
  out.reserve(pts.size());
  for (const Vec3& p : pts) out.push_back({shown(p.x), shown(p.y), shown(p.z)});
  return out;
}

// A construction trace and the line that introduces it in the text output.
struct CurveTrace {
  TraceTable table;
  std::string heading;
};

struct Sampling {
  bool single = true;
  double t = 0;   // --at
  int count = 1;  // --samples
};

Sampling sampling(const CurveOptions& o, const std::string& name) {
  const bool has_at = !o.at.empty(), has_samples = !o.samples.empty();
  if (has_at == has_samples) fail("curve " + name + ": give exactly one of --at T or --samples N");
  Sampling s;
  if (has_at) s.t = parse_unit_parameter(o.at, "--at");
  else {
    s.single = false;
    s.count = parse_samples(o.samples, "--samples");
  }
  return s;
}

void check_work(double per_point, const Sampling& s, const std::string& name) {
  if (per_point * (s.single ? 1 : s.count) > kMaxWork)
    fail("curve " + name + ": too much work for one request (" + format_number(per_point) +
         " steps per point); use fewer control points or samples");
}

template <typename Eval>
std::vector<Vec3> evaluate_all(const Sampling& s, Eval eval) {
  if (s.single) return {eval(s.t)};
  std::vector<Vec3> out(static_cast<std::size_t>(s.count));
  for (int i = 0; i < s.count; ++i)
    out[static_cast<std::size_t>(i)] = eval(s.count == 1 ? 0.0 : static_cast<double>(i) / (s.count - 1));
  return out;
}

// --png / --svg and the work its picture takes (kCurvePictureSamples evaluations).
void check_picture(const CurveOptions& o, double per_point, const std::string& name, double extra_points = 0) {
  if (!o.picture()) return;
  check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
  if (per_point * (kCurvePictureSamples + extra_points) > kMaxWork)
    fail(std::string(o.png.empty() ? "--svg" : "--png") + ": drawing this curve " + name + " is too much work for one request (" + format_number(per_point) +
         " steps per point); use fewer control points");
}

// --trace needs the one parameter of --at, and a table of bounded size.
void check_trace(const CurveOptions& o, const Sampling& s, double rows) {
  if (!o.trace) return;
  if (!s.single) fail("--trace: the construction is traced at one parameter; give --at T instead of --samples");
  if (rows > kMaxTraceRows)
    fail("--trace: the construction has " + format_number(rows) + " points, more than " + format_number(kMaxTraceRows) +
         " to print; use fewer control points or a lower degree");
}

nlohmann::json value_json(const TraceValue& v) {
  if (const auto* i = std::get_if<long long>(&v)) return *i;
  return as_real(v);
}

// --joints: per interior knot its value, multiplicity, point and the continuity of the two pieces.
nlohmann::json bspline_joints_json(const std::vector<BSplineJoint>& joints, int dim) {
  nlohmann::json a = nlohmann::json::array();
  for (const BSplineJoint& b : joints) {
    const JointContinuity& c = b.continuity;
    a.push_back({{"t", b.t}, {"multiplicity", b.multiplicity}, {"point", points_json({b.point}, dim)[0]},
                 {"continuity", c.highest()}, {"c0", c.c0}, {"g1", c.g1}, {"c1", c.c1}, {"c2", c.c2},
                 {"gap", c.gap}, {"tangent_angle", c.tangent_angle}});
  }
  return a;
}

void print_bspline_joints_text(std::ostream& out, const std::vector<BSplineJoint>& joints) {
  for (const BSplineJoint& b : joints)
    out << "joint at t = " << format_number(b.t) << " (multiplicity " << b.multiplicity << "): " << b.continuity.highest()
        << ", gap " << format_number(b.continuity.gap) << ", tangent angle " << format_number(b.continuity.tangent_angle)
        << " degrees\n";
}

void print_curve(Io& io, const CurveOptions& o, const std::vector<Vec3>& pts, int dim,
                 const std::optional<CurveTrace>& trace = std::nullopt,
                 const std::optional<std::vector<BSplineJoint>>& joints = std::nullopt) {
  if (o.json) {
    nlohmann::json j{{"points", points_json(shown_points(pts, o.digits), dim)}};
    if (joints) j["joints"] = bspline_joints_json(*joints, dim);
    if (trace) {
      j["trace"] = trace_rows_json(trace->table, [](const TraceColumn&, double v) { return nlohmann::json(v); });
      for (const TraceResult& r : trace->table.results) j[r.name] = value_json(r.value);
    }
    picture_json(o, j);
    print_json(io, j);
    return;
  }
  print_points_text(io.out, shown_points(pts, o.digits), dim);
  if (trace) io.out << trace->heading << "\n" << trace_table_text(trace->table);
  if (joints) print_bspline_joints_text(io.out, *joints);
}

void run_bezier(Io& io, const CurveOptions& o) {
  o.digits.check();
  const int dim = point_list_dimension(o.points, "--points");
  const BezierCurve c(parse_points_arg(o.points, dim, "--points"));
  const Sampling s = sampling(o, "bezier");
  const double n1 = c.degree() + 1.0;
  check_work(n1 * n1 / 2, s, "bezier");
  check_trace(o, s, n1 * (n1 + 1) / 2);
  check_picture(o, n1 * n1 / 2, "bezier");
  const std::optional<double> at = s.single ? std::optional<double>(s.t) : std::nullopt;
  if (o.picture()) write_curve_picture(o, bezier_diagram(c, at));
  std::optional<CurveTrace> trace;
  if (o.trace)
    trace = CurveTrace{de_casteljau_table(c.de_casteljau_levels(s.t), s.t, dim == 3),
                       "de Casteljau at t = " + format_number(s.t) + ": P_i^r = (1 - t) P_i^(r-1) + t P_(i+1)^(r-1), P(t) = P_0^" +
                           std::to_string(c.degree())};
  print_curve(io, o, evaluate_all(s, [&](double t) { return c.evaluate(t); }), dim, trace);
}

void run_bspline(Io& io, const CurveOptions& o) {
  o.digits.check();
  const int dim = point_list_dimension(o.points, "--points");
  auto pts = parse_points_arg(o.points, dim, "--points");
  if (o.degree.empty()) fail("curve bspline: --degree K is required");
  const long long k = parse_integer_or_fail(o.degree, "--degree");
  if (k < 0) fail("--degree: must not be negative");
  if (k >= static_cast<long long>(pts.size()))
    fail("--degree: degree " + std::to_string(k) + " needs at least " + std::to_string(k + 1) + " control points, got " +
         std::to_string(pts.size()));
  const int n = static_cast<int>(pts.size()), kk = static_cast<int>(k);
  std::vector<double> knots;
  if (!o.knots.empty()) {
    knots = parse_number_tuple(o.knots, -1, "--knots");
    for (double t : knots)
      if (std::fabs(t) > kMaxCoordinate) fail("--knots: " + format_number(t) + " is beyond the limit of 10^6");
    try {
      validate_knots(knots, n, kk);
    } catch (const Error& e) {
      fail(std::string("--knots: ") + e.what());
    }
  } else {
    knots = clamped_uniform_knots(n, kk);
  }
  const BSplineCurve c(std::move(pts), kk, std::move(knots));
  const Sampling s = sampling(o, "bspline");
  check_work((kk + 1.0) * (kk + 1.0) / 2 + 16, s, "bspline");
  check_trace(o, s, (kk + 1.0) * (kk + 2.0) / 2);
  // The picture: the samples, up to 2 more per span, and the knots C(t_i).
  check_picture(o, (kk + 1.0) * (kk + 1.0) / 2 + 16, "bspline", 3.0 * n + kk + 1);
  const std::optional<double> at = s.single ? std::optional<double>(s.t) : std::nullopt;
  if (o.picture()) write_curve_picture(o, bspline_diagram(c, at));
  std::optional<CurveTrace> trace;
  if (o.trace) {
    const DeBoorTrace tr = c.de_boor_trace(c.parameter(s.t));
    trace = CurveTrace{de_boor_table(tr, kk, dim == 3),
                       "de Boor at T = " + format_number(s.t) + " (t = " + format_number(tr.t) + ", span s = " +
                           std::to_string(tr.span) + ", K = " + std::to_string(kk) +
                           "): d_i^r = (1 - alpha) d_(i-1)^(r-1) + alpha d_i^(r-1), alpha = (t - t_i)/(t_(i+K+1-r) - t_i)"};
  }
  std::optional<std::vector<BSplineJoint>> joints;
  if (o.joints) joints = bspline_joints(c);
  print_curve(io, o, evaluate_all(s, [&](double t) { return c.evaluate_normalized(t); }), dim, trace, joints);
}

void run_hermite(Io& io, const CurveOptions& o) {
  o.digits.check();
  const int dim = point_list_dimension(o.points, "--points");
  const auto p = parse_points_arg(o.points, dim, "--points");
  if (p.size() != 2) fail("--points: hermite takes exactly 2 end points, got " + std::to_string(p.size()));
  if (o.tangents.empty()) fail("curve hermite: --tangents \"tx0,ty0 tx1,ty1\" is required");
  const auto t = parse_points_arg(o.tangents, dim, "--tangents");
  if (t.size() != 2) fail("--tangents: hermite takes exactly 2 tangents, got " + std::to_string(t.size()));
  const HermiteCurve c = make_hermite(p[0], p[1], t[0], t[1]);
  const Sampling s = sampling(o, "hermite");
  check_picture(o, 1, "hermite");
  if (o.picture()) write_curve_picture(o, hermite_diagram(c, s.single ? std::optional<double>(s.t) : std::nullopt));
  print_curve(io, o, evaluate_all(s, [&](double x) { return c.evaluate(x); }), dim);
}

void run_lagrange(Io& io, const CurveOptions& o) {
  o.digits.check();
  const auto p3 = parse_points_arg(o.points, 2, "--points");
  const bool has_at = !o.at.empty(), has_samples = !o.samples.empty();
  if (has_at == has_samples) fail("curve lagrange: give exactly one of --at X (the abscissa) or --samples N");
  const double n = static_cast<double>(p3.size());
  if (n * n > kMaxWork) fail("--points: too many points for one Lagrange polynomial");
  std::vector<Vec2> pts;
  pts.reserve(p3.size());
  for (const Vec3& q : p3) pts.push_back({q.x, q.y});
  const LagrangePolynomial l(std::move(pts));
  auto value = [&](double x) {
    const double y = l(x);
    if (!std::isfinite(y)) fail("curve lagrange: the value at x = " + format_number(x) + " overflows");
    return y;
  };
  if (o.picture()) {
    check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
    if (n * n * kCurvePictureSamples > kMaxWork)
      fail(std::string(o.png.empty() ? "--svg" : "--png") + ": too many points to draw one Lagrange polynomial");
  }
  if (has_samples) {
    // N abscissae evenly spaced over [min x_i, max x_i] (N = 1: the smallest).
    const int count = parse_samples(o.samples, "--samples");
    if (n * n * count > kMaxWork)
      fail("curve lagrange: too much work for one request (" + format_number(n * n) +
           " steps per point); use fewer points or samples");
    double lo = p3[0].x, hi = p3[0].x;
    for (const Vec3& q : p3) lo = std::min(lo, q.x), hi = std::max(hi, q.x);
    std::vector<Vec3> out(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
      const double x = i == count - 1 && count > 1 ? hi : lo + (hi - lo) * (count == 1 ? 0.0 : static_cast<double>(i) / (count - 1));
      out[static_cast<std::size_t>(i)] = {x, value(x), 0};
    }
    if (o.picture()) write_curve_picture(o, lagrange_diagram(l, std::nullopt));
    print_curve(io, o, out, 2);
    return;
  }
  const double x = parse_double_or_fail(o.at, "--at");
  if (std::fabs(x) > kMaxCoordinate) fail("--at: " + format_number(x) + " is beyond the limit of 10^6");
  const double y = value(x);
  if (o.picture()) write_curve_picture(o, lagrange_diagram(l, x));
  if (o.json) {
    nlohmann::json j{{"y", o.digits(y)}};
    picture_json(o, j);
    print_json(io, j);
    return;
  }
  io.out << "y = " << format_number(o.digits(y)) << "\n";
}

CLI::App* add_curve_kind(CLI::App& curve, const std::string& name, const std::string& help,
                         const std::shared_ptr<CurveOptions>& o) {
  CLI::App* sub = curve.add_subcommand(name, help);
  sub->add_option("--points", o->points, "Points: \"x,y x,y ...\" or \"x,y,z ...\"")->required();
  sub->add_option("--png", o->png, "Also draw the curve, its control points and, with --at, the point to a PNG");
  sub->add_option("--svg", o->svg, "Also write the picture as SVG to this file (as does --png FILE.svg)");
  add_digits_option(*sub, o->digits, "the points, or y; traces keep every digit");
  add_json_flag(*sub, o->json);
  return sub;
}

}  // namespace

Action register_curve(CLI::App& app) {
  auto o = std::make_shared<CurveOptions>();
  CLI::App* curve = app.add_subcommand("curve", "Evaluate a Bezier, B-spline, Hermite or Lagrange curve");
  curve->require_subcommand(1);

  CLI::App* bez = add_curve_kind(*curve, "bezier", "Bezier curve of any degree (de Casteljau)", o);
  bez->add_option("--at", o->at, "Parameter T in [0,1]");
  bez->add_option("--samples", o->samples, "N points at T = i/(N-1)");
  bez->add_flag("--trace", o->trace, "With --at: print de Casteljau's points P_i^r level by level");

  CLI::App* bsp = add_curve_kind(*curve, "bspline", "B-spline of degree K (de Boor)", o);
  bsp->add_option("--degree", o->degree, "Degree K (n >= K + 1 control points)")->required();
  bsp->add_option("--knots", o->knots, "n + K + 1 non-decreasing knots \"k0,k1,...\" [clamped uniform]");
  bsp->add_option("--at", o->at, "Parameter T in [0,1], mapped onto [t_K, t_n]");
  bsp->add_option("--samples", o->samples, "N points at T = i/(N-1)");
  bsp->add_flag("--trace", o->trace, "With --at: print the span and de Boor's alphas and points level by level");
  bsp->add_flag("--joints", o->joints, "Also give the continuity (C0, G1, C1, C2) at each interior knot");

  CLI::App* her = add_curve_kind(*curve, "hermite", "Cubic Hermite segment", o);
  her->add_option("--tangents", o->tangents, "End tangents \"tx0,ty0 tx1,ty1\"")->required();
  her->add_option("--at", o->at, "Parameter t in [0,1]");
  her->add_option("--samples", o->samples, "N points at t = i/(N-1)");

  CLI::App* lag = add_curve_kind(*curve, "lagrange", "Lagrange interpolation polynomial y(x) through \"x,y ...\"", o);
  lag->add_option("--at", o->at, "Abscissa X");
  lag->add_option("--samples", o->samples, "N points (x, y(x)), x evenly spaced over [min x, max x] of the nodes");

  return [o, bez, bsp, her, lag](Io& io) {
    if (bez->parsed()) run_bezier(io, *o);
    else if (bsp->parsed()) run_bspline(io, *o);
    else if (her->parsed()) run_hermite(io, *o);
    else if (lag->parsed()) run_lagrange(io, *o);
  };
}

}  // namespace softgfx::cli
