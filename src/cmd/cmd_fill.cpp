// softgfx fill polygon|flood: the scan-line polygon fill with the contract's pixel rule, and the
// seed / boundary fill of an image region (4- or 8-connected, optionally with a pattern tile).
#include "cmd/cli.h"
#include "cmd/output_files.h"

#include <cmath>
#include <optional>
#include <ostream>

#include "cmd/image_files.h"
#include "cmd/render_capture.h"
#include "cmd/trace_json.h"
#include <softgfx/raster2d/flood_fill.h>
#include <softgfx/raster2d/lattice_image.h>
#include <softgfx/raster2d/limits.h>
#include <softgfx/raster2d/pattern_fill.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/raster2d/polygon_fill_trace.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

struct FillOptions {
  // fill polygon
  std::string points, rule = "evenodd", png, size, zoom;
  std::string view, svg;
  // fill flood
  std::string input, x, y, color, boundary, pattern, output, connectivity = "4";
  bool json = false;
  // both: --trace and the rows it keeps
  bool trace = false;
  std::string trace_limit;
};

// At most 10^5 rows a table: the --json rows are built as json values (about 1 KB each).
constexpr long long kDefaultTraceLimit = 5000, kMaxTraceLimit = 100'000;

std::size_t trace_limit_of(const FillOptions& o) {
  if (o.trace_limit.empty()) return static_cast<std::size_t>(kDefaultTraceLimit);
  if (!o.trace) fail("--trace-limit needs --trace");
  const long long n = parse_integer_or_fail(o.trace_limit, "--trace-limit");
  if (n < 1 || n > kMaxTraceLimit) fail("--trace-limit: " + std::to_string(n) + " is out of range (1..100000)");
  return static_cast<std::size_t>(n);
}

// The traces' reals in JSON: integral values as integers where they are exact, no negative zeros.
nlohmann::json fill_real_json(const TraceColumn&, double v) {
  if (v == 0) return 0;
  if (std::floor(v) == v && std::fabs(v) < 9007199254740992.0) return static_cast<long long>(v);
  return v;
}

// The scan lines of the trace in words, one line per scan line: the active-edge list in sorted
// order, the spans filled, the edges' x on the next line.
void print_scan_lines(Io& io, const TraceTable& t) {
  const bool even_odd = t.find_column("count").has_value();
  const std::string after = even_odd ? "count" : "winding_sum";
  std::size_t i = 0;
  while (i < t.rows.size()) {
    const long long y = as_integer(t.at(i, "y"));
    std::string ael, spans, next;
    for (; i < t.rows.size() && as_integer(t.at(i, "y")) == y; ++i) {
      auto cell = [&](std::string_view name) { return trace_value_text(t.at(i, name)); };
      if (as_text(t.at(i, "entry")) == "span") {
        spans += (spans.empty() ? "" : ", ") + cell("first") + ".." + cell("last");
        continue;
      }
      const long long w = as_integer(t.at(i, "winding"));
      ael += (ael.empty() ? "" : ", ") + cell("x") + " (e" + cell("edge") + (even_odd ? "" : w > 0 ? " +1" : " -1") +
             ", pixel " + cell("pixel") + ", " + (even_odd ? "count " : "sum ") + cell(after) + ")";
      next += (next.empty() ? "" : ", ") + std::string("e") + cell("edge") + " " +
              (is_none(t.at(i, "next_x")) ? std::string("leaves") : cell("next_x"));
    }
    io.out << "  y = " << y << ": AEL " << (ael.empty() ? "empty" : ael) << "; "
           << (spans.empty() ? "no span" : "span" + std::string(spans.find(',') != std::string::npos ? "s " : " ") + spans)
           << "; next x: " << next << "\n";
  }
}


FillRule rule_of(const std::string& r) {
  if (const std::optional<FillRule> rule = find_enum(kFillRuleNames, r)) return *rule;
  fail("--rule: unknown fill rule '" + r + "' (" + enum_choices(kFillRuleNames, ", ") + ")");
}

