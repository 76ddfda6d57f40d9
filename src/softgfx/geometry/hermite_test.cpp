#include <softgfx/geometry/hermite.h>

#include <random>

#include <gtest/gtest.h>

#include <softgfx/geometry/detail/curve_test_util.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using testing::expect_near;

TEST(Hermite, BasisHandValues) {
  // At t = 1/2: H0 = 2/8 − 3/4 + 1 = 1/2, H1 = 1/2, H2 = 1/8 − 1/2 + 1/2 = 1/8, H3 = 1/8 − 1/4 = −1/8.
  const auto h = hermite_basis(0.5);
  EXPECT_DOUBLE_EQ(h[0], 0.5);
  EXPECT_DOUBLE_EQ(h[1], 0.5);
  EXPECT_DOUBLE_EQ(h[2], 0.125);
  EXPECT_DOUBLE_EQ(h[3], -0.125);
  for (double t = 0; t <= 1; t += 0.1) EXPECT_NEAR(hermite_basis(t)[0] + hermite_basis(t)[1], 1, 1e-15);
}

TEST(Hermite, EndValuesAndTangents) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int k = 0; k < 50; ++k) {
    const HermiteCurve c = make_hermite({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)},
                                        {u(rng), u(rng), u(rng)});
    EXPECT_EQ(c.evaluate(0), c.p0) << "sample " << k;
    EXPECT_EQ(c.evaluate(1), c.p1) << "sample " << k;
    expect_near(c.derivative(0), c.t0, 1e-15, "start tangent");
    expect_near(c.derivative(1), c.t1, 1e-15, "end tangent");
    // The basis itself is interpolating: the limit t → 0 of the general formula agrees.
    expect_near(c.evaluate(1e-12), c.p0, 1e-10, "near the start");
  }
}

TEST(Hermite, HandComputedPoint) {
  // P0 = (0,0), P1 = (1,0), T0 = (0,1), T1 = (0,−1) at t = 1/2: x = 1/2, y = 1/8 + 1/8 = 1/4.
  const HermiteCurve c = make_hermite({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0});
  expect_near(c.evaluate(0.5), {0.5, 0.25, 0}, 1e-15, "t = 1/2");
}

TEST(Hermite, IsTheBezierCurveWithThirdTangents) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-4, 4);
  const HermiteCurve c = make_hermite({u(rng), u(rng), 0}, {u(rng), u(rng), 0}, {u(rng), u(rng), 0}, {u(rng), u(rng), 0});
  const BezierCurve b = c.to_bezier();
  for (double t = 0; t <= 1; t += 0.05) {
    expect_near(c.evaluate(t), b.evaluate(t), 1e-12, "t " + std::to_string(t));
    expect_near(c.derivative(t), b.derivative_at(t), 1e-12, "derivative at t " + std::to_string(t));
    expect_near(c.second_derivative(t), b.derivative_at(t, 2), 1e-11, "second derivative at t " + std::to_string(t));
  }
}

TEST(Hermite, NonFiniteInputIsAnError) {
  EXPECT_THROW((void)make_hermite({0, 0, 0}, {1, 0, 0}, {INFINITY, 0, 0}, {0, 0, 0}), Error);
}

}  // namespace
}  // namespace softgfx
