#include <softgfx/math/projection.h>

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <softgfx/math/angle.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

Vec2 project(const Mat4& m, Vec3 p) {
  const Vec3 q = apply_point(m, p);
  return {q.x, q.y};
}

Vec3 random_point(std::mt19937& rng, double r = 3) {
  std::uniform_real_distribution<double> u(-r, r);
  return {u(rng), u(rng), u(rng)};
}

double angle_deg(Vec2 a, Vec2 b) { return degrees(std::acos(dot(a, b) / (length(a) * length(b)))); }

TEST(Projection, PerspectiveHandValues) {
  // x' = x·d/(z + d): (1, 2, 3) with d = 2 goes to (2/5, 4/5, 0).
  const Vec3 q = apply_point(perspective(2), {1, 2, 3});
  EXPECT_NEAR(q.x, 0.4, 1e-15);
  EXPECT_NEAR(q.y, 0.8, 1e-15);
  EXPECT_NEAR(q.z, 0.0, 1e-15);
  // The line from C = (1, 1, −4) through P = (3, 5, 4) meets z = 0 halfway: (2, 3).
  const Vec3 c = apply_point(perspective_center({1, 1, -4}), {3, 5, 4});
  EXPECT_NEAR(c.x, 2, 1e-15);
  EXPECT_NEAR(c.y, 3, 1e-15);
  // view_plane(2): x' = x·d/z, z' = d.
  const Vec3 v = apply_point(view_plane(2), {2, 4, 8});
  EXPECT_NEAR(v.x, 0.5, 1e-15);
  EXPECT_NEAR(v.y, 1.0, 1e-15);
  EXPECT_NEAR(v.z, 2.0, 1e-15);
}

TEST(Projection, PerspectiveCenterOnTheAxisIsTheStandardPerspective) {
  std::mt19937 rng(7);
  for (int k = 0; k < 100; ++k) {
    const Vec3 p = random_point(rng);
    const Vec2 a = project(perspective(5), p), b = project(perspective_center({0, 0, -5}), p);
    EXPECT_NEAR(a.x, b.x, 1e-12) << "sample " << k;
    EXPECT_NEAR(a.y, b.y, 1e-12) << "sample " << k;
  }
}

TEST(Projection, ParallelHandValuesAndViews) {
  // Along (1, 2, −2) from (1, 1, 4): t = −z/c = 2 reaches z = 0 at (3, 5).
  const Vec3 q = apply_point(parallel({1, 2, -2}), {1, 1, 4});
  EXPECT_NEAR(q.x, 3, 1e-15);
  EXPECT_NEAR(q.y, 5, 1e-15);
  EXPECT_NEAR(q.z, 0, 1e-15);
  const Vec3 p{1, 2, 3};
  EXPECT_EQ(project(orthographic_front(), p), Vec2(1, 2));
  EXPECT_EQ(project(orthographic_top(), p), Vec2(1, -3));
  EXPECT_EQ(project(orthographic_side(), p), Vec2(-3, 2));
}

TEST(Projection, ParallelLinesStayParallelUnderParallelProjections) {
  std::mt19937 rng(11);
  const Mat4 projections[] = {parallel({0.3, -0.7, 1.1}), cavalier(30), cabinet(63.4), isometric(),
                              dimetric(0.5),             trimetric(1, 0.8, 0.6), oblique(-20, 0.7),
                              orthographic_front(),      orthographic_top(),     orthographic_side()};
  int which = 0;
  for (const Mat4& m : projections) {
    for (int k = 0; k < 50; ++k) {
      const Vec3 dir = random_point(rng), a = random_point(rng), b = random_point(rng);
      const Vec2 da = project(m, a + dir) - project(m, a), db = project(m, b + dir) - project(m, b);
      // Same direction and the same length: parallel projection is affine.
      EXPECT_NEAR(da.x, db.x, 1e-12) << "projection " << which << " sample " << k;
      EXPECT_NEAR(da.y, db.y, 1e-12) << "projection " << which << " sample " << k;
    }
    ++which;
  }
}

