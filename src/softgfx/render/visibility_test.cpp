// The six visibility methods against each other and against definitions: every method renders an
// opaque scene as the z-buffer does (colour and view depth), except on pixels where two surfaces
// are within rounding of each other in depth; the id-buffer methods against a brute-force
// "nearest polygon at each pixel centre" on seeded random polygon soups; hand-worked cases for
// the A-buffer's compositing, the BSP tree, Newell's splitting, the scan-line spans and Warnock's
// cases.
#include <softgfx/render/visibility.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh.h>
#include <softgfx/render/abuffer.h>
#include <softgfx/render/bsp_tree.h>
#include <softgfx/render/painters.h>
#include <softgfx/render/raster_renderer.h>
#include <softgfx/render/scanline_visibility.h>
#include <softgfx/render/warnock.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

constexpr Visibility kOthers[] = {Visibility::ABuffer, Visibility::Painter, Visibility::Bsp, Visibility::ScanLine,
                                  Visibility::Warnock};

// ---- Scenes ----------------------------------------------------------------------------------------

Scene base_scene(int w, int h, Vec3 eye, Vec3 target) {
  Scene s;
  s.camera.eye = eye;
  s.camera.target = target;
  s.camera.fov_y_deg = 45;
  s.camera.near = 0.5;
  s.camera.far = 30;
  s.image.width = w;
  s.image.height = h;
  s.image.background = {0.1, 0.2, 0.3};
  s.ambient = {0.2, 0.2, 0.2};
  Light l;
  l.position = {2, 5, 4};
  s.lights.push_back(l);
  return s;
}

std::uint32_t material(Scene& s, Color c, double transmit = 0) {
  Material m;
  m.name = "m" + std::to_string(s.materials.size());
  m.color = c;
  m.ks = 0.4;
  m.transmit = transmit;
  s.materials.push_back(m);
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

void add(Scene& s, Shape shape, std::uint32_t m) {
  SceneObject o;
  o.shape = std::move(shape);
  o.material = m;
  o.name = "objects[" + std::to_string(s.objects.size()) + "]";
  s.objects.push_back(std::move(o));
}

// Two quads crossing each other along a line (interpenetration), and a box through a sphere.
Scene interpenetrating() {
  Scene s = base_scene(160, 120, {0.3, 0.8, 4}, {0, 0, 0});
  add(s, QuadShape{{-1.2, -0.8, -0.6}, {2.4, 0, 0}, {0, 1.6, 1.2}}, material(s, {0.9, 0.3, 0.2}));
  add(s, QuadShape{{-1.0, -0.9, 0.5}, {2.0, 0, 0}, {0, 1.5, -1.3}}, material(s, {0.2, 0.8, 0.3}));
  add(s, SphereShape{{0.9, 0.2, 0}, 0.45}, material(s, {0.3, 0.3, 0.9}));
  add(s, BoxShape{{0.5, -0.1, -0.3}, {1.4, 0.3, 0.3}}, material(s, {0.8, 0.8, 0.2}));
  return s;
}

// Three long thin quads, each over the next one and under the previous: a cycle no ordering of
// whole polygons can draw (the textbook case for splitting).
Scene cyclic() {
  Scene s = base_scene(150, 150, {0, 0, 5}, {0, 0, 0});
  s.lights[0].position = {0, 0, 6};
  const Color colors[3] = {{0.9, 0.2, 0.2}, {0.2, 0.9, 0.2}, {0.2, 0.3, 0.9}};
  for (int k = 0; k < 3; ++k) {
    const double a = k * 2.0943951023931953;  // 120°
    const Vec3 dir{std::cos(a), std::sin(a), 0}, side{-std::sin(a), std::cos(a), 0};
    // From near (z = +0.3) at one end to far (z = −0.3) at the other, offset sideways.
    const Vec3 start = dir * -1.3 + side * 0.35 + Vec3{0, 0, 0.3};
    add(s, QuadShape{start - side * 0.15, dir * 2.6 + Vec3{0, 0, -0.6}, side * 0.3}, material(s, colors[k]));
  }
  return s;
}

Scene small_builtin(const char* name, int w, int h) {
  Scene s = builtin_scene(name);
  s.image.width = w;
  s.image.height = h;
  return s;
}

RasterFrame render(const Scene& s, Visibility v, ShadingMode mode = ShadingMode::Phong, bool shadows = true, int threads = 2) {
  RasterOptions o;
  o.visibility = v;
  o.shading = mode;
  o.shadows = shadows;
  o.shadow_resolution = 512;
  o.threads = threads;
  o.keep_depth = true;
  return render_raster(s, o);
}

// Pixels where `f` differs from the z-buffer's `ref` in colour or depth.  Each must be a pixel
// where the two surfaces seen lie within rounding of each other in depth (a near tie, e.g. where
// two faces meet or cross); returns how many there were, and how many of those were not ties.
struct Differences {
  std::size_t differ = 0, not_ties = 0;
  std::string first;
};
Differences compare(const RasterFrame& ref, const RasterFrame& f) {
  Differences d;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(ref.width()) + static_cast<std::size_t>(x);
      const Rgba a = ref.color.at(x, y), b = f.color.at(x, y);
      const bool same_color = a.r == b.r && a.g == b.g && a.b == b.b;
      const float za = ref.depth[i], zb = f.depth[i];
      if (same_color && (za == zb || (std::isinf(za) && std::isinf(zb)))) continue;
      ++d.differ;
      const bool tie = std::isfinite(za) && std::isfinite(zb) && std::fabs(za - zb) <= 1e-4f * std::fabs(za);
      if (!tie) {
        if (d.not_ties++ == 0)
          d.first = "pixel " + std::to_string(x) + "," + std::to_string(y) + " depth " + std::to_string(za) + " vs " + std::to_string(zb);
      }
    }
  return d;
}

