// The vector drawings against independent answers: the Weiler–Atherton SVG rasterised by the 2D
// stage's own SVG renderer (and by rsvg-convert, where installed) is the --shading flat image
// except along edges; the pieces' areas add up to the area the z-buffer covers; hidden-line
// removal keeps exactly the edges of front-facing faces of a box (their projected lengths computed
// from the camera alone); a wireframe SVG has one <line> per edge.
#include <softgfx/render/vector_drawing.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh.h>
#include <softgfx/image/image_io.h>
#include <softgfx/raster2d/clip_polygon.h>
#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/raster2d/svg.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>

namespace softgfx {
namespace {

Scene small(const char* name, int w, int h) {
  Scene s = builtin_scene(name);
  s.image.width = w;
  s.image.height = h;
  return s;
}

RasterOptions flat_wa() {
  RasterOptions o;
  o.visibility = Visibility::WeilerAtherton;
  o.shading = ShadingMode::Flat;
  o.shadows = false;
  o.threads = 2;
  o.keep_depth = true;
  o.patch_steps = 6;  // the teapot in 2 304 triangles: the method is O(n²), and this runs under sanitizers too
  return o;
}

Rgba background_of(const Scene& s) {
  return {static_cast<float>(s.image.background.r), static_cast<float>(s.image.background.g),
          static_cast<float>(s.image.background.b), 1};
}

// The distance from a pixel's centre to the nearest piece boundary.
double edge_distance(const std::vector<VectorPolygon>& polys, int x, int y) {
  double d = INFINITY;
  for (const VectorPolygon& p : polys) d = std::min(d, distance_to_boundary(p.outline, {x + 0.5, y + 0.5}));
  return d;
}

struct Mismatch {
  std::size_t pixels = 0, interior = 0;  // differing pixels; of those, farther than `near` from every edge
  std::size_t compared_interior = 0;     // pixels inside a region of one colour
};
// Pixels of `svg_pixel(x, y)` (8-bit RGB) against the frame's 8-bit codes.
template <typename F>
Mismatch compare(const RasterFrame& f, const std::vector<VectorPolygon>& polys, double near, int tolerance, F&& svg_pixel) {
  Mismatch m;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const Rgba c = f.color.at(x, y);
      const int want[3] = {encode_8bit(c.r, false), encode_8bit(c.g, false), encode_8bit(c.b, false)};
      int got[3];
      svg_pixel(x, y, got);
      bool same = true;
      for (int k = 0; k < 3; ++k) same = same && std::abs(got[k] - want[k]) <= tolerance;
      // (Not vacuous: count the pixels inside a flat region, whose 8 neighbours have its colour.)
      bool flat = x > 0 && y > 0 && x + 1 < f.width() && y + 1 < f.height();
      for (int dy = -1; flat && dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) flat = flat && f.color.at(x + dx, y + dy) == c;
      m.compared_interior += flat ? 1 : 0;
      if (same) continue;
      ++m.pixels;
      if (edge_distance(polys, x, y) > near) ++m.interior;
    }
  return m;
}

TEST(VectorDrawing, SvgRasterisedByRender2dIsTheFlatImageExceptAlongEdges) {
  for (const char* name : {"cornell", "teapot"}) {
    const Scene s = small(name, 120, 90);
    RasterRenderer r(s, flat_wa());
    const RasterFrame f = r.render();
    const std::vector<VectorPolygon> polys = r.vector_polygons();
    const std::string svg = polygons_svg(polys, 120, 90, background_of(s), false);
    const Canvas c = render_svg(parse_svg(svg));
    ASSERT_EQ(c.width(), 120);
    // (The canvas has y up: image row y is canvas row H − 1 − y.)  The pieces' half-pixel
    // strokes are drawn as 1-pixel Bresenham lines between rounded end points, which may reach a
    // pixel whose centre lies up to about 1.2 pixels from the edge: only pixels farther than 1.5
    // must be equal.
    const Mismatch m = compare(f, polys, 1.5, 0, [&](int x, int y, int* rgb) {
      const Rgba8 p = c.at(x, 89 - y);
      rgb[0] = red8(p), rgb[1] = green8(p), rgb[2] = blue8(p);
    });
    EXPECT_EQ(m.interior, 0u) << name << ": pixels farther than 1.5 from every edge differ";
    EXPECT_GT(m.compared_interior, 120u * 90u / 4) << name << ": most of the image lies inside flat regions";
  }
}

TEST(VectorDrawing, SvgRasterisedByRsvgConvertIsTheFlatImageExceptAlongEdges) {
  if (std::system("command -v rsvg-convert > /dev/null 2>&1") != 0) GTEST_SKIP() << "rsvg-convert is not installed";
  const Scene s = small("cornell", 120, 90);
  RasterRenderer r(s, flat_wa());
  const RasterFrame f = r.render();
  const std::vector<VectorPolygon> polys = r.vector_polygons();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "softgfx_vector_rsvg";
  std::filesystem::create_directories(dir);
  std::ofstream((dir / "c.svg").string()) << polygons_svg(polys, 120, 90, background_of(s), false);
  const std::string cmd = "rsvg-convert -w 120 -h 90 -o '" + (dir / "c.png").string() + "' '" + (dir / "c.svg").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Image png = read_image((dir / "c.png").string());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(png.width(), 120);
  // An antialiasing renderer blends the pixels that edges cross (and a seam between two pieces
  // shows faintly): those within 1.5 pixels of an edge may differ, by rounding 1 level elsewhere.
  const Mismatch m = compare(f, polys, 1.5, 1, [&](int x, int y, int* rgb) {
    const Rgba p = png.at(x, y);
    rgb[0] = static_cast<int>(std::lround(p.r * 255)), rgb[1] = static_cast<int>(std::lround(p.g * 255)),
    rgb[2] = static_cast<int>(std::lround(p.b * 255));
  });
  EXPECT_EQ(m.interior, 0u);
  EXPECT_GT(m.compared_interior, 120u * 90u / 2);
}

TEST(VectorDrawing, PiecesAddUpToTheAreaTheZBufferCovers) {
  const Scene s = small("teapot", 160, 120);
  RasterRenderer r(s, flat_wa());
  r.render();
  double area = 0;
  for (const VisiblePiece& p : r.visible_pieces()) {
    const Polygon2 in_image = sutherland_hodgman(p.outline, Rect2{0, 0, 160, 120});
    if (in_image.size() >= 3) area += std::fabs(signed_area(in_image));
  }
  RasterOptions z = flat_wa();
  z.visibility = Visibility::ZBuffer;
  const RasterFrame f = render_raster(s, z);
  double covered = 0, boundary = 0;
  for (std::size_t i = 0; i < f.depth.size(); ++i) covered += std::isfinite(f.depth[i]) ? 1 : 0;
  // The pixel count differs from the exact area by the pixels the silhouette crosses: at most
  // the covered pixels with an uncovered 4-neighbour.
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      auto at = [&](int u, int v) { return u >= 0 && v >= 0 && u < 160 && v < 120 && std::isfinite(f.depth[static_cast<std::size_t>(v * 160 + u)]); };
      if (at(x, y) && (!at(x - 1, y) || !at(x + 1, y) || !at(x, y - 1) || !at(x, y + 1))) ++boundary;
    }
  EXPECT_GT(covered, 1000);
  EXPECT_NEAR(area, covered, boundary);
}

