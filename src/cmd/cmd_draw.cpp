// softgfx draw line|circle|ellipse: the 2D scan-conversion algorithms on the integer lattice
// (y up), printing the chosen pixels, optionally the per-step decision table (--trace) and a
// picture (--png, plain or the --zoom teaching view).
#include "cmd/cli.h"
#include "cmd/output_files.h"
#include "cmd/image_files.h"
#include "cmd/render_capture.h"
#include "cmd/trace_json.h"

#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/lattice_image.h>
#include <softgfx/raster2d/limits.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/step_marks.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

enum class Shape { Line, Circle, Ellipse };

struct DrawOptions {
  std::vector<std::string> args;  // the shape's integer arguments, as typed
  std::string algo;
  std::string segments;
  bool trace = false;
  bool json = false;
  std::string png;
  std::string size;
  std::string zoom;
  std::string view, svg;
  bool steps = false, midpoints = false;
};

struct ShapeCommand {
  CLI::App* app = nullptr;
  Shape shape{};
  std::shared_ptr<DrawOptions> o;
};

int integer_arg(const std::string& text, const std::string& name) {
  const long long v = parse_integer_or_fail(text, "argument " + name);
  check_coordinate(v, "argument " + name);
  return static_cast<int>(v);
}

nlohmann::json number_json(double v) {
  if (std::floor(v) == v && std::abs(v) < 9007199254740992.0) return static_cast<long long>(v);
  return v;
}

// Decision variables as JSON numbers: integral values as integers (they are exact).
nlohmann::json decision_json(const TraceColumn&, double v) { return number_json(v); }

struct Drawn {
  std::string title;            // "bresenham line (0,0) -> (5,2)"
  PixelList pixels;
  DecisionTrace trace;
  std::vector<IdealShape> ideal;
  std::string algorithm;        // the trace table's name: "bresenham", "midpoint circle", ...
  DecisionName d_name = DecisionName::D;  // the notes' name of the decision variable

  TraceTable trace_header() const { return decision_trace_header(algorithm, d_name); }
};

Drawn draw_line_cmd(const DrawOptions& o) {
  const int x0 = integer_arg(o.args[0], "X0"), y0 = integer_arg(o.args[1], "Y0");
  const int x1 = integer_arg(o.args[2], "X1"), y1 = integer_arg(o.args[3], "Y1");
  const std::string algo = o.algo.empty() ? std::string(enum_name(kLineAlgoNames, LineAlgo::Bresenham)) : o.algo;
  const std::optional<LineAlgo> line_algo = find_enum(kLineAlgoNames, algo);
  if (!line_algo) fail("--algo: '" + algo + "' is not a line algorithm (" + enum_choices(kLineAlgoNames) + ")");
  Drawn d;
  d.pixels = line_pixels(*line_algo, {x0, y0}, {x1, y1}, o.trace ? &d.trace : nullptr);
  d.algorithm = algo;
  if (*line_algo == LineAlgo::Dda) d.d_name = dda_trace_name({x0, y0}, {x1, y1});
  d.title = algo + " line (" + std::to_string(x0) + "," + std::to_string(y0) + ") -> (" + std::to_string(x1) +
            "," + std::to_string(y1) + ")";
  d.ideal = {IdealShape::segment({static_cast<double>(x0), static_cast<double>(y0)},
                                 {static_cast<double>(x1), static_cast<double>(y1)})};
  return d;
}