void expect_same_as_zbuffer(const Scene& s, const std::string& name, ShadingMode mode, std::size_t max_ties) {
  const RasterFrame ref = render(s, Visibility::ZBuffer, mode);
  for (Visibility v : kOthers) {
    const RasterFrame f = render(s, v, mode);
    const Differences d = compare(ref, f);
    EXPECT_EQ(d.not_ties, 0u) << name << " " << to_string(v) << ": first " << d.first;
    EXPECT_LE(d.differ, max_ties) << name << " " << to_string(v);
  }
}

TEST(Visibility, ParseAndNames) {
  for (Visibility v : {Visibility::ZBuffer, Visibility::ABuffer, Visibility::Painter, Visibility::Bsp, Visibility::ScanLine,
                       Visibility::Warnock})
    EXPECT_EQ(parse_visibility(to_string(v)), v);
  EXPECT_THROW(parse_visibility("zbufer"), Error);
  EXPECT_THROW(parse_visibility(""), Error);
}

TEST(Visibility, AllMethodsRenderTheCornellBoxAsTheZBuffer) {
  expect_same_as_zbuffer(small_builtin("cornell", 160, 120), "cornell", ShadingMode::Phong, 40);
}

TEST(Visibility, AllMethodsRenderTheTeapotAsTheZBuffer) {
  expect_same_as_zbuffer(small_builtin("teapot", 160, 120), "teapot", ShadingMode::Gouraud, 60);
}

TEST(Visibility, AllMethodsAgreeOnInterpenetratingSurfaces) {
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Phong})
    expect_same_as_zbuffer(interpenetrating(), "interpenetrating", mode, 60);
}

TEST(Visibility, AllMethodsAgreeUnderAParallelProjection) {
  // The depth key is then affine in z_v and the BSP's eye lies at infinity.
  Scene s = interpenetrating();
  s.camera.projection = SceneProjection::Orthographic;
  s.camera.height = 3;
  expect_same_as_zbuffer(s, "orthographic", ShadingMode::Phong, 60);
}

TEST(Visibility, AllMethodsResolveCyclicOverlap) {
  const Scene s = cyclic();
  expect_same_as_zbuffer(s, "cyclic", ShadingMode::Phong, 20);
  // The cycle really is one: each quad is seen somewhere (its colour's channel dominates).
  const RasterFrame f = render(s, Visibility::Painter);
  int seen[3] = {0, 0, 0};
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const Rgba c = f.color.at(x, y);
      if (c.r > 2 * c.g && c.r > 2 * c.b) ++seen[0];
      if (c.g > 2 * c.r && c.g > 2 * c.b) ++seen[1];
      if (c.b > 2 * c.r && c.b > 1.5f * c.g) ++seen[2];
    }
  for (int k = 0; k < 3; ++k) EXPECT_GT(seen[k], 100) << "quad " << k;
}

