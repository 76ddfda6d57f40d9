#include <softgfx/raster2d/circles.h>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>
#include <softgfx/util/error.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include <softgfx/raster2d/lines.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

PixelList symmetric8(const PixelList& octant) {
  PixelList out;
  for (const Pixel& p : octant)
    for (int sx : {1, -1})
      for (int sy : {1, -1}) {
        out.push_back({sx * p.x, sy * p.y});
        out.push_back({sx * p.y, sy * p.x});
      }
  return as_set(out);
}

PixelList shifted(PixelList l, int dx, int dy) {
  for (Pixel& p : l) p = {p.x + dx, p.y + dy};
  return l;
}

TEST(MidpointCircle, RadiusTenMatchesTheTextbookTable) {
  // Hearn & Baker's worked example (R = 10): p0 = 1 − R = −9 and the decisions −9, −6, −1, 6,
  // −3, 8, 5 give (1,10) (2,10) (3,10) (4,9) (5,9) (6,8) (7,7).
  DecisionTrace t;
  const PixelList l = midpoint_circle({0, 0}, 10, &t);
  const double h[] = {-9, -6, -1, 6, -3, 8, 5};
  const Pixel pts[] = {{1, 10}, {2, 10}, {3, 10}, {4, 9}, {5, 9}, {6, 8}, {7, 7}};
  const char* steps[] = {"E", "E", "E", "SE", "E", "SE", "SE"};
  ASSERT_EQ(t.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(t[i].d, h[i]) << "step " << i;
    EXPECT_EQ((Pixel{t[i].x, t[i].y}), pts[i]) << "step " << i;
    EXPECT_EQ(t[i].step, steps[i]) << "step " << i;
  }
  PixelList octant{{0, 10}};
  octant.insert(octant.end(), std::begin(pts), std::end(pts));
  EXPECT_EQ(as_set(l), symmetric8(octant));
  EXPECT_EQ(unique_in_order(l).size(), l.size()) << "duplicates";
}

TEST(MidpointCircle, SmallRadiiByHand) {
  // R = 0: the centre.  R = 1: h = 0 → SE to (1,0): the 4-pixel diamond.
  EXPECT_EQ(as_set(midpoint_circle({3, 4}, 0)), (PixelList{{3, 4}}));
  EXPECT_EQ(as_set(midpoint_circle({0, 0}, 1)), (PixelList{{-1, 0}, {0, -1}, {0, 1}, {1, 0}}));
  // R = 2: h = −1 → E (1,2), h = 2 → SE (2,1).
  EXPECT_EQ(as_set(midpoint_circle({0, 0}, 2)), symmetric8({{0, 2}, {1, 2}, {2, 1}}));
  // R = 5: h = −4 E, −1 E, 4 SE, 3 SE: (0,5) (1,5) (2,5) (3,4) (4,3); 28 pixels.
  DecisionTrace t;
  const PixelList l5 = midpoint_circle({-7, 2}, 5, &t);
  EXPECT_EQ(as_set(l5), as_set(shifted(symmetric8({{0, 5}, {1, 5}, {2, 5}, {3, 4}, {4, 3}}), -7, 2)));
  EXPECT_EQ(l5.size(), 28u);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].d, -4);
  EXPECT_EQ(t[1].d, -1);
  EXPECT_EQ(t[2].d, 4);
  EXPECT_EQ(t[3].d, 3);
  EXPECT_EQ((Pixel{t[3].x, t[3].y}), (Pixel{-7 + 4, 2 + 3})) << "trace points are absolute";
}

