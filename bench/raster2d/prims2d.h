// The benchmark primitive list ../shared/bench/prims2d.txt.gz, one primitive per line, in the
// contract's 2D convention (integer lattice, pixel named by its integer centre, y up, image row
// H−1−y):  "line X0 Y0 X1 Y1 R G B", "poly N x0 y0 .. R G B" (even-odd), "circle XC YC RAD R G B",
// plus "canvas W H" and "seed S" headers and '#' comments.
#pragma once

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/raster2d/polygon_fill.h>

namespace softgfx::bench {

struct LinePrim {
  int x0, y0, x1, y1;
  Rgba8 color;
};
struct PolyPrim {
  std::vector<Vec2> vertices;
  Rgba8 color;
};
struct CirclePrim {
  int xc, yc, r;
  Rgba8 color;
};

struct Prims2d {
  int width = 1024, height = 1024;
  std::vector<LinePrim> lines;
  std::vector<PolyPrim> polys;
  std::vector<CirclePrim> circles;
};

inline Rgba8 read_color(std::istringstream& in) {
  int r = 0, g = 0, b = 0;
  in >> r >> g >> b;
  return rgba8(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b));
}

inline Prims2d load_prims2d(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  Prims2d p;
  int lineno = 0;
  std::string error;
  auto parse = [&](const std::string& text) {
    ++lineno;
    std::istringstream in(text);
    std::string kind;
    if (!(in >> kind) || kind[0] == '#') return;
    if (kind == "canvas") {
      in >> p.width >> p.height;
    } else if (kind == "line") {
      LinePrim l{};
      in >> l.x0 >> l.y0 >> l.x1 >> l.y1;
      l.color = read_color(in);
      p.lines.push_back(l);
    } else if (kind == "poly") {
      int n = 0;
      in >> n;
      PolyPrim q;
      for (int i = 0; i < n; ++i) {
        double x = 0, y = 0;
        in >> x >> y;
        q.vertices.push_back({x, y});
      }
      q.color = read_color(in);
      p.polys.push_back(std::move(q));
    } else if (kind == "circle") {
      CirclePrim c{};
      in >> c.xc >> c.yc >> c.r;
      c.color = read_color(in);
      p.circles.push_back(c);
    } else if (kind != "seed") {
      error = path + ":" + std::to_string(lineno) + ": unknown primitive '" + kind + "'";
    }
    if (in.fail() && error.empty()) error = path + ":" + std::to_string(lineno) + ": malformed " + kind;
  };
  std::string line;
  char buf[4096];
  while (error.empty() && gzgets(f, buf, sizeof buf)) {
    line += buf;
    if (line.back() != '\n') continue;  // the rest of a line longer than the buffer follows
    parse(line);
    line.clear();
  }
  if (error.empty() && !line.empty()) parse(line);
  if (!error.empty()) {
    gzclose(f);
    throw std::runtime_error(error);
  }
  gzclose(f);
  return p;
}

// The four benchmarked kinds of primitives.
enum Kind { kLines, kPolygons, kOutlines, kDiscs, kKinds };
inline const char* const kKindName[kKinds] = {"lines", "polygons", "circle outlines", "filled circles"};

// Lattice pixels of each kind as softgfx draws them (the nominal work for Mpixel/s).
inline std::size_t count_pixels(Kind k, const Prims2d& p) {
  std::size_t n = 0;
  const LatticeRect all{0, 0, p.width - 1, p.height - 1};
  switch (k) {
    case kLines:
      for (const LinePrim& l : p.lines) {
        const auto r = clip_bresenham_steps({l.x0, l.y0}, {l.x1, l.y1}, all);
        if (r) n += static_cast<std::size_t>(r->last - r->first + 1);
      }
      break;
    case kPolygons: {
      PolygonFiller f;
      for (const PolyPrim& q : p.polys) {
        f.clear();
        f.add_contour(q.vertices);
        f.spans(FillRule::EvenOdd, all);
        n += f.pixel_count();
      }
      break;
    }
    case kOutlines:
      for (const CirclePrim& c : p.circles)
        for (const Pixel& q : midpoint_circle({c.xc, c.yc}, c.r)) n += all.contains(q) ? 1 : 0;
      break;
    case kDiscs:
      for (const CirclePrim& c : p.circles) {
        std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> rows;
        for (const Pixel& q : midpoint_circle({c.xc, c.yc}, c.r)) {
          auto [it, fresh] = rows.try_emplace(q.y, q.x, q.x);
          it->second.first = std::min(it->second.first, q.x);
          it->second.second = std::max(it->second.second, q.x);
        }
        for (const auto& [y, e] : rows)
          if (y >= 0 && y < p.height) {
            const std::int64_t a = std::max<std::int64_t>(e.first, 0), b = std::min<std::int64_t>(e.second, p.width - 1);
            if (a <= b) n += static_cast<std::size_t>(b - a + 1);
          }
      }
      break;
    default: break;
  }
  return n;
}

}  // namespace softgfx::bench
