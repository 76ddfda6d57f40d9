// softgfx clip line|polygon: analytic clipping of a segment (Cohen–Sutherland, Liang–Barsky,
// Cyrus–Beck) or a polygon (Sutherland–Hodgman, Weiler–Atherton), with the traces of the
// clippers and an optional picture of the result.
#include "cmd/cli.h"
#include "cmd/digits_option.h"
#include "cmd/output_files.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <ostream>

#include "cmd/image_files.h"
#include "cmd/trace_json.h"
#include <softgfx/raster2d/clip_line.h>
#include <softgfx/raster2d/clip_polygon.h>
#include <softgfx/raster2d/diagram.h>
#include <softgfx/raster2d/limits.h>
#include <softgfx/util/enum_names.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/parse.h>

namespace softgfx::cli {
namespace {

// The algorithms of clip line (clip_line.h) and clip polygon (clip_polygon.h), by --algo name.
enum class LineClipAlgo { CohenSutherland, LiangBarsky, CyrusBeck };
inline constexpr EnumName<LineClipAlgo> kLineClipAlgoNames[] = {{LineClipAlgo::CohenSutherland, "cohen-sutherland"},
                                                         {LineClipAlgo::LiangBarsky, "liang-barsky"},
                                                         {LineClipAlgo::CyrusBeck, "cyrus-beck"}};
enum class PolygonClipAlgo { SutherlandHodgman, WeilerAtherton };
inline constexpr EnumName<PolygonClipAlgo> kPolygonClipAlgoNames[] = {{PolygonClipAlgo::SutherlandHodgman, "sutherland-hodgman"},
                                                               {PolygonClipAlgo::WeilerAtherton, "weiler-atherton"}};

struct ClipOptions {
  std::vector<std::string> coords;  // clip line: X0 Y0 X1 Y1; clip polygon: POINTS
  std::vector<std::string> window;
  std::string polygon, clip, algo, png;
  std::string svg;  // --svg: the picture as SVG (also --png FILE.svg)
  bool trace = false, json = false;
  DigitsOption digits;  // --digits: the result's numbers rounded (the traces keep every digit)
};

double coordinate(const std::string& text, const std::string& what) {
  const double v = parse_double_or_fail(text, what);
  if (std::fabs(v) > static_cast<double>(kMaxCoordinate))
    fail(what + ": " + text + " is out of range (at most 1e6 in magnitude)");
  return v;
}

std::vector<Vec2> point_list(const std::string& text, const std::string& what) {
  std::vector<Vec2> pts;
  for (const auto& p : parse_point_list(text, 2, what)) {
    for (double v : p)
      if (std::fabs(v) > static_cast<double>(kMaxCoordinate))
        fail(what + ": point " + std::to_string(pts.size() + 1) + " is out of range (at most 1e6 in magnitude)");
    pts.push_back({p[0], p[1]});
  }
  return pts;
}

Rect2 window_of(const std::vector<std::string>& w) {
  const Rect2 r{coordinate(w[0], "--window XMIN"), coordinate(w[1], "--window YMIN"), coordinate(w[2], "--window XMAX"),
                coordinate(w[3], "--window YMAX")};
  if (!(r.xmin < r.xmax) || !(r.ymin < r.ymax))
    fail("--window: degenerate window (needs XMIN < XMAX and YMIN < YMAX)");
  return r;
}

// JSON numbers without negative zeros (−0 reads back equal but looks like a sign error).
double num(double v) { return v == 0 ? 0.0 : v; }
nlohmann::json pt(Vec2 p) { return nlohmann::json::array({num(p.x), num(p.y)}); }
std::string fmt(Vec2 p) { return "(" + format_number(p.x) + ", " + format_number(p.y) + ")"; }
Vec2 shown_point(Vec2 p, const DigitsOption& shown) { return {shown(p.x), shown(p.y)}; }

std::vector<Vec2> rect_polygon(const Rect2& w) {
  return {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
}

// The clip region: the window as a rectangle polygon, or the given polygon.
struct Region {
  Rect2 window{};
  std::vector<Vec2> polygon;
};
Region region_of(const ClipOptions& o, bool has_window, const std::string& points, const char* what) {
  Region r;
  if (has_window) {
    r.window = window_of(o.window);
    r.polygon = rect_polygon(r.window);
  } else {
    r.polygon = point_list(points, what);
  }
  return r;
}

Rect2 bounds_of(std::initializer_list<std::span<const Vec2>> sets) {
  Rect2 b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (auto s : sets)
    for (const Vec2& p : s) {
      b.xmin = std::min(b.xmin, p.x);
      b.ymin = std::min(b.ymin, p.y);
      b.xmax = std::max(b.xmax, p.x);
      b.ymax = std::max(b.ymax, p.y);
    }
  return b;
}

const Rgba8 kRegion = rgba8(40, 90, 200), kSubject = rgba8(150, 150, 150), kResult = rgba8(220, 30, 30),
            kResultFill = rgba8(250, 190, 170), kEnter = rgba8(0, 160, 0), kLeave = rgba8(230, 140, 0);
const Rgba8 kPoint = rgba8(60, 60, 60), kEdgeRegion = rgba8(255, 246, 220), kCornerRegion = rgba8(238, 232, 250),
            kRegionLine = rgba8(200, 200, 200), kCode = rgba8(120, 110, 90);

// ---- pictures ------------------------------------------------------------------------------

// A label beside a point, on the side away from the nearer picture edges so it stays inside.
void label_point(Diagram& d, Vec2 p, const std::string& text, Rgba8 color) {
  const Rect2 v = d.visible_world();
  const bool right = p.x > (v.xmin + v.xmax) / 2, up = p.y > (v.ymin + v.ymax) / 2;
  d.text(p, text, color, right ? HAlign::Right : HAlign::Left, up ? VAlign::Top : VAlign::Bottom,
         {right ? -7.0 : 7.0, up ? -7.0 : 7.0}, 0, kWhite8);
}

// Cohen–Sutherland's nine outcode regions around the window, shaded and labelled with their
// codes b1b2b3b4 (clip_line.h's outcode of a point inside each), and the window's edge lines.
void outcode_regions(Diagram& d, const Rect2& w) {
  const Rect2 v = d.visible_world();
  const double xs[4] = {std::min(v.xmin, w.xmin), w.xmin, w.xmax, std::max(v.xmax, w.xmax)};
  const double ys[4] = {std::min(v.ymin, w.ymin), w.ymin, w.ymax, std::max(v.ymax, w.ymax)};
  d.set_role("outcode-region");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const Rect2 cell{xs[c], ys[r], xs[c + 1], ys[r + 1]};
      const unsigned code = outcode({(cell.xmin + cell.xmax) / 2, (cell.ymin + cell.ymax) / 2}, w);
      const int bits = std::popcount(code);
      if (bits > 0) d.fill(rect_polygon(cell), bits == 1 ? kEdgeRegion : kCornerRegion);
    }
  d.set_role("outcode-line");
  for (double x : {w.xmin, w.xmax}) d.segment({x, v.ymin}, {x, v.ymax}, kRegionLine, 1);
  for (double y : {w.ymin, w.ymax}) d.segment({v.xmin, y}, {v.xmax, y}, kRegionLine, 1);
  d.set_role("outcode");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const Vec2 m{(std::max(xs[c], v.xmin) + std::min(xs[c + 1], v.xmax)) / 2,
                   (std::max(ys[r], v.ymin) + std::min(ys[r + 1], v.ymax)) / 2};
      // Codes of the side regions sit near the window's corners' lines, not on the segment's middle.
      d.text(m, outcode_bits(outcode(m, w)), kCode, HAlign::Centre, VAlign::Middle);
    }
  d.set_role("");
}

void write_diagram(Diagram& d, const ClipOptions& o) {
  write_picture(&d.canvas(), &d.picture(), o.png, o.svg);
}

// ---- clip line ---------------------------------------------------------------------------

// The trace tables' reals in JSON: without negative zeros, except the parameters t (as written
// since the traces were added).
nlohmann::json clip_real_json(const TraceColumn& c, double v) {
  return c.name == "t" || c.name.starts_with("t_") ? v : num(v);
}

// One line per row of the table, in the words of the notes, then its results.
void print_trace(Io& io, const TraceTable& t) {
  io.out << "trace:\n";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    auto cell = [&](std::string_view name) { return trace_value_text(t.at(i, name)); };
    std::string line = "  ";
    if (t.algorithm == "cohen-sutherland") {
      line += cell("iteration") + ": P0 " + cell("p0") + " code " + cell("code0") + ", P1 " + cell("p1") + " code " +
              cell("code1") + " -> ";
      const std::string action = cell("action");
      if (action == "clip")
        line += "clip " + cell("endpoint") + " against " + cell("boundary") + " at " + cell("point");
      else
        line += action == "accept" ? "trivial accept (code0 | code1 = 0000)" : "trivial reject (code0 & code1 != 0000)";
    } else if (t.algorithm == "liang-barsky") {
      line += cell("boundary") + ": p = " + cell("p") + ", q = " + cell("q") + " -> " + cell("kind") +
              (is_none(t.at(i, "t")) ? "" : " t = " + cell("t")) + "; t0 = " + cell("t_enter") + ", t1 = " +
              cell("t_leave");
      if (!is_none(t.at(i, "action"))) {
        if (cell("action") == "accept")
          line += " -> accept (t0 <= t1)";
        else
          line += cell("kind") == "parallel-outside" ? " -> reject (parallel to it and outside)" : " -> reject (t0 > t1)";
      }
    } else {
      line += "edge " + cell("edge") + ": n = " + cell("normal") + ", n.(P0-PE) = " + cell("numerator") +
              ", -n.D = " + cell("denominator") + " -> " + cell("kind") +
              (is_none(t.at(i, "t")) ? "" : " t = " + cell("t"));
    }
    io.out << line << "\n";
  }
  if (t.results.empty()) return;
  io.out << "  ";
  for (std::size_t k = 0; k < t.results.size(); ++k)
    io.out << (k ? ", " : "") << t.results[k].name << " = " << trace_value_text(t.results[k].value);
  io.out << "\n";
}

