// The construction traces of de Casteljau and de Boor against values worked by hand and against
// each other (a clamped B-spline with n = K + 1 is the Bezier curve, and every α is then t).
#include <softgfx/geometry/curve_trace.h>

#include <random>

#include <gtest/gtest.h>

#include <softgfx/geometry/bezier.h>
#include <softgfx/geometry/bspline.h>
#include <softgfx/geometry/detail/curve_test_util.h>

namespace softgfx {
namespace {

using testing::expect_near;
using testing::random_points;

TEST(DeCasteljauLevels, QuadraticAtOneHalfIsMidpoints) {
  // P0 (0,0), P1 (2,4), P2 (4,0): level 1 the midpoints of the legs (1,2), (3,2); level 2 their
  // midpoint (2,2).
  const BezierCurve c({{0, 0, 0}, {2, 4, 0}, {4, 0, 0}});
  const auto levels = c.de_casteljau_levels(0.5);
  ASSERT_EQ(levels.size(), 3u);
  ASSERT_EQ(levels[1].size(), 2u);
  ASSERT_EQ(levels[2].size(), 1u);
  EXPECT_EQ(levels[0][1], Vec3(2, 4, 0));
  EXPECT_EQ(levels[1][0], Vec3(1, 2, 0));
  EXPECT_EQ(levels[1][1], Vec3(3, 2, 0));
  EXPECT_EQ(levels[2][0], Vec3(2, 2, 0));
}

TEST(DeCasteljauLevels, LastLevelIsTheCurvesPointAndEachLevelInterpolates) {
  std::mt19937 rng(11);
  const BezierCurve c(random_points(rng, 6));
  for (double u : {0.0, 0.3, 0.75, 1.0}) {
    const auto levels = c.de_casteljau_levels(u);
    ASSERT_EQ(levels.size(), 6u);
    EXPECT_EQ(levels.back()[0], c.evaluate(u)) << "u " << u;
    for (std::size_t r = 1; r < levels.size(); ++r)
      for (std::size_t i = 0; i < levels[r].size(); ++i)
        expect_near(levels[r][i], levels[r - 1][i] * (1 - u) + levels[r - 1][i + 1] * u, 1e-12,
                    "P_" + std::to_string(i) + "^" + std::to_string(r));
  }
}

TEST(DeBoorTrace, UniformCubicAlphasByHand) {
  // Knots 0..7, K = 3, t = 3.5 lies in span s = 3.  Level 1: i = 1, 2, 3 with
  // α = (t − t_i)/(t_{i+3} − t_i) = 2.5/3, 1.5/3, 0.5/3; level 2: i = 2, 3, α = (t − t_i)/(t_{i+2} − t_i)
  // = 1.5/2, 0.5/2; level 3: i = 3, α = (3.5 − 3)/(4 − 3) = 0.5.
  const BSplineCurve c({{0, 0, 0}, {6, 0, 0}, {6, 6, 0}, {0, 6, 0}}, 3, {0, 1, 2, 3, 4, 5, 6, 7});
  const DeBoorTrace tr = c.de_boor_trace(3.5);
  EXPECT_EQ(tr.span, 3u);
  EXPECT_EQ(tr.t, 3.5);
  ASSERT_EQ(tr.points.size(), 4u + 3 + 2 + 1);
  const double want[][3] = {{1, 1, 2.5 / 3}, {1, 2, 1.5 / 3}, {1, 3, 0.5 / 3}, {2, 2, 0.75}, {2, 3, 0.25}, {3, 3, 0.5}};
  for (std::size_t k = 0; k < 6; ++k) {
    const DeBoorPoint& p = tr.points[4 + k];
    EXPECT_EQ(p.r, static_cast<int>(want[k][0])) << "row " << k;
    EXPECT_EQ(p.i, static_cast<std::size_t>(want[k][1])) << "row " << k;
    EXPECT_NEAR(p.alpha, want[k][2], 1e-15) << "row " << k;
  }
  // Level 0 is P_0..P_3; level 1's d_1 = (1 − 5/6) P_0 + 5/6 P_1 = (5, 0).
  EXPECT_EQ(tr.points[0].point, Vec3(0, 0, 0));
  expect_near(tr.points[4].point, {5, 0, 0}, 1e-14, "d_1^1");
  EXPECT_EQ(tr.points.back().point, c.evaluate(3.5));
}

TEST(DeBoorTrace, ClampedBezierEquivalentIsDeCasteljau) {
  // n = K + 1 with clamped knots: every α = t and d_i^r = P_{i−r}^r of de Casteljau.
  std::mt19937 rng(12);
  const auto p = random_points(rng, 5);
  const BSplineCurve bs(p, 4);
  const BezierCurve bz(p);
  for (double t : {0.0, 0.2, 0.5, 0.9}) {
    const DeBoorTrace tr = bs.de_boor_trace(t);
    const auto levels = bz.de_casteljau_levels(t);
    EXPECT_EQ(tr.span, 4u);
    for (const DeBoorPoint& d : tr.points) {
      const std::string what = "t " + std::to_string(t) + " d_" + std::to_string(d.i) + "^" + std::to_string(d.r);
      if (d.r > 0) {
        EXPECT_NEAR(d.alpha, t, 1e-15) << what;
        EXPECT_EQ(d.t_lo, 0.0) << what;
        EXPECT_EQ(d.t_hi, 1.0) << what;
      }
      expect_near(d.point, levels[static_cast<std::size_t>(d.r)][d.i - static_cast<std::size_t>(d.r)], 1e-12, what);
    }
  }
}

TEST(CurveTraceTables, ColumnsRowsAndResults) {
  const BezierCurve c({{0, 0, 0}, {2, 4, 0}, {4, 0, 0}});
  const TraceTable t = de_casteljau_table(c.de_casteljau_levels(0.5), 0.5, false);
  ASSERT_EQ(t.rows.size(), 6u);  // 3 + 2 + 1
  EXPECT_FALSE(t.find_column("z").has_value());
  EXPECT_EQ(as_integer(t.at(4, "r")), 1);
  EXPECT_EQ(as_integer(t.at(4, "i")), 1);
  EXPECT_EQ(as_real(t.at(4, "x")), 3);
  EXPECT_EQ(as_real(t.at(5, "y")), 2);
  EXPECT_EQ(as_real(*t.result("t")), 0.5);
  EXPECT_TRUE(de_casteljau_table(c.de_casteljau_levels(0.5), 0.5, true).find_column("z").has_value());

  const BSplineCurve b({{0, 0, 1}, {6, 0, 1}, {6, 6, 1}, {0, 6, 1}}, 3, {0, 1, 2, 3, 4, 5, 6, 7});
  const TraceTable d = de_boor_table(b.de_boor_trace(3.5), 3, true);
  ASSERT_EQ(d.rows.size(), 10u);
  EXPECT_TRUE(is_none(d.at(0, "alpha")));  // level 0: the control points
  EXPECT_NEAR(as_real(d.at(9, "alpha")), 0.5, 1e-15);
  EXPECT_EQ(as_real(d.at(9, "t_i")), 3);
  EXPECT_EQ(as_real(d.at(9, "t_i+K+1-r")), 4);
  EXPECT_EQ(as_real(d.at(9, "z")), 1);
  EXPECT_EQ(as_integer(*d.result("span")), 3);
}

}  // namespace
}  // namespace softgfx