void run_fill_polygon(Io& io, const FillOptions& o) {
  check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
  const FillRule rule = rule_of(o.rule);
  std::vector<Vec2> pts;
  for (const auto& p : parse_point_list(o.points, 2, "POINTS")) {
    for (double v : p)
      if (std::fabs(v) > static_cast<double>(kMaxCoordinate))
        fail("POINTS: point " + std::to_string(pts.size() + 1) + " is out of range (at most 1e6 in magnitude)");
    pts.push_back({p[0], p[1]});
  }
  const bool want_picture = !o.png.empty() || !o.svg.empty();
  if (!want_picture && (!o.size.empty() || !o.zoom.empty() || !o.view.empty()))
    fail(std::string(!o.size.empty() ? "--size" : !o.zoom.empty() ? "--zoom" : "--view") + " needs --png FILE (or --svg FILE)");
  if (!o.size.empty() && !o.view.empty()) fail("--view: give --size or --view, not both");
  const std::size_t limit = trace_limit_of(o);
  std::optional<PolygonFillTrace> trace;
  if (o.trace) {
    trace.emplace();
    trace->limit = limit;
  }
  std::vector<Span> spans =
      trace ? fill_polygon_spans_traced(pts, rule, *trace, kMaxResultPixels) : fill_polygon_spans(pts, rule, kMaxResultPixels);
  std::size_t count = 0;
  for (const Span& s : spans) count += static_cast<std::size_t>(s.x_last - s.x_first + 1);

  if (want_picture) {
    PixelList pixels;
    pixels.reserve(count);
    for (const Span& s : spans)
      for (int x = s.x_first; x <= s.x_last; ++x) pixels.push_back({x, s.y});
    std::optional<LatticeSize> size;
    if (!o.size.empty()) size = parse_lattice_size(o.size, "--size");
    std::optional<LatticeRect> view;
    if (!o.view.empty()) view = parse_lattice_view(o.view, "--view");
    const bool svg_only = o.png.empty() || is_svg_path(o.png);
    std::optional<Canvas> picture;
    std::optional<Picture> vector;
    if (!o.zoom.empty()) {
      const long long k = parse_integer_or_fail(o.zoom, "--zoom");
      if (k < 1 || k > kMaxZoom) fail("--zoom: " + std::to_string(k) + " is out of range (1..1024)");
      // Framed on the whole ideal polygon with a lattice point of margin, unless a region is given.
      const std::vector<IdealShape> ideal{IdealShape::polygon(pts)};
      const LatticeRect region = view ? *view : size ? image_region(pixels, size) : teaching_region(pixels, ideal);
      TeachingOptions t;
      t.labels = t.legend = true;
      t.ideal_name = "ideal polygon";
      vector = teaching_picture(pixels, region, static_cast<int>(k), ideal, t);
      if (!svg_only) picture = render_picture(*vector);
    } else {
      const LatticeRect region = view ? *view : image_region(pixels, size);
      if (!svg_only) picture = lattice_image(pixels, region);
      if (svg_only || !o.svg.empty()) vector = lattice_picture(pixels, region);
    }
    write_picture(picture ? &*picture : nullptr, vector ? &*vector : nullptr, o.png, o.svg);
  }

  if (o.json) {
    nlohmann::json a = nlohmann::json::array();
    for (const Span& s : spans) a.push_back({s.y, s.x_first, s.x_last});
    nlohmann::json j{{"spans", a}, {"count", count}};
    if (trace) {
      j["trace"] = trace_rows_json(polygon_fill_scan_table(*trace), fill_real_json);
      j["trace_edges"] = trace_rows_json(polygon_fill_edge_table(*trace), fill_real_json);
      j["trace_cut"] = trace->cut();
      j["trace_rows"] = trace->entry_count;
      j["trace_edge_rows"] = trace->edge_count;
    }
    print_json(io, j);
  }
  // A binding's capture takes the spans themselves: moved, so the array it shows is this memory.
  if (PixelCapture* capture = pixel_capture_of(io.out)) {
    capture->spans = std::move(spans);
    return;
  }
  if (o.json) return;
  io.out << count << (count == 1 ? " pixel" : " pixels") << " in " << spans.size() << (spans.size() == 1 ? " span" : " spans")
         << " (" << o.rule << ")\n";
  for (const Span& s : spans) io.out << "  y = " << s.y << ": x = " << s.x_first << " .. " << s.x_last << "\n";
  if (!trace) return;
  io.out << "edge table (non-horizontal edges by first scan line; an edge covers ymin <= y < ymax):\n"
         << trace_table_text(polygon_fill_edge_table(*trace));
  if (trace->edge_count > trace->edges.size())
    io.out << "  ... cut: " << trace->edges.size() << " of " << trace->edge_count << " edges shown (--trace-limit)\n";
  io.out << "scan lines (AEL: x (edge, first pixel at or right of x, " << (rule == FillRule::EvenOdd ? "crossings so far" : "winding sum")
         << "); pixels between crossings filled; x += 1/m to the next line):\n";
  print_scan_lines(io, polygon_fill_scan_table(*trace));
  if (trace->entry_count > trace->entries.size())
    io.out << "  ... cut: " << trace->entries.size() << " of " << trace->entry_count << " rows shown (--trace-limit)\n";
}

