#include <softgfx/shading/cull.h>

#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/camera.h>

namespace softgfx {
namespace {

TEST(Cull, NotesDefinitionOnAHandMadeFace) {
  // Counterclockwise seen from +z: outward normal (P1 − P0) × (P2 − P0) = (0, 0, 1)·(area·2).
  const Vec3 p0{0, 0, 0}, p1{1, 0, 0}, p2{0, 1, 0};
  EXPECT_EQ(outward_normal(p0, p1, p2), (Vec3{0, 0, 1}));
  // Eye at +z: OP = P − O points toward −z, n·OP < 0: a front face.
  EXPECT_FALSE(is_back_face(p0, p1, p2, Vec3{0.2, 0.2, 5}));
  // Eye at −z: the face turns its back.
  EXPECT_TRUE(is_back_face(p0, p1, p2, Vec3{0.2, 0.2, -5}));
  // Eye in the face's plane: n·OP = 0, not a back face (it covers no pixel anyway).
  EXPECT_FALSE(is_back_face(p0, p1, p2, Vec3{3, 3, 0}));
  // Parallel projection along −z (from +z into the scene): front; along +z: back.
  EXPECT_FALSE(is_back_face_parallel(p0, p1, p2, Vec3{0, 0, -1}));
  EXPECT_TRUE(is_back_face_parallel(p0, p1, p2, Vec3{0, 0, 1}));
}

TEST(Cull, ACubeSeenFromOutsideShowsAtMostThreeFaces) {
  // The six faces of the unit cube, counterclockwise from outside (one triangle each suffices).
  const Vec3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[6][3] = {{0, 3, 2}, {4, 5, 6}, {0, 1, 5}, {3, 7, 6}, {0, 4, 7}, {1, 2, 6}};
  const Vec3 eye{3, 2.5, 4};  // sees the faces x = 1, y = 1, z = 1
  int front = 0;
  for (const auto& f : faces) front += is_back_face(c[f[0]], c[f[1]], c[f[2]], eye) ? 0 : 1;
  EXPECT_EQ(front, 3);
  // From inside every face is a back face.
  int inside_front = 0;
  for (const auto& f : faces) inside_front += is_back_face(c[f[0]], c[f[1]], c[f[2]], Vec3{0.5, 0.5, 0.5}) ? 0 : 1;
  EXPECT_EQ(inside_front, 0);
}

// The clip-space determinant agrees with the notes' world-space test on random triangles, for
// perspective and parallel cameras, vertices behind the eye included.
TEST(Cull, ClipSpaceTestIsTheNotesTest) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-6, 6);
  const CameraPose pose{{1, 2, 7}, {0.5, -0.3, 0}, {0, 1, 0}, 25};
  const Camera cams[] = {Camera::perspective_fov(pose, 50, 1.5, 0.3, 40), Camera::orthographic(pose, 6, 1.5, -10, 40)};
  for (const Camera& cam : cams) {
    const Mat4 m = cam.projection() * cam.view();
    const bool persp = cam.kind() == CameraProjection::Perspective;
    const Vec3 d = normalize(apply_direction(cam.view_inverse(), Vec3{0, 0, 1}));
    int agree = 0;
    for (int trial = 0; trial < 5000; ++trial) {
      const Vec3 p[3] = {{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
      const double s = persp ? dot(outward_normal(p[0], p[1], p[2]), p[0] - pose.eye) : dot(outward_normal(p[0], p[1], p[2]), d);
      if (std::fabs(s) < 1e-3) continue;  // nearly edge-on: either answer is right
      Vec4f c[3];
      for (int k = 0; k < 3; ++k) {
        const Vec4 h = m * homogeneous_point(p[k]);
        c[k] = {static_cast<float>(h.x), static_cast<float>(h.y), static_cast<float>(h.z), static_cast<float>(h.w)};
      }
      ASSERT_EQ(is_back_face_clip(c[0], c[1], c[2]), s > 0) << "trial " << trial << (persp ? " perspective" : " parallel");
      ++agree;
    }
    EXPECT_GT(agree, 4500);
  }
}

TEST(Cull, ModesFollowTheContract) {
  EXPECT_TRUE(culls_back_faces(CullMode::Auto, true));
  EXPECT_FALSE(culls_back_faces(CullMode::Auto, false));
  EXPECT_TRUE(culls_back_faces(CullMode::On, false));
  EXPECT_FALSE(culls_back_faces(CullMode::Off, true));
}

}  // namespace
}  // namespace softgfx
