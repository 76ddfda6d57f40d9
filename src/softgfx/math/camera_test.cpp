#include <softgfx/math/camera.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

Vec3 random_vec(std::mt19937& rng, double r) {
  std::uniform_real_distribution<double> u(-r, r);
  return {u(rng), u(rng), u(rng)};
}

CameraPose front_pose(double dist = 5) { return {{0, 0, dist}, {0, 0, 0}, {0, 1, 0}, 0}; }

TEST(Camera, FramesAreOrthonormalAndLeftHanded) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> tw(-180, 180);
  for (int k = 0; k < 200; ++k) {
    CameraPose pose{random_vec(rng, 10), random_vec(rng, 10), {0, 1, 0}, tw(rng)};
    const Camera c = Camera::perspective_fov(pose, 50, 1.5, 0.1, 100);
    const ViewFrame f = c.frame();
    EXPECT_NEAR(dot(f.x_v, f.x_v), 1, 1e-12) << "sample " << k;
    EXPECT_NEAR(dot(f.y_v, f.y_v), 1, 1e-12) << "sample " << k;
    EXPECT_NEAR(dot(f.z_v, f.z_v), 1, 1e-12) << "sample " << k;
    EXPECT_NEAR(dot(f.x_v, f.y_v), 0, 1e-12) << "sample " << k;
    EXPECT_NEAR(dot(f.y_v, f.z_v), 0, 1e-12) << "sample " << k;
    EXPECT_NEAR(dot(f.x_v, f.z_v), 0, 1e-12) << "sample " << k;
    // Left-handed: x_v × y_v = −z_v in the (right-handed) world, det[x_v; y_v; z_v] = −1.
    EXPECT_NEAR(dot(cross(f.x_v, f.y_v), f.z_v), -1, 1e-12) << "sample " << k;
    // z_v points from C toward F whatever the twist.
    const Vec3 toward = normalize(pose.target - pose.eye);
    EXPECT_NEAR(dot(f.z_v, toward), 1, 1e-12) << "sample " << k;
    // The view matrix and its inverse undo each other.
    EXPECT_LT(max_abs_diff(c.view() * c.view_inverse(), Mat4::identity()), 1e-12) << "sample " << k;
  }
}

TEST(Camera, ViewMatrixHandValues) {
  // From (0, 0, 5) toward the origin: x_v = x, y_v = y, z_v = −z, so (1, 2, 3) → (1, 2, 2).
  const Camera c = Camera::perspective_fov(front_pose(), 60, 1, 0.1, 10);
  const Vec3 v = apply_affine(c.view(), {1, 2, 3});
  EXPECT_NEAR(v.x, 1, 1e-15);
  EXPECT_NEAR(v.y, 2, 1e-15);
  EXPECT_NEAR(v.z, 2, 1e-15);
  // A twist of 90°: V = R_z(90)·B·T(−C) takes (1, 0, 0) to B·T = (1, 0, 5), then to (0, 1, 5).
  CameraPose twisted = front_pose();
  twisted.twist_deg = 90;
  const Vec3 w = apply_affine(Camera::perspective_fov(twisted, 60, 1, 0.1, 10).view(), {1, 0, 0});
  EXPECT_NEAR(w.x, 0, 1e-15);
  EXPECT_NEAR(w.y, 1, 1e-15);
  EXPECT_NEAR(w.z, 5, 1e-15);
}

