// Side-by-side timing of the 2D primitives of ../shared/bench/prims2d.txt.gz in softgfx, Cairo
// (image surface, CAIRO_ANTIALIAS_NONE) and AGG (aliased: the scan-line rasteriser with a binary
// scanline and a 0.5 coverage threshold, and for lines and circles also renderer_primitives,
// AGG's integer Bresenham routines), all in one run on one 1024×1024 RGBA canvas each.  Each
// pass draws every primitive of one kind; passes are interleaved engine by engine and the
// median of --reps passes is reported with Mpixel/s (lattice pixels of the softgfx result per
// second).  Times are the thread's CPU time (clock_gettime(CLOCK_THREAD_CPUTIME_ID)), so other
// load on a shared machine inflates them less than wall-clock time; the wall-clock medians are
// printed too.  "agree" is the share of touched pixels whose colour matches the softgfx image.
//   compare_raster2d [--prims FILE] [--reps N] [--svg DIR] [--tsv] [--kind K]
// --svg DIR also writes the primitives as SVG files for `softgfx render2d`; --kind K (0 lines,
// 1 polygons, 2 circle outlines, 3 filled circles) runs that kind only and --engine E (softgfx,
// cairo, agg, agg-prim, render2d) that engine only (for callgrind, which counts the whole run).
#include <cairo.h>

#include <agg_conv_stroke.h>
#include <agg_ellipse.h>
#include <agg_gamma_functions.h>
#include <agg_path_storage.h>
#include <agg_pixfmt_rgba.h>
#include <agg_rasterizer_scanline_aa.h>
#include <agg_renderer_base.h>
#include <agg_renderer_primitives.h>
#include <agg_renderer_scanline.h>
#include <agg_rendering_buffer.h>
#include <agg_scanline_bin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/raster2d/svg.h>

#include "prims2d.h"

namespace softgfx::bench {
namespace {


// ---- Cairo: device y down, pixel (i, j) centred at (i + ½, j + ½); lattice (x, y) is at
// (x + ½, H − y − ½).
struct CairoEngine {
  int w, h;
  cairo_surface_t* surface;
  cairo_t* cr;
  CairoEngine(int w_, int h_) : w(w_), h(h_) {
    surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cr = cairo_create(surface);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    cairo_set_line_width(cr, 1.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);  // both end pixels, as the lattice lines have
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  }
  ~CairoEngine() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  CairoEngine(const CairoEngine&) = delete;
  CairoEngine& operator=(const CairoEngine&) = delete;
  double dx(double x) const { return x + 0.5; }
  double dy(double y) const { return h - y - 0.5; }
  void color(Rgba8 c) { cairo_set_source_rgb(cr, red8(c) / 255.0, green8(c) / 255.0, blue8(c) / 255.0); }
  void clear() {
    cairo_surface_flush(surface);
    std::memset(cairo_image_surface_get_data(surface), 0,
                static_cast<std::size_t>(cairo_image_surface_get_stride(surface)) * static_cast<std::size_t>(h));
    cairo_surface_mark_dirty(surface);
  }
  void draw(Kind k, const Prims2d& p) {
    switch (k) {
      case kLines:
        for (const LinePrim& l : p.lines) {
          color(l.color);
          cairo_move_to(cr, dx(l.x0), dy(l.y0));
          cairo_line_to(cr, dx(l.x1), dy(l.y1));
          cairo_stroke(cr);
        }
        break;
      case kPolygons:
        for (const PolyPrim& q : p.polys) {
          color(q.color);
          cairo_move_to(cr, dx(q.vertices[0].x), dy(q.vertices[0].y));
          for (std::size_t i = 1; i < q.vertices.size(); ++i) cairo_line_to(cr, dx(q.vertices[i].x), dy(q.vertices[i].y));
          cairo_close_path(cr);
          cairo_fill(cr);
        }
        break;
      case kOutlines:
      case kDiscs:
        for (const CirclePrim& c : p.circles) {
          color(c.color);
          cairo_new_sub_path(cr);
          cairo_arc(cr, dx(c.xc), dy(c.yc), c.r, 0, 2 * std::numbers::pi);
          if (k == kOutlines) cairo_stroke(cr); else cairo_fill(cr);
        }
        break;
      default: break;
    }
    cairo_surface_flush(surface);
  }
  // Lattice (x, y) as packed RGBA (Cairo stores premultiplied ARGB in native order; opaque here).
  Rgba8 at(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface) +
                               static_cast<std::ptrdiff_t>(h - 1 - y) * cairo_image_surface_get_stride(surface);
    std::uint32_t v = 0;
    std::memcpy(&v, row + 4 * x, 4);
    return rgba8(static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v),
                 static_cast<std::uint8_t>(v >> 24));
  }
};

