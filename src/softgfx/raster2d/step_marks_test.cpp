#include <softgfx/raster2d/step_marks.h>

#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/lines.h>

namespace softgfx {
namespace {

TEST(StepMarks, BresenhamTestsTheImplicitLineAtEachMidpoint) {
  // The decision variable is the notes' F(M) = 2(dy·u − dx·v) at the midpoint M, with u, v the
  // coordinates of M − P0 along the major and minor axes, counted in the directions of the steps.
  for (const auto& [p0, p1] : std::vector<std::pair<Pixel, Pixel>>{
           {{0, 0}, {5, 2}}, {{0, 0}, {2, 5}}, {{3, 1}, {-4, 3}}, {{0, 0}, {-3, -7}}, {{-2, 4}, {6, -1}}, {{1, 1}, {1, 6}}, {{0, 0}, {4, 4}}}) {
    DecisionTrace trace;
    const PixelList px = bresenham_line(p0, p1, &trace);
    const std::vector<StepMark> marks = line_steps(p0, p1, trace);
    ASSERT_EQ(marks.size(), px.size());
    const long long dx = p1.x - p0.x, dy = p1.y - p0.y;
    const bool x_major = std::llabs(dx) >= std::llabs(dy);
    const double sx = dx < 0 ? -1 : 1, sy = dy < 0 ? -1 : 1;
    const double major = static_cast<double>(x_major ? std::llabs(dx) : std::llabs(dy));
    const double minor = static_cast<double>(x_major ? std::llabs(dy) : std::llabs(dx));
    EXPECT_EQ(marks[0].step, 0);
    EXPECT_FALSE(marks[0].midpoint);
    for (std::size_t k = 1; k < marks.size(); ++k) {
      ASSERT_TRUE(marks[k].midpoint);
      EXPECT_EQ(marks[k].step, static_cast<int>(k));
      EXPECT_EQ(marks[k].pixel, px[k]);
      const Vec2 m = *marks[k].midpoint;
      const double ux = (m.x - p0.x) * sx, uy = (m.y - p0.y) * sy;
      const double u = x_major ? ux : uy, v = x_major ? uy : ux;
      EXPECT_EQ(trace[k - 1].d, 2 * (minor * u - major * v)) << "step " << k;
      // The chosen pixel is one of the two candidates half a step from M along the minor axis.
      const double along = x_major ? px[k].x - m.x : px[k].y - m.y, across = x_major ? px[k].y - m.y : px[k].x - m.x;
      EXPECT_EQ(along, 0);
      EXPECT_EQ(std::fabs(across), 0.5);
    }
  }
}

TEST(StepMarks, MidpointCircleTestsXSquaredPlusYSquaredMinusRSquared) {
  // h = 1 − R starts at M = (1, R − ½): F(M) = x² + y² − R² = 5/4 − R, so h = F(M) − ¼ at every step.
  for (int r : {1, 2, 5, 7, 10, 23}) {
    const Pixel c{3, -2};
    DecisionTrace trace;
    midpoint_circle(c, r, &trace);
    const std::vector<StepMark> marks = circle_steps(c, r, trace);
    ASSERT_EQ(marks.size(), trace.size() + 1);
    EXPECT_EQ(marks[0].pixel, (Pixel{c.x, c.y + r}));
    for (std::size_t k = 1; k < marks.size(); ++k) {
      const Vec2 m = *marks[k].midpoint - Vec2{static_cast<double>(c.x), static_cast<double>(c.y)};
      EXPECT_EQ(trace[k - 1].d, m.x * m.x + m.y * m.y - static_cast<double>(r) * r - 0.25) << "R " << r << " step " << k;
      EXPECT_EQ(marks[k].pixel.x - c.x, m.x) << "both candidates lie in the column of M";
    }
  }
}

TEST(StepMarks, MidpointEllipseTestsTheImplicitEllipse) {
  // d1 and d2 are F(M) = b²x² + a²y² − a²b² at the region's midpoint (exact quarters).
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{3, 2}, {10, 4}, {4, 10}, {7, 7}, {12, 1}, {1, 9}}) {
    DecisionTrace trace;
    midpoint_ellipse({0, 0}, a, b, &trace);
    const std::vector<StepMark> marks = ellipse_steps({0, 0}, b, trace);
    ASSERT_EQ(marks.size(), trace.size() + 1);
    const double a2 = static_cast<double>(a) * a, b2 = static_cast<double>(b) * b;
    for (std::size_t k = 1; k < marks.size(); ++k) {
      if (!trace[k - 1].has_d) {
        EXPECT_FALSE(marks[k].midpoint);
        continue;
      }
      const Vec2 m = *marks[k].midpoint;
      EXPECT_EQ(trace[k - 1].d, b2 * m.x * m.x + a2 * m.y * m.y - a2 * b2) << a << "x" << b << " step " << k;
    }
  }
}

TEST(StepMarks, NumberedStepsCountTheRows) {
  DecisionTrace trace;
  explicit_circle({0, 0}, 3, &trace);
  const std::vector<StepMark> marks = numbered_steps(trace);
  ASSERT_EQ(marks.size(), trace.size());
  for (std::size_t k = 0; k < marks.size(); ++k) {
    EXPECT_EQ(marks[k].step, static_cast<int>(k + 1));
    EXPECT_EQ(marks[k].pixel, (Pixel{trace[k].x, trace[k].y}));
    EXPECT_FALSE(marks[k].midpoint);
  }
}

}  // namespace
}  // namespace softgfx
