// The inline triangle setup (raster/detail/triangle_setup.h): the AVX2 snap against its scalar
// twin, the shift-based ⌊·/256⌋ and ⌈·/256⌉ against the real quotients, and the bounds and
// planes of setup_triangle against a direct evaluation in doubles.
#include <softgfx/raster/detail/triangle_setup.h>
#include <softgfx/raster/detail/rasterize.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// A coordinate for the snap test: mostly ordinary raster positions, some exactly on a half
// sub-pixel (the ties of round-to-nearest-even), some at or just past the ±65536 limit, a few
// non-finite.
float snap_test_coordinate(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<float> wide(-70000.0f, 70000.0f), screen(-10.0f, 2000.0f);
  switch (kind(rng)) {
    case 0: return static_cast<float>(std::uniform_int_distribution<int>(-4000, 4000)(rng)) / 512.0f;  // halves of 1/256
    case 1: return std::uniform_int_distribution<int>(0, 1)(rng) ? 65536.0f : -65536.0f;
    case 2: return std::nextafter(65536.0f, 1e9f) * (std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0f : -1.0f);
    case 3: return wide(rng);
    case 4: {
      const float special[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::max(), -0.0f,
                               std::numeric_limits<float>::denorm_min()};
      return special[std::uniform_int_distribution<int>(0, 5)(rng)];
    }
    default: return screen(rng);
  }
}

TEST(TriangleSetup, SnapMatchesItsScalarTwin) {
  std::mt19937 rng(7);
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Vec2f p[3];
    for (Vec2f& v : p) v = {snap_test_coordinate(rng), snap_test_coordinate(rng)};
    std::int64_t X[3], Y[3], Xs[3], Ys[3];
    const bool ok = detail::snap_vertices(p, X, Y);
    ASSERT_EQ(ok, detail::snap_vertices_scalar(p, Xs, Ys)) << trial;
    if (!ok) {
      ++rejected;
      continue;
    }
    ++accepted;
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(X[k], Xs[k]) << trial;
      ASSERT_EQ(Y[k], Ys[k]) << trial;
    }
  }
  // Both outcomes were exercised.
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(rejected, 1000);
}

// The snap with its bounds (AVX2: the bounds from the snapped lanes) against the scalar snap and
// the int64 bounds, on the snap test's coordinates near and far from viewports of several sizes.
TEST(TriangleSetup, SnapAndBoundsMatchTheirScalarTwin) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> corner(-100, 1500), side(1, 2100);
  int accepted = 0, empty = 0, nonempty = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Vec2f p[3];
    for (Vec2f& v : p) v = {snap_test_coordinate(rng), snap_test_coordinate(rng)};
    if (trial % 3 == 0) {  // small ones too
      p[1] = {p[0].x + 1.3f, p[0].y - 0.4f};
      p[2] = {p[0].x - 0.2f, p[0].y + 0.9f};
    }
    const int x0 = corner(rng), y0 = corner(rng);
    const ScreenRect viewport{x0, y0, x0 + side(rng), y0 + side(rng)};
    std::int64_t X[3], Y[3], Xs[3], Ys[3];
    ScreenRect bounds;
    const bool ok = detail::snap_and_bound(p, viewport, X, Y, bounds);
    ASSERT_EQ(ok, detail::snap_vertices_scalar(p, Xs, Ys)) << trial;
    if (!ok) continue;
    ++accepted;
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(X[k], Xs[k]) << trial;
      ASSERT_EQ(Y[k], Ys[k]) << trial;
    }
    const ScreenRect twin = detail::snapped_bounds(Xs, Ys, viewport);
    ASSERT_EQ(bounds.x0, twin.x0) << trial;
    ASSERT_EQ(bounds.y0, twin.y0) << trial;
    ASSERT_EQ(bounds.x1, twin.x1) << trial;
    ASSERT_EQ(bounds.y1, twin.y1) << trial;
    ++(twin.empty() ? empty : nonempty);
  }
  EXPECT_GT(accepted, 50000);
  EXPECT_GT(empty, 10000);
  EXPECT_GT(nonempty, 10000);
}

