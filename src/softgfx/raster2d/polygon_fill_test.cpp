#include <softgfx/raster2d/polygon_fill.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include <softgfx/raster2d/orient2d.h>
#include <softgfx/raster2d/pattern_fill.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using Pts = std::vector<Vec2>;

// The contract's rule, pixel by pixel, in exact integer arithmetic: every vertex coordinate is a
// multiple of 2^-k, so after scaling by 2^k the test "crossing at or left of x" is
// (X − X0)(Y1 − Y0) − (Y − Y0)(X1 − X0) ≥ 0 on integers (edge directed upward).
bool reference_inside(const Pts& p, FillRule rule, int px, int py, int k) {
  const double s = std::ldexp(1.0, k);
  const long long X = static_cast<long long>(px) * static_cast<long long>(s);
  const long long Y = static_cast<long long>(py) * static_cast<long long>(s);
  int count = 0, winding = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec2 a = p[i], b = p[(i + 1) % p.size()];
    if (a.y == b.y) continue;
    const int dir = a.y < b.y ? 1 : -1;
    if (a.y > b.y) std::swap(a, b);
    if (!(a.y <= py && py < b.y)) continue;
    const long long x0 = static_cast<long long>(a.x * s), y0 = static_cast<long long>(a.y * s);
    const long long x1 = static_cast<long long>(b.x * s), y1 = static_cast<long long>(b.y * s);
    if ((X - x0) * (y1 - y0) - (Y - y0) * (x1 - x0) >= 0) {
      ++count;
      winding += dir;
    }
  }
  return rule == FillRule::EvenOdd ? (count % 2 == 1) : winding != 0;
}

std::set<std::pair<int, int>> pixel_set(const std::vector<Span>& spans) {
  std::set<std::pair<int, int>> s;
  for (const Span& sp : spans)
    for (int x = sp.x_first; x <= sp.x_last; ++x) s.insert({x, sp.y});
  return s;
}

// Spans sorted by y then x, non-empty, and maximal (no two touching in one row).
void expect_well_formed(const std::vector<Span>& spans, const std::string& what) {
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_LE(spans[i].x_first, spans[i].x_last) << what << " span " << i;
    if (i == 0) continue;
    const Span &p = spans[i - 1], &q = spans[i];
    EXPECT_TRUE(p.y < q.y || (p.y == q.y && p.x_last + 1 < q.x_first)) << what << " spans " << i - 1 << "," << i;
  }
}

TEST(PolygonFill, HandWorkedTriangle) {
  // (0,0),(4,0),(0,4): the left edge x = 0 is inside, the hypotenuse x = 4 − y outside, the top
  // vertex row y = 4 outside (ymax): rows 0..3 hold x = 0..3−y, 10 pixels.
  const auto spans = fill_polygon_spans(Pts{{0, 0}, {4, 0}, {0, 4}}, FillRule::EvenOdd);
  const std::vector<Span> expected{{0, 0, 3}, {1, 0, 2}, {2, 0, 1}, {3, 0, 0}};
  EXPECT_EQ(spans, expected);
}

TEST(PolygonFill, VertexOnPixelCentre) {
  // Diamond (2,0),(4,2),(2,4),(0,2): at y = 0 both edges cross at x = 2, so pixel (2,0) has two
  // crossings at or left of it (even): outside.  Rows 1..3: [1,2], [0,3], [1,2]; 8 = area.
  const auto spans = fill_polygon_spans(Pts{{2, 0}, {4, 2}, {2, 4}, {0, 2}}, FillRule::EvenOdd);
  const std::vector<Span> expected{{1, 1, 2}, {2, 0, 3}, {3, 1, 2}};
  EXPECT_EQ(spans, expected);
}

TEST(PolygonFill, HalfIntegerSquare) {
  // Edges at x = 0.5 and 2.5, y = 0.5 and 2.5: centres 1, 2 on each axis are inside.
  const auto spans = fill_polygon_spans(Pts{{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}, {0.5, 2.5}}, FillRule::EvenOdd);
  const std::vector<Span> expected{{1, 1, 2}, {2, 1, 2}};
  EXPECT_EQ(spans, expected);
}

TEST(PolygonFill, CollinearFillsNothing) {
  EXPECT_TRUE(fill_polygon_spans(Pts{{0, 0}, {3, 3}, {7, 7}}, FillRule::EvenOdd).empty());
  EXPECT_TRUE(fill_polygon_spans(Pts{{0, 0}, {3, 3}, {7, 7}}, FillRule::NonZero).empty());
  EXPECT_TRUE(fill_polygon_spans(Pts{{0.25, 1.5}, {9.75, 1.5}, {3, 1.5}}, FillRule::EvenOdd).empty());
  EXPECT_TRUE(fill_polygon_spans(Pts{{1, 0}, {1, 5}}, FillRule::EvenOdd).empty());
}