Drawn draw_circle_cmd(const DrawOptions& o) {
  const int xc = integer_arg(o.args[0], "XC"), yc = integer_arg(o.args[1], "YC");
  const long long r = parse_integer_or_fail(o.args[2], "argument R");
  check_radius(r, "argument R");
  const std::string algo = o.algo.empty() ? std::string(enum_name(kCircleAlgoNames, CircleAlgo::Midpoint)) : o.algo;
  int segments = kDefaultCircleSegments;
  if (!o.segments.empty()) {
    const long long n = parse_integer_or_fail(o.segments, "--segments");
    if (n < 3 || n > kMaxCircleSegments)
      fail("--segments: " + std::to_string(n) + " is out of range (3..100000)");
    segments = static_cast<int>(n);
  }
  const std::optional<CircleAlgo> circle_algo = find_enum(kCircleAlgoNames, algo);
  if (!circle_algo) fail("--algo: '" + algo + "' is not a circle algorithm (" + enum_choices(kCircleAlgoNames) + ")");
  Drawn d;
  DecisionTrace* t = o.trace ? &d.trace : nullptr;
  const Pixel c{xc, yc};
  const int radius = static_cast<int>(r);
  const Vec2 centre{static_cast<double>(xc), static_cast<double>(yc)};
  d.ideal = {IdealShape::circle(centre, static_cast<double>(r))};
  switch (*circle_algo) {
    case CircleAlgo::Midpoint:
      d.pixels = midpoint_circle(c, radius, t);
      d.d_name = DecisionName::H;
      break;
    case CircleAlgo::Explicit:
      d.pixels = explicit_circle(c, radius, t);
      d.d_name = DecisionName::Explicit;
      break;
    case CircleAlgo::Polygon: {
      d.pixels = polygon_circle(c, radius, segments, t);
      d.d_name = DecisionName::Polygon;
      std::vector<Vec2> v;
      for (const Pixel& p : circle_polygon_vertices(c, radius, segments))
        v.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
      d.ideal.push_back(IdealShape::polygon(std::move(v)));
      break;
    }
  }
  d.algorithm = algo + " circle";
  d.title = algo + " circle centre (" + std::to_string(xc) + "," + std::to_string(yc) + ") R " + std::to_string(r);
  if (*circle_algo == CircleAlgo::Polygon) d.title += ", " + std::to_string(segments) + " segments";
  return d;
}

Drawn draw_ellipse_cmd(const DrawOptions& o) {
  const int xc = integer_arg(o.args[0], "XC"), yc = integer_arg(o.args[1], "YC");
  const long long a = parse_integer_or_fail(o.args[2], "argument A");
  const long long b = parse_integer_or_fail(o.args[3], "argument B");
  check_semi_axis(a, "argument A");
  check_semi_axis(b, "argument B");
  if (!o.algo.empty() && o.algo != "midpoint")
    fail("--algo: '" + o.algo + "' is not an ellipse algorithm (midpoint)");
  Drawn d;
  d.pixels = midpoint_ellipse({xc, yc}, static_cast<int>(a), static_cast<int>(b), o.trace ? &d.trace : nullptr);
  d.title = "midpoint ellipse centre (" + std::to_string(xc) + "," + std::to_string(yc) + ") A " + std::to_string(a) +
            " B " + std::to_string(b);
  d.ideal = {IdealShape::ellipse({static_cast<double>(xc), static_cast<double>(yc)}, static_cast<double>(a),
                                 static_cast<double>(b))};
  d.algorithm = "midpoint ellipse";
  d.d_name = DecisionName::Regions;
  return d;
}

// The trace table's rows, written one by one: up to 2·10^6 steps (a line across the coordinate
// range), which as one json value would take a map of small strings per step (over 1 GB).
void write_trace_json(std::ostream& out, const Drawn& d) {
  const TraceTable table = d.trace_header();
  out << "[";
  TraceRow row;
  bool first = true;
  for (const DecisionStep& s : d.trace) {
    decision_trace_row(s, d.d_name, row);
    out << (first ? "" : ",") << trace_row_json(table, row, decision_json).dump();
    first = false;
  }
  out << "]";
}

