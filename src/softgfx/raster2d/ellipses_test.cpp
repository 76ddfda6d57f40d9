#include <softgfx/raster2d/ellipses.h>

#include <gtest/gtest.h>

#include <map>
#include <random>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

PixelList symmetric4(const PixelList& quadrant) {
  PixelList out;
  for (const Pixel& p : quadrant)
    for (int sx : {1, -1})
      for (int sy : {1, -1}) out.push_back({sx * p.x, sy * p.y});
  return as_set(out);
}

TEST(MidpointEllipse, EightBySixByHand) {
  // A = 8, B = 6: d1 = 36 − 64·6 + 64/4 = −332; E adds 36(2x + 3), SE adds that + 64(2 − 2y).
  // Region 1: −332 E, −224 E, −44 E, 208 SE, −108 E, 288 SE, reaching (6,4) where
  // A²(y − ½) = 224 ≤ B²(x + 1) = 252.  d2 = 36·6.5² + 64·3² − 64·36 = −207: SE, −23 SE,
  // 361 S, 297 S.  (Hearn & Baker's version of this example switches regions one step later
  // and reports the same pixels and d2 = −23 at (7,3).)
  DecisionTrace t;
  const PixelList l = midpoint_ellipse({0, 0}, 8, 6, &t);
  const PixelList quadrant{{0, 6}, {1, 6}, {2, 6}, {3, 6}, {4, 5}, {5, 5}, {6, 4}, {7, 3}, {8, 2}, {8, 1}, {8, 0}};
  EXPECT_EQ(as_set(l), symmetric4(quadrant));
  EXPECT_EQ(unique_in_order(l).size(), l.size());
  const double d[] = {-332, -224, -44, 208, -108, 288, -207, -23, 361, 297};
  const char* steps[] = {"E", "E", "E", "SE", "E", "SE", "SE", "SE", "S", "S"};
  const int regions[] = {1, 1, 1, 1, 1, 1, 2, 2, 2, 2};
  ASSERT_EQ(t.size(), 10u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].d, d[i]) << "step " << i;
    EXPECT_EQ(t[i].step, steps[i]) << "step " << i;
    EXPECT_EQ(t[i].region, regions[i]) << "step " << i;
    EXPECT_EQ((Pixel{t[i].x, t[i].y}), quadrant[i + 1]) << "step " << i;
  }
}

TEST(MidpointEllipse, QuarterValuedDecisions) {
  // A = 3, B = 2: d1 = 4 − 18 + 9/4 = −11.75 E (adds 12), 0.25 SE to (2,1) where
  // A²(y − ½) = 4.5 ≤ B²·3 = 12; d2 = 4·2.5² + 0 − 36 = −11 SE to (3,0).
  DecisionTrace t;
  const PixelList l = midpoint_ellipse({10, 20}, 3, 2, &t);
  PixelList q{{0, 2}, {1, 2}, {2, 1}, {3, 0}};
  PixelList expected = symmetric4(q);
  for (Pixel& p : expected) p = {p.x + 10, p.y + 20};
  EXPECT_EQ(as_set(l), as_set(expected));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].d, -11.75);
  EXPECT_EQ(t[1].d, 0.25);
  EXPECT_EQ(t[1].step, "SE");
  EXPECT_EQ(t[2].d, -11);
  EXPECT_EQ(t[2].region, 2);
  EXPECT_EQ((Pixel{t[2].x, t[2].y}), (Pixel{13, 20}));
}