Scene box_scene() {
  Scene s;
  s.camera.eye = {2.2, 1.7, 3.1};
  s.camera.target = {0, 0, 0};
  s.image.width = 200;
  s.image.height = 150;
  Material m;
  m.name = "m";
  s.materials.push_back(m);
  SceneObject o;
  o.shape = BoxShape{{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}};
  o.material = 0;
  o.name = "box";
  s.objects.push_back(o);
  return s;
}

TEST(VectorDrawing, HiddenLineRemovalKeepsTheEdgesOfFrontFacesOfABox) {
  const Scene s = box_scene();
  const Mesh mesh = world_mesh(s);
  const Camera camera = camera_for(s, 200, 150);
  WireframeOptions wo;
  const std::vector<ProjectedSegment> all = wireframe_segments(s, mesh, camera, 200, 150, wo, {});
  EXPECT_EQ(all.size(), unique_edges(mesh).size()) << "the whole box is in view";
  wo.hidden_lines = true;
  const std::vector<ProjectedSegment> shown = wireframe_segments(s, mesh, camera, 200, 150, wo, {});
  double shown_length = 0;
  for (const ProjectedSegment& g : shown) shown_length += length(g.b - g.a);
  // Independently: an edge of a convex box is seen when a face it bounds faces the eye; its
  // length on the image from the camera's own projection of its end points.
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> seen;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::span<const std::uint32_t> face = mesh.face(f);
    const Vec3 a = mesh.positions[face[0]], b = mesh.positions[face[1]], c = mesh.positions[face[2]];
    const bool front = dot(cross(b - a, c - a), s.camera.eye - a) > 0;
    for (std::size_t k = 0; k < face.size(); ++k) {
      std::uint32_t u = face[k], v = face[(k + 1) % face.size()];
      if (u > v) std::swap(u, v);
      seen[{u, v}] = seen[{u, v}] || front;
    }
  }
  double expected = 0;
  std::size_t front_edges = 0;
  for (const auto& [e, front] : seen) {
    if (!front) continue;
    ++front_edges;
    const auto p = camera.world_to_raster(mesh.positions[e.first], 200, 150), q = camera.world_to_raster(mesh.positions[e.second], 200, 150);
    ASSERT_TRUE(p && q);
    expected += length(Vec2{p->x, p->y} - Vec2{q->x, q->y});
  }
  EXPECT_LT(front_edges, seen.size());
  EXPECT_NEAR(shown_length, expected, 1e-3 * expected);
}