// ---- AGG: the same device frame as Cairo.
struct AggEngine {
  using PixFmt = agg::pixfmt_rgba32;
  using Base = agg::renderer_base<PixFmt>;
  int w, h;
  std::vector<unsigned char> buf;
  agg::rendering_buffer rbuf;
  PixFmt pf;
  Base base;
  agg::renderer_scanline_bin_solid<Base> solid;
  agg::renderer_primitives<Base> prim;
  agg::rasterizer_scanline_aa<> ras;
  agg::scanline_bin sl;
  bool primitives;  // renderer_primitives (Bresenham) instead of the scan-line rasteriser
  AggEngine(int w_, int h_, bool use_primitives)
      : w(w_), h(h_), buf(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_) * 4),
        rbuf(buf.data(), static_cast<unsigned>(w_), static_cast<unsigned>(h_), w_ * 4), pf(rbuf), base(pf),
        solid(base), prim(base), primitives(use_primitives) {
    ras.gamma(agg::gamma_threshold(0.5));
  }
  double dx(double x) const { return x + 0.5; }
  double dy(double y) const { return h - y - 0.5; }
  static agg::rgba8 color(Rgba8 c) { return agg::rgba8(red8(c), green8(c), blue8(c), 255); }
  void clear() { std::fill(buf.begin(), buf.end(), 0); }
  bool supports(Kind k) const { return !primitives || k != kPolygons; }
  template <class Path>
  void fill_path(Path& path, Rgba8 c) {
    ras.reset();
    ras.add_path(path);
    solid.color(color(c));
    agg::render_scanlines(ras, sl, solid);
  }
  void draw(Kind k, const Prims2d& p) {
    if (primitives) {
      switch (k) {
        case kLines:
          for (const LinePrim& l : p.lines) {
            prim.line_color(color(l.color));
            prim.line(prim.coord(dx(l.x0)), prim.coord(dy(l.y0)), prim.coord(dx(l.x1)), prim.coord(dy(l.y1)), true);
          }
          break;
        case kOutlines:
          for (const CirclePrim& c : p.circles) {
            prim.line_color(color(c.color));
            prim.ellipse(c.xc, h - 1 - c.yc, c.r, c.r);
          }
          break;
        case kDiscs:
          for (const CirclePrim& c : p.circles) {
            prim.fill_color(color(c.color));
            prim.solid_ellipse(c.xc, h - 1 - c.yc, c.r, c.r);
          }
          break;
        default: break;
      }
      return;
    }
    switch (k) {
      case kLines:
        for (const LinePrim& l : p.lines) {
          agg::path_storage path;
          path.move_to(dx(l.x0), dy(l.y0));
          path.line_to(dx(l.x1), dy(l.y1));
          agg::conv_stroke<agg::path_storage> stroke(path);
          stroke.width(1.0);
          stroke.line_cap(agg::square_cap);
          fill_path(stroke, l.color);
        }
        break;
      case kPolygons:
        ras.filling_rule(agg::fill_even_odd);
        for (const PolyPrim& q : p.polys) {
          agg::path_storage path;
          path.move_to(dx(q.vertices[0].x), dy(q.vertices[0].y));
          for (std::size_t i = 1; i < q.vertices.size(); ++i) path.line_to(dx(q.vertices[i].x), dy(q.vertices[i].y));
          path.close_polygon();
          fill_path(path, q.color);
        }
        ras.filling_rule(agg::fill_non_zero);
        break;
      case kOutlines:
        for (const CirclePrim& c : p.circles) {
          agg::ellipse e(dx(c.xc), dy(c.yc), c.r, c.r);
          agg::conv_stroke<agg::ellipse> stroke(e);
          stroke.width(1.0);
          fill_path(stroke, c.color);
        }
        break;
      case kDiscs:
        for (const CirclePrim& c : p.circles) {
          agg::ellipse e(dx(c.xc), dy(c.yc), c.r, c.r);
          fill_path(e, c.color);
        }
        break;
      default: break;
    }
  }
  Rgba8 at(int x, int y) const {
    const unsigned char* q = buf.data() + (static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4;
    return rgba8(q[0], q[1], q[2], q[3]);
  }
};