Rgba8 color_arg(const std::string& text, const std::string& what) {
  const std::vector<double> v = parse_number_tuple(text, 3, what);
  for (double c : v)
    if (c != std::floor(c) || c < 0 || c > 255) fail(what + ": '" + text + "' needs three integers 0..255 (R,G,B)");
  return rgba8(static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]), static_cast<std::uint8_t>(v[2]));
}

// A tile read as a canvas (row 0 at the bottom) as the pattern's texels (row 0 at the top).
Pattern pattern_of(const Canvas& tile) {
  std::vector<Rgba8> texels;
  texels.reserve(static_cast<std::size_t>(tile.width()) * static_cast<std::size_t>(tile.height()));
  for (int j = tile.height() - 1; j >= 0; --j) texels.insert(texels.end(), tile.row(j), tile.row(j) + tile.width());
  return Pattern(tile.width(), tile.height(), std::move(texels));
}

void run_fill_flood(Io& io, const FillOptions& o) {
  const long long x = parse_integer_or_fail(o.x, "X"), y = parse_integer_or_fail(o.y, "Y");
  const std::optional<Connectivity> connectivity = find_enum(kConnectivityNames, o.connectivity);
  if (!connectivity) fail("--connectivity: '" + o.connectivity + "' must be " + enum_choices(kConnectivityNames));
  const Connectivity conn = *connectivity;
  if (o.color.empty() == o.pattern.empty()) fail("fill flood: give exactly one of --color R,G,B or --pattern TILE.png");
  const bool has_color = !o.color.empty(), boundary_mode = !o.boundary.empty();
  const Rgba8 color = has_color ? color_arg(o.color, "--color") : kBlack8;
  const Rgba8 boundary = boundary_mode ? color_arg(o.boundary, "--boundary") : kBlack8;
  if (boundary_mode && !has_color) fail("--boundary: the boundary fill takes --color, not --pattern");
  if (o.output.empty()) fail("fill flood: -o OUT.png is required");
  check_output_files({{"-o", o.output}});

  // The image packed to 8 bits as it is read (4 bytes per pixel, never a float copy); the
  // canvas' lattice row y is image row H−1−y.
  Canvas c = load_canvas_file(o.input);
  if (x < 0 || y < 0 || x >= c.width() || y >= c.height())
    fail("X, Y: " + std::to_string(x) + "," + std::to_string(y) + " is outside the " + std::to_string(c.width()) + "x" +
         std::to_string(c.height()) + " image " + o.input);
  const int row = c.height() - 1 - static_cast<int>(y);  // canvas lattice row of image row Y
  FloodResult r;
  const std::size_t limit = trace_limit_of(o);
  FloodTrace trace_steps;
  trace_steps.limit = limit;
  FloodTrace* trace = o.trace ? &trace_steps : nullptr;
  if (!o.pattern.empty()) {
    const Pattern tile = pattern_of(load_canvas_file(o.pattern));
    r = seed_fill_pattern(c, static_cast<int>(x), row, tile, conn, trace);
  } else if (boundary_mode) {
    r = boundary_fill(PixelGrid::of(c), static_cast<int>(x), row, boundary, color, conn, trace);
  } else {
    r = seed_fill(PixelGrid::of(c), static_cast<int>(x), row, color, conn, trace);
  }
  save_canvas_file(c, o.output);
  // The trace names image rows (row 0 at the top), as X and Y do.
  const TraceTable table = trace ? flood_trace_table(*trace, c.height()) : TraceTable{};
  if (o.json) {
    nlohmann::json j{{"output", o.output},
                     {"width", c.width()},
                     {"height", c.height()},
                     {"pixels", r.pixels},
                     {"runs", r.runs},
                     {"connectivity", conn == Connectivity::Four ? 4 : 8},
                     {"mode", boundary_mode ? "boundary" : "seed"}};
    if (trace) {
      j["trace"] = trace_rows_json(table, fill_real_json);
      j["trace_cut"] = trace->cut();
      j["trace_steps"] = trace->count;
    }
    print_json(io, j);
    return;
  }
  io.out << (boundary_mode ? "boundary" : "seed") << " fill from (" << x << ", " << y << "), " << (conn == Connectivity::Four ? 4 : 8)
         << "-connected: " << r.pixels << " pixels in " << r.runs << " runs -> " << o.output << "\n";
  if (!trace) return;
  io.out << "trace (fill: a maximal run of row y; push: a range of a neighbouring row to scan, going on in direction "
            "dy; pop: the range taken from the stack; y = image row, 0 at the top):\n"
         << trace_table_text(table);
  if (trace->cut())
    io.out << "  ... cut: " << trace->steps.size() << " of " << trace->count << " steps shown (--trace-limit)\n";
}

}  // namespace