TEST(MidpointEllipse, FlatEllipseIsFinishedAlongTheAxis) {
  // A = 10, B = 1: region 1 runs E along y = 1 (d1 = 1 − 100 + 25 = −74, −71, ..., −11, 6)
  // and takes SE from (8,1) to (9,0); region 2 has nothing to do at y = 0, so (10,0) is added.
  DecisionTrace t;
  const PixelList l = midpoint_ellipse({0, 0}, 10, 1, &t);
  PixelList q;
  for (int x = 0; x <= 8; ++x) q.push_back({x, 1});
  q.push_back({9, 0});
  q.push_back({10, 0});
  EXPECT_EQ(as_set(l), symmetric4(q));
  ASSERT_EQ(t.size(), 10u);
  EXPECT_EQ(t[0].d, -74);
  EXPECT_EQ(t[8].d, 6);
  EXPECT_EQ(t[8].step, "SE");
  EXPECT_FALSE(t[9].has_d);
  EXPECT_EQ((Pixel{t[9].x, t[9].y}), (Pixel{10, 0}));
  // A = 5, B = 1 reaches (5,0) by itself: −17.75 E, −14.75 E, −9.75 E, −2.75 E, 6.25 SE.
  EXPECT_EQ(as_set(midpoint_ellipse({0, 0}, 5, 1)), symmetric4({{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 0}}));
}