TEST(Camera, PerspectiveProjectionMapsTheFrustumOntoTheCube) {
  // fov_y 90°, aspect 2, d = 1: the window is [−2, 2] × [−1, 1].
  const Camera c = Camera::perspective_fov(front_pose(), 90, 2, 1, 11);
  EXPECT_NEAR(c.window().xmax, 2, 1e-15);
  EXPECT_NEAR(c.window().ymax, 1, 1e-15);
  const Mat4 p = c.projection();
  // The view point (4, 2, 2) projects to the window corner (2, 1): NDC (1, 1).
  const Vec3 corner = apply_point(p, {4, 2, 2});
  EXPECT_NEAR(corner.x, 1, 1e-15);
  EXPECT_NEAR(corner.y, 1, 1e-15);
  EXPECT_NEAR(apply_point(p, {0, 0, 1}).z, 0, 1e-15);   // near → 0
  EXPECT_NEAR(apply_point(p, {0, 0, 11}).z, 1, 1e-15);  // far → 1
  // An off-centre window: [0, 2] × [0, 1] at d = 2; view (2, 1, 4) projects to the plane at (1, 0.5),
  // the window centre, NDC (0, 0).
  const Camera off = Camera::perspective(front_pose(), 2, {0, 0, 2, 1}, 1, 10);
  const Vec3 q = apply_point(off.projection(), {2, 1, 4});
  EXPECT_NEAR(q.x, 0, 1e-15);
  EXPECT_NEAR(q.y, 0, 1e-15);
}

// The face planes against a second method: the clip-space inequalities −w ≤ x, y ≤ w, 0 ≤ z ≤ w.
void expect_volume_matches_clip_space(const Camera& c, std::mt19937& rng, const char* name) {
  const ViewVolume world = c.view_volume_world();
  const Mat4 vp = c.view_projection();
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p = c.pose().target + random_vec(rng, 6);
    const Vec4 h = vp * homogeneous_point(p);
    const bool clip_in = h.w > 0 && -h.w <= h.x && h.x <= h.w && -h.w <= h.y && h.y <= h.w && 0 <= h.z && h.z <= h.w;
    // Points within round-off of a face can go either way; skip them.
    double margin = 1e300;
    for (const Plane& pl : world.planes) margin = std::min(margin, std::fabs(pl.signed_distance(p)));
    if (margin < 1e-9) continue;
    EXPECT_EQ(world.contains(p), clip_in) << name << " point " << p.x << "," << p.y << "," << p.z;
    inside += clip_in;
  }
  EXPECT_GT(inside, 50) << name << ": too few samples inside to test anything";
}

TEST(Camera, ViewVolumePlanesAgreeWithClipSpace) {
  std::mt19937 rng(17);
  const CameraPose pose{{3, 2, 6}, {0, 0.5, 0}, {0, 1, 0}, 15};
  expect_volume_matches_clip_space(Camera::perspective_fov(pose, 60, 1.5, 2, 10), rng, "perspective");
  expect_volume_matches_clip_space(Camera::perspective(pose, 2, {-1, -0.5, 2, 1.5}, 3, 9), rng, "off-centre");
  expect_volume_matches_clip_space(Camera::orthographic(pose, 5, 1.2, 1, 12), rng, "orthographic");
  expect_volume_matches_clip_space(
      Camera::parallel(pose, {-3, -2, 3, 2}, 2, 10, {std::cos(radians(45)), std::sin(radians(45)), 1}), rng,
      "oblique");
}

TEST(Camera, FrustumCornersLieOnTheirFaces) {
  // Window [−2, 2] × [−1, 1] at d = 1, near 1, far 3: the near corners are the window corners, the far
  // corners three times as large.
  const Camera c = Camera::perspective_fov(front_pose(), 90, 2, 1, 3);
  const ViewVolume v = c.view_volume_view();
  for (double s : {1.0, 3.0})
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const Vec3 p{2 * sx * s, sy * s, s};
        EXPECT_NEAR(v.planes[sx < 0 ? ViewVolume::Left : ViewVolume::Right].signed_distance(p), 0, 1e-14);
        EXPECT_NEAR(v.planes[sy < 0 ? ViewVolume::Bottom : ViewVolume::Top].signed_distance(p), 0, 1e-14);
        EXPECT_NEAR(v.planes[s == 1 ? ViewVolume::Near : ViewVolume::Far].signed_distance(p), 0, 1e-14);
        EXPECT_TRUE(v.contains(p, 1e-12));
      }
  // Unit normals, inside positive: the axis point (0, 0, 2) is 1 from near and far.
  EXPECT_NEAR(v.planes[ViewVolume::Near].signed_distance({0, 0, 2}), 1, 1e-15);
  EXPECT_NEAR(v.planes[ViewVolume::Far].signed_distance({0, 0, 2}), 1, 1e-15);
  // Left face through the eye and x = −2z: its distance from (0, 0, 2) is 4/√5.
  EXPECT_NEAR(v.planes[ViewVolume::Left].signed_distance({0, 0, 2}), 4 / std::sqrt(5.0), 1e-15);
  EXPECT_FALSE(v.contains({0, 0, 0.5}));
  EXPECT_FALSE(v.contains({7, 0, 2}));
}