TEST(TriangleSetup, SnapRoundsHalvesToEven) {
  // 1/512 pixel is half a sub-pixel: 0.5 → 0, 1.5 → 2, −0.5 → 0, −1.5 → −2 sub-pixels.
  const Vec2f p[3] = {{0.5f / 256, 1.5f / 256}, {-0.5f / 256, -1.5f / 256}, {2.5f / 256, 65536.0f}};
  std::int64_t X[3], Y[3];
  ASSERT_TRUE(detail::snap_vertices(p, X, Y));
  EXPECT_EQ(X[0], 0);
  EXPECT_EQ(Y[0], 2);
  EXPECT_EQ(X[1], 0);
  EXPECT_EQ(Y[1], -2);
  EXPECT_EQ(X[2], 2);
  EXPECT_EQ(Y[2], 65536 * 256);
}

TEST(TriangleSetup, ShiftDivisionsAreFloorAndCeiling) {
  for (std::int64_t a = -2000; a <= 2000; ++a) {
    ASSERT_EQ(detail::floor_subpixels(a), static_cast<std::int64_t>(std::floor(static_cast<double>(a) / 256.0))) << a;
    ASSERT_EQ(detail::ceil_subpixels(a), static_cast<std::int64_t>(std::ceil(static_cast<double>(a) / 256.0))) << a;
  }
  const std::int64_t far = std::int64_t{1} << 40;
  EXPECT_EQ(detail::floor_subpixels(-far - 1), -(far >> 8) - 1);
  EXPECT_EQ(detail::ceil_subpixels(far + 1), (far >> 8) + 1);
}

TEST(TriangleSetup, BoundsAndPlanesAgreeWithDirectEvaluation) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-50.0f, 300.0f), value(-2.0f, 2.0f);
  const ScreenRect viewport{0, 0, 256, 200};
  int set_up = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2f p[3] = {{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
    const float depth[3] = {value(rng), value(rng), value(rng)};
    RasterTriangle t;
    if (!setup_triangle(p, depth, viewport, t)) continue;
    ++set_up;
    // The bounds: pixels whose centres lie within the snapped box, from the quotients in doubles.
    double X[3], Y[3];
    for (int k = 0; k < 3; ++k) X[k] = std::nearbyint(double{p[k].x} * 256), Y[k] = std::nearbyint(double{p[k].y} * 256);
    const double lo_x = std::min({X[0], X[1], X[2]}), hi_x = std::max({X[0], X[1], X[2]});
    const double lo_y = std::min({Y[0], Y[1], Y[2]}), hi_y = std::max({Y[0], Y[1], Y[2]});
    const ScreenRect box{static_cast<int>(std::ceil((lo_x - 128) / 256)), static_cast<int>(std::ceil((lo_y - 128) / 256)),
                         static_cast<int>(std::floor((hi_x - 128) / 256)) + 1, static_cast<int>(std::floor((hi_y - 128) / 256)) + 1};
    const ScreenRect expect = box.intersect(viewport);
    ASSERT_EQ(t.bounds.x0, expect.x0);
    ASSERT_EQ(t.bounds.y0, expect.y0);
    ASSERT_EQ(t.bounds.x1, expect.x1);
    ASSERT_EQ(t.bounds.y1, expect.y1);
    // The depth plane reproduces the vertex depths at the snapped vertices (barycentric weights
    // 1, 0, 0 there), to the float rounding of its three coefficients.
    for (int k = 0; k < 3; ++k) {
      const double u = (X[k] - 128) / 256 - t.bounds.x0, v = (Y[k] - 128) / 256 - t.bounds.y0;
      const double at = double{t.depth.c} + double{t.depth.dx} * u + double{t.depth.dy} * v;
      const double size = 1 + std::fabs(double{t.depth.c}) + std::fabs(double{t.depth.dx} * u) + std::fabs(double{t.depth.dy} * v);
      ASSERT_NEAR(at, depth[k], 1e-5 * size) << trial << " vertex " << k;
    }
  }
  EXPECT_GT(set_up, 5000);
}

