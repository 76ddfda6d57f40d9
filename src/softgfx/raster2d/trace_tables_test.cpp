// The traces as data: the tables of the decision traces (lines, circles, ellipse) and of the
// line clippers, checked against values worked by hand from the algorithms' formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <softgfx/raster2d/circles.h>
#include <softgfx/raster2d/clip_line.h>
#include <softgfx/raster2d/ellipses.h>
#include <softgfx/raster2d/lines.h>

namespace softgfx {
namespace {

std::vector<std::string> column_names(const TraceTable& t) {
  std::vector<std::string> names;
  for (const TraceColumn& c : t.columns) names.push_back(c.name);
  return names;
}

using Names = std::vector<std::string>;

TEST(DecisionTraceTable, PolygonCircleNamesTheVertexAngle) {
  // R = 10, N = 8: vertex k at angle 45k degrees, (round(10 cos), round(10 sin)); no decision is
  // tested, so d holds that angle, and the angle column the same value under its own name.
  DecisionTrace trace;
  polygon_circle({0, 0}, 10, 8, &trace);
  const TraceTable t = decision_trace_table(trace, "polygon circle", DecisionName::Polygon);
  EXPECT_EQ(column_names(t), (Names{"x", "y", "d", "angle", "step", "move"}));
  ASSERT_EQ(t.rows.size(), 8u);
  const int xs[8] = {10, 7, 0, -7, -10, -7, 0, 7}, ys[8] = {0, 7, 10, 7, 0, -7, -10, -7};
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(as_integer(t.at(k, "x")), xs[k]) << k;
    EXPECT_EQ(as_integer(t.at(k, "y")), ys[k]) << k;
    EXPECT_EQ(as_real(t.at(k, "d")), 45.0 * static_cast<double>(k)) << k;
    EXPECT_EQ(as_real(t.at(k, "angle")), 45.0 * static_cast<double>(k)) << k;
    EXPECT_EQ(as_text(t.at(k, "step")), "vertex") << k;
  }
  EXPECT_NE(t.columns[3].meaning.find("angle"), std::string::npos);
}

TEST(DecisionTraceTable, BresenhamByHand) {
  // (0,0)→(5,2): dx = 5, dy = 2, d = 2·dy − dx = −1 → E; E adds 2·dy = 4, NE adds
  // 2·(dy − dx) = −6: −1 E, 3 NE, −3 E, 1 NE, −5 E.
  DecisionTrace trace;
  bresenham_line({0, 0}, {5, 2}, &trace);
  const TraceTable t = decision_trace_table(trace, "bresenham", DecisionName::D);
  EXPECT_EQ(t.algorithm, "bresenham");
  EXPECT_EQ(column_names(t), (Names{"x", "y", "d", "step", "move"}));
  EXPECT_TRUE(t.columns[t.column("move")].optional);
  EXPECT_FALSE(t.columns[t.column("d")].optional);
  const long long x[] = {1, 2, 3, 4, 5}, y[] = {0, 1, 1, 2, 2};
  const double d[] = {-1, 3, -3, 1, -5};
  const char* step[] = {"E", "NE", "E", "NE", "E"};
  ASSERT_EQ(t.rows.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(as_integer(t.at(i, "x")), x[i]) << "row " << i;
    EXPECT_EQ(as_integer(t.at(i, "y")), y[i]) << "row " << i;
    EXPECT_EQ(as_real(t.at(i, "d")), d[i]) << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "step")), step[i]) << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "move")), step[i]) << "octant 0: the compass move is the step";
  }
  EXPECT_TRUE(t.results.empty());
  EXPECT_EQ(trace_table_text(t),
            "  x  y   d  step  move\n"
            "  1  0  -1  E     E\n"
            "  2  1   3  NE    NE\n"
            "  3  1  -3  E     E\n"
            "  4  2   1  NE    NE\n"
            "  5  2  -5  E     E\n");
  // The header and the row of one step are the table in parts.
  const TraceTable header = decision_trace_header("bresenham", DecisionName::D);
  EXPECT_EQ(column_names(header), column_names(t));
  EXPECT_TRUE(header.rows.empty());
  EXPECT_EQ(decision_trace_row(trace[3], DecisionName::D), t.rows[3]);
}

