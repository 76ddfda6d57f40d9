// The six visibility methods through the raster renderer: every method renders an opaque scene as
// the z-buffer does (colour and view depth), except on pixels where two surfaces are within
// rounding of each other in depth; the A-buffer's compositing of a translucent surface by formula.
#include <softgfx/render/raster_renderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/detail/scene_test_util.h>
#include <softgfx/util/error.h>
#include <softgfx/visibility/visibility.h>

namespace softgfx {
namespace {

constexpr Visibility kOthers[] = {Visibility::ABuffer, Visibility::Painter, Visibility::Bsp, Visibility::ScanLine,
                                  Visibility::Warnock, Visibility::WeilerAtherton};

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

// Two quads crossing each other along a line (interpenetration), and a box through a sphere.
Scene interpenetrating() {
  Scene s = base_scene(160, 120, {0.3, 0.8, 4}, {0, 0, 0});
  add_test_object(s, QuadShape{{-1.2, -0.8, -0.6}, {2.4, 0, 0}, {0, 1.6, 1.2}}, material(s, {0.9, 0.3, 0.2}));
  add_test_object(s, QuadShape{{-1.0, -0.9, 0.5}, {2.0, 0, 0}, {0, 1.5, -1.3}}, material(s, {0.2, 0.8, 0.3}));
  add_test_object(s, SphereShape{{0.9, 0.2, 0}, 0.45}, material(s, {0.3, 0.3, 0.9}));
  add_test_object(s, BoxShape{{0.5, -0.1, -0.3}, {1.4, 0.3, 0.3}}, material(s, {0.8, 0.8, 0.2}));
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
    add_test_object(s, QuadShape{start - side * 0.15, dir * 2.6 + Vec3{0, 0, -0.6}, side * 0.3}, material(s, colors[k]));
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
    add_test_object(s, MeshShape{"", mesh, 0.0}, material(s, {0.8, 0.6, 0.3}));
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
  add_test_object(s, QuadShape{{-1, -1, 10}, {2, 0, 0}, {0, 2, 0}}, material(s, {1, 1, 1}));  // behind the eye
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
  add_test_object(s, QuadShape{{-1.5, -1, -1}, {2, 0, 0}, {0, 2, 0}}, flat({1, 0, 0}, 0));
  add_test_object(s, QuadShape{{-0.3, -0.6, 0}, {2, 0, 0}, {0, 1.2, 0}}, flat({0, 1, 0}, 0.25));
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


TEST(Visibility, ZBufferOnlyOptionsNameTheMethodAndTheFields) {
  const Scene s = cyclic();
  RasterOptions o;
  o.visibility = Visibility::Painter;
  o.depth_test = DepthTest::Greater;
  try {
    RasterRenderer r(s, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "visibility");
    EXPECT_EQ(e.value(), "painter");
    EXPECT_STREQ(e.what(), "visibility painter: depth_test needs the z-buffer");
  }
  o.depth_test = DepthTest::Less;
  std::vector<float> depth(150 * 150, 1.0f);
  o.depth_in = &depth;
  o.visibility = Visibility::Bsp;
  try {
    RasterRenderer r(s, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "visibility");
    EXPECT_STREQ(e.what(), "visibility bsp: depth_in and color_in need the z-buffer");
  }
}
}  // namespace
}  // namespace softgfx
