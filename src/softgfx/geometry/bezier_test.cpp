#include <softgfx/geometry/bezier.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/geometry/detail/curve_test_util.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using testing::expect_near;
using testing::random_points;

TEST(Bezier, BinomialAndBernsteinHandValues) {
  EXPECT_EQ(binomial(5, 2), 10);
  EXPECT_EQ(binomial(10, 5), 252);
  EXPECT_EQ(binomial(52, 5), 2598960);
  EXPECT_EQ(binomial(7, 0), 1);
  EXPECT_EQ(binomial(7, 8), 0);
  // B_{1,3}(1/2) = 3·(1/2)·(1/4) = 3/8; B_{2,4}(1/4) = 6·(1/16)·(9/16) = 54/256.
  EXPECT_DOUBLE_EQ(bernstein(1, 3, 0.5), 0.375);
  EXPECT_DOUBLE_EQ(bernstein(2, 4, 0.25), 54.0 / 256.0);
}

TEST(Bezier, BernsteinBasisIsAPartitionOfUnityAndMatchesTheFormula) {
  for (int n : {0, 1, 2, 3, 7, 20}) {
    for (double u : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      const auto b = bernstein_basis(n, u);
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        EXPECT_GE(b[i], 0) << "n " << n << " u " << u;
        EXPECT_NEAR(b[i], bernstein(i, n, u), 1e-14) << "i " << i << " n " << n << " u " << u;
        sum += b[i];
      }
      EXPECT_NEAR(sum, 1, 1e-14) << "n " << n << " u " << u;
    }
  }
}

TEST(Bezier, HandComputedPoints) {
  // Quadratic (0,0), (1,2), (2,0) at u = 1/2: (1/4)P0 + (1/2)P1 + (1/4)P2 = (1, 1).
  const BezierCurve q({{0, 0, 0}, {1, 2, 0}, {2, 0, 0}});
  EXPECT_EQ(q.evaluate(0.5), Vec3(1, 1, 0));
  // Cubic (0,0), (0,1), (1,1), (1,0) at 1/2: (0·1 + 0·3 + 1·3 + 1·1)/8, (0 + 3 + 3 + 0)/8 = (0.5, 0.75).
  const BezierCurve c({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}});
  expect_near(c.evaluate(0.5), {0.5, 0.75, 0}, 1e-15, "cubic at 1/2");
  // At u = 1/4: weights (27, 27, 9, 1)/64 → x = 10/64, y = 36/64.
  expect_near(c.evaluate(0.25), {10.0 / 64, 36.0 / 64, 0}, 1e-15, "cubic at 1/4");
  expect_near(c.evaluate_bernstein(0.25), {10.0 / 64, 36.0 / 64, 0}, 1e-15, "Bernstein form at 1/4");
}

TEST(Bezier, DeCasteljauAgreesWithTheBernsteinForm) {
  std::mt19937 rng(1);
  for (int n = 1; n <= 12; ++n) {
    const BezierCurve c(random_points(rng, n + 1));
    for (double u = 0; u <= 1; u += 0.0625)
      expect_near(c.evaluate(u), c.evaluate_bernstein(u), 1e-12, "degree " + std::to_string(n) + " u " + std::to_string(u));
  }
}

TEST(Bezier, InterpolatesTheEndPointsAndIsTangentToTheEndLegs) {
  std::mt19937 rng(2);
  for (int n = 1; n <= 9; ++n) {
    const auto p = random_points(rng, n + 1);
    const BezierCurve c(p);
    EXPECT_EQ(c.evaluate(0), p.front()) << "degree " << n;
    EXPECT_EQ(c.evaluate(1), p.back()) << "degree " << n;
    // P'(0) = n(P1 − P0), P'(1) = n(Pn − Pn−1) ...
    expect_near(c.derivative_at(0), (p[1] - p[0]) * n, 1e-12, "start tangent, degree " + std::to_string(n));
    expect_near(c.derivative_at(1), (p[n] - p[n - 1]) * n, 1e-12, "end tangent, degree " + std::to_string(n));
    // ... and a one-sided difference quotient agrees (an independent check of the hodograph).
    const double h = 1e-6;
    expect_near((c.evaluate(h) - c.evaluate(0)) / h, (p[1] - p[0]) * n, 1e-3 * n * n, "difference quotient");
  }
}