// ---- softgfx.
struct SoftgfxEngine {
  Canvas canvas;
  PolygonFiller filler;
  SoftgfxEngine(int w, int h) : canvas(w, h, 0) {}
  void clear() { canvas.clear(0); }
  void draw(Kind k, const Prims2d& p) {
    switch (k) {
      case kLines:
        for (const LinePrim& l : p.lines) draw_bresenham_line(canvas, {l.x0, l.y0}, {l.x1, l.y1}, l.color);
        break;
      case kPolygons:
        for (const PolyPrim& q : p.polys) {
          filler.clear();
          filler.add_contour(q.vertices);
          filler.fill(canvas, q.color, FillRule::EvenOdd);
        }
        break;
      case kOutlines:
        for (const CirclePrim& c : p.circles) draw_midpoint_circle(canvas, {c.xc, c.yc}, c.r, c.color);
        break;
      case kDiscs:
        for (const CirclePrim& c : p.circles) fill_midpoint_circle(canvas, {c.xc, c.yc}, c.r, c.color);
        break;
      default: break;
    }
  }
  Rgba8 at(int x, int y) const { return canvas.at(x, y); }
};

template <class A, class B>
double agreement(const A& a, const B& b, int w, int h) {
  std::size_t touched = 0, same = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba8 u = a.at(x, y), v = b.at(x, y);
      if (u == 0 && v == 0) continue;
      ++touched;
      same += u == v ? 1 : 0;
    }
  return touched ? static_cast<double>(same) / static_cast<double>(touched) : 1.0;
}

std::string svg_color(Rgba8 c) {
  char s[16];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", red8(c), green8(c), blue8(c));
  return s;
}

