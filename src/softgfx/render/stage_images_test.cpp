// The stage pictures on scenes whose values follow by hand: depths of facing quads at known z_v,
// the overdraw and A-buffer counts of overlapping quads, Warnock's windows around two quads in
// opposite quarters, the painter's order, the BSP nodes, normals of a facing quad, the geometry
// stage's counts with known back faces and one triangle through the near plane, shadow-map faces.
#include <softgfx/render/stage_images.h>

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <softgfx/geometry/mesh.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/scene/builtin_scenes.h>
#include <softgfx/scene/scene.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// Eye on +z looking at the origin; orthographic scenes show the window [−2, 2]² on 64 × 64 pixels,
// so world (x, y) is pixel ((x + 2)·16, (2 − y)·16).
Scene scene_base(bool ortho) {
  Scene s;
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.camera.near = 1;
  s.camera.far = 20;
  if (ortho) s.camera.projection = SceneProjection::Orthographic, s.camera.height = 4;
  s.image.width = s.image.height = 64;
  s.image.background = {0.1, 0.2, 0.3};
  Material m;
  m.name = "m";
  s.materials.push_back(m);
  Light l;
  l.position = {1, 2, 6};
  s.lights.push_back(l);
  return s;
}

void add(Scene& s, Shape shape, double transmit = 0) {
  Material m;
  m.name = "m" + std::to_string(s.materials.size());
  m.transmit = transmit;
  s.materials.push_back(m);
  SceneObject o;
  o.shape = std::move(shape);
  o.material = static_cast<std::uint32_t>(s.materials.size() - 1);
  o.name = "objects[" + std::to_string(s.objects.size()) + "]";
  s.objects.push_back(std::move(o));
}

// A quad [x0, x1] × [y0, y1] in the plane z, facing +z.
QuadShape facing_quad(double x0, double y0, double x1, double y1, double z) {
  return QuadShape{{x0, y0, z}, {x1 - x0, 0, 0}, {0, y1 - y0, 0}};
}

// One triangle (a polygon of its own: the geometry stage's polygons are triangles, a quad is two).
MeshShape triangle(Vec3 a, Vec3 b, Vec3 c) {
  auto mesh = std::make_shared<Mesh>();
  mesh->add_vertex(a);
  mesh->add_vertex(b);
  mesh->add_vertex(c);
  mesh->add_face({0, 1, 2});
  MeshShape m;
  m.mesh = mesh;
  return m;
}

StageImage stage_of(const Scene& s, RasterStage stage, RasterOptions o = {}, RasterStats* stats = nullptr,
                    StageFormat format = StageFormat::Image) {
  o.shadow_resolution = 256;
  o.visibility = stage_visibility(stage).value_or(o.visibility);
  RasterRenderer r(s, stage_raster_options(o, stage));
  StageImage img = r.render_stage(stage, format);
  if (stats) *stats = r.stats();
  return img;
}

float value(const StageImage& img, int x, int y) { return img.values[static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)]; }

TEST(StageImages, NamesParseAndEveryVisibilityStageNamesItsMethod) {
  for (const auto& row : kRasterStageNames) EXPECT_EQ(parse_raster_stage(std::string(row.name)), row.value);
  EXPECT_THROW(parse_raster_stage("zbuffer"), Error);
  EXPECT_EQ(stage_visibility(RasterStage::Warnock), Visibility::Warnock);
  EXPECT_EQ(stage_visibility(RasterStage::Overdraw), Visibility::ZBuffer);
  EXPECT_FALSE(stage_visibility(RasterStage::Depth).has_value());
  EXPECT_TRUE(stage_supports(RasterStage::Bsp, StageFormat::Svg));
  EXPECT_FALSE(stage_supports(RasterStage::Depth, StageFormat::Svg));
}