TEST(DecisionTraceTable, MidpointCircleNamesItH) {
  // R = 2: h = 1 − R = −1 → E to (1,2); h += 2x + 3 = 3 → 2 → SE to (2,1).
  DecisionTrace trace;
  midpoint_circle({0, 0}, 2, &trace);
  const TraceTable t = decision_trace_table(trace, "midpoint circle", DecisionName::H);
  EXPECT_EQ(column_names(t), (Names{"x", "y", "d", "h", "step", "move"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(as_real(t.at(0, "h")), -1);
  EXPECT_EQ(as_real(t.at(1, "h")), 2);
  EXPECT_EQ(t.at(1, "h"), t.at(1, "d"));
  EXPECT_EQ(as_text(t.at(1, "step")), "SE");
  EXPECT_EQ(as_integer(t.at(1, "x")), 2);
  EXPECT_EQ(as_integer(t.at(1, "y")), 1);
}

TEST(DecisionTraceTable, ExplicitCircleFirstPointHasNoMove) {
  // R = 2: y = √(R² − x²) for x = 0, 1, 2: 2, √3, 0; the first point (0, 2) is no move, then
  // y = round(√3) = 2 (E), then 0: a drop of two rows, a gap.
  DecisionTrace trace;
  explicit_circle({0, 0}, 2, &trace);
  const TraceTable t = decision_trace_table(trace, "explicit circle", DecisionName::Explicit);
  EXPECT_EQ(column_names(t), (Names{"x", "y", "y_real", "d", "step", "move"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(as_real(t.at(1, "y_real")), std::sqrt(3.0));
  EXPECT_EQ(as_real(t.at(1, "d")), std::sqrt(3.0) - 2);  // rounded up to 2: d = √3 − 2 ≈ −0.27
  EXPECT_TRUE(is_none(t.at(0, "move")));
  EXPECT_EQ(as_text(t.at(0, "step")), "start");
  EXPECT_EQ(as_text(t.at(1, "move")), "E");
  EXPECT_EQ(as_text(t.at(2, "step")), "gap");
  EXPECT_TRUE(is_none(t.at(2, "move")));
}

TEST(DecisionTraceTable, ExplicitCircleStepsSayHowFarYDropped) {
  // R = 5: y = round(√(25 − x²)) = 5, 5 (√24 ≈ 4.90), 5 (√21 ≈ 4.58), 4, 3, 0 for x = 0..5.
  DecisionTrace trace;
  explicit_circle({10, -3}, 5, &trace);
  const TraceTable t = decision_trace_table(trace, "explicit circle", DecisionName::Explicit);
  const long long y[] = {5, 5, 5, 4, 3, 0};
  const char* step[] = {"start", "E", "E", "SE", "SE", "gap"};
  ASSERT_EQ(t.rows.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(as_integer(t.at(i, "x")), 10 + static_cast<long long>(i)) << "row " << i;
    EXPECT_EQ(as_integer(t.at(i, "y")), -3 + y[i]) << "row " << i;
    EXPECT_EQ(as_real(t.at(i, "y_real")), std::sqrt(25.0 - static_cast<double>(i * i))) << "row " << i;
    const double d = as_real(t.at(i, "d"));  // y_real − y, what rounding removed: |d| ≤ 1/2
    EXPECT_NEAR(d, std::sqrt(25.0 - static_cast<double>(i * i)) - static_cast<double>(y[i]), 1e-15) << "row " << i;
    EXPECT_LE(std::abs(d), 0.5) << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "step")), step[i]) << "row " << i;
  }
}

TEST(DecisionTraceTable, DdaShowsTheAccumulatedCoordinateAndWhatRoundingRemoved) {
  // (0,0)→(7,3): x-major, m = 3/7; after i steps y_real = 3i/7 and y = round(y_real) half up:
  // 0.43→0, 0.86→1, 1.29→1, 1.71→2, 2.14→2, 2.57→3, 3.
  DecisionTrace trace;
  dda_line({0, 0}, {7, 3}, &trace);
  EXPECT_EQ(dda_trace_name({0, 0}, {7, 3}), DecisionName::DdaXMajor);
  const TraceTable t = decision_trace_table(trace, "dda", DecisionName::DdaXMajor);
  EXPECT_EQ(column_names(t), (Names{"x", "y", "y_real", "d", "increment", "step", "move"}));
  const long long y[] = {0, 1, 1, 2, 2, 3, 3};
  ASSERT_EQ(t.rows.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(as_integer(t.at(i, "x")), static_cast<long long>(i + 1)) << "row " << i;
    EXPECT_EQ(as_integer(t.at(i, "y")), y[i]) << "row " << i;
    EXPECT_NEAR(as_real(t.at(i, "y_real")), 3.0 * static_cast<double>(i + 1) / 7.0, 1e-12) << "row " << i;
    // d = y_real − y: 3/7, 6/7 − 1, 9/7 − 1, 12/7 − 2, … each in [−1/2, 1/2).
    EXPECT_NEAR(as_real(t.at(i, "d")), 3.0 * static_cast<double>(i + 1) / 7.0 - static_cast<double>(y[i]), 1e-12) << "row " << i;
    EXPECT_EQ(as_real(t.at(i, "increment")), 3.0 / 7.0) << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "step")), i == 0 || y[i] == y[i - 1] ? "E" : "NE") << "row " << i;
  }
  // Steep and walked down-left: (0,0)→(−2,−5) is y-major, x accumulates −2/5 per step.
  trace.clear();
  dda_line({0, 0}, {-2, -5}, &trace);
  EXPECT_EQ(dda_trace_name({0, 0}, {-2, -5}), DecisionName::DdaYMajor);
  const TraceTable s = decision_trace_table(trace, "dda", DecisionName::DdaYMajor);
  EXPECT_EQ(column_names(s), (Names{"x", "y", "x_real", "d", "increment", "step", "move"}));
  ASSERT_EQ(s.rows.size(), 5u);
  EXPECT_EQ(as_real(s.at(0, "increment")), -0.4);
  EXPECT_NEAR(as_real(s.at(1, "x_real")), -0.8, 1e-15);
  EXPECT_EQ(as_integer(s.at(1, "x")), -1);  // round(−0.8) = −1
  EXPECT_NEAR(as_real(s.at(1, "d")), 0.2, 1e-15);  // −0.8 − (−1)
  EXPECT_EQ(as_integer(s.at(1, "y")), -2);
}