TEST(Visibility, AllMethodsAgreeOnRandomTriangleSoups) {
  // Seeded soups of large random triangles through one another (an open mesh: seen from both
  // sides), the hardest case for painter's and BSP (many splits).
  std::mt19937 rng(7031);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int round = 0; round < 3; ++round) {
    Scene s = base_scene(96, 72, {0.2, 0.4, 4}, {0, 0, 0});
    auto mesh = std::make_shared<Mesh>();
    for (int k = 0; k < 12 + 8 * round; ++k) {
      const Vec3 c{u(rng), u(rng), u(rng) * 0.8};
      std::uint32_t v[3];
      for (std::uint32_t& i : v) i = mesh->add_vertex(c + Vec3{u(rng), u(rng), u(rng)} * 0.6);
      mesh->add_face({v[0], v[1], v[2]});
    }
    add(s, MeshShape{"", mesh, 0.0}, material(s, {0.8, 0.6, 0.3}));
    expect_same_as_zbuffer(s, "soup " + std::to_string(round), ShadingMode::Flat, 60);
  }
}

TEST(Visibility, PainterSplitsOnCyclesAndBspSplitsCrossingPlanes) {
  RasterOptions o;
  o.shadows = false;
  o.threads = 1;
  o.visibility = Visibility::Painter;
  RasterRenderer p(cyclic(), o);
  p.render();
  EXPECT_GE(p.stats().visibility.splits, 1u) << "a cycle of three cannot be drawn without a split";
  EXPECT_EQ(p.stats().visibility.unresolved, 0u);
  EXPECT_GE(p.stats().visibility.reorders, 1u);
  o.visibility = Visibility::Bsp;
  RasterRenderer b(interpenetrating(), o);
  b.render();
  const VisibilityStats& v = b.stats().visibility;
  EXPECT_GE(v.splits, 1u) << "the crossing quads cut each other's planes";
  EXPECT_LE(v.pieces, v.polygons + v.splits) << "each split makes one polygon at most two";
  EXPECT_GE(v.pieces, v.splits);
  EXPECT_GE(v.nodes, 1u);
}

TEST(Visibility, SameImageForAnyThreadCount) {
  const Scene s = interpenetrating();
  for (Visibility v : kOthers) {
    const RasterFrame a = render(s, v, ShadingMode::Phong, true, 1);
    const RasterFrame b = render(s, v, ShadingMode::Phong, true, 3);
    EXPECT_EQ(a.color.pixels(), b.color.pixels()) << to_string(v);
    EXPECT_EQ(a.depth, b.depth) << to_string(v);
  }
}

TEST(Visibility, NothingInViewIsTheBackground) {
  Scene s = base_scene(40, 30, {0, 0, 4}, {0, 0, 0});
  add(s, QuadShape{{-1, -1, 10}, {2, 0, 0}, {0, 2, 0}}, material(s, {1, 1, 1}));  // behind the eye
  Scene none = base_scene(40, 30, {0, 0, 4}, {0, 0, 0});
  for (const Scene* scene : {&s, &none})
    for (Visibility v : kOthers) {
      const RasterFrame f = render(*scene, v);
      for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
          const Rgba c = f.color.at(x, y);
          EXPECT_EQ(c.r, 0.1f) << to_string(v) << " pixel " << x << "," << y;
          EXPECT_EQ(c.b, 0.3f) << to_string(v) << " pixel " << x << "," << y;
          EXPECT_TRUE(std::isinf(f.depth[static_cast<std::size_t>(y * 40 + x)])) << to_string(v);
        }
    }
}

TEST(Visibility, ZBufferOnlyOptionsAreRefused) {
  const Scene s = cyclic();
  RasterOptions o;
  o.visibility = Visibility::Warnock;
  o.depth_test = DepthTest::Greater;
  EXPECT_THROW(RasterRenderer(s, o), Error);
  o.depth_test = DepthTest::Less;
  std::vector<float> depth(150 * 150, 1.0f);
  o.depth_in = &depth;
  EXPECT_THROW(RasterRenderer(s, o), Error);
}

// ---- The A-buffer's compositing ------------------------------------------------------------------