void print_text(Io& io, const Drawn& d) {
  io.out << d.title << ": " << d.pixels.size() << " pixel" << (d.pixels.size() == 1 ? "" : "s") << "\n";
  for (std::size_t i = 0; i < d.pixels.size(); ++i)
    io.out << (i % 8 == 0 ? "  " : " ") << "(" << d.pixels[i].x << "," << d.pixels[i].y << ")"
           << (i % 8 == 7 || i + 1 == d.pixels.size() ? "\n" : "");
  if (d.trace.empty()) return;
  // The table's rows one by one, as for --json.  The values go by the notes' names: the decision
  // variable d, again as h or as d1/d2 by region; the DDA's accumulated coordinate and increment;
  // the explicit circle's exact y.
  const TraceTable table = d.trace_header();
  const std::size_t cx = table.column("x"), cy = table.column("y");
  const std::size_t cstep = table.column("step"), cmove = table.column("move");
  const std::optional<std::size_t> cregion = table.find_column("region");
  struct Shown {
    std::string label;
    std::size_t column;
    std::size_t width = 18;  // the DDA's and the explicit circle's reals take up to 20 characters
  };
  std::vector<Shown> shown;
  std::string legend;
  switch (d.d_name) {
    case DecisionName::D:
    case DecisionName::H:
    case DecisionName::Regions: {
      const std::string dn = d.d_name == DecisionName::Regions ? "d1/d2" : d.d_name == DecisionName::H ? "h" : "d";
      shown = {{dn, table.column("d")}};
      legend = dn + " = the decision variable tested, x y = the pixel it chose";
      break;
    }
    case DecisionName::DdaXMajor:
    case DecisionName::DdaYMajor: {
      const bool xm = d.d_name == DecisionName::DdaXMajor;
      const std::string real = xm ? "y_real" : "x_real";
      shown = {{real, table.column(real), 21}, {"d", table.column("d"), 21}, {"increment", table.column("increment"), 21}};
      legend = real + " = the " + (xm ? "y" : "x") + " accumulated before rounding, d = " + real + " - " +
               (xm ? "y" : "x") + ", increment = " + (xm ? "dy/dx" : "dx/dy") +
               " added each step, x y = the pixel it chose";
      break;
    }
    case DecisionName::Polygon:
      shown = {{"d", table.column("d")}, {"angle", table.column("angle")}};
      legend = "x y = vertex k of the polygon, d = angle = 360k/N, its angle in degrees: no decision is tested";
      break;
    case DecisionName::Explicit:
      shown = {{"y_real", table.column("y_real"), 21}, {"d", table.column("d"), 21}};
      legend = "y_real = sqrt(R^2 - x^2), x y = the pixel it chose, y = round(y_real), d = y_real - y";
      break;
  }
  io.out << "trace (" << legend << "):\n";
  io.out << "     #        x        y  ";
  for (const Shown& v : shown) io.out << v.label << std::string(v.width + 1 - v.label.size(), ' ');
  io.out << "step" << (cregion ? "  region\n" : "\n");
  auto pad = [](std::string t, std::size_t w) { return t.size() >= w ? t : std::string(w - t.size(), ' ') + t; };
  auto padr = [](std::string t, std::size_t w) { return t.size() >= w ? t : t + std::string(w - t.size(), ' '); };
  TraceRow row;
  std::size_t i = 0;
  for (const DecisionStep& s : d.trace) {
    decision_trace_row(s, d.d_name, row);
    const std::string& step_name = as_text(row[cstep]);
    const std::string move = is_none(row[cmove]) ? "" : as_text(row[cmove]);
    const std::string step = step_name + (move.empty() || move == step_name ? "" : " (" + move + ")");
    io.out << "  " << pad(std::to_string(++i), 4) << " " << pad(trace_value_text(row[cx]), 8) << " "
           << pad(trace_value_text(row[cy]), 8) << "  ";
    for (const Shown& v : shown) io.out << padr(trace_value_text(row[v.column]), v.width) << " ";
    if (cregion)
      io.out << padr(step, 10) << " " << (is_none(row[shown[0].column]) ? "finish" : trace_value_text(row[*cregion]));
    else
      io.out << step;
    io.out << "\n";
  }
}

// The algorithm's steps for --steps / --midpoints: step numbers and the midpoints tested
// (step_marks.h), from the trace of the same drawing.
std::vector<StepMark> picture_steps(Shape shape, const DrawOptions& o, const Drawn& d) {
  DecisionTrace trace = d.trace;
  if (!o.trace) {
    DrawOptions t = o;
    t.trace = true;
    trace = (shape == Shape::Line ? draw_line_cmd(t) : shape == Shape::Circle ? draw_circle_cmd(t) : draw_ellipse_cmd(t)).trace;
  }
  const IdealShape& ideal = d.ideal[0];
  auto pixel = [](Vec2 p) { return Pixel{static_cast<int>(p.x), static_cast<int>(p.y)}; };
  if (o.midpoints && d.algorithm != "bresenham" && d.algorithm != "midpoint circle" && d.algorithm != "midpoint ellipse")
    fail("--midpoints: the " + d.algorithm + " algorithm tests no midpoint (bresenham, midpoint circle and midpoint ellipse do)");
  if (shape == Shape::Line) return line_steps(pixel(ideal.points[0]), pixel(ideal.points[1]), trace);
  if (d.algorithm == "midpoint circle") return circle_steps(pixel(ideal.centre), static_cast<int>(ideal.rx), trace);
  if (shape == Shape::Ellipse) return ellipse_steps(pixel(ideal.centre), static_cast<int>(ideal.ry), trace);
  return numbered_steps(trace);
}