void run_clip_line(Io& io, const ClipOptions& o) {
  o.digits.check();
  check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
  if (o.coords.size() != 4) fail("clip line: expected 4 coordinates X0 Y0 X1 Y1, got " + std::to_string(o.coords.size()));
  const Segment2 s{{coordinate(o.coords[0], "X0"), coordinate(o.coords[1], "Y0")},
                   {coordinate(o.coords[2], "X1"), coordinate(o.coords[3], "Y1")}};
  if (!o.clip.empty()) fail("clip line: --clip is for clip polygon; use --window or --polygon");
  const bool has_window = !o.window.empty(), has_polygon = !o.polygon.empty();
  if (has_window == has_polygon) fail("clip line: give exactly one of --window XMIN YMIN XMAX YMAX or --polygon POINTS");
  const std::string algo =
      o.algo.empty() ? std::string(enum_name(kLineClipAlgoNames, has_polygon ? LineClipAlgo::CyrusBeck : LineClipAlgo::CohenSutherland))
                     : o.algo;
  const std::optional<LineClipAlgo> line_algo = find_enum(kLineClipAlgoNames, algo);
  if (has_polygon && line_algo != LineClipAlgo::CyrusBeck)
    fail("--algo: " + algo + " clips against a rectangle; use --window, or --algo cyrus-beck with --polygon");

  const auto [w, region] = region_of(o, has_window, o.polygon, "--polygon");
  if (!line_algo) fail("--algo: unknown algorithm '" + algo + "' (" + enum_choices(kLineClipAlgoNames, ", ") + ")");

  LineClip r;
  TraceTable trace;
  if (*line_algo == LineClipAlgo::CohenSutherland) {
    std::vector<CohenSutherlandStep> steps;
    r = cohen_sutherland(s, w, &steps);
    trace = cohen_sutherland_table(steps);
  } else if (*line_algo == LineClipAlgo::LiangBarsky) {
    std::vector<LiangBarskyStep> steps;
    r = liang_barsky(s, w, &steps);
    trace = liang_barsky_table(steps);
  } else {
    CyrusBeckTrace tr;
    r = cyrus_beck(s, region, &tr, "--polygon");
    trace = cyrus_beck_table(tr);
  }

  if (!o.png.empty() || !o.svg.empty()) {
    Rect2 b = bounds_of({region, std::span<const Vec2>(&s.p0, 2)});
    const bool outcodes = *line_algo == LineClipAlgo::CohenSutherland;
    if (outcodes) {
      // Room for all nine outcode regions: a third of the window's size beyond each edge.
      const double m = std::max(w.xmax - w.xmin, w.ymax - w.ymin) / 3;
      b = {std::min(b.xmin, w.xmin - m), std::min(b.ymin, w.ymin - m), std::max(b.xmax, w.xmax + m), std::max(b.ymax, w.ymax + m)};
    }
    Diagram d(b);
    if (outcodes) outcode_regions(d, w);
    d.set_role("window");
    d.outline(region, kRegion, 2);
    d.set_role("segment");
    d.segment(s.p0, s.p1, kSubject, 1);
    d.set_role("visible");
    if (r.visible) d.segment(r.segment.p0, r.segment.p1, kResult, 3);
    d.set_role("endpoint");
    d.mark(s.p0, kSubject);
    d.mark(s.p1, kSubject);
    // The intersections each Cohen–Sutherland iteration computed, then the visible part's ends.
    std::vector<Vec2> labelled{s.p0, s.p1};
    auto is_new = [&](Vec2 p) { return std::none_of(labelled.begin(), labelled.end(), [&](Vec2 q) { return q == p; }); };
    d.set_role("intersection");
    if (outcodes)
      for (std::size_t i = 0; i < trace.rows.size(); ++i)
        if (trace_value_text(trace.at(i, "action")) == "clip") {
          const TracePoint tp = as_point(trace.at(i, "point"));
          const Vec2 p{tp.x, tp.y};
          if (r.visible && (p == r.segment.p0 || p == r.segment.p1)) continue;
          if (!is_new(p)) continue;
          d.mark(p, kPoint, 3);
          label_point(d, p, fmt(p), kPoint);
          labelled.push_back(p);
        }
    if (r.visible) {
      d.mark(r.segment.p0, kEnter);
      d.mark(r.segment.p1, kLeave);
      for (const Vec2& p : {r.segment.p0, r.segment.p1})
        if (is_new(p)) {
          label_point(d, p, fmt(p), p == r.segment.p0 ? kEnter : kLeave);
          labelled.push_back(p);
        }
    }
    d.set_role("label");
    label_point(d, s.p0, "P0", kPoint);
    label_point(d, s.p1, "P1", kPoint);
    std::vector<LegendEntry> legend{{LegendEntry::Swatch::Outline, kRegion, has_window ? "window" : "clip polygon"},
                                    {LegendEntry::Swatch::Line, kSubject, "segment P0P1"},
                                    {LegendEntry::Swatch::Line, kResult, "visible part"},
                                    {LegendEntry::Swatch::Dot, kEnter, "start of visible part"},
                                    {LegendEntry::Swatch::Dot, kLeave, "end of visible part"}};
    if (outcodes) {
      legend.push_back({LegendEntry::Swatch::Dot, kPoint, "intersection"});
      legend.push_back({LegendEntry::Swatch::Text, kCode, "outcode: above right below left", "1001"});
    }
    d.set_role("legend");
    d.legend(legend);
    write_diagram(d, o);
  }

  if (o.json) {
    nlohmann::json j{{"visible", r.visible}};
    const DigitsOption& shown = o.digits;
    if (r.visible)
      j["segment"] = {num(shown(r.segment.p0.x)), num(shown(r.segment.p0.y)), num(shown(r.segment.p1.x)),
                      num(shown(r.segment.p1.y))};
    if (o.trace) {
      j["trace"] = trace_rows_json(trace, clip_real_json);
      for (const TraceResult& res : trace.results) j[res.name] = as_real(res.value);
    }
    if (!o.png.empty()) j["png"] = o.png;
    if (!o.svg.empty()) j["svg"] = o.svg;
    print_json(io, j);
    return;
  }
  io.out << algo << ": ";
  if (r.visible)
    io.out << "visible " << fmt(shown_point(r.segment.p0, o.digits)) << " -> " << fmt(shown_point(r.segment.p1, o.digits)) << "\n";
  else
    io.out << "not visible\n";
  if (o.trace) print_trace(io, trace);
}