// Perspective: quads at world z = 1, 0, −1 are at view depths z_v = 4, 5, 6 (the eye at z = 5), so
// the greys are 1, 1 − 0.75·½ = 0.625 and 0.25.  Pixel of world (x, y) at depth z_v:
// 32 + x/z_v · 32/tan 22.5°.
TEST(StageImages, DepthOfFacingQuadsIsLinearInViewDepthFromWhiteToQuarterGrey) {
  Scene s = scene_base(false);
  add(s, facing_quad(-0.3, -0.3, 0.3, 0.3, 1));
  add(s, facing_quad(0.5, -0.25, 1.0, 0.25, 0));
  add(s, facing_quad(-1.5, -1.5, 1.5, 1.5, -1));
  const StageImage img = stage_of(s, RasterStage::Depth);
  const double f = 32 / std::tan(22.5 * M_PI / 180);
  auto pixel = [&](double x, double y, double zv, int& px, int& py) {
    px = static_cast<int>(std::floor(32 + x / zv * f)), py = static_cast<int>(std::floor(32 - y / zv * f));
  };
  EXPECT_NEAR(img.min, 4, 1e-5);
  EXPECT_NEAR(img.max, 6, 1e-5);
  const double want[3][4] = {{0, 0, 4, 1.0}, {0.75, 0, 5, 0.625}, {-1, -1, 6, 0.25}};
  for (const auto& w : want) {
    int px, py;
    pixel(w[0], w[1], w[2], px, py);
    EXPECT_NEAR(value(img, px, py), w[2], 1e-5) << px << "," << py;
    EXPECT_NEAR(img.image.at(px, py).r, w[3], 1e-5) << px << "," << py;
    EXPECT_EQ(img.image.at(px, py).r, img.image.at(px, py).b);
  }
  EXPECT_EQ(img.image.at(0, 0).r, 0.0f) << "background black";
  EXPECT_TRUE(std::isnan(value(img, 0, 0)));
}

// Two overlapping quads, far one first: the near one passes the depth test over it, 2 fragments in
// the overlap; near one first: the far one fails there, 1.  The counts add up to the z-buffer's.
TEST(StageImages, OverdrawIsTwoInTheOverlapOfQuadsDrawnBackToFront) {
  for (const bool back_to_front : {true, false}) {
    Scene s = scene_base(true);
    const QuadShape far_quad = facing_quad(-1.5, -1.5, 0.5, 0.5, -1), near_quad = facing_quad(-0.5, -0.5, 1.5, 1.5, 0);
    add(s, back_to_front ? far_quad : near_quad);
    add(s, back_to_front ? near_quad : far_quad);
    RasterStats st;
    const StageImage img = stage_of(s, RasterStage::Overdraw, {}, &st);
    // World (0, 0) lies in both: pixel (32, 32) ± ; (−1, −1) only in the far quad; (1, 1) only the near.
    EXPECT_EQ(value(img, 35, 29), back_to_front ? 2.0f : 1.0f);
    EXPECT_EQ(value(img, 12, 52), 1.0f);
    EXPECT_EQ(value(img, 52, 12), 1.0f);
    EXPECT_EQ(value(img, 2, 2), 0.0f);
    EXPECT_EQ(img.max, back_to_front ? 2 : 1);
    double sum = 0;
    for (float v : img.values) sum += v;
    EXPECT_EQ(sum, static_cast<double>(st.fragments));
    EXPECT_EQ(img.items, st.fragments);
    // 32 × 32 pixels per quad, 16 × 16 shared.
    EXPECT_EQ(st.fragments, back_to_front ? 2u * 32 * 32 : 2u * 32 * 32 - 16 * 16);
    const Color top = heat_color(1.0);
    EXPECT_EQ(img.image.at(35, 29).r, static_cast<float>(top.r));
    EXPECT_EQ(img.image.at(35, 29).b, static_cast<float>(back_to_front ? 1.0 : top.b));
  }
  EXPECT_EQ(heat_color(0.5).r, 1.0);
  EXPECT_EQ(heat_color(0.5).g, 0.5);
  EXPECT_EQ(heat_color(0.5).b, 0.0);
}