TEST(MidpointCircle, EqualsTheMidpointRuleInClosedForm) {
  // Second method, no recurrence: the algorithm keeps y while F(x, y − ½) < 0, so in the octant
  // y(x) is the smallest y with (y + ½)² ≥ R² − x², i.e. (2y + 1)² ≥ 4(R² − x²); it stops after
  // the first x with y(x) ≤ x.
  for (int r = 0; r <= 300; ++r) {
    PixelList octant;
    for (long long x = 0;; ++x) {
      long long y = 0;
      while ((2 * y + 1) * (2 * y + 1) < 4 * (static_cast<long long>(r) * r - x * x)) ++y;
      octant.push_back({static_cast<int>(x), static_cast<int>(y)});
      if (y <= x) break;
    }
    ASSERT_EQ(as_set(midpoint_circle({0, 0}, r)), symmetric8(octant)) << "R = " << r;
  }
}

TEST(MidpointCircle, SymmetricConnectedAndClosed) {
  for (int r = 1; r <= 120; ++r) {
    const PixelList l = midpoint_circle({0, 0}, r);
    const PixelList s = as_set(l);
    EXPECT_EQ(s.size(), l.size()) << "duplicates, R = " << r;
    for (const Pixel& p : s) {
      EXPECT_TRUE(std::binary_search(s.begin(), s.end(), Pixel{p.y, p.x})) << "R " << r << " pixel " << p.x << "," << p.y;
      EXPECT_TRUE(std::binary_search(s.begin(), s.end(), Pixel{-p.x, p.y})) << "R " << r;
      EXPECT_TRUE(std::binary_search(s.begin(), s.end(), Pixel{p.x, -p.y})) << "R " << r;
      // Every pixel is within half a pixel of the circle along its steep direction: |x²+y²−R²| < R + ½.
      EXPECT_LT(std::abs(p.x * p.x + p.y * p.y - r * r), r + 1) << "R " << r;
    }
    EXPECT_EQ(components_8(l), 1) << "gap, R = " << r;
    for (int n : neighbour_counts_8(l)) EXPECT_GE(n, 2) << "open end, R = " << r;
  }
}

TEST(ExplicitCircle, RoundsTheSquareRootAndLeavesGapsWhereSteep) {
  // y = round(√(R² − x²)): R = 5 → 5, 5, 5, 4, 3, 0.
  EXPECT_EQ(as_set(explicit_circle({0, 0}, 5)),
            as_set(PixelList{{0, 5}, {0, -5}, {1, 5}, {-1, 5}, {1, -5}, {-1, -5}, {2, 5}, {-2, 5}, {2, -5}, {-2, -5},
                             {3, 4}, {-3, 4}, {3, -4}, {-3, -4}, {4, 3}, {-4, 3}, {4, -3}, {-4, -3},
                             {5, 0}, {-5, 0}}));
  for (int r = 0; r <= 400; ++r) {
    PixelList expected;
    for (int x = 0; x <= r; ++x) {
      const int y = static_cast<int>(std::lround(std::sqrt(static_cast<double>(r * r - x * x))));
      for (int sx : {1, -1})
        for (int sy : {1, -1}) expected.push_back({sx * x, sy * y});
    }
    const PixelList l = explicit_circle({0, 0}, r);
    ASSERT_EQ(as_set(l), as_set(expected)) << "R = " << r;
    EXPECT_EQ(unique_in_order(l).size(), l.size());
  }
  // One pixel per column: near (±R, 0) the circle is steep and the columns leave gaps.
  EXPECT_GT(components_8(explicit_circle({0, 0}, 10)), 1);
  EXPECT_EQ(components_8(explicit_circle({0, 0}, 1)), 1);
  EXPECT_EQ(components_8(explicit_circle({0, 0}, 2)), 4);  // y = 2, 2, 0: (2,0) is cut off
}

