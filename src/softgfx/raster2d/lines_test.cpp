#include <softgfx/raster2d/lines.h>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <cstdlib>
#include <random>
#include <sstream>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

std::string show(const PixelList& l) {
  std::ostringstream s;
  for (const Pixel& p : l) s << "(" << p.x << "," << p.y << ")";
  return s.str();
}

PixelList shifted(PixelList l, int dx, int dy) {
  for (Pixel& p : l) p = {p.x + dx, p.y + dy};
  return l;
}

// Hand-worked: (0,0)→(5,2) has dx = 5, dy = 2, d = 2·2 − 5 = −1, i_neg = 4, i_pos = −6:
// d = −1 E, 3 NE, −3 E, 1 NE, −5 E.  The other octants are its reflections, walked from P0.
struct OctantCase {
  int octant;
  Pixel p1;
  PixelList expected;
};

const OctantCase kOctants[] = {
    {0, {5, 2}, {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}},
    {1, {2, 5}, {{0, 0}, {0, 1}, {1, 2}, {1, 3}, {2, 4}, {2, 5}}},
    {2, {-2, 5}, {{0, 0}, {0, 1}, {-1, 2}, {-1, 3}, {-2, 4}, {-2, 5}}},
    {3, {-5, 2}, {{0, 0}, {-1, 0}, {-2, 1}, {-3, 1}, {-4, 2}, {-5, 2}}},
    {4, {-5, -2}, {{0, 0}, {-1, 0}, {-2, -1}, {-3, -1}, {-4, -2}, {-5, -2}}},
    {5, {-2, -5}, {{0, 0}, {0, -1}, {-1, -2}, {-1, -3}, {-2, -4}, {-2, -5}}},
    {6, {2, -5}, {{0, 0}, {0, -1}, {1, -2}, {1, -3}, {2, -4}, {2, -5}}},
    {7, {5, -2}, {{0, 0}, {1, 0}, {2, -1}, {3, -1}, {4, -2}, {5, -2}}},
};

TEST(Bresenham, HandWorkedEveryOctant) {
  for (const auto& c : kOctants) {
    EXPECT_EQ(bresenham_line({0, 0}, c.p1), c.expected) << "octant " << c.octant << ": got "
                                                        << show(bresenham_line({0, 0}, c.p1));
    // The same line away from the origin is the same pattern, translated.
    EXPECT_EQ(bresenham_line({10, -7}, {10 + c.p1.x, -7 + c.p1.y}), shifted(c.expected, 10, -7))
        << "octant " << c.octant << " translated";
  }
}

TEST(Bresenham, HandWorkedDecisionTrace) {
  // (0,0)→(7,3): d = 2·3 − 7 = −1, E adds 6, NE adds 2·(3 − 7) = −8.
  DecisionTrace t;
  const PixelList l = bresenham_line({0, 0}, {7, 3}, &t);
  EXPECT_EQ(l, (PixelList{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}, {6, 3}, {7, 3}})) << show(l);
  const double d[] = {-1, 5, -3, 3, -5, 1, -7};
  const char* step[] = {"E", "NE", "E", "NE", "E", "NE", "E"};
  ASSERT_EQ(t.size(), 7u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].d, d[i]) << "step " << i;
    EXPECT_EQ(t[i].step, step[i]) << "step " << i;
    EXPECT_EQ((Pixel{t[i].x, t[i].y}), l[i + 1]) << "step " << i;
  }
  // Compass names in a steep octant walked downward-left (octant 5).
  DecisionTrace t5;
  bresenham_line({0, 0}, {-2, -5}, &t5);
  EXPECT_EQ(t5[0].move, "S");
  EXPECT_EQ(t5[1].move, "SW");
}