// ---- clip polygon ------------------------------------------------------------------------

// Sutherland–Hodgman pass by pass: each vertex pair's case, crossing and what it emits, then the
// polygon the pass leaves.
void print_sutherland_hodgman_trace(Io& io, const SutherlandHodgmanTrace& tr) {
  const TraceTable steps = sutherland_hodgman_table(tr);
  const TraceTable passes = sutherland_hodgman_passes_table(tr);
  io.out << "trace (per boundary, each edge s -> p of the polygon so far: in->in emits p, in->out the "
            "crossing I, out->in I and p, out->out nothing):\n";
  std::size_t i = 0, k = 0;
  for (long long pass = 1; pass <= static_cast<long long>(tr.passes.size()); ++pass) {
    io.out << "  pass " << pass << ": " << tr.passes[static_cast<std::size_t>(pass - 1)].boundary << "\n";
    for (; i < steps.rows.size() && as_integer(steps.at(i, "pass")) == pass; ++i) {
      auto cell = [&](std::string_view name) { return trace_value_text(steps.at(i, name)); };
      io.out << "    " << cell("s") << " -> " << cell("p") << ": " << cell("case")
             << (is_none(steps.at(i, "crossing")) ? "" : ", I = " + cell("crossing")) << " -> emit " << cell("emitted")
             << "\n";
    }
    std::string out;
    for (; k < passes.rows.size() && as_integer(passes.at(k, "pass")) == pass; ++k)
      if (!is_none(passes.at(k, "point"))) out += " " + trace_value_text(passes.at(k, "point"));
    io.out << "    output:" << (out.empty() ? " (empty)" : out) << "\n";
  }
}