void run_draw(Io& io, Shape shape, const DrawOptions& o) {
  check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
  const bool want_picture = !o.png.empty() || !o.svg.empty();
  if (!want_picture && (!o.size.empty() || !o.zoom.empty() || !o.view.empty()))
    fail(std::string(!o.size.empty() ? "--size" : !o.zoom.empty() ? "--zoom" : "--view") + " needs --png FILE (or --svg FILE)");
  if (o.zoom.empty() && (o.steps || o.midpoints))
    fail(std::string(o.steps ? "--steps" : "--midpoints") + " needs the teaching view (--png FILE --zoom K)");
  if (!o.size.empty() && !o.view.empty()) fail("--view: give --size or --view, not both");
  Drawn d = shape == Shape::Line ? draw_line_cmd(o) : shape == Shape::Circle ? draw_circle_cmd(o) : draw_ellipse_cmd(o);
  check_result_size(d.pixels.size(), "draw");

  // The picture: the plain image (one image pixel per lattice point) or the teaching view, as a
  // raster canvas for --png and as a display list for SVG.
  std::optional<Canvas> picture;
  int picture_w = 0, picture_h = 0;
  if (want_picture) {
    std::optional<LatticeSize> size;
    if (!o.size.empty()) size = parse_lattice_size(o.size, "--size");
    std::optional<LatticeRect> view;
    if (!o.view.empty()) view = parse_lattice_view(o.view, "--view");
    const bool svg_only = o.png.empty() || is_svg_path(o.png);
    std::optional<Picture> vector;
    if (!o.zoom.empty()) {
      const long long k = parse_integer_or_fail(o.zoom, "--zoom");
      if (k < 1 || k > kMaxZoom) fail("--zoom: " + std::to_string(k) + " is out of range (1..1024)");
      // Framed on the whole ideal shape with a lattice point of margin, unless a region is given.
      const LatticeRect region = view ? *view : size ? image_region(d.pixels, size) : teaching_region(d.pixels, d.ideal);
      TeachingOptions t;
      t.labels = t.legend = true;
      t.numbers = o.steps;
      t.midpoints = o.midpoints;
      if (o.steps || o.midpoints) t.steps = picture_steps(shape, o, d);
      vector = teaching_picture(d.pixels, region, static_cast<int>(k), d.ideal, t);
      if (!svg_only) picture = render_picture(*vector);
    } else {
      const LatticeRect region = view ? *view : image_region(d.pixels, size);
      if (!svg_only) picture = lattice_image(d.pixels, region);
      if (svg_only || !o.svg.empty()) vector = lattice_picture(d.pixels, region);
    }
    picture_w = picture ? picture->width() : vector->width;
    picture_h = picture ? picture->height() : vector->height;
    write_picture(picture ? &*picture : nullptr, vector ? &*vector : nullptr, o.png, o.svg);
  }

  if (o.json) {
    // The keys in nlohmann's (sorted) order: pixels first, then count, height, png, trace,
    // width.  The pixel list (up to 10^7 pairs) and the trace are written directly; a json value
    // per pixel would cost two allocations each.
    nlohmann::json head;
    head["count"] = d.pixels.size();
    if (want_picture) {
      if (!o.png.empty()) head["png"] = o.png;
      if (!o.svg.empty()) head["svg"] = o.svg;
      head["height"] = picture_h;
    }
    io.out << "{\"pixels\":[";
    for (std::size_t i = 0; i < d.pixels.size(); ++i)
      io.out << (i ? ",[" : "[") << d.pixels[i].x << "," << d.pixels[i].y << "]";
    const std::string h = head.dump();
    io.out << "]," << h.substr(1, h.size() - 2);
    if (o.trace) {
      io.out << ",\"trace\":";
      write_trace_json(io.out, d);
    }
    if (want_picture) io.out << ",\"width\":" << picture_w;
    io.out << "}\n";
  }
  // A binding's capture takes the list itself: moved, so the array it shows is this memory.
  if (PixelCapture* capture = pixel_capture_of(io.out)) {
    capture->pixels = std::move(d.pixels);
    return;
  }
  if (o.json) return;
  print_text(io, d);
  for (const std::string& f : {o.png, o.svg})
    if (!f.empty()) io.out << "wrote " << f << " (" << picture_w << "x" << picture_h << ")\n";
}