TEST(DecisionTraceTable, EllipseRegionsByHand) {
  // A = 3, B = 2: d1 = B² − A²B + A²/4 = 4 − 18 + 2.25 = −11.75 → E; d1 += B²(2x + 3) = 12 →
  // 0.25 → SE to (2,1); region 2 at (2,1): d2 = B²(x + ½)² + A²(y − 1)² − A²B² = 25 + 0 − 36.
  DecisionTrace trace;
  midpoint_ellipse({0, 0}, 3, 2, &trace);
  const TraceTable t = decision_trace_table(trace, "midpoint ellipse", DecisionName::Regions);
  EXPECT_EQ(column_names(t), (Names{"x", "y", "d", "d1", "d2", "step", "move", "region"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(as_real(t.at(0, "d1")), -11.75);
  EXPECT_EQ(as_real(t.at(1, "d1")), 0.25);
  EXPECT_EQ(as_real(t.at(2, "d2")), -11);
  EXPECT_TRUE(is_none(t.at(0, "d2")));
  EXPECT_TRUE(is_none(t.at(2, "d1")));
  EXPECT_EQ(as_integer(t.at(1, "region")), 1);
  EXPECT_EQ(as_integer(t.at(2, "region")), 2);
  EXPECT_EQ(as_text(t.at(2, "step")), "SE");
  // A = 10, B = 1 finishes along the axis: the last point (10, 0) tested no decision.
  trace.clear();
  midpoint_ellipse({0, 0}, 10, 1, &trace);
  const TraceTable flat = decision_trace_table(trace, "midpoint ellipse", DecisionName::Regions);
  const std::size_t last = flat.rows.size() - 1;
  EXPECT_TRUE(is_none(flat.at(last, "d")));
  EXPECT_TRUE(is_none(flat.at(last, "d2")));
  EXPECT_EQ(as_integer(flat.at(last, "x")), 10);
}

TEST(ClipTraceTable, CohenSutherlandByHand) {
  // (5,−2)→(−1,4) on the line x + y = 3 against [0,4]²: P0 is right and below (0110), P1 left
  // (0001); P0 moves to x = 4 → (4,−1), then to y = 0 → (3,0); P1 to x = 0 → (0,3); accept.
  std::vector<CohenSutherlandStep> steps;
  cohen_sutherland({{5, -2}, {-1, 4}}, {0, 0, 4, 4}, &steps);
  const TraceTable t = cohen_sutherland_table(steps);
  EXPECT_EQ(t.algorithm, "cohen-sutherland");
  EXPECT_EQ(column_names(t),
            (Names{"iteration", "p0", "p1", "code0", "code1", "action", "endpoint", "boundary", "point"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(as_integer(t.at(0, "iteration")), 1);
  EXPECT_EQ(as_point(t.at(0, "p0")), (TracePoint{5, -2}));
  EXPECT_EQ(as_text(t.at(0, "code0")), "0110");
  EXPECT_EQ(as_text(t.at(0, "code1")), "0001");
  const char* endpoint[] = {"P0", "P0", "P1"};
  const char* boundary[] = {"right", "bottom", "left"};
  const TracePoint point[] = {{4, -1}, {3, 0}, {0, 3}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(as_text(t.at(i, "action")), "clip") << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "endpoint")), endpoint[i]) << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "boundary")), boundary[i]) << "row " << i;
    EXPECT_EQ(as_point(t.at(i, "point")), point[i]) << "row " << i;
  }
  EXPECT_EQ(as_text(t.at(1, "code0")), "0010");
  EXPECT_EQ(as_text(t.at(3, "action")), "accept");
  EXPECT_EQ(as_text(t.at(3, "code0")) + as_text(t.at(3, "code1")), "00000000");
  EXPECT_TRUE(is_none(t.at(3, "endpoint")));
  EXPECT_TRUE(is_none(t.at(3, "point")));
  EXPECT_TRUE(t.columns[t.column("point")].optional);
}