// Weiler–Atherton: the two vertex lists with the intersections inserted and labelled, then the
// traversal loop by loop.
void print_weiler_atherton_trace(Io& io, const WeilerAthertonTrace& tr) {
  io.out << "trace (both polygons counterclockwise; entry/exit: the subject boundary enters/leaves the clip region):\n";
  for (int list = 0; list < 2; ++list) {
    const TraceTable t = weiler_atherton_list_table(tr, list);
    io.out << "  " << (list == 0 ? "subject" : "clip") << " list:\n";
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      auto cell = [&](std::string_view name) { return trace_value_text(t.at(i, name)); };
      io.out << "    " << cell("index") << " " << cell("point");
      if (!is_none(t.at(i, "label")))
        io.out << "  intersection " << cell("label") << " (" << (list == 0 ? "clip " : "subject ") << cell("other") << ")";
      io.out << "\n";
    }
  }
  const TraceTable x = weiler_atherton_intersections_table(tr);
  io.out << "  intersections:" << (x.rows.empty() ? " none" : "") << "\n";
  for (std::size_t i = 0; i < x.rows.size(); ++i)
    io.out << "    " << trace_value_text(x.at(i, "intersection")) << " " << trace_value_text(x.at(i, "point")) << " "
           << trace_value_text(x.at(i, "label")) << " (subject " << trace_value_text(x.at(i, "subject")) << ", clip "
           << trace_value_text(x.at(i, "clip")) << ")\n";
  const TraceTable t = weiler_atherton_traversal_table(tr);
  io.out << "  traversal:" << (t.rows.empty() ? " none (no piece of either boundary lies inside the other)" : "") << "\n";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    auto cell = [&](std::string_view name) { return trace_value_text(t.at(i, name)); };
    const std::string action = cell("action");
    io.out << "    polygon " << cell("polygon") << ": ";
    if (action == "close")
      io.out << "back at " << cell("point") << ": close -> output polygon " << cell("result") << "\n";
    else if (action == "discard")
      io.out << "back at " << cell("point") << ": no area, discarded\n";
    else
      io.out << action << " " << cell("list") << " " << cell("index") << " " << cell("point") << "\n";
  }
}