Action register_fill(CLI::App& app) {
  auto o = std::make_shared<FillOptions>();
  CLI::App* fill = app.add_subcommand("fill", "Area fill: scan-line polygon fill, seed and boundary fill");
  fill->require_subcommand(1);
  CLI::App* poly = fill->add_subcommand("polygon", "Scan-line fill of a polygon with real vertices");
  poly->add_option("POINTS", o->points, "Vertices \"x,y x,y ...\"")->required();
  poly->add_option("--rule", o->rule, "evenodd (default) or nonzero");
  poly->add_option("--png", o->png, "Also write the pixels to this image (lattice y up)");
  poly->add_option("--size", o->size, "With --png: show the origin-based WxH lattice region");
  poly->add_option("--zoom", o->zoom, "With --png: enlarged teaching view, K×K image pixels per lattice point");
  poly->add_flag("--trace", o->trace, "Print the edge table and, per scan line, the active-edge list and spans");
  poly->add_option("--trace-limit", o->trace_limit, "With --trace: rows kept per table (1..100000) [5000]");
  poly->add_option("--view", o->view, "With --png: show the lattice rectangle X0,Y0,X1,Y1 (plain or teaching view)");
  poly->add_option("--svg", o->svg, "Also write the picture as SVG to this file (as does --png FILE.svg)");
  add_json_flag(*poly, o->json);
  CLI::App* flood = fill->add_subcommand("flood", "Seed fill (or boundary fill) of an image region");
  flood->add_option("IN", o->input, "Input image")->required();
  flood->add_option("X", o->x, "Seed column")->required();
  flood->add_option("Y", o->y, "Seed row (row 0 at the top)")->required();
  flood->add_option("--color", o->color, "Fill colour R,G,B (0..255)");
  flood->add_option("--pattern", o->pattern, "Fill with this tile image instead, anchored at the image's bottom-left");
  flood->add_option("--boundary", o->boundary, "Boundary fill: stop at this colour R,G,B (and at the fill colour)");
  flood->add_option("--connectivity", o->connectivity, "4 (default) or 8");
  flood->add_option("-o,--output", o->output, "Output image")->required();
  flood->add_flag("--trace", o->trace, "Print the visiting order: runs filled, ranges pushed and popped");
  flood->add_option("--trace-limit", o->trace_limit, "With --trace: steps kept (1..100000) [5000]");
  add_json_flag(*flood, o->json);
  return [o, poly, flood](Io& io) {
    if (poly->parsed()) run_fill_polygon(io, *o);
    else if (flood->parsed()) run_fill_flood(io, *o);
  };
}

}  // namespace softgfx::cli