TEST(VectorDrawing, WireframeSvgHasOneLinePerEdgeInEveryProjection) {
  const Scene s = small("teapot", 160, 120);
  const Mesh mesh = world_mesh(s);
  const std::size_t edges = unique_edges(mesh).size();
  for (const auto& [kind, name] : kProjectionKindNames) {
    if (kind == ProjectionKind::Perspective) continue;  // (the scene's own camera may not frame it all)
    const Camera camera = wireframe_camera(kind, mesh.positions, 160, 120);
    const std::string svg = segments_svg(wireframe_segments(s, mesh, camera, 160, 120, {}, {}), 160, 120, {1, 1, 1, 1}, false);
    std::size_t lines = 0;
    for (std::size_t at = svg.find("<line"); at != std::string::npos; at = svg.find("<line", at + 1)) ++lines;
    EXPECT_EQ(lines, edges) << name;
  }
}

}  // namespace
}  // namespace softgfx

namespace softgfx {
namespace {

TEST(VectorDrawing, ALimitHitRemovingHiddenLinesNamesHiddenLines) {
  // The method's own error (30 stacked squares, a limit of 10 clips), as hidden-line removal
  // words it: about --hidden-lines, without the advice to pick another --visibility.
  VisibilityInput in;
  in.width = in.height = 64;
  for (int k = 0; k < 30; ++k) {
    const double a = k, b = k + 20, z = 0.1 + 0.02 * k;
    for (Vec3 p : {Vec3{a, a, z}, Vec3{b, a, z}, Vec3{b, b, z}, Vec3{a, b, z}}) in.points.push_back(p);
    in.first.push_back(static_cast<std::uint32_t>(in.points.size()));
  }
  WeilerAthertonLimits limits;
  limits.max_clips = 10;
  VisibilityStats stats;
  try {
    weiler_atherton_pieces(in, stats, limits);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--visibility"), std::string::npos) << e.what();
    const Error h = hidden_lines_limit_error(e);
    EXPECT_EQ(h.field(), "hidden_lines");
    EXPECT_EQ(h.exit_status(), 2);
    const std::string m = h.what();
    EXPECT_EQ(m.find("--visibility"), std::string::npos) << m;
    EXPECT_NE(m.find("more than 10 clips"), std::string::npos) << m;
    EXPECT_NE(m.find("--hidden-lines show"), std::string::npos) << m;
  }
  // Any other error passes unchanged.
  const Error other("width", "must be positive", ErrorKind::BadInput);
  EXPECT_STREQ(hidden_lines_limit_error(other).what(), other.what());
}

}  // namespace
}  // namespace softgfx