TEST(ABuffer, TranslucentQuadOverAnOpaqueOneFollowsTheCompositingFormula) {
  // Ambient light only (ka = 1, kd = 0): a surface's colour is ambient · color exactly.
  Scene s = base_scene(80, 60, {0, 0, 4}, {0, 0, 0});
  s.lights.clear();
  s.ambient = {1, 1, 1};
  s.image.background = {0, 0, 1};
  auto flat = [&](Color c, double transmit) {
    const std::uint32_t m = material(s, c, transmit);
    s.materials[m].kd = 0;
    s.materials[m].ks = 0;
    return m;
  };
  // The opaque red quad behind (z = −1) covers the left part; the green one, transmit 0.25 (opacity
  // 0.75), lies in front (z = 0) and covers the right part: they overlap in the middle.
  add(s, QuadShape{{-1.5, -1, -1}, {2, 0, 0}, {0, 2, 0}}, flat({1, 0, 0}, 0));
  add(s, QuadShape{{-0.3, -0.6, 0}, {2, 0, 0}, {0, 1.2, 0}}, flat({0, 1, 0}, 0.25));
  RasterOptions o;
  o.visibility = Visibility::ABuffer;
  o.shadows = false;
  o.keep_depth = true;
  RasterRenderer r(s, o);
  const RasterFrame f = r.render();
  // Where both cover: w₀ = α_g = 0.75, w₁ = α_r · (1 − α_g) = 0.25, T = 0.
  //   I = 0.75 · (0, 1, 0) + 0.25 · (1, 0, 0) = (0.25, 0.75, 0).
  // Green over the background: 0.75 · (0, 1, 0) + 0.25 · (0, 0, 1) = (0, 0.75, 0.25).
  // Red alone: (1, 0, 0).  Neither: the background.
  struct Probe {
    int x, y;
    Rgba expected;
    float z_v;
  };
  // Screen columns: the camera at z = 4 with fov 45°: x_ndc = x / (z_v tan 22.5°) · (60/80).
  auto column = [&](double x_world, double z_v) {
    const double t = std::tan(22.5 * 3.14159265358979 / 180);
    return static_cast<int>(std::floor((x_world / (z_v * t) * 60.0 / 80.0 + 1) * 40));
  };
  const Probe probes[] = {
      {column(0.1, 4), 30, {0.25f, 0.75f, 0, 1}, 4},  // both
      {column(1.2, 4), 30, {0, 0.75f, 0.25f, 1}, 4},  // green over the background
      {column(-1.0, 5), 30, {1, 0, 0, 1}, 5},         // red only
      {column(0.1, 4), 2, {0, 0, 1, 1}, INFINITY},    // above both
  };
  for (const Probe& p : probes) {
    const Rgba c = f.color.at(p.x, p.y);
    EXPECT_NEAR(c.r, p.expected.r, 1e-6) << "pixel " << p.x << "," << p.y;
    EXPECT_NEAR(c.g, p.expected.g, 1e-6) << "pixel " << p.x << "," << p.y;
    EXPECT_NEAR(c.b, p.expected.b, 1e-6) << "pixel " << p.x << "," << p.y;
    const float z = f.depth[static_cast<std::size_t>(p.y) * 80 + static_cast<std::size_t>(p.x)];
    if (std::isinf(p.z_v))
      EXPECT_TRUE(std::isinf(z)) << "pixel " << p.x << "," << p.y;
    else
      EXPECT_NEAR(z, p.z_v, 1e-4) << "the nearest surface's depth, pixel " << p.x << "," << p.y;
  }
  EXPECT_GT(r.stats().visibility.translucent, 100u);
  EXPECT_EQ(r.stats().visibility.max_fragments, 2u);
}