TEST(Camera, PrimaryRayGoesThroughThePixelCentre) {
  // Window [−2, 2] × [−1, 1] (fov 90, aspect 2, d = 1) on a 4 × 2 image: pixel (0, 0) has its centre
  // at the window point (−2 + 0.5·1, 1 − 0.5·1) = (−1.5, 0.5); in view space the ray goes along
  // (−1.5, 0.5, 1), in the world (from (0, 0, 5) toward −z) along (−1.5, 0.5, −1).
  const Camera c = Camera::perspective_fov(front_pose(), 90, 2, 0.5, 20);
  const Ray r = c.primary_ray(0, 0, 4, 2);
  const Vec3 expect = normalize(Vec3{-1.5, 0.5, -1});
  EXPECT_EQ(r.origin, Vec3(0, 0, 5));
  EXPECT_NEAR(r.direction.x, expect.x, 1e-15);
  EXPECT_NEAR(r.direction.y, expect.y, 1e-15);
  EXPECT_NEAR(r.direction.z, expect.z, 1e-15);
  // The centre pixel of an odd image looks straight at the target.
  const Ray mid = c.primary_ray(2, 1, 5, 3);
  EXPECT_NEAR(mid.direction.x, 0, 1e-15);
  EXPECT_NEAR(mid.direction.y, 0, 1e-15);
}

TEST(Camera, RaysProjectBackToTheirPixels) {
  std::mt19937 rng(23);
  const CameraPose pose{{2, 3, 7}, {0, 0, 0}, {0, 1, 0}, -25};
  const Camera cams[] = {Camera::perspective_fov(pose, 40, 4.0 / 3.0, 0.5, 50),
                         Camera::orthographic(pose, 6, 4.0 / 3.0, 0.5, 50),
                         Camera::parallel(pose, {-4, -3, 4, 3}, 0.5, 50, {0.5, 0.25, 1})};
  std::uniform_int_distribution<int> pi(0, 639), pj(0, 479);
  std::uniform_real_distribution<double> tt(0.1, 20);
  for (const Camera& c : cams)
    for (int k = 0; k < 100; ++k) {
      const int i = pi(rng), j = pj(rng);
      const Ray r = c.primary_ray(i, j, 640, 480);
      EXPECT_NEAR(length(r.direction), 1, 1e-14);
      const auto back = c.world_to_raster(r.at(tt(rng)), 640, 480);
      ASSERT_TRUE(back) << to_string(c.kind());
      EXPECT_NEAR(back->x, i + 0.5, 1e-9) << to_string(c.kind()) << " pixel " << i << "," << j;
      EXPECT_NEAR(back->y, j + 0.5, 1e-9) << to_string(c.kind()) << " pixel " << i << "," << j;
    }
}