void run_clip_polygon(Io& io, const ClipOptions& o) {
  o.digits.check();
  check_picture_files({{"--png", o.png}, {"--svg", o.svg}});
  if (o.coords.size() != 1) fail("clip polygon: expected one POINTS argument \"x,y x,y ...\", got " + std::to_string(o.coords.size()));
  if (!o.polygon.empty()) fail("clip polygon: --polygon is for clip line; use --clip POINTS");
  const std::vector<Vec2> subject = point_list(o.coords[0], "POINTS");
  const bool has_window = !o.window.empty(), has_clip = !o.clip.empty();
  if (has_window == has_clip) fail("clip polygon: give exactly one of --window XMIN YMIN XMAX YMAX or --clip POINTS");
  const std::string algo =
      o.algo.empty()
          ? std::string(enum_name(kPolygonClipAlgoNames, has_window ? PolygonClipAlgo::SutherlandHodgman : PolygonClipAlgo::WeilerAtherton))
          : o.algo;
  const std::optional<PolygonClipAlgo> polygon_algo = find_enum(kPolygonClipAlgoNames, algo);
  if (!polygon_algo)
    fail("--algo: unknown polygon algorithm '" + algo + "' (" + enum_choices(kPolygonClipAlgoNames, ", ") + ")");

  const auto [w, region] = region_of(o, has_window, o.clip, "--clip");
  std::vector<Polygon2> result;
  const bool single = *polygon_algo == PolygonClipAlgo::SutherlandHodgman;
  SutherlandHodgmanTrace sh_trace;
  WeilerAthertonTrace wa_trace;
  if (single) {
    SutherlandHodgmanTrace* t = o.trace ? &sh_trace : nullptr;
    Polygon2 p = has_window ? sutherland_hodgman(subject, w, "POINTS", t)
                            : sutherland_hodgman(subject, region, "POINTS", "--clip", t);
    if (!p.empty()) result.push_back(std::move(p));
  } else {
    result = weiler_atherton(subject, region, "POINTS", has_window ? "--window" : "--clip", o.trace ? &wa_trace : nullptr);
  }

  if (!o.png.empty() || !o.svg.empty()) {
    Diagram d(bounds_of({subject, region}));
    d.set_role("result");
    for (const auto& p : result) d.fill(p, kResultFill);
    d.set_role("window");
    d.outline(region, kRegion, 2);
    d.set_role("subject");
    d.outline(subject, kSubject, 1);
    d.set_role("result");
    for (const auto& p : result) d.outline(p, kResult, 3);
    const std::vector<LegendEntry> legend{
        {LegendEntry::Swatch::Outline, kRegion, has_window ? "window" : "clip polygon"},
        {LegendEntry::Swatch::Line, kSubject, "subject polygon"},
        {LegendEntry::Swatch::Outline, kResult, result.size() == 1 ? "clipped polygon" : "clipped polygons", "", kResultFill}};
    d.set_role("legend");
    d.legend(legend);
    write_diagram(d, o);
  }

  auto poly_json = [&o](const Polygon2& p) {
    nlohmann::json a = nlohmann::json::array();
    for (const Vec2& v : p) a.push_back(pt(shown_point(v, o.digits)));
    return a;
  };
  if (o.json) {
    nlohmann::json j;
    if (single) {
      j["polygon"] = result.empty() ? nlohmann::json::array() : poly_json(result[0]);
    } else {
      j["polygons"] = nlohmann::json::array();
      for (const auto& p : result) j["polygons"].push_back(poly_json(p));
    }
    if (o.trace && single) {
      j["trace"] = trace_rows_json(sutherland_hodgman_table(sh_trace), clip_real_json);
      j["trace_passes"] = trace_rows_json(sutherland_hodgman_passes_table(sh_trace), clip_real_json);
    } else if (o.trace) {
      j["trace"] = trace_rows_json(weiler_atherton_traversal_table(wa_trace), clip_real_json);
      j["trace_intersections"] = trace_rows_json(weiler_atherton_intersections_table(wa_trace), clip_real_json);
      j["trace_subject"] = trace_rows_json(weiler_atherton_list_table(wa_trace, 0), clip_real_json);
      j["trace_clip"] = trace_rows_json(weiler_atherton_list_table(wa_trace, 1), clip_real_json);
    }
    if (!o.png.empty()) j["png"] = o.png;
    if (!o.svg.empty()) j["svg"] = o.svg;
    print_json(io, j);
    return;
  }
  io.out << algo << ": " << result.size() << (result.size() == 1 ? " polygon" : " polygons") << "\n";
  for (const auto& p : result) {
    io.out << " ";
    for (const Vec2& v : p) io.out << " " << format_number(o.digits(v.x)) << "," << format_number(o.digits(v.y));
    io.out << "   (area " << format_number(o.digits(std::fabs(signed_area(p)))) << ")\n";
  }
  if (o.trace && single) print_sutherland_hodgman_trace(io, sh_trace);
  else if (o.trace) print_weiler_atherton_trace(io, wa_trace);
}