TEST(ABuffer, ListsSortFrontToBackAndDropTheFarthestBeyondTheCap) {
  ABufferTile t;
  t.reset({0, 0, 2, 1}, 2);
  // Pixel (0, 0): three fragments, keys 0.2 (far), 0.5, 0.9 (near); cap 2 drops the 0.2 one.
  t.add(0, 0, 0.5f, 7, 0.5f);
  t.add(0, 0, 0.2f, 8, 1.0f);
  t.add(0, 0, 0.9f, 9, 0.25f);
  // Pixel (1, 0): equal keys sort by id (scene order); the first is opaque and hides the second.
  t.add(1, 0, 0.4f, 5, 1.0f);
  t.add(1, 0, 0.4f, 3, 1.0f);
  t.resolve();
  EXPECT_EQ(t.dropped(), 1u);
  EXPECT_EQ(t.fragments(), 5u);
  EXPECT_EQ(t.max_fragments(), 2u);
  int n = 0;
  const ABufferTile::Layer* l = t.layers(0, 0, n);
  ASSERT_EQ(n, 2);
  // w₀ = 0.25, w₁ = 0.5 · 0.75 = 0.375, T = 0.75 · 0.5 = 0.375.
  EXPECT_EQ(l[0].id, 9u);
  EXPECT_FLOAT_EQ(l[0].weight, 0.25f);
  EXPECT_TRUE(l[0].nearest);
  EXPECT_EQ(l[1].id, 7u);
  EXPECT_FLOAT_EQ(l[1].weight, 0.375f);
  EXPECT_FLOAT_EQ(t.transmittance(0, 0), 0.375f);
  l = t.layers(1, 0, n);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(l[0].id, 3u);
  EXPECT_EQ(l[0].weight, 1.0f);
  EXPECT_EQ(t.transmittance(1, 0), 0.0f);
}

// ---- The id-buffer methods on hand-made screen-space input ---------------------------------------

void add_polygon(VisibilityInput& in, const std::vector<Vec3>& v) {
  const auto id = static_cast<std::uint32_t>(in.polygon_count());
  for (const Vec3& p : v) in.points.push_back(p);
  in.first.push_back(static_cast<std::uint32_t>(in.points.size()));
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const Vec2f xy[3] = {{static_cast<float>(v[0].x), static_cast<float>(v[0].y)},
                         {static_cast<float>(v[k].x), static_cast<float>(v[k].y)},
                         {static_cast<float>(v[k + 1].x), static_cast<float>(v[k + 1].y)}};
    const float z[3] = {static_cast<float>(v[0].z), static_cast<float>(v[k].z), static_cast<float>(v[k + 1].z)};
    RasterTriangle t;
    if (!setup_triangle(xy, z, {0, 0, in.width, in.height}, t)) continue;
    in.triangles.push_back(t);
    in.owner.push_back(id);
  }
}

// The definition: at each pixel centre the nearest polygon covering it (larger key), ties to the
// lower id; also the gap to the second nearest, to tell near ties.
void brute_force(const VisibilityInput& in, std::vector<std::uint32_t>& ids, std::vector<float>& gap) {
  ids.assign(static_cast<std::size_t>(in.width * in.height), kNoPolygon);
  gap.assign(ids.size(), INFINITY);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      float best = -INFINITY, second = -INFINITY;
      std::uint32_t id = kNoPolygon;
      for (std::size_t t = 0; t < in.triangles.size(); ++t) {
        if (!covers(in.triangles[t], x, y)) continue;
        const float z = depth_at(in.triangles[t], x, y);
        if (z > best || (z == best && in.owner[t] < id)) {
          if (id != in.owner[t]) second = best;
          best = z, id = in.owner[t];
        } else if (in.owner[t] != id) {
          second = std::max(second, z);
        }
      }
      const std::size_t i = static_cast<std::size_t>(y * in.width + x);
      ids[i] = id;
      gap[i] = best - second;
    }
}

using Method = void (*)(const VisibilityInput&, std::vector<std::uint32_t>&, VisibilityStats&);
void painter_method(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& s) { painters_visibility(in, ids, s); }
const std::pair<const char*, Method> kIdMethods[] = {
    {"painter", painter_method}, {"scanline", scanline_visibility}, {"warnock", warnock_visibility}};