// The primitives as SVG (device y down: lattice (x, y) at (x + ½, H − y − ½)).
void write_svgs(const Prims2d& p, const std::string& dir) {
  const double h = p.height;
  auto X = [](double x) { return x + 0.5; };
  auto Y = [h](double y) { return h - y - 0.5; };
  auto open = [&](const std::string& name) {
    auto f = std::make_unique<std::ofstream>(dir + "/" + name);
    if (!*f) throw std::runtime_error("cannot write " + dir + "/" + name);
    *f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << p.width << "\" height=\"" << p.height
       << "\" viewBox=\"0 0 " << p.width << " " << p.height << "\">\n";
    return f;
  };
  {
    auto f = open("lines.svg");
    for (const LinePrim& l : p.lines)
      *f << "<line x1=\"" << X(l.x0) << "\" y1=\"" << Y(l.y0) << "\" x2=\"" << X(l.x1) << "\" y2=\"" << Y(l.y1)
         << "\" stroke=\"" << svg_color(l.color) << "\"/>\n";
    *f << "</svg>\n";
  }
  {
    auto f = open("polygons.svg");
    f->precision(17);
    for (const PolyPrim& q : p.polys) {
      *f << "<polygon fill-rule=\"evenodd\" fill=\"" << svg_color(q.color) << "\" points=\"";
      for (std::size_t i = 0; i < q.vertices.size(); ++i) *f << (i ? " " : "") << X(q.vertices[i].x) << "," << Y(q.vertices[i].y);
      *f << "\"/>\n";
    }
    *f << "</svg>\n";
  }
  for (const bool filled : {false, true}) {
    auto f = open(filled ? "circles_filled.svg" : "circles_outline.svg");
    for (const CirclePrim& c : p.circles)
      *f << "<circle cx=\"" << X(c.xc) << "\" cy=\"" << Y(c.yc) << "\" r=\"" << c.r << "\" "
         << (filled ? "fill=\"" + svg_color(c.color) + "\"" : "fill=\"none\" stroke=\"" + svg_color(c.color) + "\"")
         << "/>\n";
    *f << "</svg>\n";
  }
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int run(int argc, char** argv) {
  std::string path = "../shared/bench/prims2d.txt.gz", svg_dir;
  int reps = 7;
  bool tsv = false;
  int only_kind = -1;
  std::string only_engine;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--prims" && i + 1 < argc) path = argv[++i];
    else if (a == "--reps" && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--svg" && i + 1 < argc) svg_dir = argv[++i];
    else if (a == "--tsv") tsv = true;
    else if (a == "--kind" && i + 1 < argc) only_kind = std::atoi(argv[++i]);
    else if (a == "--engine" && i + 1 < argc) only_engine = argv[++i];
    else {
      std::cerr << "usage: compare_raster2d [--prims FILE] [--reps N] [--svg DIR] [--tsv] [--kind K] [--engine E]\n";
      return 2;
    }
  }
  const Prims2d p = load_prims2d(path);
  if (!svg_dir.empty()) write_svgs(p, svg_dir);

  SoftgfxEngine soft(p.width, p.height);
  CairoEngine cairo(p.width, p.height);
  AggEngine agg_scan(p.width, p.height, false), agg_prim(p.width, p.height, true);
  const char* names[] = {"softgfx", "cairo", "agg", "agg-prim", "render2d"};
  constexpr int kEngines = 5;
  // With --svg: the SVG files parsed once, then render_svg (what `softgfx render2d` times as
  // time_ms.render: canvas, drawing, row order) timed in the same interleaved passes.
  std::vector<SvgDocument> docs;
  if (!svg_dir.empty())
    for (const char* file : {"lines.svg", "polygons.svg", "circles_outline.svg", "circles_filled.svg"})
      docs.push_back(load_svg(svg_dir + "/" + file));

  std::vector<double> ms[kKinds][kEngines], wall[kKinds][kEngines];
  double agree[kKinds][kEngines] = {};
  using Clock = std::chrono::steady_clock;
  for (int rep = 0; rep < reps; ++rep)
    for (int k = 0; k < kKinds; ++k) {
      if (only_kind >= 0 && k != only_kind) continue;
      const Kind kind = static_cast<Kind>(k);
      auto timed = [&](int e, auto& engine) {
        if (!only_engine.empty() && only_engine != names[e]) return;
        engine.clear();
        const auto w0 = Clock::now();
        const double c0 = thread_cpu_ms();
        engine.draw(kind, p);
        ms[k][e].push_back(thread_cpu_ms() - c0);
        wall[k][e].push_back(std::chrono::duration<double, std::milli>(Clock::now() - w0).count());
      };
      timed(0, soft);
      timed(1, cairo);
      timed(2, agg_scan);
      if (agg_prim.supports(kind)) timed(3, agg_prim);
      if (!docs.empty() && (only_engine.empty() || only_engine == names[4])) {
        const auto w0 = Clock::now();
        const double c0 = thread_cpu_ms();
        const Canvas c = render_svg(docs[static_cast<std::size_t>(k)]);
        ms[k][4].push_back(thread_cpu_ms() - c0);
        wall[k][4].push_back(std::chrono::duration<double, std::milli>(Clock::now() - w0).count());
      }
      if (rep == reps - 1 && only_engine.empty()) {
        agree[k][0] = 1;
        agree[k][1] = agreement(soft, cairo, p.width, p.height);
        agree[k][2] = agreement(soft, agg_scan, p.width, p.height);
        if (agg_prim.supports(kind)) agree[k][3] = agreement(soft, agg_prim, p.width, p.height);
      }
    }

  if (tsv) std::cout << "kind\tengine\tpixels\tms\tmpix_s\tagree\twall_ms\n";
  for (int k = 0; k < kKinds; ++k) {
    const std::size_t px = count_pixels(static_cast<Kind>(k), p);
    for (int e = 0; e < kEngines; ++e) {
      if (ms[k][e].empty()) continue;
      const double t = median(ms[k][e]);
      const double mpix = static_cast<double>(px) * 1e-3 / t;
      if (tsv)
        std::cout << kKindName[k] << "\t" << names[e] << "\t" << px << "\t" << t << "\t" << mpix << "\t" << agree[k][e]
                  << "\t" << median(wall[k][e]) << "\n";
      else
        std::printf("%-16s %-9s %10zu px %9.2f ms %9.1f Mpix/s  agree %.3f  (wall %.2f ms)\n", kKindName[k], names[e], px,
                    t, mpix, agree[k][e], median(wall[k][e]));
    }
  }
  return 0;
}

}  // namespace
}  // namespace softgfx::bench

int main(int argc, char** argv) {
  try {
    return softgfx::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "compare_raster2d: " << e.what() << "\n";
    return 1;
  }
}