void add_common(CLI::App* sub, const std::shared_ptr<ClipOptions>& o) {
  sub->add_option("--window", o->window, "Clip rectangle XMIN YMIN XMAX YMAX (closed)")->expected(4)->allow_extra_args(false);
  sub->add_option("--algo", o->algo, "Algorithm");
  sub->add_option("--png", o->png, "Also draw the result to this PNG");
  sub->add_option("--svg", o->svg, "Also draw the result as SVG to this file (as does --png FILE.svg)");
  add_digits_option(*sub, o->digits, "the result's coordinates; traces keep every digit");
  add_json_flag(*sub, o->json);
}

}  // namespace

Action register_clip(CLI::App& app) {
  auto o = std::make_shared<ClipOptions>();
  CLI::App* clip = app.add_subcommand("clip", "Clip a segment or a polygon");
  clip->require_subcommand(1);
  CLI::App* line = clip->add_subcommand("line", "Clip the segment X0 Y0 X1 Y1 against a window or a convex polygon");
  line->add_option("X0 Y0 X1 Y1", o->coords, "The segment's end points")->expected(4)->required();
  add_common(line, o);
  line->add_option("--polygon", o->polygon, "Convex clip polygon \"x,y x,y ...\" (either orientation; with --algo cyrus-beck)");
  line->add_option("--clip", o->clip, "(for clip polygon)")->group("");
  line->add_flag("--trace", o->trace, "Print the outcodes per iteration (Cohen-Sutherland) or the t values (Liang-Barsky, Cyrus-Beck)");
  line->footer("--algo cohen-sutherland (default with --window) | liang-barsky | cyrus-beck (with --polygon; default there)");
  CLI::App* poly = clip->add_subcommand("polygon", "Clip a polygon against a window or another polygon");
  poly->add_option("POINTS", o->coords, "Subject polygon \"x,y x,y ...\"")->expected(1)->required();
  add_common(poly, o);
  poly->add_option("--clip", o->clip, "Clip polygon \"x,y x,y ...\" (concave allowed with weiler-atherton)");
  poly->add_option("--polygon", o->polygon, "(for clip line)")->group("");
  poly->add_flag("--trace", o->trace,
                 "Print each pass's vertex pairs (Sutherland-Hodgman) or the vertex lists, intersections and "
                 "traversal (Weiler-Atherton)");
  poly->footer("--algo sutherland-hodgman (default with --window; convex --clip) | weiler-atherton (default with --clip)");
  return [o, line, poly](Io& io) {
    if (line->parsed()) run_clip_line(io, *o);
    else if (poly->parsed()) run_clip_polygon(io, *o);
  };
}

}  // namespace softgfx::cli
