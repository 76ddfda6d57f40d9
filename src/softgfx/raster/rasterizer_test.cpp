#include <softgfx/raster/rasterizer.h>

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/raster/detail/rasterize.h>

namespace softgfx {
namespace {

constexpr ScreenRect kView{0, 0, 48, 40};

// Pixels written by rasterize() for one triangle, counted per pixel.
void draw_counts(const Vec2f p[3], std::vector<int>& counts, const ScreenRect& view = kView, const ScreenRect* clip = nullptr) {
  const float z[3] = {0, 0, 0};
  RasterTriangle t;
  if (!setup_triangle(p, z, view, t)) return;
  rasterize(t, clip ? *clip : view, [&](int x, int y, unsigned mask, simd::F8) {
    for (int i = 0; i < 8; ++i)
      if (mask & (1u << i)) ++counts[static_cast<std::size_t>(y * view.width() + x + i)];
  });
}

// The reference: the contract's definition written out independently.  A pixel centre is covered
// when it lies strictly inside the (snapped) triangle, or exactly on an edge that is a top edge
// (horizontal, with the triangle below it in image coordinates, y down) or a left edge (not
// horizontal, with the triangle's interior to its right).
bool reference_covers(const Vec2f p[3], int i, int j) {
  std::int64_t X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    X[k] = std::llround(static_cast<double>(p[k].x) * 256);
    Y[k] = std::llround(static_cast<double>(p[k].y) * 256);
  }
  const std::int64_t px = 256 * std::int64_t{i} + 128, py = 256 * std::int64_t{j} + 128;
  const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return false;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3, c = k;  // edge a-b, opposite vertex c
    // Side of the centre and of the opposite vertex relative to the line a-b.
    const std::int64_t s = (X[b] - X[a]) * (py - Y[a]) - (Y[b] - Y[a]) * (px - X[a]);
    const std::int64_t sc = (X[b] - X[a]) * (Y[c] - Y[a]) - (Y[b] - Y[a]) * (X[c] - X[a]);
    if (s != 0) {
      if ((s > 0) != (sc > 0)) return false;
      continue;
    }
    bool owns;
    if (Y[a] == Y[b]) {
      owns = Y[c] > Y[a];  // top edge: the triangle lies below (larger y)
    } else {
      // x of the edge's line at the opposite vertex's height; a left edge has the interior to its right.
      const double t = static_cast<double>(Y[c] - Y[a]) / static_cast<double>(Y[b] - Y[a]);
      const double xe = static_cast<double>(X[a]) + t * static_cast<double>(X[b] - X[a]);
      owns = static_cast<double>(X[c]) > xe;
    }
    if (!owns) return false;
  }
  return true;
}

TEST(Rasterizer, SquareOwnsItsTopAndLeftEdgesOnly) {
  // The square [2.5, 6.5]² has pixel centres on all four edges: the left column (x = 2.5) and the
  // top row (y = 2.5) belong to it, the right column and the bottom row do not: pixels 2..5 × 2..5.
  const Vec2f a[3] = {{2.5f, 2.5f}, {6.5f, 2.5f}, {6.5f, 6.5f}};
  const Vec2f b[3] = {{2.5f, 2.5f}, {6.5f, 6.5f}, {2.5f, 6.5f}};
  std::vector<int> counts(static_cast<std::size_t>(kView.width() * kView.height()), 0);
  draw_counts(a, counts);
  draw_counts(b, counts);
  for (int j = 0; j < kView.height(); ++j)
    for (int i = 0; i < kView.width(); ++i) {
      const int expected = (i >= 2 && i <= 5 && j >= 2 && j <= 5) ? 1 : 0;
      EXPECT_EQ(counts[static_cast<std::size_t>(j * kView.width() + i)], expected) << "pixel " << i << "," << j;
    }
}

TEST(Rasterizer, DiagonalThroughPixelCentresIsDrawnOnce) {
  // The shared diagonal passes through the centres (k + ½, k + ½); exactly one of the two triangles owns each.
  const Vec2f lower[3] = {{0.5f, 0.5f}, {10.5f, 10.5f}, {0.5f, 10.5f}};
  const Vec2f upper[3] = {{0.5f, 0.5f}, {10.5f, 0.5f}, {10.5f, 10.5f}};
  std::vector<int> cl(static_cast<std::size_t>(kView.width() * kView.height()), 0), cu = cl;
  draw_counts(lower, cl);
  draw_counts(upper, cu);
  for (int k = 0; k < 10; ++k) {
    const std::size_t i = static_cast<std::size_t>(k * kView.width() + k);
    EXPECT_EQ(cl[i] + cu[i], 1) << "diagonal pixel " << k;
    // The diagonal runs down-right: it is the lower triangle's right edge... and the upper one's left edge.
    EXPECT_EQ(cu[i], 1) << "diagonal pixel " << k;
  }
  for (std::size_t i = 0; i < cl.size(); ++i) EXPECT_LE(cl[i] + cu[i], 1) << "pixel index " << i;
}