TEST(PolygonFill, RectanglePixelCountIsArea) {
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int> c(-50, 50), sz(0, 40);
  for (int it = 0; it < 500; ++it) {
    const int x0 = c(rng), y0 = c(rng), w = sz(rng), h = sz(rng);
    Pts r{{double(x0), double(y0)}, {double(x0 + w), double(y0)}, {double(x0 + w), double(y0 + h)}, {double(x0), double(y0 + h)}};
    if (it % 2) std::reverse(r.begin(), r.end());
    for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
      const auto spans = fill_polygon_spans(r, rule);
      std::size_t n = 0;
      for (const Span& s : spans) {
        n += static_cast<std::size_t>(s.x_last - s.x_first + 1);
        EXPECT_EQ(s.x_first, x0) << it;
        EXPECT_EQ(s.x_last, x0 + w - 1) << it;
      }
      EXPECT_EQ(n, static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) << "rect " << x0 << "," << y0 << " " << w << "x" << h;
    }
  }
}

// Random polygons (possibly self-intersecting) with vertices on a 2^-k grid, against the exact
// per-pixel rule.
TEST(PolygonFill, MatchesExactRuleOnDyadicVertices) {
  std::mt19937_64 rng(42);
  for (int it = 0; it < 400; ++it) {
    const int k = it % 4;  // integers, halves, quarters, eighths
    const double s = std::ldexp(1.0, k);
    std::uniform_int_distribution<int> c(-20 * static_cast<int>(s), 20 * static_cast<int>(s));
    const int n = 3 + it % 9;
    Pts p;
    for (int i = 0; i < n; ++i) p.push_back({c(rng) / s, c(rng) / s});
    for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
      const auto spans = fill_polygon_spans(p, rule);
      expect_well_formed(spans, "iteration " + std::to_string(it));
      const auto got = pixel_set(spans);
      for (int y = -22; y <= 22; ++y)
        for (int x = -22; x <= 22; ++x)
          ASSERT_EQ(got.count({x, y}) == 1, reference_inside(p, rule, x, y, k))
              << "iteration " << it << " rule " << int(rule) << " pixel " << x << "," << y;
    }
  }
}

// Long edges with rational slopes through many integer centres: the incremental x drifts, the
// exact classification must still hold at every centre the edge passes through.
TEST(PolygonFill, LongEdgesThroughLatticePoints) {
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> c(-3000, 3000);
  for (int it = 0; it < 40; ++it) {
    const Pts p{{double(c(rng)), double(c(rng))}, {double(c(rng)), double(c(rng))}, {double(c(rng)), double(c(rng))}};
    const auto got = fill_polygon_spans(p, FillRule::EvenOdd);
    // Compare the span ends of every row against the exact rule evaluated at the ends and just
    // beyond them.
    for (const Span& s : got) {
      ASSERT_TRUE(reference_inside(p, FillRule::EvenOdd, s.x_first, s.y, 0)) << it << " row " << s.y;
      ASSERT_TRUE(reference_inside(p, FillRule::EvenOdd, s.x_last, s.y, 0)) << it << " row " << s.y;
      ASSERT_FALSE(reference_inside(p, FillRule::EvenOdd, s.x_first - 1, s.y, 0)) << it << " row " << s.y;
      ASSERT_FALSE(reference_inside(p, FillRule::EvenOdd, s.x_last + 1, s.y, 0)) << it << " row " << s.y;
    }
  }
}

TEST(PolygonFill, RandomDoublesMatchOrientationRule) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> c(-30, 30);
  for (int it = 0; it < 200; ++it) {
    Pts p;
    for (int i = 0; i < 3 + it % 7; ++i) p.push_back({c(rng), c(rng)});
    const auto got = pixel_set(fill_polygon_spans(p, FillRule::NonZero));
    for (int y = -31; y <= 31; ++y)
      for (int x = -31; x <= 31; ++x) {
        int w = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          Vec2 a = p[i], b = p[(i + 1) % p.size()];
          if (a.y == b.y) continue;
          const int dir = a.y < b.y ? 1 : -1;
          if (a.y > b.y) std::swap(a, b);
          if (a.y <= y && y < b.y && orient2d_sign(a, b, {double(x), double(y)}) <= 0) w += dir;
        }
        ASSERT_EQ(got.count({x, y}) == 1, w != 0) << "iteration " << it << " pixel " << x << "," << y;
      }
  }
}