TEST(Camera, RayBasisHandValues) {
  // The camera of PrimaryRayGoesThroughThePixelCentre: window [−2, 2] × [−1, 1] at d = 1 on a
  // 4 × 2 image, view → world (x, y, z) ↦ (x, y, −z).  The raster point (0, 0) is the window's
  // top-left corner (−2, 1, 1), one pixel right adds (4/4, 0, 0), one pixel down (0, −2/2, 0).
  const Camera c = Camera::perspective_fov(front_pose(), 90, 2, 0.5, 20);
  const RasterRayBasis b = c.ray_basis(4, 2);
  EXPECT_EQ(b.origin, Vec3(0, 0, 5));
  EXPECT_EQ(b.origin_dx, Vec3(0, 0, 0));
  EXPECT_EQ(b.origin_dy, Vec3(0, 0, 0));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.direction[k], (Vec3{-2, 1, -1})[k], 1e-15) << k;
    EXPECT_NEAR(b.direction_dx[k], (Vec3{1, 0, 0})[k], 1e-15) << k;
    EXPECT_NEAR(b.direction_dy[k], (Vec3{0, -1, 0})[k], 1e-15) << k;
  }
  // Parallel along (1, 0, 1) onto the window [−2, 2]² at d = 5 (|F − C|), near 1: the projector
  // of the corner starts at (−2 + 1·(1 − 5), 2, 1) in view space, (−6, 2, 4) in the world.
  const Camera p = Camera::parallel(front_pose(), {-2, -2, 2, 2}, 1, 9, {1, 0, 1});
  const RasterRayBasis q = p.ray_basis(4, 4);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(q.origin[k], (Vec3{-6, 2, 4})[k], 1e-14) << k;
    EXPECT_NEAR(q.origin_dx[k], (Vec3{1, 0, 0})[k], 1e-15) << k;
    EXPECT_NEAR(q.origin_dy[k], (Vec3{0, -1, 0})[k], 1e-15) << k;
  }
  EXPECT_EQ(q.direction_dx, Vec3(0, 0, 0));
  EXPECT_EQ(q.direction_dy, Vec3(0, 0, 0));
  EXPECT_NEAR(length(q.direction - Vec3{1, 0, -1} / std::sqrt(2.0)), 0, 1e-15);
}

TEST(Camera, RayBasisGivesRayThroughEverywhere) {
  // The affine form against ray_through at random raster points (pixel centres and stratified
  // samples alike), for the three kinds of camera: equal up to rounding.
  std::mt19937 rng(5);
  const CameraPose pose{{2, 3, 7}, {0, 0.5, 0}, {0, 1, 0}, 17};
  const Camera cams[] = {Camera::perspective_fov(pose, 40, 16.0 / 9.0, 0.5, 50),
                         Camera::orthographic(pose, 6, 16.0 / 9.0, 0.5, 50),
                         Camera::parallel(pose, {-4, -3, 4, 3}, 0.5, 50, {0.5, 0.25, 1})};
  std::uniform_real_distribution<double> ux(0, 1920), uy(0, 1080);
  for (const Camera& c : cams) {
    const RasterRayBasis b = c.ray_basis(1920, 1080);
    for (int k = 0; k < 1000; ++k) {
      const double x = ux(rng), y = uy(rng);
      const Ray r = c.ray_through(x, y, 1920, 1080);
      const Vec3 o = b.origin + b.origin_dx * x + b.origin_dy * y;
      const Vec3 d = normalize(b.direction + b.direction_dx * x + b.direction_dy * y);
      EXPECT_NEAR(length(o - r.origin), 0, 1e-13) << to_string(c.kind()) << " at " << x << "," << y;
      EXPECT_NEAR(length(d - r.direction), 0, 1e-15) << to_string(c.kind()) << " at " << x << "," << y;
    }
  }
}

TEST(Camera, ParallelRaysStartOnTheNearPlane) {
  const Camera c = Camera::parallel(front_pose(), {-2, -2, 2, 2}, 1, 9, {1, 0, 1});
  const Ray r = c.primary_ray(0, 0, 4, 4);
  const Vec3 o = apply_affine(c.view(), r.origin);
  EXPECT_NEAR(o.z, 1, 1e-15);
  // Along (1, 0, 1)/√2 in view space, i.e. (1, 0, −1)/√2 in the world.
  EXPECT_NEAR(r.direction.x, 1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.direction.z, -1 / std::sqrt(2.0), 1e-15);
}

TEST(Camera, OrthographicFromOneOneOneIsTheContractIsometric) {
  const Camera c = Camera::orthographic({{4, 4, 4}, {0, 0, 0}, {0, 1, 0}, 0}, 2, 1, 0.1, 20);
  const Mat4 m = c.view_plane_projection(), iso = isometric();
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(m.m[r][k], iso.m[r][k], 1e-15) << "row " << r << " col " << k;
}