// The A-buffer lists every fragment, in either order: three stacked quads give 3, 2 and 1.
TEST(StageImages, ABufferCountsListEveryFragmentOfStackedQuads) {
  Scene s = scene_base(true);
  add(s, facing_quad(-0.5, -0.5, 1.5, 1.5, 0), 0.5);
  add(s, facing_quad(-1.5, -1.5, 0.5, 0.5, -1));
  add(s, facing_quad(-1, -1, 1, 1, -2));
  RasterStats st;
  const StageImage img = stage_of(s, RasterStage::ABufferCount, {}, &st);
  EXPECT_EQ(value(img, 36, 28), 3.0f);  // world (0.25, 0.25): all three
  EXPECT_EQ(value(img, 12, 52), 1.0f);  // (−1.25, −1.25): the middle quad only
  EXPECT_EQ(value(img, 20, 44), 2.0f);  // (−0.75, −0.75): the middle and the back one
  EXPECT_EQ(img.max, 3);
  EXPECT_EQ(img.items, st.visibility.fragments);
  EXPECT_EQ(img.items, 3u * 32 * 32);
}

// One triangle: the whole screen is decided at once (one polygon reaches it).  Two triangles in the
// top-left and bottom-right quarters: the screen is cut once, two quarters are single, two empty.
// (A quad would be two polygons, its two triangles: windows along its diagonal would be cut.)
TEST(StageImages, WarnockWindowsAroundOneAndTwoTriangles) {
  Scene one = scene_base(true);
  add(one, triangle({-1.5, 0.5, 0}, {-0.5, 0.5, 0}, {-1.5, 1.5, 0}));
  RasterStats st;
  const StageImage a = stage_of(one, RasterStage::Warnock, {}, &st);
  ASSERT_EQ(a.windows.size(), 1u);
  EXPECT_EQ(a.windows[0].decided, WarnockCase::Single);
  EXPECT_EQ(st.visibility.windows, 1u);

  Scene two = one;
  add(two, triangle({0.5, -1.5, 0}, {1.5, -1.5, 0}, {1.5, -0.5, 0}));
  const StageImage b = stage_of(two, RasterStage::Warnock, {}, &st);
  ASSERT_EQ(b.windows.size(), 5u);
  EXPECT_EQ(st.visibility.windows, 5u);
  EXPECT_EQ(b.windows[0].decided, WarnockCase::Subdivided);
  int single = 0, empty = 0;
  for (std::size_t i = 1; i < 5; ++i) {
    const ScreenRect& r = b.windows[i].rect;
    EXPECT_EQ(r.width(), 32);
    EXPECT_EQ(r.height(), 32);
    const bool diagonal = r.x0 == r.y0;
    EXPECT_EQ(b.windows[i].decided, diagonal ? WarnockCase::Single : WarnockCase::Empty) << r.x0 << "," << r.y0;
    (diagonal ? single : empty) += 1;
  }
  EXPECT_EQ(single, 2);
  EXPECT_EQ(empty, 2);
  EXPECT_EQ(b.marked, 4u);
  // The outlines: the top-right quarter's border in the empty case's colour, its inside the image.
  EXPECT_EQ(value(b, 40, 10), static_cast<float>(WarnockCase::Empty));
  EXPECT_EQ(b.image.at(32, 10).b, 1.0f);
  EXPECT_NEAR(b.image.at(40, 10).b, 0.3f * 0.45f, 1e-6) << "the background, dimmed";
}

