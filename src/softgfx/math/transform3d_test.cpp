#include <softgfx/math/transform3d.h>
#include <softgfx/math/classify.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

constexpr double kEps3d = 1e-12;

void expect_vec(Vec3 got, Vec3 want, double tol, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

TEST(Transform3d, ElementaryRotationsFollowTheNotesAndTheRightHandRule) {
  // rotate_z(90) maps +x to +y; rotate_x(90) maps +y to +z; rotate_y(90) maps +z to +x.
  expect_vec(apply_point(rotate_z(90), {1, 0, 0}), {0, 1, 0}, kEps3d, "Rz x");
  expect_vec(apply_point(rotate_x(90), {0, 1, 0}), {0, 0, 1}, kEps3d, "Rx y");
  expect_vec(apply_point(rotate_y(90), {0, 0, 1}), {1, 0, 0}, kEps3d, "Ry z");
  // R_y(θ) as written in the notes: [[c,0,s],[0,1,0],[−s,0,c]].
  const double c = std::cos(0.5), s = std::sin(0.5);
  Mat4 ry = rotate_y(0.5 * 180 / kPi);
  EXPECT_NEAR(ry.m[0][2], s, kEps3d);
  EXPECT_NEAR(ry.m[2][0], -s, kEps3d);
  EXPECT_NEAR(ry.m[2][2], c, kEps3d);
  for (double a : {10.0, 95.0, -170.0})
    for (const Mat4& r : {rotate_x(a), rotate_y(a), rotate_z(a)}) {
      EXPECT_NEAR(determinant(r), 1.0, kEps3d);
      EXPECT_LT(max_abs_diff(transpose(r) * r, Mat4::identity()), kEps3d);
    }
}

TEST(Transform3d, ShearsAndReflectionsAreTheContractMatrices) {
  Mat4 a = shear_xy(2, 3);
  EXPECT_EQ(a.m[0][2], 2);
  EXPECT_EQ(a.m[1][2], 3);
  Mat4 b = shear_yz(4, 5);
  EXPECT_EQ(b.m[1][0], 4);
  EXPECT_EQ(b.m[2][0], 5);
  Mat4 c = shear_xz(6, 7);
  EXPECT_EQ(c.m[0][1], 6);
  EXPECT_EQ(c.m[2][1], 7);
  expect_vec(apply_point(reflect_xy(), {1, 2, 3}), {1, 2, -3}, 0, "xy");
  expect_vec(apply_point(reflect_yz(), {1, 2, 3}), {-1, 2, 3}, 0, "yz");
  expect_vec(apply_point(reflect_xz(), {1, 2, 3}), {1, -2, 3}, 0, "xz");
  EXPECT_EQ(rh_to_lh(), reflect_xy());
}

TEST(Transform3d, RotateAxisMatchesRodriguesOnRandomAxes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int k = 0; k < 200; ++k) {
    Vec3 a1{u(rng), u(rng), u(rng)}, a2{u(rng), u(rng), u(rng)};
    double th = u(rng) * 90;
    Mat4 composed = rotate_axis(a1, a2, th);
    Mat4 closed = rotate_axis_rodrigues(a1, a2 - a1, th);
    EXPECT_LT(max_abs_diff(composed, closed), 1e-9) << "axis " << k;
  }
  // Axes along ±Oy, where the notes' angle α is undefined.
  for (Vec3 d : {Vec3{0, 1, 0}, Vec3{0, -2, 0}}) {
    EXPECT_LT(max_abs_diff(rotate_axis({1, 2, 3}, Vec3{1, 2, 3} + d, 33), rotate_axis_rodrigues({1, 2, 3}, d, 33)), 1e-12);
  }
  EXPECT_THROW((void)rotate_axis({1, 1, 1}, {1, 1, 1}, 10), Error);
}

TEST(Transform3d, RotateAxisFixesTheAxisAndTurnsPerpendicularsCounterclockwise) {
  Vec3 a1{1, -2, 0.5}, a2{3, 1, 2};
  const double th = 40;
  Mat4 m = rotate_axis(a1, a2, th);
  for (double t : {-1.0, 0.0, 0.3, 2.0}) expect_vec(apply_point(m, a1 + (a2 - a1) * t), a1 + (a2 - a1) * t, 1e-9, "axis point");
  // A unit vector perpendicular to the axis turns by θ, toward k × v (counterclockwise seen
  // from A2 looking back to A1).
  Vec3 k = normalize(a2 - a1);
  Vec3 v = normalize(cross(k, Vec3{0, 0, 1}));
  Vec3 w = apply_direction(m, v);
  EXPECT_NEAR(dot(w, v), std::cos(th * kPi / 180), 1e-9);
  EXPECT_NEAR(dot(w, cross(k, v)), std::sin(th * kPi / 180), 1e-9);
  EXPECT_NEAR(determinant(m), 1.0, 1e-9);
}

