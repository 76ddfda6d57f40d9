#include <softgfx/render/wireframe.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <softgfx/geometry/teapot.h>
#include <softgfx/math/angle.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

const Rgba kWhite{1, 1, 1, 1}, kInk{0, 0, 0, 1};

int inked(const Image& img) {
  int n = 0;
  for (const Rgba& p : img.pixels()) n += !(p == kWhite);
  return n;
}

// Orthographic from +z onto a 4 × 2 image: window [−2, 2] × [−1, 1], so pixel (i, j) covers world
// x ∈ [i − 2, i − 1], y ∈ [1 − j, −j] in the plane z = 0.
Camera front_camera() { return Camera::orthographic({{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0}, 2, 2, 1, 9); }

TEST(Wireframe, ClipSegmentHandValues) {
  const ViewVolume v = front_camera().view_volume_view();  // view x ∈ [−2, 2], y ∈ [−1, 1], z ∈ [1, 9]
  // From x = −4 to x = 4 at z = 5: enters at t = 1/4, leaves at 3/4.
  auto t = clip_segment(v, {-4, 0, 5}, {4, 0, 5});
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->first, 0.25, 1e-15);
  EXPECT_NEAR(t->second, 0.75, 1e-15);
  // Through the near plane: z from 0 to 4 crosses z = 1 at t = 1/4.
  t = clip_segment(v, {0, 0, 0}, {0, 0, 4});
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->first, 0.25, 1e-15);
  EXPECT_EQ(t->second, 1);
  EXPECT_FALSE(clip_segment(v, {3, 0, 5}, {5, 0, 5}));   // beside the volume
  EXPECT_FALSE(clip_segment(v, {-3, 2, 5}, {3, 4, 5}));  // above it
  // A segment across a corner region that misses the volume although it crosses two slabs.
  EXPECT_FALSE(clip_segment(v, {1, 3, 5}, {5, -1, 5}));
}

TEST(Wireframe, SegmentsBehindThePerspectiveEyeAreClippedNotWrapped) {
  // Eye at z = 5 looking toward −z; a segment from in front of the eye to behind it.
  const Camera c = Camera::perspective_fov({{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 0}, 60, 1, 0.5, 20);
  Image img(64, 64, kWhite);
  WireframeRenderer r(img, c);
  EXPECT_TRUE(r.draw_segment({0.5, 0.25, 0}, {0.5, 0.25, 10}, kInk));
  EXPECT_EQ(r.stats().clipped, 1u);
  // What is drawn runs from the far point's image toward the near plane's: it stays on the side
  // x > 0, y > 0 of the picture (right, up), never on the opposite side as a wrapped line would.
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
      if (!(img.at(i, j) == kWhite)) {
        EXPECT_GE(i, 32) << "pixel " << i << "," << j;
        EXPECT_LT(j, 32) << "pixel " << i << "," << j;
      }
  EXPECT_GT(inked(img), 3);
  // Wholly behind the eye: nothing.
  EXPECT_FALSE(r.draw_segment({0, 0, 6}, {1, 1, 8}, kInk));
  EXPECT_EQ(r.stats().rejected, 1u);
}

TEST(Wireframe, SegmentPixelsHandValues) {
  Image img(4, 2, kWhite);
  WireframeRenderer r(img, front_camera());
  // y = 0.5 is the middle of row 0; x from −1.5 to 1.5 covers the pixel centres 0..3.
  r.draw_segment({-1.5, 0.5, 0}, {1.5, 0.5, 0}, kInk);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(img.at(i, 0), kInk) << "pixel " << i << ",0";
    EXPECT_EQ(img.at(i, 1), kWhite) << "pixel " << i << ",1";
  }
}