// The painter's order: the farther quad's two triangles are painted first (ranks 0 and 1, blue
// to cyan), the nearer quad's last (ranks 2 and 3, yellow-green to red), whatever the scene
// order; crossing quads are split.
TEST(StageImages, PainterOrderIsFarFirstAndSplitPiecesAreMarked) {
  Scene s = scene_base(true);
  add(s, facing_quad(-0.5, -0.5, 1.5, 1.5, 0));
  add(s, facing_quad(-1.5, -1.5, 0.5, 0.5, -1));
  const StageImage img = stage_of(s, RasterStage::Painter);
  EXPECT_EQ(img.items, 4u);
  EXPECT_EQ(img.marked, 0u);
  EXPECT_LT(value(img, 12, 52), 2.0f);
  EXPECT_GE(value(img, 36, 28), 2.0f);
  EXPECT_GE(value(img, 52, 12), 2.0f);
  EXPECT_GT(img.image.at(12, 52).b, img.image.at(12, 52).r);
  EXPECT_GT(img.image.at(52, 12).r, img.image.at(52, 12).b);
  // The rank-0 triangle is pure blue: hue 240 at saturation 0.85 → (0.15, 0.15, 1).
  bool first = false;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (value(img, x, y) == 0.0f) {
        first = true;
        EXPECT_NEAR(img.image.at(x, y).r, 0.15f, 1e-6);
        EXPECT_EQ(img.image.at(x, y).b, 1.0f);
      }
  EXPECT_TRUE(first);

  Scene x = scene_base(false);
  x.camera.eye = {0.3, 0.8, 4};
  add(x, QuadShape{{-1.2, -0.8, -0.6}, {2.4, 0, 0}, {0, 1.6, 1.2}});
  add(x, QuadShape{{-1.0, -0.9, 0.5}, {2.0, 0, 0}, {0, 1.5, -1.3}});
  RasterStats st;
  const StageImage cut = stage_of(x, RasterStage::Painter, {}, &st);
  EXPECT_GE(st.visibility.splits, 1u);
  EXPECT_GE(cut.marked, 2u);
  EXPECT_EQ(cut.items, st.visibility.pieces);
}

// Two parallel quads: a BSP tree of two nodes (each quad's two triangles are coplanar); each quad's
// pixels carry its node, and the diagram draws both.
TEST(StageImages, BspNodesColourTheirPolygonsAndTheDiagramDrawsEveryNode) {
  Scene s = scene_base(true);
  add(s, facing_quad(-0.5, -0.5, 1.5, 1.5, 0));
  add(s, facing_quad(-1.5, -1.5, 0.5, 0.5, -1));
  RasterStats st;
  const StageImage img = stage_of(s, RasterStage::Bsp, {}, &st, StageFormat::Svg);
  EXPECT_EQ(img.items, 2u);
  EXPECT_EQ(st.visibility.nodes, 2u);
  const float near_node = value(img, 52, 12), far_node = value(img, 12, 52);
  EXPECT_NE(near_node, far_node);
  EXPECT_EQ(value(img, 36, 28), near_node) << "the near quad is painted last in the overlap";
  EXPECT_TRUE(std::isnan(value(img, 2, 2)));
  EXPECT_EQ(img.marked, 2u);
  std::size_t boxes = 0;
  for (std::size_t at = img.svg.find(">node "); at != std::string::npos; at = img.svg.find(">node ", at + 1)) ++boxes;
  EXPECT_EQ(boxes, 2u);
  EXPECT_EQ(img.svg.rfind("<svg", 0), 0u);
}

// A quad facing +z has the normal (0, 0, 1): colour (0.5, 0.5, 1), seen from either side (an open
// surface is shaded on the side facing the eye).
TEST(StageImages, NormalsOfAFacingQuadAreHalfHalfOne) {
  for (const ShadingMode mode : {ShadingMode::Phong, ShadingMode::Gouraud, ShadingMode::Flat}) {
    Scene s = scene_base(true);
    add(s, facing_quad(-1.5, -1.5, 0, 1.5, 0));
    add(s, QuadShape{{0.2, -1.5, 0}, {0, 3, 0}, {1, 0, 0}});  // its front faces −z, away from the eye
    RasterOptions o;
    o.shading = mode;
    const StageImage img = stage_of(s, RasterStage::Normals, o);
    for (const int x : {10, 50}) {
      const Rgba c = img.image.at(x, 32);
      EXPECT_NEAR(c.r, 0.5f, 1e-6) << x;
      EXPECT_NEAR(c.g, 0.5f, 1e-6) << x;
      EXPECT_NEAR(c.b, 1.0f, 1e-6) << x;
    }
    EXPECT_EQ(img.image.at(33, 32).b, 0.0f) << "between the quads: nothing";
  }
}