TEST(IdBufferMethods, MatchTheNearestPolygonOnRandomSoups) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> pos(-10, 70), depth(0.1, 1.0);
  for (int round = 0; round < 12; ++round) {
    VisibilityInput in;
    in.width = 61;
    in.height = 47;
    const int n = 4 + round * 3;
    for (int k = 0; k < n; ++k) {
      // Random triangles and quads, planar in (x, y, ζ) by construction (ζ = a·x + b·y + c).
      const double a = depth(rng) * 0.01 - 0.005, b = depth(rng) * 0.01 - 0.005, c = depth(rng);
      std::vector<Vec3> v;
      const double cx = pos(rng), cy = pos(rng), r = 5 + 20 * depth(rng);
      const int corners = k % 2 == 0 ? 3 : 4;
      const double phase = 6.283 * depth(rng);
      for (int i = 0; i < corners; ++i) {
        const double ang = phase + 6.283185307 * i / corners;
        const double x = cx + r * std::cos(ang), y = cy + r * std::sin(ang);
        v.push_back({x, y, a * x + b * y + c});
      }
      add_polygon(in, v);
    }
    std::vector<std::uint32_t> expected;
    std::vector<float> gap;
    brute_force(in, expected, gap);
    for (const auto& [name, method] : kIdMethods) {
      std::vector<std::uint32_t> ids;
      VisibilityStats stats;
      method(in, ids, stats);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        if (ids[i] == expected[i] || gap[i] < 1e-5f) continue;
        ADD_FAILURE() << name << " round " << round << ": pixel " << i % 61 << "," << i / 61 << " is " << ids[i]
                      << ", the nearest is " << expected[i];
        break;
      }
    }
  }
}

TEST(IdBufferMethods, HandWorkedCases) {
  VisibilityInput in;
  in.width = 16;
  in.height = 8;
  // Polygon 0: the rectangle x ∈ [2, 10], y ∈ [1, 5] at depth 0.5; polygon 1: x ∈ [6, 14],
  // y ∈ [3, 7] nearer (0.8).  Pixel centres i + ½: polygon 0 covers columns 2..9, rows 1..4.
  add_polygon(in, {{2, 1, 0.5}, {10, 1, 0.5}, {10, 5, 0.5}, {2, 5, 0.5}});
  add_polygon(in, {{6, 3, 0.8}, {14, 3, 0.8}, {14, 7, 0.8}, {6, 7, 0.8}});
  auto expected = [](int x, int y) -> std::uint32_t {
    if (x >= 6 && x < 14 && y >= 3 && y < 7) return 1;
    if (x >= 2 && x < 10 && y >= 1 && y < 5) return 0;
    return kNoPolygon;
  };
  for (const auto& [name, method] : kIdMethods) {
    std::vector<std::uint32_t> ids;
    VisibilityStats stats;
    method(in, ids, stats);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 16; ++x) EXPECT_EQ(ids[static_cast<std::size_t>(y * 16 + x)], expected(x, y)) << name << " pixel " << x << "," << y;
    if (std::string(name) == "scanline") {
      // Each rectangle enters as two fan triangles split by its diagonal (polygon 0's from (2, 1)
      // to (10, 5), crossing row y + ½ at x = 2 + 2·(y + ½ − 1)), so a row of one rectangle has
      // two spans.  Row 3: polygon 0's triangles cover columns 2–6 and 7–9, polygon 1's 6 and
      // 7–13: crossings at 2, 6, 7, 10, 14 → four spans, two overlapped ([6, 7) and [7, 10)).
      // Row 4: 2–8 and 9; 6–8 and 9–13: crossings 2, 6, 9, 10, 14 → four spans, two overlapped.
      EXPECT_EQ(stats.spans, 2u + 2u + 4u + 4u + 2u + 2u);
      EXPECT_EQ(stats.depth_spans, 4u);
    }
    if (std::string(name) == "painter") {
      EXPECT_EQ(stats.splits, 0u);
      EXPECT_EQ(stats.pieces, 2u);
    }
  }
  // Warnock: nothing at all is one empty window; a polygon surrounding the whole screen in front
  // of another is decided at the root (case 3).
  VisibilityInput empty;
  empty.width = 16;
  empty.height = 8;
  std::vector<std::uint32_t> ids;
  VisibilityStats w;
  warnock_visibility(empty, ids, w);
  EXPECT_EQ(w.windows, 1u);
  EXPECT_EQ(w.empty, 1u);
  VisibilityInput cover = empty;
  // (One triangle, so that a single polygon surrounds the screen: a quad's two fan triangles would
  // each cover only half of it.)
  add_polygon(cover, {{-1, -1, 0.9}, {40, -1, 0.9}, {-1, 30, 0.9}});
  add_polygon(cover, {{3, 2, 0.4}, {9, 2, 0.4}, {9, 6, 0.4}});
  w = {};
  warnock_visibility(cover, ids, w);
  EXPECT_EQ(w.windows, 1u);
  EXPECT_EQ(w.surrounded, 1u);
  for (std::uint32_t id : ids) EXPECT_EQ(id, 0u);
}

