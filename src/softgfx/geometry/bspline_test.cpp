#include <softgfx/geometry/bspline.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/geometry/bezier.h>
#include <softgfx/geometry/detail/curve_test_util.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using testing::expect_near;
using testing::random_points;

std::vector<double> random_knots(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<double> t;
  for (int i = 0; i < count; ++i) t.push_back(std::round(u(rng) * 4) / 4);  // repeats happen
  std::sort(t.begin(), t.end());
  return t;
}

TEST(BSpline, ClampedUniformKnotsHandValues) {
  const auto t = clamped_uniform_knots(5, 2);
  const std::vector<double> want{0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1};
  ASSERT_EQ(t.size(), want.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_DOUBLE_EQ(t[i], want[i]) << "knot " << i;
  const auto u = uniform_knots(4, 3);  // 8 knots i/7
  EXPECT_DOUBLE_EQ(u[3], 3.0 / 7);
}

TEST(BSpline, ClampedCurveStartsAndEndsAtTheEndControlPoints) {
  std::mt19937 rng(1);
  for (int k = 1; k <= 5; ++k) {
    const auto p = random_points(rng, k + 4);
    const BSplineCurve c(p, k);
    expect_near(c.evaluate_normalized(0), p.front(), 1e-12, "start, degree " + std::to_string(k));
    expect_near(c.evaluate_normalized(1), p.back(), 1e-12, "end, degree " + std::to_string(k));
    // Tangent to the end leg: P'(t_K) = K/(t_{K+1} − t_1)·(P1 − P0).
    const auto& t = c.knots();
    const Vec3 d0 = c.derivative().evaluate(c.domain().first);
    expect_near(d0, (p[1] - p[0]) * (k / (t[k + 1] - t[1])), 1e-9, "start tangent, degree " + std::to_string(k));
  }
}

TEST(BSpline, UniformCubicAtAKnotIsTheOneFourOneAverage) {
  // Uniform knots: at t_3 the only non-zero cubic basis functions are N_0, N_1, N_2 with values
  // 1/6, 4/6, 1/6.
  const std::vector<Vec3> p{{0, 0, 0}, {6, 0, 0}, {6, 6, 0}, {0, 6, 6}};
  const BSplineCurve c(p, 3, uniform_knots(4, 3));
  expect_near(c.evaluate_normalized(0), (p[0] + p[1] * 4.0 + p[2]) / 6.0, 1e-12, "at t_3");
  expect_near(c.evaluate_normalized(1), (p[1] + p[2] * 4.0 + p[3]) / 6.0, 1e-12, "at t_4");
}

TEST(BSpline, BasisIsAPartitionOfUnity) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 40; ++trial) {
    const int k = trial % 5, n = k + 1 + trial % 6;
    std::vector<double> knots;
    if (trial % 3 == 0) knots = clamped_uniform_knots(n, k);
    else if (trial % 3 == 1) knots = uniform_knots(n, k);
    else {
      do knots = random_knots(rng, n + k + 1);
      while (!(knots[k] < knots[n]));
    }
    const BSplineCurve c(random_points(rng, n), k, knots);
    const auto [a, b] = c.domain();
    for (int s = 0; s <= 40; ++s) {
      const double t = a + (b - a) * s / 40.0;
      double sum = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const double v = c.basis(i, t);
        EXPECT_GE(v, -1e-15) << "trial " << trial << " i " << i << " t " << t;
        sum += v;
      }
      EXPECT_NEAR(sum, 1, 1e-12) << "trial " << trial << " t " << t;
    }
  }
}

TEST(BSpline, DeBoorAgreesWithTheBasisSum) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const int k = 1 + trial % 4, n = k + 2 + trial % 5;
    std::vector<double> knots;
    do knots = random_knots(rng, n + k + 1);
    while (!(knots[k] < knots[n]));
    const auto p = random_points(rng, n);
    const BSplineCurve c(p, k, knots);
    for (double T = 0; T <= 1; T += 0.05) {
      const double t = c.parameter(T);
      Vec3 sum;
      for (std::size_t i = 0; i < p.size(); ++i) sum += p[i] * c.basis(i, t);
      expect_near(c.evaluate(t), sum, 1e-10, "trial " + std::to_string(trial) + " T " + std::to_string(T));
    }
  }
}

