// The traces of the scan-line fill, the span flood fill and the polygon clippers, against values
// worked by hand; each traced run gives the untraced run's result.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <softgfx/raster2d/clip_polygon.h>
#include <softgfx/raster2d/flood_fill.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/raster2d/polygon_fill_trace.h>

namespace softgfx {
namespace {

// ---- scan-line polygon fill ----------------------------------------------------------------

TEST(PolygonFillTrace, TriangleEdgeTableAndActiveEdgesByHand) {
  // (0,0) (4,0) (0,3): the bottom edge is horizontal and never enters the table.  Edge
  // (4,0)→(0,3) goes up: ymin 0, ymax 3, x at ymin 4, 1/m = −4/3; edge (0,3)→(0,0) goes down,
  // 1/m = 0.  Scan lines 0, 1, 2 (y = 3 is the top vertex, excluded): the right crossing is at
  // x = 4 − 4y/3 = 4, 8/3, 4/3, so the first pixel right of it is 4, 3, 2 and the spans are
  // 0..3, 0..2, 0..1.
  const std::vector<Vec2> tri{{0, 0}, {4, 0}, {0, 3}};
  PolygonFillTrace trace;
  const std::vector<Span> spans = fill_polygon_spans_traced(tri, FillRule::EvenOdd, trace);
  EXPECT_EQ(spans, fill_polygon_spans(tri, FillRule::EvenOdd));
  EXPECT_EQ(spans, (std::vector<Span>{{0, 0, 3}, {1, 0, 2}, {2, 0, 1}}));
  ASSERT_EQ(trace.edges.size(), 2u);
  const std::size_t r = trace.edges[0].winding == 1 ? 0 : 1;  // the rising (right) edge
  const FillTraceEdge& right = trace.edges[r];
  const FillTraceEdge& left = trace.edges[1 - r];
  EXPECT_EQ(right.ymin, 0);
  EXPECT_EQ(right.ymax, 3);
  EXPECT_EQ(right.x_at_ymin, 4);
  EXPECT_DOUBLE_EQ(right.inv_slope, -4.0 / 3.0);
  EXPECT_EQ(right.first_line, 0);
  EXPECT_EQ(right.last_line, 2);
  EXPECT_EQ(left.winding, -1);
  EXPECT_EQ(left.inv_slope, 0);
  EXPECT_EQ(left.x_at_ymin, 0);

  const TraceTable edges = polygon_fill_edge_table(trace);
  EXPECT_EQ(edges.rows.size(), 2u);
  EXPECT_EQ(as_real(edges.at(r, "inv_slope")), right.inv_slope);
  const TraceTable t = polygon_fill_scan_table(trace);
  ASSERT_EQ(t.rows.size(), 9u);  // per line two crossings and a span
  const double right_x[] = {4, 8.0 / 3.0, 4.0 / 3.0};
  const long long pixel[] = {4, 3, 2};
  for (std::size_t line = 0; line < 3; ++line) {
    const std::size_t i = 3 * line;
    const auto y = static_cast<long long>(line);
    EXPECT_EQ(as_integer(t.at(i, "y")), y);
    EXPECT_EQ(as_text(t.at(i, "entry")), "crossing");
    EXPECT_EQ(as_real(t.at(i, "x")), 0) << "sorted by x: the left edge first, line " << line;
    EXPECT_EQ(as_integer(t.at(i, "count")), 1);
    EXPECT_NEAR(as_real(t.at(i + 1, "x")), right_x[line], 1e-12) << "line " << line;
    EXPECT_EQ(as_integer(t.at(i + 1, "pixel")), pixel[line]) << "line " << line;
    EXPECT_EQ(as_integer(t.at(i + 1, "count")), 2);
    EXPECT_EQ(as_text(t.at(i + 2, "entry")), "span");
    EXPECT_EQ(as_integer(t.at(i + 2, "first")), 0);
    EXPECT_EQ(as_integer(t.at(i + 2, "last")), pixel[line] - 1);
    // x += 1/m on to the next line; on the last line both edges leave the list.
    if (line < 2) {
      EXPECT_NEAR(as_real(t.at(i + 1, "next_x")), right_x[line + 1], 1e-12) << "line " << line;
      EXPECT_EQ(as_real(t.at(i, "next_x")), 0);
    } else {
      EXPECT_TRUE(is_none(t.at(i, "next_x")));
      EXPECT_TRUE(is_none(t.at(i + 1, "next_x")));
    }
  }
  EXPECT_FALSE(trace.cut());
}

TEST(PolygonFillTrace, NonzeroShowsTheWindingSum) {
  // The same triangle counterclockwise: the left edge runs down (−1), the right one up (+1): the
  // sum is −1 between them (inside) and 0 after the right one.
  const std::vector<Vec2> tri{{0, 0}, {4, 0}, {0, 3}};
  PolygonFillTrace trace;
  EXPECT_EQ(fill_polygon_spans_traced(tri, FillRule::NonZero, trace), fill_polygon_spans(tri, FillRule::NonZero));
  const TraceTable t = polygon_fill_scan_table(trace);
  EXPECT_FALSE(t.find_column("count").has_value());
  EXPECT_EQ(as_integer(t.at(0, "winding")), -1);
  EXPECT_EQ(as_integer(t.at(0, "winding_sum")), -1);
  EXPECT_EQ(as_integer(t.at(1, "winding_sum")), 0);
  // A doubly wound square (the contour twice): the sum reaches ±2, one span per line.
  const std::vector<Vec2> twice{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 2}, {0, 2}};
  PolygonFillTrace t2;
  EXPECT_EQ(fill_polygon_spans_traced(twice, FillRule::NonZero, t2), fill_polygon_spans(twice, FillRule::NonZero));
  const TraceTable s = polygon_fill_scan_table(t2);
  EXPECT_EQ(as_integer(s.at(1, "winding_sum")), -2);
  EXPECT_EQ(as_text(s.at(4, "entry")), "span");
}

TEST(PolygonFillTrace, LargePolygonTraceIsCut) {
  // A 1000-line-tall triangle has 3000 scan rows; a limit of 10 keeps 10 and counts them all.
  const std::vector<Vec2> tri{{0, 0}, {1000, 0}, {0, 1000}};
  PolygonFillTrace trace;
  trace.limit = 10;
  EXPECT_EQ(fill_polygon_spans_traced(tri, FillRule::EvenOdd, trace), fill_polygon_spans(tri, FillRule::EvenOdd));
  EXPECT_EQ(trace.entries.size(), 10u);
  EXPECT_EQ(trace.entry_count, 3000u);
  EXPECT_TRUE(trace.cut());
}

// ---- flood fill ----------------------------------------------------------------------------

TEST(FloodTrace, VisitingOrderByHand) {
  // A 4×3 grid, all one colour except a wall at (2, 1): seed (0, 1).  Row 1's run is 0..1; rows
  // 2 and 0 get the range 0..1 (4-connected: no diagonal widening); row 0, pushed last, is popped
  // first: its run 0..3 sticks out right of 0..1, so row 1's 2..3 is pushed back (run 3..3).
  std::vector<Rgba8> px(12, kBlack8);
  PixelGrid g{px.data(), 4, 3, 4};
  g.row(1)[2] = kWhite8;
  std::vector<Rgba8> copy = px;
  PixelGrid g2{copy.data(), 4, 3, 4};
  FloodTrace trace;
  const FloodResult r = seed_fill(g, 0, 1, rgba8(255, 0, 0), Connectivity::Four, &trace);
  const FloodResult plain = seed_fill(g2, 0, 1, rgba8(255, 0, 0));
  EXPECT_EQ(px, copy) << "the traced fill paints the same pixels";
  EXPECT_EQ(r.pixels, plain.pixels);
  EXPECT_EQ(r.runs, plain.runs);
  EXPECT_EQ(r.pixels, 11u);
  const TraceTable t = flood_trace_table(trace);
  ASSERT_GE(t.rows.size(), 6u);
  auto row = [&](std::size_t i) {
    return as_text(t.at(i, "action")) + " " + std::to_string(as_integer(t.at(i, "y"))) + " " +
           std::to_string(as_integer(t.at(i, "x_first"))) + ".." + std::to_string(as_integer(t.at(i, "x_last")));
  };
  EXPECT_EQ(row(0), "fill 1 0..1");
  EXPECT_EQ(row(1), "push 2 0..1");
  EXPECT_EQ(row(2), "push 0 0..1");
  EXPECT_EQ(row(3), "pop 0 0..1");  // the last pushed, first popped
  EXPECT_EQ(row(4), "fill 0 0..3");
  EXPECT_EQ(row(5), "push -1 0..3");
  EXPECT_EQ(row(6), "push 1 2..3");
  EXPECT_EQ(as_integer(t.at(1, "stack")), 1);
  EXPECT_EQ(as_integer(t.at(2, "stack")), 2);
  EXPECT_EQ(as_integer(t.at(3, "stack")), 1);
  EXPECT_TRUE(is_none(t.at(0, "dy")));
  EXPECT_EQ(as_integer(t.at(1, "dy")), 1);
  std::size_t fills = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) fills += as_text(t.at(i, "action")) == "fill";
  EXPECT_EQ(fills, r.runs);
  // As image rows of a 3-row canvas: row r is named 2 − r and the direction turns over.
  const TraceTable img = flood_trace_table(trace, 3);
  EXPECT_EQ(as_integer(img.at(1, "y")), 0);
  EXPECT_EQ(as_integer(img.at(1, "dy")), -1);
}