TEST(Bezier, LiesInTheConvexHullOfItsControlPoints) {
  // For every direction the curve's support value max_u (P(u)·w) is at most the control points'
  // max_i (P_i·w): that is containment in the convex hull.
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    const auto p = random_points(rng, 2 + trial % 8);
    const BezierCurve c(p);
    for (int k = 0; k < 20; ++k) {
      const Vec3 w = normalize(Vec3{g(rng), g(rng), g(rng)});
      double hull = -1e300;
      for (const Vec3& q : p) hull = std::max(hull, dot(q, w));
      for (double u = 0; u <= 1; u += 1.0 / 64) EXPECT_LE(dot(c.evaluate(u), w), hull + 1e-12) << "trial " << trial;
    }
  }
}

TEST(Bezier, SubdivisionTracesTheSameCurve) {
  std::mt19937 rng(4);
  for (double split : {0.5, 0.3, 0.9}) {
    const BezierCurve c(random_points(rng, 6));
    const auto [l, r] = c.subdivide(split);
    EXPECT_EQ(l.degree(), 5);
    EXPECT_EQ(r.degree(), 5);
    for (double s = 0; s <= 1; s += 0.125) {
      expect_near(l.evaluate(s), c.evaluate(split * s), 1e-12, "left half at " + std::to_string(s));
      expect_near(r.evaluate(s), c.evaluate(split + (1 - split) * s), 1e-12, "right half at " + std::to_string(s));
    }
    EXPECT_EQ(l.control_points().back(), r.control_points().front());
  }
}

TEST(Bezier, DegreeElevationKeepsTheCurve) {
  std::mt19937 rng(5);
  const BezierCurve c(random_points(rng, 4));
  const BezierCurve e = c.elevated().elevated();
  EXPECT_EQ(e.degree(), 5);
  for (double u = 0; u <= 1; u += 0.1) expect_near(e.evaluate(u), c.evaluate(u), 1e-12, "u " + std::to_string(u));
  // Elevating a line (0,0)-(3,0) gives evenly spaced control points (0,0), (1,0), (2,0), (3,0).
  const BezierCurve line = BezierCurve({{0, 0, 0}, {3, 0, 0}}).elevated().elevated();
  EXPECT_EQ(line.control_points()[1], Vec3(1, 0, 0));
  EXPECT_EQ(line.control_points()[2], Vec3(2, 0, 0));
}

TEST(Bezier, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(6);
  const BezierCurve c(random_points(rng, 5));
  const double h = 1e-5;
  for (double u = 0.1; u < 0.95; u += 0.1) {
    expect_near(c.derivative_at(u), (c.evaluate(u + h) - c.evaluate(u - h)) / (2 * h), 1e-5, "first at " + std::to_string(u));
    expect_near(c.derivative_at(u, 2), (c.derivative_at(u + h) - c.derivative_at(u - h)) / (2 * h), 1e-4,
                "second at " + std::to_string(u));
  }
  EXPECT_EQ(c.derivative_at(0.3, 5), Vec3(0, 0, 0));  // beyond the degree
}

TEST(Bezier, ControlIsGlobal) {
  std::mt19937 rng(7);
  auto p = random_points(rng, 6);
  const BezierCurve a(p);
  p[2] += Vec3{0.5, -0.25, 0.125};
  const BezierCurve b(p);
  for (double u = 0.05; u < 1; u += 0.05) EXPECT_GT(length(a.evaluate(u) - b.evaluate(u)), 1e-6) << "u " << u;
}

TEST(Bezier, PlanarCurvesStayInTheirPlane) {
  std::mt19937 rng(8);
  const BezierCurve c(random_points(rng, 7, 5, true));
  for (const Vec3& q : c.sample(33)) EXPECT_EQ(q.z, 0);
  EXPECT_EQ(c.sample(1).size(), 1u);
  EXPECT_EQ(c.sample(5)[4], c.control_points().back());
}

TEST(Bezier, BadInputIsAnError) {
  EXPECT_THROW(BezierCurve({}), Error);
  EXPECT_THROW(BezierCurve({{0, 0, 0}, {NAN, 0, 0}}), Error);
  EXPECT_THROW((void)BezierCurve({{0, 0, 0}}).sample(0), Error);
}

}  // namespace
}  // namespace softgfx