TEST(Projection, PerspectiveLinesMeetAtTheVanishingPoint) {
  std::mt19937 rng(5);
  // A generic view (3-point perspective): look_at from an oblique eye, then the view-plane form.
  const Mat4 m = view_plane(1.5) * look_at({6, 4, 7}, {0, 0.5, 0}, 10);
  for (int k = 0; k < 100; ++k) {
    const Vec3 dir = random_point(rng), p = random_point(rng);
    const auto vp = vanishing_point(m, dir);
    ASSERT_TRUE(vp.has_value()) << "sample " << k;
    // The image of P + t·D tends to the vanishing point ...
    const Vec2 far = project(m, p + dir * 1e10);
    EXPECT_NEAR(far.x, vp->x, 1e-5 * (1 + std::fabs(vp->x))) << "sample " << k;
    EXPECT_NEAR(far.y, vp->y, 1e-5 * (1 + std::fabs(vp->y))) << "sample " << k;
    // ... and every image of the line passes through it (collinear with two of its points),
    // so two parallel lines meet there.
    const Vec2 a = project(m, p), b = project(m, p + dir * 0.5);
    const double cr = cross(b - a, *vp - a) / (length(b - a) * length(*vp - a) + 1e-300);
    EXPECT_NEAR(cr, 0, 1e-9) << "sample " << k;
  }
}

TEST(Projection, VanishingPointsOfTheStandardPerspective) {
  // perspective(d): the z axis (0, 0, 1, 0) → (0, 0, 0, 1/d): the vanishing point is the foot of
  // the centre (0, 0); x and y are parallel to the plane.  Direction (1, 0, 1) → (d, 0).
  const Mat4 m = perspective(4);
  const auto p = principal_vanishing_points(m);
  EXPECT_EQ(p.count(), 1);
  EXPECT_FALSE(p.axis[0]);
  EXPECT_FALSE(p.axis[1]);
  ASSERT_TRUE(p.axis[2]);
  EXPECT_NEAR(p.axis[2]->x, 0, 1e-15);
  EXPECT_NEAR(p.axis[2]->y, 0, 1e-15);
  const auto v = vanishing_point(m, {1, 0, 1});
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->x, 4, 1e-15);
  EXPECT_NEAR(v->y, 0, 1e-15);
  // Parallel projections have none.
  EXPECT_EQ(principal_vanishing_points(cavalier(45)).count(), 0);
  EXPECT_EQ(principal_vanishing_points(isometric()).count(), 0);
}

TEST(Projection, OneTwoAndThreePointPerspective) {
  // From the origin toward (1, 0, 1): x_v = (−1, 0, 1)/√2, y_v = (0, 1, 0), z_v = (1, 0, 1)/√2, so
  // e_x has view coordinates (−1/√2, 0, 1/√2) → (−d, 0), e_z → (d, 0), and e_y none: 2-point.
  const double d = 2;
  const auto two = principal_vanishing_points(view_plane(d) * look_at({0, 0, 0}, {1, 0, 1}));
  EXPECT_EQ(two.count(), 2);
  ASSERT_TRUE(two.axis[0] && two.axis[2]);
  EXPECT_FALSE(two.axis[1]);
  EXPECT_NEAR(two.axis[0]->x, -d, 1e-12);
  EXPECT_NEAR(two.axis[0]->y, 0, 1e-12);
  EXPECT_NEAR(two.axis[2]->x, d, 1e-12);
  EXPECT_NEAR(two.axis[2]->y, 0, 1e-12);
  EXPECT_EQ(principal_vanishing_points(view_plane(d) * look_at({0, 0, 5}, {0, 0, 0})).count(), 1);
  EXPECT_EQ(principal_vanishing_points(view_plane(d) * look_at({4, 3, 5}, {0, 0, 0})).count(), 3);
  // A twist turns the picture but does not change the count.
  EXPECT_EQ(principal_vanishing_points(view_plane(d) * look_at({0, 0, 5}, {0, 0, 0}, 30)).count(), 1);
}