TEST(IdBufferMethods, PainterSplitsInterpenetratingPolygons) {
  // Two rectangles crossing along x = 8: polygon 0 goes from far (left) to near (right), polygon
  // 1 the other way, so each is in front on one side.
  VisibilityInput in;
  in.width = 16;
  in.height = 8;
  add_polygon(in, {{0, 0, 0.2}, {16, 0, 0.8}, {16, 8, 0.8}, {0, 8, 0.2}});
  add_polygon(in, {{0, 0, 0.8}, {16, 0, 0.2}, {16, 8, 0.2}, {0, 8, 0.8}});
  std::vector<std::uint32_t> ids;
  VisibilityStats s;
  painters_visibility(in, ids, s);
  EXPECT_GE(s.splits, 1u);
  EXPECT_EQ(s.unresolved, 0u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      EXPECT_EQ(ids[static_cast<std::size_t>(y * 16 + x)], x < 8 ? 1u : 0u) << "pixel " << x << "," << y;
}

TEST(IdBufferMethods, PainterTerminatesWithinItsWorkLimit) {
  // Many mutually crossing strips with a tiny work limit: it stops, paints everything, and says
  // how many overlaps it left.
  VisibilityInput in;
  in.width = 40;
  in.height = 40;
  for (int k = 0; k < 30; ++k) {
    const double z0 = (k % 2 == 0) ? 0.2 : 0.8, z1 = 1.0 - z0;
    add_polygon(in, {{0, k * 1.0, z0}, {40, k * 1.0 + 5, z1}, {40, k * 1.0 + 8, z1}, {0, k * 1.0 + 3, z0}});
  }
  std::vector<std::uint32_t> ids;
  VisibilityStats s;
  painters_visibility(in, ids, s, PainterLimits{0, 3});
  EXPECT_LE(s.splits + s.reorders, 3u);
  EXPECT_GE(s.pieces, 30u);
  EXPECT_GT(s.unresolved, 0u);
  // And with a limit on the pair tests: everything is still painted.
  s = {};
  PainterLimits few_tests;
  few_tests.max_tests = 10;
  painters_visibility(in, ids, s, few_tests);
  EXPECT_EQ(s.unresolved, 1u);
  EXPECT_GE(s.pieces, 30u);
  std::size_t painted = 0;
  for (std::uint32_t id : ids) painted += id != kNoPolygon ? 1 : 0;
  EXPECT_GT(painted, 40u * 30u) << "the strips cover most of the image";
}

// ---- The BSP tree ------------------------------------------------------------------------------

std::vector<Vec3> square(double z, double x0 = -1, double x1 = 1) { return {{x0, -1, z}, {x1, -1, z}, {x1, 1, z}, {x0, 1, z}}; }

TEST(BspTree, ParallelPolygonsNeedNoSplitAndSortByTheEye) {
  const std::vector<std::vector<Vec3>> polys = {square(0), square(1), square(2)};
  BspTree t;
  t.build(polys.size(), [&](std::size_t i) { return polys[i]; });
  EXPECT_EQ(t.splits(), 0u);
  EXPECT_EQ(t.fragments().size(), 3u);
  std::vector<std::uint32_t> order;
  auto sources = [&] {
    std::vector<std::uint32_t> s;
    for (std::uint32_t f : order) s.push_back(t.fragments()[f].source);
    return s;
  };
  t.back_to_front({0, 0, 10}, true, {}, order);
  EXPECT_EQ(sources(), (std::vector<std::uint32_t>{0, 1, 2}));
  t.back_to_front({0, 0, -10}, true, {}, order);
  EXPECT_EQ(sources(), (std::vector<std::uint32_t>{2, 1, 0}));
  t.back_to_front({0, 0, 1.5}, true, {}, order);  // between: the far ones on either side first
  const std::vector<std::uint32_t> s = sources();
  EXPECT_EQ(s.back() == 1 || s.back() == 2, true);
  EXPECT_EQ(s.size(), 3u);
  // A parallel projection looking along −z: the eye at +∞.
  t.back_to_front({}, false, {0, 0, -1}, order);
  EXPECT_EQ(sources(), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(BspTree, CrossingPolygonIsSplitIntoPiecesOnEachSide) {
  // The square z = 0 and the square x = 0 (in the y–z plane), crossing along the y axis.
  const std::vector<std::vector<Vec3>> polys = {square(0), {{0, -1, -1}, {0, -1, 1}, {0, 1, 1}, {0, 1, -1}}};
  BspTree t;
  t.build(polys.size(), [&](std::size_t i) { return polys[i]; });
  EXPECT_EQ(t.splits(), 1u);
  EXPECT_EQ(t.fragments().size(), 4u);  // two inputs, and the split one's two halves (the original stays in storage)
  std::vector<std::uint32_t> order;
  t.back_to_front({3, 0.5, 2}, true, {}, order);
  EXPECT_EQ(order.size(), 3u) << "the split polygon is drawn as its two halves";
  // Property: a fragment is never drawn before one that lies behind it on the eye's line of
  // sight — checked here as: every later fragment is not entirely behind an earlier one's plane
  // as the eye sees it.
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const std::span<const Vec3> a = t.fragment(order[i]), b = t.fragment(order[j]);
      // Plane of a: the eye's side positive.
      const Vec3 n = normalize(cross(a[1] - a[0], a[2] - a[0]));
      const double d = -dot(n, a[0]);
      const double eye_side = dot(n, Vec3{3, 0.5, 2}) + d;
      bool b_behind = true;
      for (const Vec3& p : b) b_behind &= (dot(n, p) + d) * eye_side < -1e-9;
      EXPECT_FALSE(b_behind) << "fragment " << order[j] << " is behind " << order[i] << " but drawn after it";
    }
}

TEST(BspTree, EveryPointOfASplitPolygonLiesInExactlyOneOfItsFragments) {
  // The same crossing squares: one is cut along the y axis into two halves.  A line through a
  // point of a polygon, crossing its plane, meets exactly one of the polygon's drawn fragments
  // there (points on the cut included: the halves are closed and open on the cut).
  const std::vector<std::vector<Vec3>> polys = {square(0), {{0, -1, -1}, {0, -1, 1}, {0, 1, 1}, {0, 1, -1}}};
  BspTree t;
  t.build(polys.size(), [&](std::size_t i) { return polys[i]; });
  ASSERT_EQ(t.splits(), 1u);
  std::size_t cut_fragments = 0;
  for (const double u : {-0.5, -0.25, 0.0, 0.25, 0.5})
    for (const double v : {-0.5, 0.0, 0.75}) {
      // Source 0 lies in z = 0 (points (u, v, 0)), source 1 in x = 0 (points (0, v, u)).
      const Vec3 a[2][2] = {{{u, v, -1}, {u, v, 1}}, {{-1, v, u}, {1, v, u}}};
      for (std::uint32_t source = 0; source < 2; ++source) {
        int hits = 0;
        for (std::uint32_t f : t.drawn_fragments()) {
          if (t.fragments()[f].source != source) continue;
          if (!t.cuts(f).empty()) ++cut_fragments;
          hits += t.line_meets_fragment(f, a[source][0], a[source][1]) ? 1 : 0;
        }
        EXPECT_EQ(hits, 1) << "source " << source << " at " << u << ", " << v;
      }
    }
  EXPECT_EQ(cut_fragments, 2u * 15u) << "the two halves of the split polygon, at every point";
  // A line parallel to the plane is not rejected (the caller has found the pixel on the polygon).
  for (std::uint32_t f : t.drawn_fragments()) {
    const Vec4& pl = t.plane(f);
    const Vec3 n{pl.x, pl.y, pl.z};
    const Vec3 along = std::fabs(n.x) > 0.5 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    EXPECT_TRUE(t.line_meets_fragment(f, Vec3{5, 5, 5}, Vec3{5, 5, 5} + along));
  }
}

TEST(BspTree, FragmentLimitIsAnError) {
  std::vector<std::vector<Vec3>> polys;
  for (int k = 0; k < 20; ++k) polys.push_back(square(k * 0.1 - 1, -2, 2));
  for (int k = 0; k < 20; ++k) polys.push_back({{k * 0.1 - 1, -1, -2}, {k * 0.1 - 1, -1, 2}, {k * 0.1 - 1, 1, 2}, {k * 0.1 - 1, 1, -2}});
  BspTree t;
  BspConfig c;
  c.max_fragments = 50;
  EXPECT_THROW(t.build(polys.size(), [&](std::size_t i) { return polys[i]; }, c), Error);
}

}  // namespace
}  // namespace softgfx