// The geometry stage's counts: a box seen from a general direction shows 3 faces and turns 3 away
// (6 triangles culled); one triangle reaching in front of the near plane is clipped into a
// quadrilateral, which the clip picture outlines as 2 triangles made by the clipper.
TEST(StageImages, ClipCountsBackFacesAndTheTriangleThroughTheNearPlane) {
  Scene s = scene_base(false);
  add(s, BoxShape{});
  s.objects.back().transform = rotate_x(30) * rotate_y(40);
  auto mesh = std::make_shared<Mesh>();
  mesh->add_vertex({-0.1, -0.1, 4.5});  // z_v = 0.5: in front of the near plane (z_v = 1)
  mesh->add_vertex({0.3, -0.2, 2});     // z_v = 3
  mesh->add_vertex({0, 0.3, 2});
  mesh->add_face({0, 1, 2});
  MeshShape m;
  m.mesh = mesh;
  add(s, m);
  RasterStats st;
  const StageImage img = stage_of(s, RasterStage::Clip, {}, &st);
  EXPECT_EQ(st.triangles, 13u);
  EXPECT_EQ(st.culled, 6u);
  EXPECT_EQ(st.outside, 0u);
  EXPECT_EQ(st.clipped, 1u);
  EXPECT_EQ(st.polygons, 7u);
  EXPECT_EQ(img.items, 8u) << "6 box triangles and the clipped quadrilateral's 2";
  EXPECT_EQ(img.marked, 2u);
  std::size_t orange = 0;
  for (float v : img.values) orange += v == 2.0f ? 1 : 0;
  EXPECT_GT(orange, 20u);
}

// A directional light has one map, a point light a cube of six (laid out 3 × 2 with 4-pixel gaps).
// A quad across a directional light is at one depth from it: every covered texel is white.
TEST(StageImages, ShadowMapFacesOfDirectionalAndPointLights) {
  Scene s = scene_base(true);
  add(s, QuadShape{{-1, 0, -1}, {0, 0, 2}, {2, 0, 0}});
  s.lights[0].type = LightType::Directional;
  s.lights[0].direction = {0, -1, 0};
  const StageImage one = stage_of(s, RasterStage::ShadowMap);
  EXPECT_EQ(one.items, 1u);
  EXPECT_EQ(one.image.width(), 256);
  EXPECT_EQ(one.min, one.max);
  std::size_t white = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) white += one.image.at(x, y).r == 1.0f ? 1 : 0;
  EXPECT_GT(white, 256u * 256 / 4);
  s.lights[0].type = LightType::Point;
  s.lights[0].position = {0, 2, 0};
  const StageImage cube = stage_of(s, RasterStage::ShadowMap);
  EXPECT_EQ(cube.items, 6u);
  EXPECT_EQ(cube.image.width(), 3 * 256 + 2 * 4);
  EXPECT_EQ(cube.image.height(), 2 * 256 + 4);
}

TEST(StageImages, AStageOfAnotherVisibilityMethodOrWithoutShadowsIsAnErrorAboutTheStage) {
  Scene s = scene_base(true);
  add(s, facing_quad(-1, -1, 1, 1, 0));
  RasterRenderer r(s, {});
  try {
    r.render_stage(RasterStage::Warnock, StageFormat::Image);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "stage");
    EXPECT_EQ(std::string(e.what()), "stage warnock: needs visibility warnock");
  }
  EXPECT_THROW(r.render_stage(RasterStage::Depth, StageFormat::Svg), Error);
  RasterOptions o;
  o.shadows = false;
  RasterRenderer dark(s, o);
  EXPECT_THROW(dark.render_stage(RasterStage::ShadowMap, StageFormat::Image), Error);
  // The renderer still renders ordinary frames afterwards.
  EXPECT_EQ(r.render().width(), 64);
}

// Every stage of the built-in cornell box renders (the pictures of docs/visibility.md).
TEST(StageImages, EveryStageOfTheCornellBox) {
  const Scene s = builtin_scene("cornell");
  for (const auto& row : kRasterStageNames) {
    RasterOptions o;
    o.width = o.height = 48;
    o.visibility = stage_visibility(row.value).value_or(Visibility::ZBuffer);
    const StageImage img = stage_of(s, row.value, o);
    EXPECT_FALSE(img.legend.empty()) << row.name;
    EXPECT_GT(img.image.width(), 0) << row.name;
  }
}

}  // namespace
}  // namespace softgfx