TEST(Rasterizer, MatchesTheReferenceOnRandomTrianglesWithTies) {
  std::mt19937 rng(12345);
  // Vertices on a half-pixel lattice make edges run through pixel centres all the time.
  std::uniform_int_distribution<int> coord(-8, 2 * 48 + 8);
  for (int trial = 0; trial < 400; ++trial) {
    Vec2f p[3];
    for (auto& v : p) v = {0.5f * static_cast<float>(coord(rng)), 0.5f * static_cast<float>(coord(rng) % 90)};
    std::vector<int> counts(static_cast<std::size_t>(kView.width() * kView.height()), 0);
    draw_counts(p, counts);
    for (int j = 0; j < kView.height(); ++j)
      for (int i = 0; i < kView.width(); ++i)
        ASSERT_EQ(counts[static_cast<std::size_t>(j * kView.width() + i)], reference_covers(p, i, j) ? 1 : 0)
            << "trial " << trial << " pixel " << i << "," << j << " triangle (" << p[0].x << "," << p[0].y << ") ("
            << p[1].x << "," << p[1].y << ") (" << p[2].x << "," << p[2].y << ")";
  }
}

// Triangles far larger than the view take the 64-bit (double) edge path: still exact.
TEST(Rasterizer, HugeTrianglesMatchTheReferenceToo) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> far(-60000, 60000);
  std::uniform_int_distribution<int> near(-4, 2 * 48 + 4);
  int drew = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // One vertex near the view on the half-pixel lattice, two far away (edges still cross the view).
    Vec2f p[3] = {{0.5f * static_cast<float>(near(rng)), 0.5f * static_cast<float>(near(rng) % 80)},
                  {0.5f * static_cast<float>(far(rng)), 0.5f * static_cast<float>(far(rng))},
                  {0.5f * static_cast<float>(far(rng)), 0.5f * static_cast<float>(far(rng))}};
    std::vector<int> counts(static_cast<std::size_t>(kView.width() * kView.height()), 0);
    draw_counts(p, counts);
    for (int j = 0; j < kView.height(); ++j)
      for (int i = 0; i < kView.width(); ++i) {
        const int c = counts[static_cast<std::size_t>(j * kView.width() + i)];
        drew += c;
        ASSERT_EQ(c, reference_covers(p, i, j) ? 1 : 0) << "trial " << trial << " pixel " << i << "," << j;
      }
  }
  EXPECT_GT(drew, 100000);
}

TEST(Rasterizer, BothWindingsCoverTheSamePixels) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-5, 50);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2f p[3] = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    const Vec2f q[3] = {p[0], p[2], p[1]};
    std::vector<int> a(static_cast<std::size_t>(kView.width() * kView.height()), 0), b = a;
    draw_counts(p, a);
    draw_counts(q, b);
    ASSERT_EQ(a, b) << "trial " << trial;
  }
}