void add_common(CLI::App* sub, DrawOptions& o, bool algo, bool segments) {
  if (algo) sub->add_option("--algo", o.algo, "Algorithm (see above)");
  if (segments) sub->add_option("--segments", o.segments, "Polygon sides for --algo polygon [64]");
  sub->add_flag("--trace", o.trace, "Add the per-step decision table");
  sub->add_option("--png", o.png, "Also write the pixels to this image (one image pixel per lattice point)");
  sub->add_option("--size", o.size, "With --png: show the origin-based WxH lattice rectangle instead of the bounding box");
  sub->add_option("--zoom", o.zoom, "With --png: the teaching view, K×K image pixels per lattice point, grid and ideal primitive");
  sub->add_option("--view", o.view, "With --png: show the lattice rectangle X0,Y0,X1,Y1 (plain or teaching view)");
  sub->add_option("--svg", o.svg, "Also write the picture as SVG to this file (as does --png FILE.svg)");
  sub->add_flag("--steps", o.steps, "With --zoom: number each step's pixel as the trace does (the start is 0)");
  sub->add_flag("--midpoints", o.midpoints, "With --zoom: mark the midpoint each decision tested (bresenham, midpoint circle/ellipse)");
  add_json_flag(*sub, o.json);
}

}  // namespace

Action register_draw(CLI::App& app) {
  CLI::App* draw = app.add_subcommand("draw", "Scan-convert a line, circle or ellipse on the integer lattice (y up)");
  draw->require_subcommand(1);
  auto shapes = std::make_shared<std::vector<ShapeCommand>>();

  auto line = std::make_shared<DrawOptions>();
  line->args.resize(4);
  CLI::App* l = draw->add_subcommand(
      "line", "draw line X0 Y0 X1 Y1 [--algo " + enum_choices(kLineAlgoNames, "|", "|") + "]: both endpoints included");
  for (int i = 0; i < 4; ++i)
    l->add_option(std::array{"X0", "Y0", "X1", "Y1"}[i], line->args[i], "Integer endpoint coordinate")->required();
  add_common(l, *line, true, false);
  shapes->push_back({l, Shape::Line, line});

  auto circle = std::make_shared<DrawOptions>();
  circle->args.resize(3);
  CLI::App* c = draw->add_subcommand(
      "circle", "draw circle XC YC R [--algo " + enum_choices(kCircleAlgoNames, "|", "|") + "] [--segments N]");
  for (int i = 0; i < 3; ++i)
    c->add_option(std::array{"XC", "YC", "R"}[i], circle->args[i], "Integer centre coordinate / radius")->required();
  add_common(c, *circle, true, true);
  shapes->push_back({c, Shape::Circle, circle});

  auto ellipse = std::make_shared<DrawOptions>();
  ellipse->args.resize(4);
  CLI::App* e = draw->add_subcommand("ellipse", "draw ellipse XC YC A B: semi-axes A along x, B along y (midpoint, two regions)");
  for (int i = 0; i < 4; ++i)
    e->add_option(std::array{"XC", "YC", "A", "B"}[i], ellipse->args[i], "Integer centre coordinate / semi-axis")->required();
  add_common(e, *ellipse, true, false);
  shapes->push_back({e, Shape::Ellipse, ellipse});

  return [shapes](Io& io) {
    for (const ShapeCommand& s : *shapes)
      if (s.app->parsed()) run_draw(io, s.shape, *s.o);
  };
}

}  // namespace softgfx::cli