TEST(FloodTrace, HugeRegionKeepsOnlyTheLimit) {
  // 512×512 of one colour: hundreds of steps, at most `limit` kept, all counted.
  std::vector<Rgba8> px(512 * 512, kBlack8);
  PixelGrid g{px.data(), 512, 512, 512};
  FloodTrace trace;
  trace.limit = 100;
  const FloodResult r = seed_fill(g, 100, 200, kWhite8, Connectivity::Eight, &trace);
  EXPECT_EQ(r.pixels, 512u * 512u);
  EXPECT_EQ(trace.steps.size(), 100u);
  EXPECT_GT(trace.count, 1000u);
  EXPECT_TRUE(trace.cut());
}

// ---- Sutherland–Hodgman ---------------------------------------------------------------------

TEST(SutherlandHodgmanTrace, TriangleAgainstTheWindowByHand) {
  // (−1,1) (3,1) (3,5) against [0,4]².  Left (x ≥ 0): (3,5)→(−1,1) runs along y = x + 2: in→out
  // at (0,2); (−1,1)→(3,1): out→in at (0,1), emits (0,1) and (3,1); (3,1)→(3,5): in→in.  Right
  // and bottom keep everything.  Top (y ≤ 4): (3,5)→(0,2) out→in at (2,4); (3,1)→(3,5) in→out
  // at (3,4).
  const std::vector<Vec2> tri{{-1, 1}, {3, 1}, {3, 5}};
  SutherlandHodgmanTrace trace;
  const Rect2 w{0, 0, 4, 4};
  EXPECT_EQ(sutherland_hodgman(tri, w, "subject", &trace), sutherland_hodgman(tri, w));
  ASSERT_EQ(trace.passes.size(), 4u);
  EXPECT_EQ(trace.passes[0].boundary, "left (x >= 0)");
  EXPECT_EQ(trace.passes[3].boundary, "top (y <= 4)");
  EXPECT_EQ(trace.passes[0].output, (Polygon2{{0, 2}, {0, 1}, {3, 1}, {3, 5}}));
  EXPECT_EQ(trace.passes[3].output, (Polygon2{{2, 4}, {0, 2}, {0, 1}, {3, 1}, {3, 4}}));
  const TraceTable t = sutherland_hodgman_table(trace);
  ASSERT_EQ(t.rows.size(), 3u + 4 + 4 + 4);
  EXPECT_EQ(as_text(t.at(0, "case")), "in->out");
  EXPECT_EQ(as_point(t.at(0, "crossing")), (TracePoint{0, 2}));
  EXPECT_EQ(as_text(t.at(0, "emitted")), "I");
  EXPECT_EQ(as_text(t.at(1, "case")), "out->in");
  EXPECT_EQ(as_point(t.at(1, "crossing")), (TracePoint{0, 1}));
  EXPECT_EQ(as_text(t.at(1, "emitted")), "I, p");
  EXPECT_EQ(as_text(t.at(2, "case")), "in->in");
  EXPECT_TRUE(is_none(t.at(2, "crossing")));
  EXPECT_EQ(as_integer(t.at(11, "pass")), 4);
  EXPECT_EQ(as_point(t.at(11, "crossing")), (TracePoint{2, 4}));
  EXPECT_EQ(as_point(t.at(14, "crossing")), (TracePoint{3, 4}));
  const TraceTable p = sutherland_hodgman_passes_table(trace);
  EXPECT_EQ(p.rows.size(), 4u + 4 + 4 + 5);
  EXPECT_EQ(as_integer(p.at(0, "vertices")), 4);
  // A subject wholly outside: the first pass leaves nothing, an empty output is one row.
  SutherlandHodgmanTrace out;
  EXPECT_TRUE(sutherland_hodgman(std::vector<Vec2>{{-3, 0}, {-2, 0}, {-2, 1}}, w, "subject", &out).empty());
  const TraceTable e = sutherland_hodgman_passes_table(out);
  EXPECT_EQ(as_integer(e.at(0, "vertices")), 0);
  EXPECT_TRUE(is_none(e.at(0, "point")));
  EXPECT_EQ(as_text(sutherland_hodgman_table(out).at(0, "case")), "out->out");
}

