// turned_camera against positions worked out by hand on a camera at distance 5 on +z.
#include <softgfx/scene/view_turn.h>

#include <cmath>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

void expect_camera_point(Vec3 a, Vec3 b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-12) << what;
  EXPECT_NEAR(a.y, b.y, 1e-12) << what;
  EXPECT_NEAR(a.z, b.z, 1e-12) << what;
}

SceneCamera camera_on_z() {
  SceneCamera c;
  c.eye = {1, 2, 8};
  c.target = {1, 2, 3};
  c.fov_y_deg = 30;
  return c;
}

TEST(ViewTurn, IdentityKeepsTheCamera) {
  const SceneCamera c = turned_camera(camera_on_z(), {});
  expect_camera_point(c.eye, {1, 2, 8}, "eye");
  expect_camera_point(c.target, {1, 2, 3}, "target");
}

TEST(ViewTurn, AzimuthElevationZoomAndPanByHand) {
  // 90 degrees about +y takes the eye from +z to +x: v = (5, 0, 0).
  expect_camera_point(turned_camera(camera_on_z(), {90, 0, 1, 0, 0}).eye, {6, 2, 3}, "azimuth 90");
  // Elevation 30 degrees: v = 5 (0, sin 30°, cos 30°) = (0, 2.5, 4.330...).
  expect_camera_point(turned_camera(camera_on_z(), {0, 30, 1, 0, 0}).eye, {1, 4.5, 3 + 5 * std::sqrt(3.0) / 2}, "elevation 30");
  // Elevation stops at 1.5 rad.
  expect_camera_point(turned_camera(camera_on_z(), {0, 120, 1, 0, 0}).eye, {1, 2 + 5 * std::sin(1.5), 3 + 5 * std::cos(1.5)}, "elevation clamped");
  // Zoom 2: twice as far, the same direction.
  expect_camera_point(turned_camera(camera_on_z(), {0, 0, 2, 0, 0}).eye, {1, 2, 13}, "zoom 2");
  // Pan (1, 1) at r = 5: right = (1, 0, 0), the target moves by (1, 1, 0) · 0.5 and the eye with it.
  const SceneCamera p = turned_camera(camera_on_z(), {0, 0, 1, 1, 1});
  expect_camera_point(p.target, {1.5, 2.5, 3}, "pan target");
  expect_camera_point(p.eye, {1.5, 2.5, 8}, "pan eye");
  EXPECT_EQ(p.fov_y_deg, 30);
}

TEST(ViewTurn, TheSceneRefitsNearAndFarForTheNewEye) {
  // A unit sphere at the origin seen from z = 4: the fitted planes bracket its depths 3..5; from
  // twice as far (zoom 2) they must bracket 7..9, which the old planes do not.
  Scene s;
  s.camera = camera_on_z();
  s.camera.eye = {0, 0, 4};
  s.camera.target = {0, 0, 0};
  SceneObject o;
  o.shape = SphereShape{{0, 0, 0}, 1};
  s.objects.push_back(o);
  fit_camera(s);
  EXPECT_LT(s.camera.far, 7);
  turn_scene_view(s, {0, 0, 2, 0, 0});
  expect_camera_point(s.camera.eye, {0, 0, 8}, "eye");
  EXPECT_LE(s.camera.near, 7);
  EXPECT_GE(s.camera.far, 9);
}

}  // namespace
}  // namespace softgfx