// Triangles of a fan over a convex polygon share edges: no pixel is drawn twice, and together
// they cover exactly the pixels of the whole polygon (no gaps).
TEST(PolygonFill, SharedEdgesNeitherOverlapNorGap) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int it = 0; it < 100; ++it) {
    const int n = 4 + it % 10;
    const bool grid = it % 2 == 0;
    Pts poly;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * (i + 0.5 * u(rng)) / n;
      Vec2 v{20 * std::cos(a), 15 * std::sin(a)};
      if (grid) v = {std::round(v.x * 2) / 2, std::round(v.y * 2) / 2};
      poly.push_back(v);
    }
    // An interior point (also on the grid for half the cases) as the common fan apex.
    Vec2 centre{0.5 * u(rng), 0.5 * u(rng)};
    if (grid) centre = {0, 0};
    std::map<std::pair<int, int>, int> hits;
    for (int i = 0; i < n; ++i) {
      const Pts tri{centre, poly[static_cast<std::size_t>(i)], poly[static_cast<std::size_t>((i + 1) % n)]};
      for (const auto& px : pixel_set(fill_polygon_spans(tri, FillRule::EvenOdd))) ++hits[px];
    }
    const auto whole = pixel_set(fill_polygon_spans(poly, FillRule::EvenOdd));
    for (const auto& [px, count] : hits) {
      EXPECT_EQ(count, 1) << "iteration " << it << " pixel " << px.first << "," << px.second;
      EXPECT_TRUE(whole.count(px)) << "iteration " << it << " pixel " << px.first << "," << px.second;
    }
    EXPECT_EQ(hits.size(), whole.size()) << "iteration " << it;
  }
}

TEST(PolygonFill, RulesDifferOnStarAndDoubleWinding) {
  // Pentagram: the centre is crossed twice to its right → outside (even-odd), winding 2 → inside.
  Pts star;
  for (int k = 0; k < 5; ++k) {
    const double a = M_PI / 2 + 2 * M_PI * (2 * k) / 5;
    star.push_back({10 * std::cos(a), 10 * std::sin(a)});
  }
  EXPECT_FALSE(pixel_set(fill_polygon_spans(star, FillRule::EvenOdd)).count({0, 0}));
  EXPECT_TRUE(pixel_set(fill_polygon_spans(star, FillRule::NonZero)).count({0, 0}));
  // Two copies of the same square as two contours: even-odd cancels, non-zero fills.
  PolygonFiller f;
  const Pts sq{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  f.add_contour(sq);
  f.add_contour(sq);
  EXPECT_TRUE(f.spans(FillRule::EvenOdd, {-10, -10, 10, 10}).empty());
  EXPECT_EQ(f.spans(FillRule::NonZero, {-10, -10, 10, 10}).size(), 4u);
  // A square with a square hole of opposite orientation: a hole under both rules.
  f.clear();
  f.add_contour(sq);
  f.add_contour(Pts{{1, 1}, {1, 3}, {3, 3}, {3, 1}});
  for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
    f.spans(rule, {-10, -10, 10, 10});
    EXPECT_EQ(f.pixel_count(), 16u - 4u);
  }
}

TEST(PolygonFill, ClippingEqualsCutSpans) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> c(-40, 40);
  PolygonFiller f;
  for (int it = 0; it < 200; ++it) {
    Pts p;
    for (int i = 0; i < 3 + it % 6; ++i) p.push_back({c(rng), c(rng)});
    const LatticeRect clip{-10 + it % 7, -12, 15, 9 + it % 5};
    std::set<std::pair<int, int>> expected;
    for (const auto& px : pixel_set(fill_polygon_spans(p, FillRule::EvenOdd)))
      if (clip.contains(px.first, px.second)) expected.insert(px);
    f.clear();
    f.add_contour(p);
    const auto& spans = f.spans(FillRule::EvenOdd, clip);
    expect_well_formed(spans, "clip iteration " + std::to_string(it));
    EXPECT_EQ(pixel_set(spans), expected) << "iteration " << it;
  }
}

TEST(PolygonFill, CanvasFillMatchesSpans) {
  Canvas canvas(64, 48, kBlack8);
  canvas.set_scissor({5, 3, 60, 40});
  const Pts p{{-10.5, 2}, {70, 20.25}, {30, 60}, {12, 10}};
  PolygonFiller f;
  f.add_contour(p);
  const Rgba8 red = rgba8(255, 0, 0);
  f.fill(canvas, red, FillRule::NonZero);
  const auto expected = pixel_set(f.spans(FillRule::NonZero, canvas.scissor()));
  for (int y = 0; y < canvas.height(); ++y)
    for (int x = 0; x < canvas.width(); ++x)
      EXPECT_EQ(canvas.at(x, y) == red, expected.count({x, y}) == 1) << "pixel " << x << "," << y;
}