TEST(Camera, ObliqueCameraIsTheCavalierProjection) {
  // Seen from +z with the projectors along (cos α, sin α, 1) in view space, i.e. (cos α, sin α, −1) in
  // the world: cavalier(α) onto the plane through the target.
  const double a = 30;
  const Camera c =
      Camera::parallel(front_pose(), {-3, -3, 3, 3}, 1, 9, {std::cos(radians(a)), std::sin(radians(a)), 1});
  const Mat4 m = c.view_plane_projection(), cav = cavalier(a);
  std::mt19937 rng(29);
  for (int k = 0; k < 50; ++k) {
    const Vec3 p = random_vec(rng, 2);
    const Vec3 q = apply_point(m, p), e = apply_point(cav, p);
    EXPECT_NEAR(q.x, e.x, 1e-14) << "sample " << k;
    EXPECT_NEAR(q.y, e.y, 1e-14) << "sample " << k;
  }
  EXPECT_EQ(c.vanishing_points(100, 100).count(), 0);
}

TEST(Camera, VanishingPointsInRasterCoordinates) {
  // From the origin toward (1, 0, 1), fov 90, square: window [−1, 1]², d = 1.  e_x vanishes at the
  // view-plane point (−1, 0), the left edge's middle, raster (0, 50); e_z at (1, 0) → (100, 50).
  const Camera c = Camera::perspective_fov({{0, 0, 0}, {1, 0, 1}, {0, 1, 0}, 0}, 90, 1, 0.1, 10);
  const auto vp = c.vanishing_points(100, 100);
  EXPECT_EQ(vp.count(), 2);
  ASSERT_TRUE(vp.axis[0] && vp.axis[2]);
  EXPECT_NEAR(vp.axis[0]->x, 0, 1e-12);
  EXPECT_NEAR(vp.axis[0]->y, 50, 1e-12);
  EXPECT_NEAR(vp.axis[2]->x, 100, 1e-12);
  EXPECT_NEAR(vp.axis[2]->y, 50, 1e-12);
  EXPECT_EQ(Camera::perspective_fov(front_pose(), 45, 1, 1, 9).vanishing_points(10, 10).count(), 1);
  EXPECT_EQ(Camera::perspective_fov({{5, 4, 6}, {0, 0, 0}, {0, 1, 0}, 0}, 45, 1, 1, 20).vanishing_points(10, 10).count(),
            3);
}

TEST(Camera, BadParametersAreErrors) {
  const CameraPose p = front_pose();
  EXPECT_THROW((void)Camera::perspective(p, 1, {1, -1, 1, 1}, 0.1, 10), Error);  // zero-width window
  EXPECT_THROW((void)Camera::perspective(p, 0, {-1, -1, 1, 1}, 0.1, 10), Error);
  EXPECT_THROW((void)Camera::perspective(p, 1, {-1, -1, 1, 1}, 0, 10), Error);
  EXPECT_THROW((void)Camera::perspective(p, 1, {-1, -1, 1, 1}, 5, 5), Error);
  EXPECT_THROW((void)Camera::perspective_fov(p, 180, 1, 0.1, 10), Error);
  EXPECT_THROW((void)Camera::perspective_fov(p, 45, 0, 0.1, 10), Error);
  EXPECT_THROW((void)Camera::parallel(p, {-1, -1, 1, 1}, 0, 10, {0, 0, -1}), Error);
  EXPECT_THROW((void)Camera::orthographic({{1, 1, 1}, {1, 1, 1}, {0, 1, 0}, 0}, 1, 1, 0, 1), Error);
  EXPECT_THROW((void)Camera::orthographic({{0, 5, 0}, {0, 0, 0}, {0, 1, 0}, 0}, 1, 1, 0, 1), Error);
  EXPECT_THROW((void)Camera::perspective_fov({{0, 0, NAN}, {0, 0, 0}, {0, 1, 0}, 0}, 45, 1, 0.1, 10), Error);
}

}  // namespace
}  // namespace softgfx