// A triangulated grid of jittered points: every pixel centre inside the grid's outline is covered
// exactly once (no cracks, no double hits), whichever tile split draws it.
TEST(Rasterizer, SharedEdgesLeaveNoCracksAndNoOverlaps) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> jitter(-0.45f, 0.45f);  // snapped: ±½ px; else ±0.2 of a cell, keeping every cell convex
  constexpr int n = 9;
  const float step = 4.0f;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2f> pts;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool border = i == 0 || j == 0 || i == n || j == n;
        // Every other trial snaps interior points to pixel centres to create ties.
        float x = 2 + step * static_cast<float>(i), y = 2 + step * static_cast<float>(j);
        if (!border) {
          x += trial % 2 ? std::round(jitter(rng) * 2) * 0.5f + 0.5f : jitter(rng) * 0.45f * step;
          y += trial % 2 ? std::round(jitter(rng) * 2) * 0.5f + 0.5f : jitter(rng) * 0.45f * step;
        }
        pts.push_back({x, y});
      }
    std::vector<int> counts(static_cast<std::size_t>(kView.width() * kView.height()), 0);
    // Draw through 16 × 16 clip rectangles, as tiles do.
    for (int ty = 0; ty < kView.y1; ty += 16)
      for (int tx = 0; tx < kView.x1; tx += 16) {
        const ScreenRect clip{tx, ty, std::min(tx + 16, kView.x1), std::min(ty + 16, kView.y1)};
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const Vec2f a = pts[static_cast<std::size_t>(j * (n + 1) + i)], b = pts[static_cast<std::size_t>(j * (n + 1) + i + 1)];
            const Vec2f c = pts[static_cast<std::size_t>((j + 1) * (n + 1) + i)], d = pts[static_cast<std::size_t>((j + 1) * (n + 1) + i + 1)];
            const Vec2f t1[3] = {a, b, d}, t2[3] = {a, d, c};
            draw_counts(t1, counts, kView, &clip);
            draw_counts(t2, counts, kView, &clip);
          }
      }
    // The outline is the square [2, 38]²: centres 2.5 … 37.5.
    for (int j = 0; j < kView.height(); ++j)
      for (int i = 0; i < kView.width(); ++i) {
        const bool inside = i >= 2 && i <= 37 && j >= 2 && j <= 37;
        ASSERT_EQ(counts[static_cast<std::size_t>(j * kView.width() + i)], inside ? 1 : 0)
            << "trial " << trial << " pixel " << i << "," << j;
      }
  }
}

TEST(Rasterizer, DepthPlaneInterpolatesBarycentrically) {
  // Vertices on the sub-pixel grid, so the plane through them is exactly the analytic one.
  const Vec2f p[3] = {{3.25f, 1.5f}, {30.0f, 9.75f}, {8.5f, 33.0f}};
  const float z[3] = {0.2f, 0.9f, 0.5f};
  RasterTriangle t;
  ASSERT_TRUE(setup_triangle(p, z, kView, t));
  const double det = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
  int seen = 0;
  rasterize(t, kView, [&](int x, int y, unsigned mask, simd::F8 zz) {
    float lanes[8];
    simd::store(lanes, zz);
    for (int i = 0; i < 8; ++i) {
      if (!(mask & (1u << i))) continue;
      const double cx = x + i + 0.5, cy = y + 0.5;
      // Barycentric weights by Cramer's rule.
      const double l1 = ((cx - p[0].x) * (p[2].y - p[0].y) - (cy - p[0].y) * (p[2].x - p[0].x)) / det;
      const double l2 = ((p[1].x - p[0].x) * (cy - p[0].y) - (p[1].y - p[0].y) * (cx - p[0].x)) / det;
      const double expected = z[0] + l1 * (z[1] - z[0]) + l2 * (z[2] - z[0]);
      EXPECT_NEAR(lanes[i], expected, 2e-6) << "pixel " << x + i << "," << y;
      ++seen;
    }
  });
  EXPECT_GT(seen, 300);
}

TEST(Rasterizer, DegenerateAndOffscreenTrianglesAreRejected) {
  RasterTriangle t;
  const float z[3] = {0, 0, 0};
  const Vec2f line[3] = {{1, 1}, {5, 5}, {9, 9}};
  EXPECT_FALSE(setup_triangle(line, z, kView, t));
  const Vec2f off[3] = {{100, 100}, {120, 100}, {110, 130}};
  EXPECT_FALSE(setup_triangle(off, z, kView, t));
  const Vec2f nan[3] = {{std::nanf(""), 1}, {5, 5}, {9, 1}};
  EXPECT_FALSE(setup_triangle(nan, z, kView, t));
  // Between pixel centres: a sliver with no centre inside.
  const Vec2f sliver[3] = {{1.6f, 1.6f}, {1.9f, 1.6f}, {1.6f, 1.9f}};
  std::vector<int> counts(static_cast<std::size_t>(kView.width() * kView.height()), 0);
  draw_counts(sliver, counts);
  for (int c : counts) EXPECT_EQ(c, 0);
}

TEST(Rasterizer, TopLeftEdgeClassification) {
  // Clockwise on screen with y down: top edges run right, left edges run up.
  EXPECT_TRUE(is_top_left_edge(5, 0));
  EXPECT_FALSE(is_top_left_edge(-5, 0));
  EXPECT_TRUE(is_top_left_edge(0, -3));
  EXPECT_TRUE(is_top_left_edge(4, -3));
  EXPECT_FALSE(is_top_left_edge(0, 3));
  EXPECT_FALSE(is_top_left_edge(-4, 3));
}

}  // namespace
}  // namespace softgfx
