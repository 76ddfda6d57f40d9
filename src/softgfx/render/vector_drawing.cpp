// Vector drawings of a frame (vector_drawing.h): the SVG documents through the 2D picture's SVG
// writer (raster2d/svg_writer.h), and hidden-line removal against the visible pieces.
#include <softgfx/render/vector_drawing.h>

#include <algorithm>
#include <cmath>

#include <softgfx/geometry/mesh.h>
#include <softgfx/raster2d/picture.h>
#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/raster2d/svg_writer.h>
#include <softgfx/scene/scene.h>

namespace softgfx {
namespace {

Rgba8 code(Rgba c, bool srgb) {
  return rgba8(encode_8bit(c.r, srgb), encode_8bit(c.g, srgb), encode_8bit(c.b, srgb), 255);
}

// Raster coordinates (y down, pixel centres at i + ½) → the picture's canvas (y up, centres at
// integers), which its SVG writer maps back onto the same place.
Vec2 canvas(Vec2 p, int height) { return {p.x - 0.5, height - 0.5 - p.y}; }

Picture blank(int width, int height, Rgba background, bool srgb) {
  Picture pic;
  pic.width = width;
  pic.height = height;
  pic.background = code(background, srgb);
  return pic;
}

// The pieces that may contain a point, by a uniform grid of cells over the image, sized for a
// few pieces a cell (2 to 32 pixels).
class PieceGrid {
 public:
  PieceGrid(std::span<const VisiblePiece> pieces, int width, int height) : pieces_(pieces) {
    const double per_piece = static_cast<double>(width) * height / static_cast<double>(std::max<std::size_t>(pieces.size(), 1));
    cell_ = std::clamp(std::sqrt(per_piece), 2.0, 32.0);
    nx_ = std::max(1, static_cast<int>(std::ceil(width / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(height / cell_)));
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      for (Vec2 v : pieces[i].outline) x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
      for (int cy = cell(y0, ny_); cy <= cell(y1, ny_); ++cy)
        for (int cx = cell(x0, nx_); cx <= cell(x1, nx_); ++cx) cells_[index(cx, cy)].push_back(static_cast<std::uint32_t>(i));
    }
  }
  double cell_size() const { return cell_; }
  const std::vector<std::uint32_t>& near(Vec2 p) const { return cells_[index(cell(p.x, nx_), cell(p.y, ny_))]; }
  // The piece containing p, or nullptr.
  const VisiblePiece* at(Vec2 p) const {
    for (std::uint32_t i : near(p))
      if (point_in_polygon(pieces_[i].outline, p)) return &pieces_[i];
    return nullptr;
  }

 private:
  int cell(double v, int n) const { return std::clamp(static_cast<int>(std::floor(v / cell_)), 0, n - 1); }
  std::size_t index(int cx, int cy) const { return static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx); }
  std::span<const VisiblePiece> pieces_;
  double cell_ = 16;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
};

// Where the segment a→b crosses the segment c→d, as a parameter of a→b in (0, 1).
bool crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double& t) {
  const Vec2 r = b - a, s = d - c;
  const double den = r.x * s.y - r.y * s.x;
  if (den == 0) return false;
  const Vec2 q = c - a;
  t = (q.x * s.y - q.y * s.x) / den;
  const double u = (q.x * r.y - q.y * r.x) / den;
  return t > 0 && t < 1 && u >= 0 && u <= 1;
}

}  // namespace

std::string polygons_svg(std::span<const VectorPolygon> polygons, int width, int height, Rgba background, bool srgb) {
  Picture pic = blank(width, height, background, srgb);
  std::vector<Vec2> pts;
  for (const VectorPolygon& p : polygons) {
    pts.clear();
    for (Vec2 v : p.outline) pts.push_back(canvas(v, height));
    pic.fill(pts, code(p.color, srgb), "piece");
  }
  // Each piece also stroked with its own colour, half a pixel wide: an antialiasing renderer
  // blends the two sides of a shared edge with the background (a visible seam) otherwise.  Drawn
  // back to front, a stroke that spills over a nearer piece is covered by that piece again.
  const std::string svg = picture_svg(pic);
  std::string out;
  out.reserve(svg.size() + svg.size() / 2);
  const std::string tag = "<polygon class=\"piece\"", fill = " fill=\"#";
  for (std::size_t at = 0; at < svg.size();) {
    const std::size_t eol = std::min(svg.find('\n', at), svg.size());
    std::string line = svg.substr(at, eol - at);
    const std::size_t f = line.find(fill);
    if (line.compare(0, tag.size(), tag) == 0 && f != std::string::npos)
      line.insert(line.size() - 2, " stroke=\"#" + line.substr(f + fill.size(), 6) + "\" stroke-width=\"0.5\" stroke-linejoin=\"round\"");
    out += line;
    if (eol < svg.size()) out += '\n';
    at = eol + 1;
  }
  return out;
}

std::string segments_svg(std::span<const ProjectedSegment> segments, int width, int height, Rgba background, bool srgb) {
  Picture pic = blank(width, height, background, srgb);
  for (const ProjectedSegment& s : segments) pic.segment(canvas(s.a, height), canvas(s.b, height), code(s.color, srgb), 1, "edge");
  return picture_svg(pic);
}