TEST(Wireframe, RasterLinesFollowTheContractsBresenham) {
  // (0,0) → (5,2): d starts at 2·2 − 5 = −1 (E), then 3 (NE), −3 (E), 1 (NE), −5 (E): the pixels
  // (0,0) (1,0) (2,1) (3,1) (4,2) (5,2).
  Image img(6, 3, kWhite);
  WireframeRenderer r(img, front_camera());
  r.draw_raster_line({0.5, 0.5}, {5.5, 2.5}, kInk);
  const int want[6] = {0, 0, 1, 1, 2, 2};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(img.at(i, j) == kInk, j == want[i]) << "pixel " << i << "," << j;
  // A line far outside the image draws nothing and does not overflow.
  Image blank(8, 8, kWhite);
  WireframeRenderer r2(blank, front_camera());
  r2.draw_raster_line({-1e15, -5}, {1e15, -5}, kInk);
  r2.draw_raster_line({-1e12, 4.5}, {1e12, 4.5}, kInk);  // clipped to the row: drawn across
  EXPECT_EQ(inked(blank), 8);
  r2.draw_raster_line({-1e300, 6.5}, {1e300, 6.5}, kInk);  // beyond double precision: no crash
  EXPECT_LE(inked(blank), 16);
}

TEST(Wireframe, FramingKeepsEveryVertexOnTheImage) {
  const Mesh m = teapot_mesh(4);
  for (ProjectionKind k : {ProjectionKind::Perspective, ProjectionKind::Parallel, ProjectionKind::Front,
                           ProjectionKind::Top, ProjectionKind::Side, ProjectionKind::Isometric,
                           ProjectionKind::Cavalier, ProjectionKind::Cabinet}) {
    const Camera c = frame_points(k, m.positions, 320, 200);
    const ViewVolume v = c.view_volume_world();
    for (const Vec3& p : m.positions) {
      ASSERT_TRUE(v.contains(p, 1e-9)) << to_string(k);
      const auto q = c.world_to_raster(p, 320, 200);
      ASSERT_TRUE(q) << to_string(k);
      EXPECT_GE(q->x, 0) << to_string(k);
      EXPECT_LE(q->x, 320) << to_string(k);
      EXPECT_GE(q->y, 0) << to_string(k);
      EXPECT_LE(q->y, 200) << to_string(k);
    }
    Image img(320, 200, kWhite);
    WireframeRenderer r(img, c);
    r.draw_mesh(m, kInk);
    EXPECT_EQ(r.stats().rejected, 0u) << to_string(k);
    EXPECT_EQ(r.stats().clipped, 0u) << to_string(k);
    EXPECT_GT(inked(img), 2000) << to_string(k);
  }
}

TEST(Wireframe, ViewsHaveTheirConventionalAxes) {
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, -1}};
  auto dir = [&](ProjectionKind k, Vec3 to) {
    const Camera c = frame_points(k, pts, 400, 400);
    const Vec3 a = *c.world_to_raster({0, 0, 0}, 400, 400), b = *c.world_to_raster(to, 400, 400);
    return Vec2{b.x - a.x, b.y - a.y};  // raster: x right, y down
  };
  // Front: x right, y up.  Top: x right, −z up.  Side: −z right, y up.
  EXPECT_GT(dir(ProjectionKind::Front, {1, 0, 0}).x, 0);
  EXPECT_LT(dir(ProjectionKind::Front, {0, 1, 0}).y, 0);
  EXPECT_GT(dir(ProjectionKind::Top, {0, 0, 1}).y, 0);  // +z points down the picture
  EXPECT_GT(dir(ProjectionKind::Top, {1, 0, 0}).x, 0);
  EXPECT_LT(dir(ProjectionKind::Side, {0, 0, 1}).x, 0);
  // Isometric: the three axes equally long, 120° apart.
  const Vec2 ix = dir(ProjectionKind::Isometric, {1, 0, 0}), iy = dir(ProjectionKind::Isometric, {0, 1, 0}),
             iz = dir(ProjectionKind::Isometric, {0, 0, 1});
  EXPECT_NEAR(length(ix), length(iy), 1e-9);
  EXPECT_NEAR(length(iy), length(iz), 1e-9);
  EXPECT_NEAR(degrees(std::acos(dot(ix, iy) / (length(ix) * length(iy)))), 120, 1e-9);
  // Cavalier: the axis receding from the viewer (−z) at 45° up-right, as long as the x axis;
  // cabinet: half as long.
  for (auto [k, ratio] : {std::pair{ProjectionKind::Cavalier, 1.0}, {ProjectionKind::Cabinet, 0.5}}) {
    const Vec2 x = dir(k, {1, 0, 0}), back = dir(k, {0, 0, -1});
    EXPECT_NEAR(length(back), ratio * length(x), 1e-9) << to_string(k);
    EXPECT_NEAR(back.x, -back.y, 1e-9) << to_string(k);  // 45°, up (raster y negative)
    EXPECT_GT(back.x, 0) << to_string(k);
  }
}