TEST(BSpline, MovingOneControlPointChangesOnlyTheSpansItSupports) {
  std::mt19937 rng(4);
  const int k = 3, n = 9;
  auto p = random_points(rng, n);
  const BSplineCurve a(p, k);
  const int j = 4;
  p[j] += Vec3{1, -2, 0.5};
  const BSplineCurve b(p, k);
  const auto& t = a.knots();
  for (int s = 0; s <= 400; ++s) {
    const double x = a.parameter(s / 400.0);
    const double diff = length(a.evaluate(x) - b.evaluate(x));
    if (x < t[j] || x >= t[j + k + 1]) {
      EXPECT_EQ(diff, 0) << "t " << x << " lies outside [t_j, t_{j+K+1})";
    } else if (x > t[j] && x < t[j + k + 1]) {
      EXPECT_GT(diff, 0) << "t " << x << " lies inside the support";
    }
  }
}

TEST(BSpline, DegreeOneIsThePolylineAndFullMultiplicityIsBezier) {
  const std::vector<Vec3> p{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 2}};
  const BSplineCurve line(p, 1);  // knots 0,0,1/3,2/3,1,1
  expect_near(line.evaluate(1.0 / 3), p[1], 1e-15, "knot 1/3");
  expect_near(line.evaluate(0.5), (p[1] + p[2]) * 0.5, 1e-15, "midway");
  // n = K + 1 with clamped knots: the Bezier curve of the same control points.
  const BSplineCurve cubic(p, 3);
  const BezierCurve bez(p);
  for (double u = 0; u <= 1; u += 0.1) expect_near(cubic.evaluate_normalized(u), bez.evaluate(u), 1e-12, "u " + std::to_string(u));
}

TEST(BSpline, DerivativeMatchesCentralDifferences) {
  std::mt19937 rng(5);
  const BSplineCurve c(random_points(rng, 7), 3, {0, 0, 0, 0, 1, 2.5, 3, 4, 4, 4, 4});
  const BSplineCurve d = c.derivative();
  EXPECT_EQ(d.degree(), 2);
  const double h = 1e-6;
  for (double t = 0.1; t < 3.95; t += 0.17) {
    expect_near(d.evaluate(t), (c.evaluate(t + h) - c.evaluate(t - h)) / (2 * h), 1e-5, "t " + std::to_string(t));
  }
}

TEST(BSpline, ParameterMapsTheUnitIntervalOntoTheDomain) {
  const BSplineCurve c({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 2, 0}}, 2, {1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_EQ(c.domain().first, 3);
  EXPECT_EQ(c.domain().second, 6);
  EXPECT_EQ(c.parameter(0), 3);
  EXPECT_EQ(c.parameter(1), 6);
  EXPECT_EQ(c.parameter(0.5), 4.5);
  EXPECT_EQ(c.span(6), 4u);
  EXPECT_EQ(c.span(3), 2u);
  EXPECT_EQ(c.span(4.5), 3u);
}

TEST(BSpline, BadKnotsAndDegreesAreErrors) {
  const std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_THROW(BSplineCurve(p, 4), Error);                                  // needs 5 points
  EXPECT_THROW(BSplineCurve(p, -1), Error);
  EXPECT_THROW(BSplineCurve(p, 2, {0, 0, 0, 1, 1, 1}), Error);              // 6 knots, need 7
  EXPECT_THROW(BSplineCurve(p, 2, {0, 0, 0, 2, 1, 1, 1}), Error);           // decreasing
  EXPECT_THROW(BSplineCurve(p, 2, {0, 0, 1, 1, 1, 1, 1}), Error);           // t_2 = t_4: empty domain
  EXPECT_THROW(BSplineCurve(p, 2, {0, 0, 0, NAN, 1, 1, 1}), Error);
  EXPECT_NO_THROW(BSplineCurve(p, 2, {0, 0, 0, 0.5, 1, 1, 1}));
}

}  // namespace
}  // namespace softgfx