std::vector<ProjectedSegment> visible_segment_parts(std::span<const ProjectedSegment> segments, const VisibilityInput& in,
                                                    std::span<const VisiblePiece> pieces) {
  std::vector<std::array<double, 3>> planes(in.polygon_count());
  std::vector<char> has_plane(in.polygon_count(), 0);
  for (std::size_t i = 0; i < planes.size(); ++i) has_plane[i] = polygon_depth_plane(in, i, planes[i].data());
  const PieceGrid grid(pieces, in.width, in.height);
  std::vector<ProjectedSegment> out;
  std::vector<double> cuts;
  std::vector<std::uint32_t> seen;
  for (const ProjectedSegment& s : segments) {
    const Vec2 d = s.b - s.a;
    const double len = std::sqrt(dot(d, d));
    if (!(len > 0)) continue;
    // Every piece near the segment (the grid's cells along it, a half cell at a time).
    seen.clear();
    const int steps = static_cast<int>(std::ceil(len / (grid.cell_size() / 2))) + 1;
    for (int k = 0; k <= steps; ++k)
      for (std::uint32_t i : grid.near(s.a + d * (static_cast<double>(k) / steps))) seen.push_back(i);
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    cuts.assign({0.0, 1.0});
    for (std::uint32_t i : seen) {
      const std::vector<Vec2>& o = pieces[i].outline;
      for (std::size_t e = 0; e < o.size(); ++e) {
        double t = 0;
        if (crossing(s.a, s.b, o[e], o[(e + 1) % o.size()], t)) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    const Vec2 normal{-d.y / len * 0.01, d.x / len * 0.01};
    bool open = false;
    double from = 0;
    auto emit = [&](double t0, double t1) {
      out.push_back({s.a + d * t0, s.a + d * t1, s.za + (s.zb - s.za) * t0, s.za + (s.zb - s.za) * t1, s.color});
    };
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double t0 = cuts[k], t1 = cuts[k + 1];
      if (t1 - t0 <= 0) continue;
      const double tm = 0.5 * (t0 + t1);
      const Vec2 m = s.a + d * tm;
      const double z = s.za + (s.zb - s.za) * tm;
      // Hidden when the surface on each side of the middle lies in front of the edge there.
      bool hidden = true;
      for (const Vec2 side : {m + normal, m - normal}) {
        const VisiblePiece* p = grid.at(side);
        if (!p || !has_plane[p->id]) {
          hidden = false;
          break;
        }
        const auto& pl = planes[p->id];
        const double zs = pl[0] * m.x + pl[1] * m.y + pl[2];
        if (!(zs > z + 1e-5 * std::max(std::fabs(z), std::fabs(zs)) + 1e-6)) {
          hidden = false;
          break;
        }
      }
      if (!hidden && !open) open = true, from = t0;
      if (hidden && open) open = false, emit(from, t0);
    }
    if (open) emit(from, 1.0);
  }
  return out;
}

std::vector<ProjectedSegment> wireframe_segments(const Scene& scene, const Mesh& mesh, const Camera& camera, int width,
                                                 int height, const WireframeOptions& options, const RasterOptions& raster) {
  std::vector<ProjectedSegment> segments;
  Image probe(1, 1);
  WireframeRenderer r(probe, camera);
  r.record_segments(&segments);
  // (The projection is the camera's alone: a 1-pixel target would scale it, so the recorder's
  // raster points are rescaled from the probe's 1 × 1 raster to the image's.)
  r.draw_mesh(mesh, options.color);
  for (ProjectedSegment& s : segments) {
    s.a = {s.a.x * width, s.a.y * height};
    s.b = {s.b.x * width, s.b.y * height};
  }
  if (!options.hidden_lines) return segments;
  RasterOptions ro = raster;
  ro.width = width;
  ro.height = height;
  ro.visibility = Visibility::WeilerAtherton;
  ro.shadows = false;
  ro.shading = ShadingMode::Flat;
  ro.camera = &camera;
  RasterRenderer renderer(scene, ro);
  try {
    renderer.render();
  } catch (const Error& e) {
    throw hidden_lines_limit_error(e);
  }
  return visible_segment_parts(segments, renderer.visibility_input(), renderer.visible_pieces());
}

Error hidden_lines_limit_error(const Error& e) {
  if (e.field() != "visibility") return e;
  std::string detail = e.detail();
  const std::string advice = kWeilerAthertonLimitAdvice;
  if (detail.ends_with(advice)) detail.erase(detail.size() - advice.size());
  return e.renamed("hidden_lines", "removing hidden lines, " + detail + "; draw with --hidden-lines show or fewer polygons");
}

Image draw_segments(std::span<const ProjectedSegment> segments, const Camera& camera, int width, int height, Rgba background) {
  Image img(width, height, background);
  WireframeRenderer r(img, camera);
  for (const ProjectedSegment& s : segments) r.draw_raster_line(s.a, s.b, s.color);
  return img;
}

}  // namespace softgfx