TEST(Wireframe, VanishingPointsCanBeFramed) {
  const std::vector<Vec3> cube{{-1, -1, -1}, {1, 1, 1}};
  FramingOptions o;
  o.view_from = {1, 1.1, 1.3};
  o.fov_y_deg = 70;
  o.include_vanishing_points = true;
  const Camera c = frame_points(ProjectionKind::Perspective, cube, 400, 300, o);
  const auto vp = c.vanishing_points(400, 300);
  ASSERT_EQ(vp.count(), 3);
  for (const auto& p : vp.axis) {
    EXPECT_GE(p->x, 0);
    EXPECT_LE(p->x, 400);
    EXPECT_GE(p->y, 0);
    EXPECT_LE(p->y, 300);
  }
  Image img(400, 300, kWhite);
  WireframeRenderer r(img, c);
  draw_vanishing_lines(r, c, 400, 300, cube[0], cube[1]);
  draw_vanishing_markers(r, c, 400, 300);
  // Each marker's centre pixel is drawn.
  for (const auto& p : vp.axis) {
    const int i = std::clamp(static_cast<int>(p->x), 0, 399), j = std::clamp(static_cast<int>(p->y), 0, 299);
    EXPECT_FALSE(img.at(i, j) == kWhite) << "vanishing point " << p->x << "," << p->y;
  }
}

TEST(Wireframe, RenderWireframeAndBadInput) {
  const Mesh m = teapot_mesh(3);
  const Camera c = frame_points(ProjectionKind::Front, m.positions, 64, 48);
  const Image img = render_wireframe(m, c, 64, 48);
  EXPECT_EQ(img.width(), 64);
  EXPECT_GT(inked(img), 100);
  EXPECT_EQ(img.at(0, 0), kWhite);  // the margin stays background
  EXPECT_THROW(frame_points(ProjectionKind::Front, std::vector<Vec3>{}, 64, 48), Error);
  EXPECT_THROW(frame_points(ProjectionKind::Front, m.positions, 0, 48), Error);
  EXPECT_THROW(parse_projection_kind("fisheye"), Error);
  EXPECT_EQ(parse_projection_kind("cabinet"), ProjectionKind::Cabinet);
}

TEST(Wireframe, ProjectionNameTableRoundTrips) {
  testing::expect_name_table_round_trips(kProjectionKindNames,
                                         {ProjectionKind::Perspective, ProjectionKind::Parallel, ProjectionKind::Front,
                                          ProjectionKind::Top, ProjectionKind::Side, ProjectionKind::Isometric,
                                          ProjectionKind::Cavalier, ProjectionKind::Cabinet},
                                         [](const std::string& t) { return parse_projection_kind(t); },
                                         [](ProjectionKind k) { return to_string(k); });
  try {
    parse_projection_kind("fisheye");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "projection");
    EXPECT_STREQ(e.what(), "projection: unknown projection 'fisheye' (perspective, parallel, front, top, side, "
                           "isometric, cavalier, cabinet)");
    EXPECT_STREQ(e.renamed("--projection").what(), "--projection: unknown projection 'fisheye' (perspective, "
                                                   "parallel, front, top, side, isometric, cavalier, cabinet)");
  }
}
}  // namespace
}  // namespace softgfx