TEST(PolygonCircle, VerticesJoinedByBresenham) {
  // N = 4, R = 3: vertices (3,0) (0,3) (−3,0) (0,−3) (cos 90° is 6e-17, rounding to 0).
  const PixelList v = circle_polygon_vertices({0, 0}, 3, 4);
  EXPECT_EQ(v, (PixelList{{3, 0}, {0, 3}, {-3, 0}, {0, -3}}));
  PixelList expected;
  for (int k = 0; k < 4; ++k) {
    const PixelList e = bresenham_line(v[k], v[(k + 1) % 4]);
    expected.insert(expected.end(), e.begin(), e.end());
  }
  EXPECT_EQ(as_set(polygon_circle({0, 0}, 3, 4)), as_set(expected));
  EXPECT_EQ(polygon_circle({0, 0}, 3, 4).size(), 12u);  // the diamond |x| + |y| = 3
  // Default N = 64; every vertex lies on the result, which is a closed 8-connected curve.
  const PixelList c = polygon_circle({5, -5}, 40);
  const PixelList s = as_set(c);
  EXPECT_EQ(s.size(), c.size());
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * std::numbers::pi * k / 64;
    const Pixel p{static_cast<int>(std::round(5 + 40 * std::cos(t))), static_cast<int>(std::round(-5 + 40 * std::sin(t)))};
    EXPECT_TRUE(std::binary_search(s.begin(), s.end(), p)) << "vertex " << k;
  }
  EXPECT_EQ(components_8(c), 1);
  EXPECT_THROW(polygon_circle({0, 0}, 5, 2), Error);
  EXPECT_THROW(polygon_circle({0, 0}, 5, kMaxCircleSegments + 1), Error);
}

TEST(Circles, BadInputIsAnError) {
  EXPECT_THROW(midpoint_circle({0, 0}, -1), Error);
  EXPECT_THROW(midpoint_circle({0, 0}, 1000001), Error);
  EXPECT_THROW(explicit_circle({1000001, 0}, 1), Error);
  EXPECT_THROW(polygon_circle({0, -1000001}, 1), Error);
  EXPECT_NO_THROW(midpoint_circle({-1000000, 1000000}, 3));
}

// The per-row extent of a pixel set: row y → [min x, max x].
std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> row_extents(const PixelList& l) {
  std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> rows;
  for (const Pixel& p : l) {
    auto [it, fresh] = rows.try_emplace(p.y, p.x, p.x);
    if (!fresh) {
      it->second.first = std::min(it->second.first, p.x);
      it->second.second = std::max(it->second.second, p.x);
    }
  }
  return rows;
}

TEST(MidpointCircle, CanvasOutlineAndFillMatchTheList) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> c(-20, 80), rr(0, 45), s(0, 60);
  for (int k = 0; k < 600; ++k) {
    const Pixel centre{c(rng), c(rng)};
    const int r = rr(rng);
    Canvas outline(64, 60), disc(64, 60);
    LatticeRect rect = k % 3 == 0 ? outline.bounds() : LatticeRect{s(rng), s(rng), s(rng), s(rng)};
    if (rect.xmin > rect.xmax) std::swap(rect.xmin, rect.xmax);
    if (rect.ymin > rect.ymax) std::swap(rect.ymin, rect.ymax);
    outline.set_scissor(rect);
    disc.set_scissor(rect);
    draw_midpoint_circle(outline, centre, r, kWhite8);
    fill_midpoint_circle(disc, centre, r, kWhite8);
    const PixelList l = midpoint_circle(centre, r);
    const PixelList set = as_set(l);
    const auto rows = row_extents(l);
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 64; ++x) {
        const bool in = outline.scissor().contains(x, y);
        const bool on = std::binary_search(set.begin(), set.end(), Pixel{x, y});
        ASSERT_EQ(outline.at(x, y) == kWhite8, in && on) << "outline pixel " << x << "," << y << " R " << r;
        const auto it = rows.find(y);
        const bool filled = it != rows.end() && x >= it->second.first && x <= it->second.second;
        ASSERT_EQ(disc.at(x, y) == kWhite8, in && filled) << "disc pixel " << x << "," << y << " R " << r;
      }
  }
}

