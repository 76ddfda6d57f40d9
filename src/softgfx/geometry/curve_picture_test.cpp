// The curve pictures: what each shows can be found in its pixels (the colours are the legend of
// docs/curves.md), and the isometric view is the documented one.
#include <softgfx/geometry/curve_picture.h>

#include <cmath>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

int count(const Canvas& c, Rgba8 color) {
  int n = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) n += c.at(x, y) == color;
  return n;
}

constexpr Rgba8 kBlack = rgba8(0, 0, 0), kRed = rgba8(220, 30, 30), kBlue = rgba8(30, 70, 200),
                kGreen = rgba8(0, 160, 0), kTeal = rgba8(0, 150, 150), kOrange = rgba8(230, 140, 0);

TEST(CurvePicture, IsometricViewWithZUp) {
  // The unit axes: z straight up, x down to the left, y down to the right, all of length √(2/3).
  const Vec2 x = picture_point({1, 0, 0}, false), y = picture_point({0, 1, 0}, false), z = picture_point({0, 0, 1}, false);
  EXPECT_NEAR(z.x, 0, 1e-15);
  EXPECT_NEAR(z.y, 2 / std::sqrt(6.0), 1e-15);
  EXPECT_LT(x.x, 0);
  EXPECT_LT(x.y, 0);
  EXPECT_GT(y.x, 0);
  EXPECT_LT(y.y, 0);
  for (Vec2 a : {x, y, z}) EXPECT_NEAR(std::hypot(a.x, a.y), std::sqrt(2.0 / 3), 1e-15);
  EXPECT_EQ(picture_point({3, -2, 7}, true), Vec2(3, -2));
}

TEST(CurvePicture, BezierShowsTheConstructionOnlyAtAParameter) {
  const BezierCurve c({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}});
  const Canvas plain = bezier_picture(c, std::nullopt);
  EXPECT_GT(count(plain, kBlue), 400);  // the curve
  EXPECT_GT(count(plain, kRed), 4 * 20);  // four dots
  EXPECT_EQ(count(plain, kBlack), 0);
  EXPECT_EQ(count(plain, kGreen), 0);
  const Canvas at = bezier_picture(c, 0.5);
  EXPECT_GT(count(at, kBlack), 40);  // the point P(1/2)
  EXPECT_GT(count(at, kGreen), 40);  // level 1
  EXPECT_GT(count(at, kOrange), 20);  // level 2
  EXPECT_EQ(plain.width(), at.width());  // the construction lies in the control polygon's hull
  // P(1/2) = (0.5, 0.75) is drawn at the centre column, 3/4 of the way up the curve's box
  // (the box is the unit square with a 24-pixel margin; the canvas is y up).
  const double s = (512 - 48) / 1.0;
  EXPECT_EQ(at.at(static_cast<int>(24 + 0.5 * s), static_cast<int>(24 + 0.75 * s)), kBlack);
}

TEST(CurvePicture, BSplineMarksItsKnotsOnTheCurve) {
  const BSplineCurve c({{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}, {6, 1, 0}}, 3);  // one interior knot
  const Canvas p = bspline_picture(c, std::nullopt);
  EXPECT_GT(count(p, kTeal), 10);
  const Canvas at = bspline_picture(c, 0.25);
  EXPECT_GT(count(at, kBlack), 40);
  EXPECT_GT(count(at, kGreen), 20);
}

TEST(CurvePicture, BSplineBreaksAreNotBridged) {
  // Quadratic with the interior knot 1 of multiplicity 3: two pieces, P0 P1 P2 and P3 P4 P5, and no
  // curve between P2 = (3, 2) and P3 = (4, 0).  Around the middle of that leg only the grey
  // control polygon is drawn; the same leg bridged by a joined polyline would be blue.
  const std::vector<Vec3> p{{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}, {6, 1, 0}, {7, 3, 0}};
  const Canvas c = bspline_picture(BSplineCurve(p, 2, {0, 0, 0, 1, 1, 1, 2, 2, 2}), std::nullopt);
  const double s = (512 - 48) / 7.0;  // the box is [0, 7] × [0, 3]
  const int cx = static_cast<int>(std::lround(24 + 3.5 * s)), cy = static_cast<int>(std::lround(24 + 1 * s));
  int grey = 0;
  for (int y = cy - 4; y <= cy + 4; ++y)
    for (int x = cx - 4; x <= cx + 4; ++x) {
      EXPECT_NE(c.at(x, y), kBlue) << x << "," << y;
      grey += c.at(x, y) == rgba8(160, 160, 160);
    }
  EXPECT_GT(grey, 0) << "the control polygon's leg passes there";
}

TEST(CurvePicture, HermiteLagrangeAndPatchDraw) {
  const HermiteCurve h = make_hermite({0, 0, 0}, {1, 0, 0}, {0, 3, 0}, {0, -3, 0});
  const Canvas hc = hermite_picture(h, 0.5);
  EXPECT_GT(count(hc, kOrange), 40);  // the handles
  EXPECT_GT(count(hc, kBlack), 40);
  const LagrangePolynomial l({{0, 1}, {1, 3}, {2, 7}});
  const Canvas lc = lagrange_picture(l, 3.0);  // x = 3 widens the range: y(3) = 13
  EXPECT_GT(count(lc, kRed), 3 * 20);
  EXPECT_GT(count(lc, kBlack), 40);
  const BezierPatch patch(1, 1, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 1}});
  const Canvas pc = bezier_patch_picture(patch, std::make_pair(0.5, 0.5));
  EXPECT_GT(count(pc, kBlue), 1000);  // 18 iso-parameter lines
  EXPECT_GT(count(pc, kRed), 4 * 20);
  EXPECT_GT(count(pc, kBlack), 40);
}

}  // namespace
}  // namespace softgfx