TEST(Projection, IsometricAxesAreEqualAnd120DegreesApart) {
  const Mat4 m = isometric();
  const Vec2 ex = project(m, {1, 0, 0}), ey = project(m, {0, 1, 0}), ez = project(m, {0, 0, 1});
  for (Vec2 e : {ex, ey, ez}) EXPECT_NEAR(length(e), std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(angle_deg(ex, ey), 120, 1e-9);
  EXPECT_NEAR(angle_deg(ey, ez), 120, 1e-9);
  EXPECT_NEAR(angle_deg(ez, ex), 120, 1e-9);
  // The contract's formula: x' = (x − z)/√2, y' = (−x + 2y − z)/√6 at (1, 2, 3).
  const Vec2 q = project(m, {1, 2, 3});
  EXPECT_NEAR(q.x, -2 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(q.y, 0.0, 1e-15);
  EXPECT_EQ(classify_axonometric(m), AxonometricKind::Isometric);
}

TEST(Projection, OrthographicViewFromOneOneOneIsTheIsometric) {
  EXPECT_LT(max_abs_diff(orthographic_view({1, 1, 1}), isometric()), 1e-15);
  EXPECT_LT(max_abs_diff(orthographic_view({2, 2, 2}), isometric()), 1e-15);
  EXPECT_LT(max_abs_diff(axonometric(1, 1, 1), isometric()), 1e-15);
  // The principal views come out as the contract's orthographic_* matrices.
  EXPECT_LT(max_abs_diff(orthographic_view({0, 0, 1}), orthographic_front()), 1e-15);
  EXPECT_LT(max_abs_diff(orthographic_view({1, 0, 0}), orthographic_side()), 1e-15);
  EXPECT_LT(max_abs_diff(orthographic_view({0, 1, 0}), orthographic_top()), 1e-15);
}

TEST(Projection, DimetricFromTheForeshorteningRatios) {
  // 1 : 1 : 1/2 scaled so that Σ f² = 2: s² = 2/2.25, f = (√(8/9), √(8/9), √(2/9)); the view
  // direction n_i = √(1 − f_i²) = (1/3, 1/3, √7/3).
  const Mat4 m = dimetric(0.5);
  const Vec3 f = axis_foreshortening(m);
  EXPECT_NEAR(f.x, std::sqrt(8.0 / 9.0), 1e-14);
  EXPECT_NEAR(f.y, std::sqrt(8.0 / 9.0), 1e-14);
  EXPECT_NEAR(f.z, std::sqrt(2.0 / 9.0), 1e-14);
  EXPECT_EQ(classify_axonometric(m), AxonometricKind::Dimetric);
  // Orthographic: the projected direction n = (1, 1, √7)/3 vanishes.
  const Vec2 n = project(m, Vec3{1, 1, std::sqrt(7.0)} / 3.0) - project(m, {0, 0, 0});
  EXPECT_NEAR(length(n), 0, 1e-14);
}

TEST(Projection, AxisForeshorteningScalesWhereSquaresWouldOverflowOrUnderflow) {
  // The projected x axis (3k, 4k) has length 5k at every scale: k = 1e200 would overflow the
  // squares' sum and k = 1e-200 would underflow it to 0 without the scaling by the larger entry.
  for (const double k : {1.0, 1e200, 1e-200}) {
    Mat4 m = Mat4::identity();
    m.m[0][0] = 3 * k;
    m.m[1][0] = 4 * k;
    EXPECT_NEAR(axis_foreshortening(m).x / (5 * k), 1, 1e-15) << "k = " << k;
  }
  Mat4 m = Mat4::identity();
  m.m[0][1] = std::numeric_limits<double>::infinity();
  m.m[1][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(axis_foreshortening(m).y, std::numeric_limits<double>::infinity());  // as C's hypot
}

TEST(Projection, TrimetricKeepsTheRatiosAndIsOrthographic) {
  const Mat4 m = trimetric(1, 0.8, 0.6);
  const Vec3 f = axis_foreshortening(m);
  EXPECT_NEAR(f.y / f.x, 0.8, 1e-12);
  EXPECT_NEAR(f.z / f.x, 0.6, 1e-12);
  EXPECT_NEAR(dot(f, f), 2, 1e-12);
  EXPECT_EQ(classify_axonometric(m), AxonometricKind::Trimetric);
  // The picture axes (the first two rows) are orthonormal: an orthographic projection.
  const Vec3 r{m.m[0][0], m.m[0][1], m.m[0][2]}, u{m.m[1][0], m.m[1][1], m.m[1][2]};
  EXPECT_NEAR(dot(r, r), 1, 1e-14);
  EXPECT_NEAR(dot(u, u), 1, 1e-14);
  EXPECT_NEAR(dot(r, u), 0, 1e-14);
  EXPECT_EQ(classify_axonometric(orthographic_front()), AxonometricKind::NotAxonometric);
}

TEST(Projection, UnrealisableForeshorteningIsAnError) {
  EXPECT_THROW((void)axonometric(1, 0.1, 0.1), Error);
  EXPECT_THROW((void)axonometric(0, 0, 0), Error);
  EXPECT_THROW((void)axonometric(-1, 1, 1), Error);
  EXPECT_THROW((void)dimetric(2), Error);
  EXPECT_THROW((void)oblique(45, 0), Error);
}

TEST(Projection, CavalierKeepsRecedingLengthsCabinetHalvesThem) {
  for (double alpha : {30.0, 45.0, 60.0, 135.0}) {
    const Vec2 cz = project(cavalier(alpha), {0, 0, 1}), kz = project(cabinet(alpha), {0, 0, 1});
    EXPECT_NEAR(length(cz), 1, 1e-15) << "alpha " << alpha;
    EXPECT_NEAR(length(kz), 0.5, 1e-15) << "alpha " << alpha;
    // Drawn at angle α to the picture's x axis.
    EXPECT_NEAR(cz.x, std::cos(radians(alpha)), 1e-15) << "alpha " << alpha;
    EXPECT_NEAR(cz.y, std::sin(radians(alpha)), 1e-15) << "alpha " << alpha;
    // Lines in the picture plane keep their true length.
    EXPECT_EQ(project(cavalier(alpha), {1, 0, 0}), Vec2(1, 0));
    EXPECT_EQ(project(cabinet(alpha), {0, 1, 0}), Vec2(0, 1));
    const Vec2 oz = project(oblique(alpha, 0.75), {0, 0, 1});
    EXPECT_NEAR(length(oz), 0.75, 1e-15) << "alpha " << alpha;
  }
  EXPECT_LT(max_abs_diff(oblique(45, 1), cavalier(45)), 1e-15);
  EXPECT_LT(max_abs_diff(oblique(45, 0.5), cabinet(45)), 1e-15);
  // Cavalier projectors meet the plane at 45°: direction (cos α, sin α, −1) has |z| = |xy|.
  const Vec3 q = apply_point(cavalier(45), {0, 0, 2});
  EXPECT_NEAR(std::hypot(q.x, q.y), 2, 1e-15);
}

TEST(Projection, AxonometricKindNameTableRoundTrips) {
  testing::expect_name_table_round_trips(
      kAxonometricKindNames,
      {AxonometricKind::NotAxonometric, AxonometricKind::Isometric, AxonometricKind::Dimetric, AxonometricKind::Trimetric},
      [](const std::string& t) { return *find_enum(kAxonometricKindNames, t); },
      [](AxonometricKind k) { return to_string(k); });
  EXPECT_STREQ(to_string(AxonometricKind::NotAxonometric), "not axonometric");
}
}  // namespace
}  // namespace softgfx