TEST(Bresenham, TiesStayOnTheMajorAxis) {
  // (0,0)→(4,2): d = 0 at x = 1 and x = 3, where the midpoint lies on the ideal line y = x/2.
  DecisionTrace t;
  EXPECT_EQ(bresenham_line({0, 0}, {4, 2}, &t), (PixelList{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
  EXPECT_EQ(t[0].d, 0);
  EXPECT_EQ(t[0].step, "E");
  EXPECT_EQ(t[2].d, 0);
  EXPECT_EQ(t[2].step, "E");
  // Walked the other way the ties stay on the other side: the rule applies to the walk from P0.
  EXPECT_EQ(bresenham_line({4, 2}, {0, 0}), (PixelList{{4, 2}, {3, 2}, {2, 1}, {1, 1}, {0, 0}}));
  // Steep and mirrored ties.
  EXPECT_EQ(bresenham_line({0, 0}, {1, 2}), (PixelList{{0, 0}, {0, 1}, {1, 2}}));
  EXPECT_EQ(bresenham_line({0, 0}, {1, -2}), (PixelList{{0, 0}, {0, -1}, {1, -2}}));
  EXPECT_EQ(bresenham_line({0, 0}, {-2, 1}), (PixelList{{0, 0}, {-1, 0}, {-2, 1}}));
  EXPECT_EQ(bresenham_line({0, 0}, {-2, -1}), (PixelList{{0, 0}, {-1, 0}, {-2, -1}}));
}

TEST(Bresenham, AxisAlignedDiagonalAndPoint) {
  EXPECT_EQ(bresenham_line({2, 3}, {2, 3}), (PixelList{{2, 3}}));
  EXPECT_EQ(bresenham_line({0, 0}, {3, 0}), (PixelList{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(bresenham_line({0, 0}, {0, -3}), (PixelList{{0, 0}, {0, -1}, {0, -2}, {0, -3}}));
  EXPECT_EQ(bresenham_line({0, 0}, {-3, 3}), (PixelList{{0, 0}, {-1, 1}, {-2, 2}, {-3, 3}}));
}

// The contract's rule stated without the recurrence: after i major steps the minor offset v is
// the lattice value nearest to i·minor/major, a tie (i·minor/major = v + ½) staying at v:
// major·(2v − 1) < 2·i·minor ≤ major·(2v + 1).
void expect_nearest_with_ties_down(Pixel p0, Pixel p1, const PixelList& l) {
  const long long dx = std::llabs(static_cast<long long>(p1.x) - p0.x);
  const long long dy = std::llabs(static_cast<long long>(p1.y) - p0.y);
  const bool xm = dx >= dy;
  const long long major = xm ? dx : dy, minor = xm ? dy : dx;
  ASSERT_EQ(l.size(), static_cast<std::size_t>(major + 1)) << "one pixel per major step";
  EXPECT_EQ(l.front(), p0);
  EXPECT_EQ(l.back(), p1);
  for (long long i = 0; i <= major; ++i) {
    const Pixel p = l[static_cast<std::size_t>(i)];
    const long long a = xm ? std::llabs(static_cast<long long>(p.x) - p0.x) : std::llabs(static_cast<long long>(p.y) - p0.y);
    const long long v = xm ? std::llabs(static_cast<long long>(p.y) - p0.y) : std::llabs(static_cast<long long>(p.x) - p0.x);
    ASSERT_EQ(a, i) << "pixel " << i << " of " << p0.x << "," << p0.y << "->" << p1.x << "," << p1.y;
    if (major > 0) {
      EXPECT_LT(major * (2 * v - 1), 2 * i * minor) << "pixel " << i;
      EXPECT_LE(2 * i * minor, major * (2 * v + 1)) << "pixel " << i;
    }
    if (i > 0) {
      const Pixel q = l[static_cast<std::size_t>(i - 1)];
      EXPECT_LE(std::abs(p.x - q.x), 1);
      EXPECT_LE(std::abs(p.y - q.y), 1);
    }
  }
}

TEST(Bresenham, RandomLinesAreNearestWithTiesTowardP0) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(-60, 60);
  for (int k = 0; k < 3000; ++k) {
    const Pixel p0{c(rng), c(rng)}, p1{c(rng), c(rng)};
    const PixelList l = bresenham_line(p0, p1);
    expect_nearest_with_ties_down(p0, p1, l);
    EXPECT_EQ(components_8(l), 1);
    EXPECT_EQ(unique_in_order(l).size(), l.size()) << "duplicates";
    for (long long i = 0; i < static_cast<long long>(l.size()); ++i)
      ASSERT_EQ(bresenham_pixel_at(p0, p1, i), l[static_cast<std::size_t>(i)]) << "closed form, step " << i;
  }
  // Long lines at the contract's coordinate limit (decision values near 4e12).
  expect_nearest_with_ties_down({-1000000, 999999}, {1000000, -1000000}, bresenham_line({-1000000, 999999}, {1000000, -1000000}));
  expect_nearest_with_ties_down({-1000000, -3}, {1000000, 77777}, bresenham_line({-1000000, -3}, {1000000, 77777}));
}

TEST(Bresenham, SymmetricUnderReflectionsOfTheWalk) {
  // Reflecting the line (x → −x, y → −y, x ↔ y) reflects its pixels: the tie rule is the same in
  // every octant.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> c(-40, 40);
  for (int k = 0; k < 500; ++k) {
    const Pixel p0{c(rng), c(rng)}, p1{c(rng), c(rng)};
    const PixelList l = bresenham_line(p0, p1);
    PixelList mx, my, sw;
    for (const Pixel& p : l) {
      mx.push_back({-p.x, p.y});
      my.push_back({p.x, -p.y});
      sw.push_back({p.y, p.x});
    }
    EXPECT_EQ(bresenham_line({-p0.x, p0.y}, {-p1.x, p1.y}), mx);
    EXPECT_EQ(bresenham_line({p0.x, -p0.y}, {p1.x, -p1.y}), my);
    if (std::abs(p1.x - p0.x) != std::abs(p1.y - p0.y)) {  // |dx| = |dy| picks x as major both ways
      EXPECT_EQ(bresenham_line({p0.y, p0.x}, {p1.y, p1.x}), sw);
    }
  }
}

TEST(Dda, WithinHalfAPixelAlongTheMinorAxis) {
  EXPECT_EQ(dda_line({0, 0}, {5, 2}), (PixelList{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> c(-500, 500);
  auto check = [](Pixel p0, Pixel p1) {
    const PixelList l = dda_line(p0, p1);
    const long long dx = static_cast<long long>(p1.x) - p0.x, dy = static_cast<long long>(p1.y) - p0.y;
    const bool xm = std::llabs(dx) >= std::llabs(dy);
    const long long major = std::max(std::llabs(dx), std::llabs(dy));
    ASSERT_EQ(l.size(), static_cast<std::size_t>(major + 1));
    EXPECT_EQ(l.back(), p1);
    for (long long i = 0; i <= major; ++i) {
      const Pixel p = l[static_cast<std::size_t>(i)];
      // Ideal minor coordinate at step i is min0 + i·Δminor/major; |chosen − ideal| ≤ ½, exactly.
      const long long chosen = xm ? p.y - p0.y : p.x - p0.x;
      const long long dminor = xm ? dy : dx;
      const long long along = xm ? std::llabs(p.x - static_cast<long long>(p0.x)) : std::llabs(p.y - static_cast<long long>(p0.y));
      ASSERT_EQ(along, i);
      if (major > 0) {
        ASSERT_LE(std::llabs(2 * (chosen * major - i * dminor)), major) << "pixel " << i;
      }
      if (i > 0) {  // 8-connected: each step moves at most one along each axis
        const Pixel q = l[static_cast<std::size_t>(i - 1)];
        ASSERT_LE(std::abs(p.x - q.x), 1) << "pixel " << i;
        ASSERT_LE(std::abs(p.y - q.y), 1) << "pixel " << i;
      }
    }
    if (l.size() < 10000) {
      EXPECT_EQ(components_8(l), 1);
    }
  };
  for (int k = 0; k < 2000; ++k) check({c(rng), c(rng)}, {c(rng), c(rng)});
  check({-1000000, -999999}, {1000000, 333333});
  check({-1000000, 1000000}, {999999, -1000000});
  check({3, 4}, {3, 4});
}

TEST(Bresenham, AnalyticClippingGivesTheScissoredPixels) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> c(-30, 70), r(0, 40);
  for (int k = 0; k < 4000; ++k) {
    Canvas a(41, 37), s(41, 37);
    const int x0 = r(rng), y0 = r(rng);
    const LatticeRect rect{x0, y0, x0 + r(rng) / 2, y0 + r(rng) / 2};
    a.set_scissor(rect);
    s.set_scissor(rect);
    const Pixel p0{c(rng), c(rng)}, p1{c(rng), c(rng)};
    draw_bresenham_line(a, p0, p1, kWhite8, ClipMode::Analytic);
    draw_bresenham_line(s, p0, p1, kWhite8, ClipMode::Scissor);
    ASSERT_TRUE(a == s) << "line " << p0.x << "," << p0.y << " -> " << p1.x << "," << p1.y << " rect "
                        << rect.xmin << "," << rect.ymin << "," << rect.xmax << "," << rect.ymax;
    // And the scissored pixels are the pixel list's points inside the rectangle.
    std::size_t inside = 0;
    for (const Pixel& p : bresenham_line(p0, p1)) inside += a.scissor().contains(p) ? 1 : 0;
    ASSERT_EQ(a.count_not(kBlack8), inside);
    // The analytic step range agrees with a brute-force scan of the walk.
    const PixelList l = bresenham_line(p0, p1);
    long long first = -1, last = -1;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (a.scissor().contains(l[i])) {
        if (first < 0) first = static_cast<long long>(i);
        last = static_cast<long long>(i);
      }
    const auto range = clip_bresenham_steps(p0, p1, a.scissor());
    ASSERT_EQ(range.has_value(), first >= 0);
    if (range) {
      EXPECT_EQ(range->first, first);
      EXPECT_EQ(range->last, last);
    }
  }
}

TEST(Dda, CanvasPathMatchesTheList) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> c(-20, 60), r(0, 40);
  for (int k = 0; k < 500; ++k) {
    Canvas cv(41, 41);
    const int x0 = r(rng), y0 = r(rng);
    cv.set_scissor({x0, y0, x0 + r(rng) / 2, y0 + r(rng) / 2});
    const Pixel p0{c(rng), c(rng)}, p1{c(rng), c(rng)};
    draw_dda_line(cv, p0, p1, kWhite8);
    const PixelList l = as_set(dda_line(p0, p1));
    for (int y = 0; y < 41; ++y)
      for (int x = 0; x < 41; ++x)
        ASSERT_EQ(cv.at(x, y) == kWhite8, cv.scissor().contains(x, y) && std::binary_search(l.begin(), l.end(), Pixel{x, y}))
            << "pixel " << x << "," << y;
  }
}

TEST(Bresenham, FarEndpointsAreClippedNotWalked) {
  // A line across the canvas with endpoints far outside: only the visible part is walked.
  Canvas a(100, 100), s(100, 100);
  const Pixel p0{-400000000, -399999950}, p1{400000000, 400000070};
  draw_bresenham_line(a, p0, p1, kWhite8, ClipMode::Analytic);
  // |dy| = 800000020 > |dx|: y is the major axis, step i is at y = p0.y + i.
  std::size_t lit = 0;
  for (int y = 0; y < 100; ++y) {
    const Pixel q = bresenham_pixel_at(p0, p1, static_cast<long long>(y) - p0.y);
    ASSERT_EQ(q.y, y);
    const bool on = q.x >= 0 && q.x < 100;
    for (int x = 0; x < 100; ++x) ASSERT_EQ(a.at(x, y) == kWhite8, on && x == q.x) << "pixel " << x << "," << y;
    lit += on ? 1 : 0;
  }
  EXPECT_EQ(lit, 40u);  // x ≈ y − 60: visible for y = 60..99
  EXPECT_THROW(bresenham_line({0, 0}, {kMaxLineCoordinate + 1, 0}), Error);
  EXPECT_THROW(draw_bresenham_line(s, {0, -kMaxLineCoordinate - 1}, {0, 0}, kWhite8), Error);
}

TEST(Lines, AlgorithmNameTableRoundTrips) {
  testing::expect_name_table_round_trips(
      kLineAlgoNames, {LineAlgo::Bresenham, LineAlgo::Dda},
      [](const std::string& t) { return parse_enum(kLineAlgoNames, t, "algo"); },
      [](LineAlgo a) { return enum_c_name(kLineAlgoNames, a); });
  EXPECT_EQ(enum_choices(kLineAlgoNames), "bresenham or dda");
}
}  // namespace
}  // namespace softgfx