TEST(Transform3d, ReflectPlaneIsAnInvolutionFixingItsPlane) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 100; ++k) {
    Vec3 p{u(rng), u(rng), u(rng)}, n{u(rng), u(rng), u(rng)};
    Mat4 m = reflect_plane(p, n);
    EXPECT_LT(max_abs_diff(m * m, Mat4::identity()), 1e-9) << k;
    EXPECT_NEAR(determinant(m), -1.0, 1e-9) << k;
    // A point of the plane is fixed; a point off it goes to the mirror image q − 2((q−p)·n̂)n̂.
    Vec3 nn = normalize(n);
    Vec3 in_plane = p + normalize(cross(n, Vec3{1, 2, 3}));
    expect_vec(apply_point(m, in_plane), in_plane, 1e-9, "plane point");
    Vec3 q{u(rng), u(rng), u(rng)};
    expect_vec(apply_point(m, q), q - nn * (2 * dot(q - p, nn)), 1e-9, "mirror");
  }
  EXPECT_THROW((void)reflect_plane({0, 0, 0}, {0, 0, 0}), Error);
}

TEST(Transform3d, LookAtSendsTheEyeToTheOriginAndTheTargetOntoPlusZ) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int k = 0; k < 100; ++k) {
    Vec3 c{u(rng), u(rng), u(rng)}, f{u(rng), u(rng), u(rng)};
    double twist = u(rng) * 10;
    Mat4 v = look_at(c, f, twist);
    expect_vec(apply_point(v, c), {0, 0, 0}, 1e-9, "eye");
    expect_vec(apply_point(v, f), {0, 0, length(f - c)}, 1e-9, "target");
    // The frame is orthonormal and left-handed: x_v × y_v = −z_v.
    ViewFrame fr = view_frame(c, f);
    EXPECT_NEAR(dot(fr.x_v, fr.y_v), 0, 1e-12);
    EXPECT_NEAR(length(fr.y_v), 1, 1e-12);
    expect_vec(cross(fr.x_v, fr.y_v), -fr.z_v, 1e-12, "left-handed");
    EXPECT_TRUE(classify(v).rigid);
  }
  // The classical front view: eye on +z looking at the origin sees +x to the right, +y up.
  Mat4 v = look_at({0, 0, 5}, {0, 0, 0});
  expect_vec(apply_point(v, {1, 0, 0}), {1, 0, 5}, 1e-12, "x right");
  expect_vec(apply_point(v, {0, 1, 0}), {0, 1, 5}, 1e-12, "y up");
  // A twist of 90° is R_z(90) after B: what was to the right is now up.
  Mat4 vt = look_at({0, 0, 5}, {0, 0, 0}, 90);
  expect_vec(apply_point(vt, {1, 0, 0}), {0, 1, 5}, 1e-12, "twisted");
  EXPECT_THROW((void)look_at({0, 0, 0}, {0, 3, 0}), Error);
  EXPECT_THROW((void)look_at({1, 1, 1}, {1, 1, 1}), Error);
}

TEST(Transform3d, ChangeOfFrameIsTheInverseOfTheAxesMatrix) {
  // Frame B: origin (1,2,3), axes rotated 90° about z: x_B = +y_A, y_B = −x_A, z_B = z_A.
  Mat4 m = change_of_frame({1, 2, 3}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
  // The A-point (1,3,3) is one unit along +y_A from B's origin: B-coordinates (1, 0, 0).
  expect_vec(apply_point(m, {1, 3, 3}), {1, 0, 0}, kEps3d, "along x_B");
  expect_vec(apply_point(m, {0, 2, 3}), {0, 1, 0}, kEps3d, "along y_B");
  expect_vec(apply_point(m, {1, 2, 3}), {0, 0, 0}, kEps3d, "origin");
  EXPECT_THROW((void)change_of_frame({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}), Error);
}

TEST(Transform3d, ClassifyTellsRigidAffineAndUniformScale) {
  TransformClass r = classify(translate3d(1, 2, 3) * rotate_axis({0, 0, 0}, {1, 1, 0}, 30));
  EXPECT_TRUE(r.rigid && r.proper && r.affine);
  TransformClass m = classify(reflect_plane({0, 0, 0}, {1, 2, 3}));
  EXPECT_TRUE(m.rigid);
  EXPECT_FALSE(m.proper);
  TransformClass s = classify(scale3d(2, 2, 2) * rotate_x(10));
  EXPECT_TRUE(s.uniform_scale && !s.rigid);
  TransformClass a = classify(shear_xy(1, 0));
  EXPECT_TRUE(a.affine && !a.orthogonal && !a.uniform_scale);
  Mat4 p = Mat4::identity();
  p.m[3][2] = 0.5;  // a perspective matrix is not affine
  EXPECT_FALSE(classify(p).affine);
}

}  // namespace
}  // namespace softgfx
