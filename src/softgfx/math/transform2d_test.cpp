#include <softgfx/math/transform2d.h>
#include <softgfx/math/classify.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

constexpr double kEps = 1e-12;

void expect_point(Vec2 got, Vec2 want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-9) << what;
  EXPECT_NEAR(got.y, want.y, 1e-9) << what;
}

TEST(Transform2d, ElementaryMatricesAreTheNotesFormulas) {
  // Written element by element from the notes' matrices.
  Mat3 t = translate2d(3, -4);
  EXPECT_EQ(t, (Mat3{{{{1, 0, 3}, {0, 1, -4}, {0, 0, 1}}}}));
  Mat3 s = scale2d(2, 5);
  EXPECT_EQ(s, (Mat3{{{{2, 0, 0}, {0, 5, 0}, {0, 0, 1}}}}));
  EXPECT_EQ(shear_x(0.5), (Mat3{{{{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}}}));
  EXPECT_EQ(shear_y(0.25), (Mat3{{{{1, 0, 0}, {0.25, 1, 0}, {0, 0, 1}}}}));
  EXPECT_EQ(reflect_x(), (Mat3{{{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}}));
  EXPECT_EQ(reflect_y(), (Mat3{{{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}}));
  EXPECT_EQ(reflect_origin(), (Mat3{{{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}}));
  // rotate(30): cos 30° = √3/2, sin 30° = 1/2.
  Mat3 r = rotate2d(30);
  Mat3 want{{{{std::sqrt(3.0) / 2, -0.5, 0}, {0.5, std::sqrt(3.0) / 2, 0}, {0, 0, 1}}}};
  EXPECT_LT(max_abs_diff(r, want), kEps);
}

TEST(Transform2d, RotationAndReflectionAnglesTakeThePortableFunctions) {
  // The playground (WebAssembly, musl's libm) must print the native matrices, so rotate2d takes
  // portable_cos/portable_sin of the angle and reflect_line portable_atan2, not the C library's:
  // glibc rounds cos 53°, sin 46° and atan2(3, 8) otherwise than musl does.
  EXPECT_EQ(rotate2d(53).m[0][0], portable_cos(radians(53)));
  EXPECT_EQ(rotate2d(46).m[1][0], portable_sin(radians(46)));
  const double phi = degrees(portable_atan2(3, 8));
  EXPECT_EQ(reflect_line(1, 2, 9, 5), translate2d(1, 2) * rotate2d(phi) * reflect_x() * rotate2d(-phi) * translate2d(-1, -2));
  // The line's direction (8, 3) is its own mirror image under the linear part.
  const Mat3 m = reflect_line(1, 2, 9, 5);
  EXPECT_NEAR(m.m[0][0] * 8 + m.m[0][1] * 3, 8, 1e-12);
  EXPECT_NEAR(m.m[1][0] * 8 + m.m[1][1] * 3, 3, 1e-12);
}

TEST(Transform2d, RotationIsOrthogonalWithDeterminantOne) {
  for (double a : {0.0, 17.0, 90.0, 135.0, -200.0, 359.0}) {
    Mat3 r = rotate2d(a);
    EXPECT_NEAR(determinant(r), 1.0, kEps) << a;
    EXPECT_LT(max_abs_diff(transpose(r) * r, Mat3::identity()), kEps) << a;
    TransformClass c = classify(r);
    EXPECT_TRUE(c.rigid && c.proper && c.orthogonal) << a;
  }
  // Counterclockwise: +x goes to +y under a quarter turn.
  expect_point(apply_point(rotate2d(90), {1, 0}), {0, 1}, "rotate(90) x axis");
}

TEST(Transform2d, RotationAboutAPointFixesItAndMatchesTheNotesClosedForm) {
  const double th = 37, cx = 2.5, cy = -1.5;
  Mat3 m = rotate2d_about(th, cx, cy);
  expect_point(apply_point(m, {cx, cy}), {cx, cy}, "centre");
  // The notes' product: [[c, −s, xc(1−c) + yc s], [s, c, yc(1−c) − xc s]].
  const double c = std::cos(th * kPi / 180), s = std::sin(th * kPi / 180);
  Mat3 want{{{{c, -s, cx * (1 - c) + cy * s}, {s, c, cy * (1 - c) - cx * s}, {0, 0, 1}}}};
  EXPECT_LT(max_abs_diff(m, want), kEps);
  // Distances to the centre are preserved.
  Vec2 p{7, 3};
  EXPECT_NEAR(length(apply_point(m, p) - Vec2{cx, cy}), length(p - Vec2{cx, cy}), 1e-9);
}

TEST(Transform2d, ReflectionsAreInvolutionsWithDeterminantMinusOne) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Mat3> refl = {reflect_x(), reflect_y()};
  for (int k = 0; k < 50; ++k) refl.push_back(reflect_line(u(rng), u(rng), u(rng), u(rng)));
  for (std::size_t i = 0; i < refl.size(); ++i) {
    EXPECT_LT(max_abs_diff(refl[i] * refl[i], Mat3::identity()), 1e-9) << "reflection " << i;
    EXPECT_NEAR(determinant(refl[i]), -1.0, 1e-9) << "reflection " << i;
  }
  EXPECT_NEAR(determinant(reflect_origin()), 1.0, kEps);  // a half turn, not a mirror
}

TEST(Transform2d, ReflectLineFixesItsLineAndMirrorsAcrossIt) {
  // The line y = x + 1 through (0,1) and (2,3): (a, b) ↦ (b − 1, a + 1).
  Mat3 m = reflect_line(0, 1, 2, 3);
  for (double t : {-3.0, 0.0, 0.5, 4.0}) expect_point(apply_point(m, {t, t + 1}), {t, t + 1}, "on the line");
  expect_point(apply_point(m, {5, 0}), {-1, 6}, "mirror image");
  EXPECT_THROW((void)reflect_line(1, 1, 1, 1), Error);
}

TEST(Transform2d, WindowViewportSendsCornersToCorners) {
  Rect2 w{-2, 1, 6, 5}, v{100, 200, 500, 400};
  Mat3 m = window_viewport(w, v);
  expect_point(apply_point(m, {-2, 1}), {100, 200}, "min corner");
  expect_point(apply_point(m, {6, 5}), {500, 400}, "max corner");
  expect_point(apply_point(m, {-2, 5}), {100, 400}, "mixed corner");
  expect_point(apply_point(m, {2, 3}), {300, 300}, "centre");
  EXPECT_THROW((void)window_viewport({0, 0, 0, 1}, v), Error);
  EXPECT_THROW((void)window_viewport({0, 3, 1, 3}, v), Error);
}

TEST(Transform2d, UniformWindowViewportKeepsTheAspectRatioAndCentres) {
  // Window 8×4 (aspect 2) into a 400×400 viewport: sx = 50, sy = 100, one scale 50.
  Rect2 w{-2, 1, 6, 5}, v{0, 0, 400, 400};
  Mat3 m = window_viewport_uniform(w, v);
  EXPECT_NEAR(m.m[0][0], 50, kEps);
  EXPECT_NEAR(m.m[1][1], 50, kEps);
  expect_point(apply_point(m, {2, 3}), {200, 200}, "window centre to viewport centre");
  // The mapped window is 400 × 200, centred vertically: y from 100 to 300.
  expect_point(apply_point(m, {-2, 1}), {0, 100}, "min corner");
  expect_point(apply_point(m, {6, 5}), {400, 300}, "max corner");
  TransformClass c = classify(m);
  EXPECT_TRUE(c.uniform_scale);
  EXPECT_FALSE(classify(window_viewport(w, v)).uniform_scale);
}

TEST(Transform2d, CompositionEqualsApplyingTheTermsOneByOne) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int k = 0; k < 20; ++k) {
    Mat3 a = translate2d(u(rng), u(rng)), b = rotate2d(u(rng) * 30), c = scale2d(u(rng), u(rng));
    Vec2 p{u(rng), u(rng)};
    Vec2 step = apply_point(a, apply_point(b, apply_point(c, p)));  // C first, then B, then A
    expect_point(apply_point(a * b * c, p), step, "A·B·C");
  }
}

TEST(Transform2d, ClassificationOfShearAndScale) {
  TransformClass sh = classify(shear_x(0.5));
  EXPECT_TRUE(sh.affine);
  EXPECT_FALSE(sh.orthogonal);
  EXPECT_FALSE(sh.rigid);
  TransformClass sc = classify(scale2d(3, 3) * rotate2d(20));
  EXPECT_TRUE(sc.uniform_scale);
  EXPECT_FALSE(sc.rigid);
  TransformClass rf = classify(translate2d(1, 2) * reflect_x());
  EXPECT_TRUE(rf.rigid);
  EXPECT_FALSE(rf.proper);
}

}  // namespace
}  // namespace softgfx