// Whether the rasterizer's walk visits a covered pixel of the triangle: the independent answer.
bool walk_covers_a_centre(const RasterEdges& t) {
  bool any = false;
  rasterize(t, t.bounds, [&](int, int, unsigned mask, simd::F8) { any |= mask != 0; });
  return any;
}

// Small triangles (a few pixels or less, where coverage is decided by the shortcut), somewhat
// larger ones (edges around the 2^12 sub-pixels the 32-bit lanes allow), and huge triangles seen
// through a tiny viewport (edge values beyond the 32-bit lanes: the scalar fallback).
TEST(TriangleSetup, CoverageShortcutMatchesItsScalarTwinAndTheWalk) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int covered = 0, empty = 0, wide = 0, shortcut_sizes = 0, scalar_fallbacks = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const int kind = trial % 4;
    ScreenRect viewport{0, 0, 64, 48};
    Vec2f p[3];
    const Vec2f centre{unit(rng) * 64, unit(rng) * 48};
    const float size = kind == 0 ? 0.6f : kind == 1 ? 3.0f : kind == 2 ? 8.0f + 12.0f * unit(rng) : 60000.0f;
    for (Vec2f& v : p) v = {centre.x + (unit(rng) - 0.5f) * size, centre.y + (unit(rng) - 0.5f) * size};
    if (kind == 3) {
      // A tiny viewport somewhere inside a huge triangle's reach.
      const int x0 = static_cast<int>(unit(rng) * 60), y0 = static_cast<int>(unit(rng) * 44);
      viewport = {x0, y0, x0 + 1 + static_cast<int>(unit(rng) * 8), y0 + 1 + static_cast<int>(unit(rng) * 8)};
    }
    RasterTriangle t;
    if (!detail::setup_edges(p, viewport, t)) continue;
    const bool scalar = detail::covers_a_centre_scalar(t);
    ASSERT_EQ(scalar, walk_covers_a_centre(t)) << trial;
    const bool small = t.bounds.width() <= detail::kCoverageSide && t.bounds.height() <= detail::kCoverageSide;
    if (small) {
      ++shortcut_sizes;
      bool wide_edges = false;
      for (int k = 0; k < 3; ++k) wide_edges |= std::abs(t.dx[k]) > 4096 || std::abs(t.dy[k]) > 4096;
      scalar_fallbacks += wide_edges;
      ASSERT_EQ(detail::covers_a_centre(t), scalar) << trial;
    } else {
      ++wide;
      ASSERT_TRUE(detail::covers_a_centre(t)) << trial;  // never dropped untested
    }
    ++(scalar ? covered : empty);
  }
  EXPECT_GT(covered, 10000);
  EXPECT_GT(empty, 5000);
  EXPECT_GT(wide, 1000);
  EXPECT_GT(shortcut_sizes, 20000);
  EXPECT_GT(scalar_fallbacks, 1000);
}

// The four-plane set-up (AVX2) against basis_planes, bit for bit, in both vertex orders.
TEST(TriangleSetup, FourPlanesMatchTheirScalarTwin) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> coord(-20.0f, 120.0f), value(-3.0f, 3.0f);
  const ScreenRect viewport{0, 0, 100, 100};
  int swapped = 0, compared = 0;
  for (int trial = 0; trial < 50000; ++trial) {
    const Vec2f p[3] = {{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
    RasterTriangle t;
    if (!detail::setup_edges(p, viewport, t)) continue;
    const detail::PlaneBasis basis = detail::plane_basis(t);
    float a[4], b[4], c[4];
    for (int i = 0; i < 4; ++i) a[i] = value(rng), b[i] = value(rng), c[i] = value(rng);
    ScreenPlane fast[4], twin[4];
    detail::basis_planes4(basis, a, b, c, fast);
    detail::basis_planes(basis, a, b, c, 4, twin);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(std::memcmp(&fast[i], &twin[i], sizeof(ScreenPlane)), 0) << trial << " plane " << i;
    swapped += t.swapped;
    ++compared;
  }
  EXPECT_GT(compared, 20000);
  EXPECT_GT(swapped, 5000);
  EXPECT_GT(compared - swapped, 5000);
}

}  // namespace
}  // namespace softgfx
