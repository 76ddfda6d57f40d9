#include <softgfx/raster2d/flood_fill.h>

#include <deque>
#include <random>

#include <gtest/gtest.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

const Rgba8 kRed = rgba8(255, 0, 0), kBlue = rgba8(0, 0, 255), kGreen = rgba8(0, 255, 0);

// Reference: breadth-first search over single pixels with a queue.
std::vector<char> bfs_region(const Canvas& c, int sx, int sy, Connectivity conn, bool boundary_mode, Rgba8 boundary,
                             Rgba8 fill) {
  const int w = c.width(), h = c.height();
  std::vector<char> in(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  const Rgba8 old = c.at(sx, sy);
  auto ok = [&](int x, int y) {
    const Rgba8 v = c.at(x, y);
    return boundary_mode ? (v != boundary && v != fill) : v == old;
  };
  if (!ok(sx, sy) || (!boundary_mode && old == fill)) return in;
  std::deque<std::pair<int, int>> q{{sx, sy}};
  in[static_cast<std::size_t>(sy) * w + sx] = 1;
  while (!q.empty()) {
    auto [x, y] = q.front();
    q.pop_front();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || (conn == Connectivity::Four && dx != 0 && dy != 0)) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        char& m = in[static_cast<std::size_t>(ny) * w + nx];
        if (!m && ok(nx, ny)) {
          m = 1;
          q.push_back({nx, ny});
        }
      }
  }
  return in;
}

TEST(FloodFill, MatchesBreadthFirstReferenceOnNoise) {
  std::mt19937_64 rng(17);
  for (int it = 0; it < 60; ++it) {
    const int w = 20 + it % 37, h = 15 + it % 23;
    Canvas c(w, h);
    std::uniform_int_distribution<int> col(0, it % 2 ? 1 : 2);
    const Rgba8 palette[3] = {kBlack8, kWhite8, kBlue};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) c.plot(x, y, palette[col(rng)]);
    const int sx = static_cast<int>(rng() % static_cast<unsigned>(w)), sy = static_cast<int>(rng() % static_cast<unsigned>(h));
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight})
      for (bool boundary_mode : {false, true}) {
        Canvas work = c;
        const auto ref = bfs_region(c, sx, sy, conn, boundary_mode, kBlack8, kRed);
        const FloodResult r = boundary_mode ? boundary_fill(PixelGrid::of(work), sx, sy, kBlack8, kRed, conn)
                                            : seed_fill(PixelGrid::of(work), sx, sy, kRed, conn);
        std::size_t n = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const bool in = ref[static_cast<std::size_t>(y) * w + x];
            n += in;
            EXPECT_EQ(work.at(x, y), in ? kRed : c.at(x, y))
                << "iteration " << it << " conn " << int(conn) << " boundary " << boundary_mode << " pixel " << x << "," << y;
          }
        EXPECT_EQ(r.pixels, n) << "iteration " << it;
      }
  }
}

TEST(FloodFill, WholeLargeCanvasBothConnectivities) {
  Canvas c(4096, 4096, kWhite8);
  for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
    const Rgba8 to = conn == Connectivity::Four ? kRed : kWhite8;
    const FloodResult r = seed_fill(PixelGrid::of(c), 2000, 3000, to, conn);
    EXPECT_EQ(r.pixels, 4096u * 4096u);
    EXPECT_EQ(c.count_not(to), 0u);
  }
}

TEST(FloodFill, CheckerboardSeparatesUnderFourJoinsUnderEight) {
  Canvas c(4096, 4096);
  for (int y = 0; y < 4096; ++y)
    for (int x = 0; x < 4096; ++x) c.plot_unchecked(x, y, (x + y) % 2 ? kBlack8 : kWhite8);
  Canvas d = c;
  EXPECT_EQ(seed_fill(PixelGrid::of(c), 10, 10, kRed, Connectivity::Four).pixels, 1u);
  EXPECT_EQ(c.at(10, 10), kRed);
  EXPECT_EQ(c.at(11, 11), kWhite8);
  // Under 8-connectivity every white square touches its diagonal neighbours: half the canvas.
  EXPECT_EQ(seed_fill(PixelGrid::of(d), 10, 10, kRed, Connectivity::Eight).pixels, 4096u * 4096u / 2);
  EXPECT_EQ(d.count_not(kBlack8), 4096u * 4096u / 2);
  EXPECT_EQ(d.at(4095, 4095), kRed);
}