TEST(PolygonFill, PatternFillAnchoredAtOrigin) {
  Canvas canvas(20, 20, kBlack8);
  const Rgba8 a = rgba8(255, 0, 0), b = rgba8(0, 0, 255);
  const Pattern checker = Pattern::checker(2, a, b);  // 4×4 tile
  PolygonFiller f;
  f.add_contour(Pts{{3, 3}, {17, 3}, {17, 17}, {3, 17}});
  f.fill(canvas, checker, FillRule::EvenOdd);
  for (int y = 3; y < 17; ++y)
    for (int x = 3; x < 17; ++x) {
      // Tile row H−1−(y mod 4) and column x mod 4; cells of 2: colour a where the cell indices
      // (u/2 + v/2) are even.
      const int u = x % 4, v = 3 - y % 4;
      EXPECT_EQ(canvas.at(x, y), ((u / 2 + v / 2) % 2 == 0) ? a : b) << "pixel " << x << "," << y;
    }
  EXPECT_EQ(canvas.at(2, 2), kBlack8);
  EXPECT_EQ(canvas.at(17, 17), kBlack8);
}

TEST(PolygonFill, Limits) {
  EXPECT_THROW(fill_polygon_spans(Pts{{0, 0}, {4000, 0}, {4000, 4000}, {0, 4000}}, FillRule::EvenOdd), Error);
  EXPECT_NO_THROW(fill_polygon_spans(Pts{{0, 0}, {3000, 0}, {3000, 3000}, {0, 3000}}, FillRule::EvenOdd));
  EXPECT_THROW(fill_polygon_spans(Pts{{0, 0}, {2e6, 0}, {0, 1}}, FillRule::EvenOdd), Error);
  // A huge thin sliver is fine: its pixel count, not its bounding box, is what is limited.
  EXPECT_NO_THROW(fill_polygon_spans(Pts{{-1e6, -1e6}, {1e6, 1e6}, {1e6, 1e6 - 1}}, FillRule::EvenOdd));
}

// Many long edges that cross each other between scan lines (the outline of a wide stroke of a
// random zigzag) made the active-edge insertion sort quadratic; its work now stays within
// O(n log n) per row, and the result is still the exact rule.
TEST(PolygonFill, CrossingEdgesSortInNLogNPerRow) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(0, 255);
  PolygonFiller f;
  const int kPieces = 3000;
  std::vector<Pts> pieces;
  for (int i = 0; i < kPieces; ++i) {
    // Thin quadrilaterals between random points of the square, vertices on a 1/4 grid.
    const double x0 = u(rng) / 4.0, y0 = u(rng) / 4.0, x1 = u(rng) / 4.0, y1 = u(rng) / 4.0;
    pieces.push_back({{x0, y0}, {x1, y1}, {x1 + 0.5, y1}, {x0 + 0.5, y0}});
    f.add_contour(pieces.back());
  }
  const LatticeRect clip{0, 0, 63, 63};
  const std::vector<Span> spans = f.spans(FillRule::EvenOdd, clip);
  // At most about 2·kPieces edges are active on one of the 64 rows.
  const double n = 2.0 * kPieces;
  EXPECT_LT(static_cast<double>(f.sort_work()), 64 * (5 * n + 64 + n * std::log2(n)));
  // Against the rule pixel by pixel (all pieces as one polygon, even-odd).
  std::set<std::pair<int, int>> filled;
  for (const Span& s : spans)
    for (int x = s.x_first; x <= s.x_last; ++x) filled.insert({x, s.y});
  for (int y = 0; y < 64; y += 3)
    for (int x = 0; x < 64; x += 3) {
      int count = 0;
      for (const Pts& p : pieces)
        for (std::size_t i = 0; i < p.size(); ++i) {
          Vec2 a = p[i], b = p[(i + 1) % p.size()];
          if (a.y == b.y) continue;
          if (a.y > b.y) std::swap(a, b);
          if (!(a.y <= y && y < b.y)) continue;
          if (orient2d_sign(a, b, {static_cast<double>(x), static_cast<double>(y)}) <= 0) ++count;
        }
      EXPECT_EQ(filled.count({x, y}) == 1, count % 2 == 1) << x << "," << y;
    }
}

}  // namespace
}  // namespace softgfx