// The outline's path for circles wholly inside the scissor (row pointers, no tests) against the
// pixel list, for every radius up to 150 at a centre that just fits, and for the circle touching
// each side of the canvas.
TEST(MidpointCircle, WhollyInsideOutlineMatchesTheList) {
  for (int r = 0; r <= 150; ++r) {
    const int side = 2 * r + 3;
    for (const Pixel centre : {Pixel{r + 1, r + 1}, Pixel{r, r}, Pixel{r + 2, r + 2}}) {
      Canvas outline(side, side);
      draw_midpoint_circle(outline, centre, r, kWhite8);
      const PixelList set = as_set(midpoint_circle(centre, r));
      std::size_t lit = 0;
      for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
          const bool on = std::binary_search(set.begin(), set.end(), Pixel{x, y});
          lit += outline.at(x, y) == kWhite8;
          ASSERT_EQ(outline.at(x, y) == kWhite8, on) << "pixel " << x << "," << y << " R " << r;
        }
      ASSERT_EQ(lit, set.size()) << "R " << r;
    }
  }
}

TEST(MidpointCircle, DiscAreaIsAboutPiRSquared) {
  for (int r : {10, 50, 200}) {
    Canvas c(2 * r + 1, 2 * r + 1);
    fill_midpoint_circle(c, {r, r}, r, kWhite8);
    const double area = static_cast<double>(c.count_not(kBlack8));
    EXPECT_NEAR(area / (std::numbers::pi * r * r), 1.0, 2.5 / r) << "R " << r;
  }
}

}  // namespace
}  // namespace softgfx

namespace softgfx {
namespace {

TEST(Circles, CanvasPathsOfTheOtherMethodsMatchTheLists) {
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> c(-10, 60), rr(0, 40), s(0, 50), n(3, 40);
  for (int k = 0; k < 300; ++k) {
    const Pixel centre{c(rng), c(rng)};
    const int r = rr(rng), segments = n(rng);
    LatticeRect rect{s(rng), s(rng), s(rng), s(rng)};
    if (rect.xmin > rect.xmax) std::swap(rect.xmin, rect.xmax);
    if (rect.ymin > rect.ymax) std::swap(rect.ymin, rect.ymax);
    Canvas e(52, 50), p(52, 50);
    e.set_scissor(rect);
    p.set_scissor(rect);
    draw_explicit_circle(e, centre, r, kWhite8);
    draw_polygon_circle(p, centre, r, segments, kWhite8);
    const PixelList le = as_set(explicit_circle(centre, r)), lp = as_set(polygon_circle(centre, r, segments));
    for (int y = 0; y < 50; ++y)
      for (int x = 0; x < 52; ++x) {
        const bool in = rect.contains(x, y);
        ASSERT_EQ(e.at(x, y) == kWhite8, in && std::binary_search(le.begin(), le.end(), Pixel{x, y}))
            << "explicit, pixel " << x << "," << y;
        ASSERT_EQ(p.at(x, y) == kWhite8, in && std::binary_search(lp.begin(), lp.end(), Pixel{x, y}))
            << "polygon, pixel " << x << "," << y;
      }
  }
}

TEST(Circles, AlgorithmNameTableRoundTrips) {
  testing::expect_name_table_round_trips(
      kCircleAlgoNames, {CircleAlgo::Midpoint, CircleAlgo::Explicit, CircleAlgo::Polygon},
      [](const std::string& t) { return parse_enum(kCircleAlgoNames, t, "algo"); },
      [](CircleAlgo a) { return enum_c_name(kCircleAlgoNames, a); });
  EXPECT_EQ(enum_choices(kCircleAlgoNames), "midpoint, explicit or polygon");
}

TEST(Circles, PolygonSidesOutOfRangeNameTheParameter) {
  for (int segments : {2, 100001}) {
    try {
      circle_polygon_vertices({0, 0}, 10, segments);
      FAIL() << "no error for " << segments;
    } catch (const Error& e) {
      EXPECT_EQ(e.field(), "segments");
      EXPECT_EQ(e.detail(), std::to_string(segments) + " is out of range (3..100000)");
    }
  }
}
}  // namespace
}  // namespace softgfx