// A one-pixel-wide square spiral corridor inside walls: the fill must follow the whole path.
TEST(FloodFill, SpiralCorridor) {
  const int n = 2049;
  Canvas c(n, n, kBlack8);
  // Carve the corridor: a path turning right at each wall, walls two pixels apart.
  std::size_t carved = 0;
  int x = 0, y = 0, dx = 1, dy = 0;
  int xmin = 0, ymin = 0, xmax = n - 1, ymax = n - 1;
  auto carve = [&](int px, int py) {
    if (c.at(px, py) != kWhite8) ++carved;
    c.plot_unchecked(px, py, kWhite8);
  };
  carve(0, 0);
  for (;;) {
    int steps = dx > 0 ? xmax - x : dx < 0 ? x - xmin : dy > 0 ? ymax - y : y - ymin;
    if (steps <= 0) break;
    for (int s = 0; s < steps; ++s) {
      x += dx;
      y += dy;
      carve(x, y);
    }
    // Shrink the boundary behind us by two (one wall pixel, one corridor pixel).
    if (dx > 0) ymin += 2;
    else if (dx < 0) ymax -= 2;
    else if (dy > 0) xmax -= 2;
    else xmin += 2;
    const int t = dx;  // turn left (counterclockwise in lattice orientation)
    dx = -dy;
    dy = t;
    if (xmin > xmax || ymin > ymax) break;
  }
  // Seed at the spiral's far end (the last carved pixel).
  Canvas four = c;
  const FloodResult r4 = seed_fill(PixelGrid::of(four), x, y, kRed, Connectivity::Four);
  EXPECT_EQ(r4.pixels, carved);
  EXPECT_EQ(four.at(0, 0), kRed);
  EXPECT_GT(r4.runs, 1000u);
  const FloodResult r8 = seed_fill(PixelGrid::of(c), x, y, kRed, Connectivity::Eight);
  EXPECT_EQ(r8.pixels, carved);
}

TEST(FloodFill, BoundaryFillWithDiagonalGap) {
  // A square outline with its corner pixel missing: 4-connected fill stays inside (the gap is
  // diagonal), 8-connected leaks out through it.
  Canvas c(40, 40, kWhite8);
  for (int i = 10; i <= 30; ++i) {
    c.plot(i, 10, kBlue);
    c.plot(i, 30, kBlue);
    c.plot(10, i, kBlue);
    c.plot(30, i, kBlue);
  }
  c.plot(30, 30, kWhite8);
  Canvas d = c;
  EXPECT_EQ(boundary_fill(PixelGrid::of(c), 20, 20, kBlue, kGreen, Connectivity::Four).pixels, 19u * 19u);
  EXPECT_EQ(c.at(35, 35), kWhite8);
  const FloodResult r8 = boundary_fill(PixelGrid::of(d), 20, 20, kBlue, kGreen, Connectivity::Eight);
  EXPECT_EQ(d.at(35, 35), kGreen);
  EXPECT_EQ(r8.pixels, 40u * 40u - (4u * 20u - 1u));
}

TEST(FloodFill, NoOpCasesAndErrors) {
  Canvas c(8, 8, kWhite8);
  EXPECT_EQ(seed_fill(PixelGrid::of(c), 3, 3, kWhite8).pixels, 0u);
  EXPECT_EQ(boundary_fill(PixelGrid::of(c), 3, 3, kWhite8, kRed).pixels, 0u);  // seed on the boundary colour
  EXPECT_THROW(seed_fill(PixelGrid::of(c), 8, 0, kRed), Error);
  EXPECT_THROW(seed_fill(PixelGrid::of(c), 0, -1, kRed), Error);
}

TEST(FloodFill, PatternSeedFill) {
  Canvas c(16, 16, kWhite8);
  for (int i = 0; i < 16; ++i) c.plot(8, i, kBlack8);  // a wall at x = 8
  // A pattern that contains the region's own colour must still terminate and stay inside.
  const Pattern p = Pattern::checker(1, kWhite8, kRed);
  const FloodResult r = seed_fill_pattern(c, 2, 2, p);
  EXPECT_EQ(r.pixels, 8u * 16u);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const Rgba8 expected = x < 8 ? p.at_lattice(x, y) : (x == 8 ? kBlack8 : kWhite8);
      EXPECT_EQ(c.at(x, y), expected) << "pixel " << x << "," << y;
    }
  const auto region = seed_region(PixelGrid::of(c), 12, 0);
  ASSERT_EQ(region.size(), 16u);
  EXPECT_EQ(region[0], (Span{0, 9, 15}));
}

TEST(FloodFill, ConnectivityAndFillRuleNameTablesRoundTrip) {
  testing::expect_name_table_round_trips(
      kConnectivityNames, {Connectivity::Four, Connectivity::Eight},
      [](const std::string& t) { return parse_enum(kConnectivityNames, t, "connectivity"); },
      [](Connectivity c) { return enum_c_name(kConnectivityNames, c); });
  EXPECT_EQ(enum_choices(kConnectivityNames), "4 or 8");
  testing::expect_name_table_round_trips(
      kFillRuleNames, {FillRule::EvenOdd, FillRule::NonZero},
      [](const std::string& t) { return parse_enum(kFillRuleNames, t, "rule"); },
      [](FillRule r) { return enum_c_name(kFillRuleNames, r); });
  EXPECT_EQ(enum_choices(kFillRuleNames, ", "), "evenodd, nonzero");
}
}  // namespace
}  // namespace softgfx
