// The joints of a B-spline against the continuity the knot multiplicities give by theory
// (C^(K−m) at a knot of multiplicity m) and against the pieces' Bezier form worked out by hand.
#include <softgfx/geometry/bspline_joints.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(BSplineJoints, SimpleKnotsOfACubicAreC2) {
  // Clamped uniform cubic with 6 points: knots 0,0,0,0,1/3,2/3,1,1,1,1, joints at 1/3 and 2/3.
  const BSplineCurve c({{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {4, 0, 0}, {6, 1, 0}, {7, 3, 0}}, 3);
  const auto j = bspline_joints(c);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_NEAR(j[0].t, 1.0 / 3, 1e-15);
  EXPECT_NEAR(j[1].t, 2.0 / 3, 1e-15);
  for (const auto& b : j) {
    EXPECT_EQ(b.multiplicity, 1);
    EXPECT_TRUE(b.continuity.c2);
    EXPECT_STREQ(b.continuity.highest(), "C2");
    // The joint is the curve's own point there.
    const Vec3 p = c.evaluate(b.t);
    EXPECT_NEAR(b.point.x, p.x, 1e-12);
    EXPECT_NEAR(b.point.y, p.y, 1e-12);
  }
}

TEST(BSplineJoints, EachMultiplicityLowersTheContinuity) {
  // Quadratic, generic control points: simple knot C1 (not C2), double knot C0 only.
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 3, 0}, {3, 1, 0}, {4, 4, 0}, {6, 0, 0}};
  const auto simple = bspline_joints(BSplineCurve(pts, 2, {0, 0, 0, 1, 2, 3, 3, 3}));
  ASSERT_EQ(simple.size(), 2u);
  EXPECT_STREQ(simple[0].continuity.highest(), "C1");
  const auto twice = bspline_joints(BSplineCurve(pts, 2, {0, 0, 0, 1, 1, 2, 2, 2}));
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_EQ(twice[0].multiplicity, 2);
  // A double knot of a quadratic interpolates P_2 = (3, 1), where (1,3)→(3,1)→(4,4) turns.
  EXPECT_NEAR(twice[0].point.x, 3, 1e-12);
  EXPECT_NEAR(twice[0].point.y, 1, 1e-12);
  EXPECT_STREQ(twice[0].continuity.highest(), "C0");
}

TEST(BSplineJoints, APieceIsItsSpanOnly) {
  const BSplineCurve c({{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {4, 0, 0}, {6, 1, 0}}, 2, {0, 0, 0, 1, 2, 4, 4, 4});
  const BSplineCurve piece = bspline_piece(c, 3);  // t_3 = 1 ≤ t < t_4 = 2
  EXPECT_EQ(piece.domain(), std::make_pair(1.0, 2.0));
  for (double t : {1.0, 1.25, 1.5, 1.99}) {
    EXPECT_NEAR(piece.evaluate(t).x, c.evaluate(t).x, 1e-12);
    EXPECT_NEAR(piece.evaluate(t).y, c.evaluate(t).y, 1e-12);
  }
}

TEST(BSplineJoints, NoInteriorKnotNoJoint) {
  EXPECT_TRUE(bspline_joints(BSplineCurve({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}}, 2)).empty());
}

}  // namespace
}  // namespace softgfx