// ---- Weiler–Atherton ------------------------------------------------------------------------

TEST(WeilerAthertonTrace, TwoOverlappingSquaresByHand) {
  // Subject [0,4]², clip [2,6]², both counterclockwise.  The subject's right edge x = 4 enters
  // the clip at (4,2) and its top edge leaves it at (2,4).  The lists gain those two points;
  // the walk starts at the entry, follows the subject to (4,4), switches to the clip list at the
  // exit (2,4), follows it through (2,2) and is back at the entry: the square [2,4]².
  const std::vector<Vec2> s{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, c{{2, 2}, {6, 2}, {6, 6}, {2, 6}};
  WeilerAthertonTrace trace;
  const auto result = weiler_atherton(s, c, "subject", "clip", &trace);
  EXPECT_EQ(result, weiler_atherton(s, c));
  ASSERT_EQ(result.size(), 1u);
  ASSERT_EQ(trace.subject.size(), 6u);
  EXPECT_EQ(trace.subject[2].point, (Vec2{4, 2}));
  EXPECT_TRUE(trace.subject[2].intersection);
  EXPECT_EQ(trace.subject[2].label, WeilerAthertonLabel::Entry);
  EXPECT_EQ(trace.subject[4].point, (Vec2{2, 4}));
  EXPECT_EQ(trace.subject[4].label, WeilerAthertonLabel::Exit);
  EXPECT_FALSE(trace.subject[3].intersection);
  ASSERT_EQ(trace.clip.size(), 6u);
  EXPECT_EQ(trace.clip[1].point, (Vec2{4, 2}));
  EXPECT_EQ(trace.clip[1].other, 2);
  EXPECT_EQ(trace.clip[5].point, (Vec2{2, 4}));
  EXPECT_EQ(trace.clip[5].label, WeilerAthertonLabel::Exit);

  const TraceTable x = weiler_atherton_intersections_table(trace);
  ASSERT_EQ(x.rows.size(), 2u);
  EXPECT_EQ(as_point(x.at(0, "point")), (TracePoint{4, 2}));
  EXPECT_EQ(as_text(x.at(0, "label")), "entry");
  EXPECT_EQ(as_integer(x.at(0, "clip")), 1);
  EXPECT_EQ(as_text(x.at(1, "label")), "exit");

  const TraceTable t = weiler_atherton_traversal_table(trace);
  ASSERT_EQ(t.rows.size(), 5u);
  const char* list[] = {"subject", "subject", "clip", "clip", "subject"};
  const TracePoint pt[] = {{4, 2}, {4, 4}, {2, 4}, {2, 2}, {4, 2}};
  const char* action[] = {"start", "follow", "switch to clip at exit", "follow", "close"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(as_integer(t.at(i, "polygon")), 1) << "row " << i;
    EXPECT_EQ(as_point(t.at(i, "point")), pt[i]) << "row " << i;
    EXPECT_EQ(as_text(t.at(i, "action")), action[i]) << "row " << i;
    if (i < 4) {
      EXPECT_EQ(as_text(t.at(i, "list")), list[i]) << "row " << i;
    }
  }
  EXPECT_EQ(as_integer(t.at(4, "result")), 1);
}

TEST(WeilerAthertonTrace, TwoOutputPolygonsOneAfterTheOther) {
  // A U-shaped subject cut by a horizontal band: the band keeps both arms, two polygons; the
  // clockwise clip is reversed first.
  const std::vector<Vec2> u{{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}};
  const std::vector<Vec2> band{{-1, 5}, {7, 5}, {7, 3}, {-1, 3}};
  WeilerAthertonTrace trace;
  const auto result = weiler_atherton(u, band, "subject", "clip", &trace);
  EXPECT_EQ(result, weiler_atherton(u, band));
  ASSERT_EQ(result.size(), 2u);
  EXPECT_EQ(trace.clip[0].point, (Vec2{-1, 3})) << "reversed to counterclockwise: the last vertex comes first";
  const TraceTable t = weiler_atherton_traversal_table(trace);
  int closes = 0, entries = 0, exits = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) closes += as_text(t.at(i, "action")) == "close";
  for (const WeilerAthertonVertex& v : trace.subject) {
    entries += v.label == WeilerAthertonLabel::Entry;
    exits += v.label == WeilerAthertonLabel::Exit;
  }
  EXPECT_EQ(closes, 2);
  EXPECT_EQ(entries, 4);
  EXPECT_EQ(exits, 4);
  EXPECT_EQ(as_integer(t.at(t.rows.size() - 1, "polygon")), 2);
}

}  // namespace
}  // namespace softgfx