TEST(ClipTraceTable, LiangBarskyByHand) {
  // (−2,1)→(6,1) against [0,4]²: Δ = (8, 0); left p = −8, q = −2, t = 0.25 entering; right
  // p = 8, q = 6, t = 0.75 leaving; bottom and top p = 0 (q = 1, 3: parallel inside).
  std::vector<LiangBarskyStep> steps;
  liang_barsky({{-2, 1}, {6, 1}}, {0, 0, 4, 4}, &steps);
  const TraceTable t = liang_barsky_table(steps);
  EXPECT_EQ(column_names(t), (Names{"boundary", "p", "q", "t", "kind", "t_enter", "t_leave", "action"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(as_text(t.at(0, "boundary")), "left");
  EXPECT_EQ(as_real(t.at(0, "p")), -8);
  EXPECT_EQ(as_real(t.at(0, "q")), -2);
  EXPECT_EQ(as_real(t.at(0, "t")), 0.25);
  EXPECT_EQ(as_text(t.at(0, "kind")), "entering");
  EXPECT_EQ(as_real(t.at(1, "t")), 0.75);
  EXPECT_EQ(as_text(t.at(1, "kind")), "leaving");
  EXPECT_EQ(as_real(t.at(1, "t_leave")), 0.75);
  EXPECT_EQ(as_real(t.at(2, "p")), 0);
  EXPECT_EQ(as_real(t.at(2, "q")), 1);
  EXPECT_TRUE(is_none(t.at(2, "t")));
  EXPECT_EQ(as_text(t.at(3, "kind")), "parallel-inside");
  ASSERT_NE(t.result("t_enter"), nullptr);
  EXPECT_EQ(as_real(*t.result("t_enter")), 0.25);
  EXPECT_EQ(as_real(*t.result("t_leave")), 0.75);
  EXPECT_EQ(as_text(t.at(3, "action")), "accept") << "the decision is on the last row";
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(is_none(t.at(i, "action"))) << "row " << i;
}

TEST(ClipTraceTable, LiangBarskySaysRejected) {
  // (−1,5)→(5,6) against [0,4]²: left t = 1/6 entering, right t = 5/6 leaving, bottom t = −5
  // entering (no change), top p = 1, q = −1: t = −1 < t_enter: rejected there.
  std::vector<LiangBarskyStep> steps;
  EXPECT_FALSE(liang_barsky({{-1, 5}, {5, 6}}, {0, 0, 4, 4}, &steps).visible);
  const TraceTable t = liang_barsky_table(steps);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(as_real(t.at(3, "t")), -1);
  EXPECT_EQ(as_text(t.at(3, "action")), "reject");
  // Parallel and outside: the first boundary already rejects.
  steps.clear();
  EXPECT_FALSE(liang_barsky({{-2, 1}, {-1, 1}}, {0, 0, 4, 4}, &steps).visible);
  EXPECT_EQ(as_text(liang_barsky_table(steps).at(steps.size() - 1, "action")), "reject");
}

TEST(ClipTraceTable, LiangBarskyCrossingsAtLatticePointsAreExact) {
  // (−1,−1)→(5,2) on y = (x + 1)/2 − 1: it enters [0,4]² through y = 0 at x = 1 and leaves
  // through x = 4 at y = 1.5, both exact in binary; Cohen–Sutherland gives the same numbers.
  const Segment2 s{{-1, -1}, {5, 2}};
  const LineClip lb = liang_barsky(s, {0, 0, 4, 4});
  const LineClip cs = cohen_sutherland(s, {0, 0, 4, 4});
  ASSERT_TRUE(lb.visible);
  EXPECT_EQ(lb.segment.p0.x, 1.0);
  EXPECT_EQ(lb.segment.p0.y, 0.0);
  EXPECT_EQ(lb.segment.p1.x, 4.0);
  EXPECT_EQ(lb.segment.p1.y, 1.5);
  EXPECT_EQ(cs.segment.p0.x, lb.segment.p0.x);
  // (0,0)→(3,10) leaves through y = 4 at x = 1.2: the same double as Cohen–Sutherland's.
  const LineClip lb2 = liang_barsky({{0, 0}, {3, 10}}, {0, 0, 4, 4});
  const LineClip cs2 = cohen_sutherland({{0, 0}, {3, 10}}, {0, 0, 4, 4});
  EXPECT_EQ(lb2.segment.p1.x, cs2.segment.p1.x);
  EXPECT_EQ(lb2.segment.p1.x, 1.2);
}

TEST(ClipTraceTable, CyrusBeckByHand) {
  // (−1,1)→(5,1), D = (6, 0), against the CCW triangle (0,0) (4,0) (0,4); n = (Δy, −Δx):
  // edge 0 n = (0,−4): −n·D = 0, n·(P0 − V0) = −4: parallel inside;
  // edge 1 n = (4,4): n·(P0 − V1) = −20 + 4 = −16, −n·D = −24, t = 2/3, PL;
  // edge 2 n = (−4,0): n·(P0 − V2) = 4, −n·D = 24, t = 1/6, PE.
  CyrusBeckTrace trace;
  const std::vector<Vec2> triangle{{0, 0}, {4, 0}, {0, 4}};
  cyrus_beck({{-1, 1}, {5, 1}}, triangle, &trace);
  const TraceTable t = cyrus_beck_table(trace);
  EXPECT_EQ(column_names(t), (Names{"edge", "normal", "numerator", "denominator", "t", "kind"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(as_point(t.at(0, "normal")), (TracePoint{0, -4}));
  EXPECT_EQ(as_real(t.at(0, "numerator")), -4);
  EXPECT_TRUE(is_none(t.at(0, "t")));
  EXPECT_EQ(as_text(t.at(0, "kind")), "parallel-inside");
  EXPECT_EQ(as_integer(t.at(1, "edge")), 1);
  EXPECT_EQ(as_point(t.at(1, "normal")), (TracePoint{4, 4}));
  EXPECT_EQ(as_real(t.at(1, "numerator")), -16);
  EXPECT_EQ(as_real(t.at(1, "denominator")), -24);
  EXPECT_DOUBLE_EQ(as_real(t.at(1, "t")), 2.0 / 3.0);
  EXPECT_EQ(as_text(t.at(1, "kind")), "PL");
  EXPECT_EQ(as_real(t.at(2, "numerator")), 4);
  EXPECT_EQ(as_real(t.at(2, "denominator")), 24);
  EXPECT_DOUBLE_EQ(as_real(t.at(2, "t")), 1.0 / 6.0);
  EXPECT_EQ(as_text(t.at(2, "kind")), "PE");
  EXPECT_DOUBLE_EQ(as_real(*t.result("t_enter")), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(as_real(*t.result("t_leave")), 2.0 / 3.0);
}

}  // namespace
}  // namespace softgfx