TEST(MidpointEllipse, DegenerateAxesDrawSegments) {
  EXPECT_EQ(as_set(midpoint_ellipse({1, 1}, 0, 0)), (PixelList{{1, 1}}));
  EXPECT_EQ(as_set(midpoint_ellipse({0, 0}, 3, 0)), (PixelList{{-3, 0}, {-2, 0}, {-1, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(as_set(midpoint_ellipse({0, 0}, 0, 2)), (PixelList{{0, -2}, {0, -1}, {0, 0}, {0, 1}, {0, 2}}));
  EXPECT_THROW(midpoint_ellipse({0, 0}, -1, 2), Error);
  EXPECT_THROW(midpoint_ellipse({0, 0}, 2, -1), Error);
  EXPECT_THROW(midpoint_ellipse({0, 0}, 32768, 2), Error);
  EXPECT_THROW(midpoint_ellipse({0, 1000001}, 2, 2), Error);
}

// Second method: the contract's rules with every decision evaluated directly from
// F(x, y) = B²x² + A²y² − A²B² at the midpoint (×4 to stay integral), no increments.
PixelList direct_quadrant(long long a, long long b) {
  auto f4 = [&](long long x2, long long y2) {  // 4·F(x2/2, y2/2)
    return b * b * x2 * x2 + a * a * y2 * y2 - 4 * a * a * b * b;
  };
  PixelList q;
  long long x = 0, y = b;
  q.push_back({0, static_cast<int>(b)});
  while (a * a * (2 * y - 1) > 2 * b * b * (x + 1)) {
    if (f4(2 * x + 2, 2 * y - 1) >= 0) --y;  // F(x + 1, y − ½) ≥ 0: SE (ties SE)
    ++x;
    q.push_back({static_cast<int>(x), static_cast<int>(y)});
  }
  while (y > 0) {
    if (f4(2 * x + 1, 2 * y - 2) < 0) ++x;  // F(x + ½, y − 1) < 0: SE (ties S)
    --y;
    q.push_back({static_cast<int>(x), static_cast<int>(y)});
  }
  while (x < a) q.push_back({static_cast<int>(++x), 0});
  return q;
}

TEST(MidpointEllipse, IncrementsAgreeWithDirectEvaluation) {
  for (int a = 1; a <= 70; ++a)
    for (int b = 1; b <= 70; ++b)
      ASSERT_EQ(as_set(midpoint_ellipse({0, 0}, a, b)), symmetric4(direct_quadrant(a, b))) << "A " << a << " B " << b;
  for (auto [a, b] : {std::pair{32767, 32767}, {32767, 1}, {1, 32767}, {30000, 12345}})
    ASSERT_EQ(as_set(midpoint_ellipse({0, 0}, a, b)), symmetric4(direct_quadrant(a, b))) << "A " << a << " B " << b;
}

TEST(MidpointEllipse, NoDecisionIsEverATie) {
  // 4·d1 = (2B(x+1))² + (A(2y−1))² − (2AB)² and 4·d2 = (B(2x+1))² + (2A(y−1))² − (2AB)²:
  // a sum of two squares with equal 2-adic valuation has an odd valuation, (2AB)² an even one,
  // and unequal valuations cannot cancel down to (2AB)², so d = 0 never happens for integer A, B
  // (the tie rules are there for completeness).
  for (int a = 1; a <= 120; ++a)
    for (int b = 1; b <= 120; ++b) {
      DecisionTrace t;
      midpoint_ellipse({0, 0}, a, b, &t);
      for (const DecisionStep& s : t)
        if (s.has_d) {
          ASSERT_NE(s.d, 0) << "A " << a << " B " << b;
        }
    }
}

TEST(MidpointEllipse, SymmetricConnectedWithTheFourVertices) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> ax(1, 150);
  for (int k = 0; k < 300; ++k) {
    const int a = ax(rng), b = ax(rng);
    const PixelList l = midpoint_ellipse({0, 0}, a, b);
    const PixelList s = as_set(l);
    EXPECT_EQ(s.size(), l.size()) << "duplicates, A " << a << " B " << b;
    for (const Pixel v : {Pixel{a, 0}, Pixel{-a, 0}, Pixel{0, b}, Pixel{0, -b}})
      EXPECT_TRUE(std::binary_search(s.begin(), s.end(), v)) << "vertex " << v.x << "," << v.y;
    for (const Pixel& p : s) {
      EXPECT_TRUE(std::binary_search(s.begin(), s.end(), Pixel{-p.x, p.y}));
      EXPECT_TRUE(std::binary_search(s.begin(), s.end(), Pixel{p.x, -p.y}));
    }
    EXPECT_EQ(components_8(l), 1) << "gap, A " << a << " B " << b;
    // A closed curve: every pixel has two neighbours, except that a flat ellipse's two halves
    // meet in a spike along the axis (the finish points) whose tip (±A, 0) has one.
    const std::vector<int> n = neighbour_counts_8(l);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool tip = (s[i].y == 0 && std::abs(s[i].x) == a) || (s[i].x == 0 && std::abs(s[i].y) == b);
      EXPECT_GE(n[i], tip ? 1 : 2) << "open end at " << s[i].x << "," << s[i].y << ", A " << a << " B " << b;
    }
  }
}

TEST(MidpointEllipse, CanvasOutlineAndFillMatchTheList) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> c(-20, 80), ax(0, 45), s(0, 60);
  for (int k = 0; k < 500; ++k) {
    const Pixel centre{c(rng), c(rng)};
    const int a = ax(rng), b = ax(rng);
    Canvas outline(64, 60), disc(64, 60);
    LatticeRect rect = k % 3 == 0 ? outline.bounds() : LatticeRect{s(rng), s(rng), s(rng), s(rng)};
    if (rect.xmin > rect.xmax) std::swap(rect.xmin, rect.xmax);
    if (rect.ymin > rect.ymax) std::swap(rect.ymin, rect.ymax);
    outline.set_scissor(rect);
    disc.set_scissor(rect);
    draw_midpoint_ellipse(outline, centre, a, b, kWhite8);
    fill_midpoint_ellipse(disc, centre, a, b, kWhite8);
    const PixelList set = as_set(midpoint_ellipse(centre, a, b));
    std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> rows;
    for (const Pixel& p : set) {
      auto [it, fresh] = rows.try_emplace(p.y, p.x, p.x);
      it->second.first = std::min(it->second.first, p.x);
      it->second.second = std::max(it->second.second, p.x);
    }
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 64; ++x) {
        const bool in = outline.scissor().contains(x, y);
        const bool on = std::binary_search(set.begin(), set.end(), Pixel{x, y});
        ASSERT_EQ(outline.at(x, y) == kWhite8, in && on) << "outline pixel " << x << "," << y;
        const auto it = rows.find(y);
        const bool filled = it != rows.end() && x >= it->second.first && x <= it->second.second;
        ASSERT_EQ(disc.at(x, y) == kWhite8, in && filled) << "fill pixel " << x << "," << y;
      }
  }
}

}  // namespace
}  // namespace softgfx
