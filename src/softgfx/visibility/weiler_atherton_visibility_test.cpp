// Weiler–Atherton hidden-surface removal against independent answers: the visible areas of
// overlapping rectangles by inclusion–exclusion, the pieces' total area against the union of the
// polygons measured by sampling, the halves of two crossing quads, a cyclic overlap, and
// degenerate, coplanar and sliver input (bounded pieces, no error), and the work limits.
// (Pixel by pixel against the nearest polygon at every centre: visibility_test.cpp's random
// soups; through the renderer against the z-buffer: render/visibility_methods_test.cpp.)
#include <softgfx/visibility/weiler_atherton_visibility.h>

#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <softgfx/visibility/visibility_test_polygons.h>

#include <softgfx/raster2d/polygon2d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using testing::add_polygon;

void add_rect(VisibilityInput& in, double x0, double y0, double x1, double y1, double z) {
  add_polygon(in, {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}});
}

std::map<std::uint32_t, double> area_by_id(const std::vector<VisiblePiece>& pieces) {
  std::map<std::uint32_t, double> a;
  for (const VisiblePiece& p : pieces) a[p.id] += piece_area(p.outline);
  return a;
}

double total_area(const std::vector<VisiblePiece>& pieces) {
  double s = 0;
  for (const VisiblePiece& p : pieces) s += piece_area(p.outline);
  return s;
}

TEST(WeilerAtherton, VisibleAreasOfOverlappingRectanglesByInclusionExclusion) {
  VisibilityInput in;
  in.width = 32;
  in.height = 32;
  // A = [0,10]² nearest, B = [5,15]² behind it, C = [8,20]×[0,4] farthest.  By hand: A shows all
  // 100; B 100 − |A∩B| = 100 − 25; C 48 − |C∩A| − |C∩B| + |C∩A∩B| = 48 − 8 − 0 + 0 = 40 (B starts at
  // y = 5, above C's y ≤ 4); the union is 100 + 75 + 40 = 215.
  add_rect(in, 8, 0, 20, 4, 0.2);
  add_rect(in, 5, 5, 15, 15, 0.5);
  add_rect(in, 0, 0, 10, 10, 0.9);
  VisibilityStats stats;
  const std::vector<VisiblePiece> pieces = weiler_atherton_pieces(in, stats);
  const auto a = area_by_id(pieces);
  EXPECT_NEAR(a.at(2), 100, 1e-9);
  EXPECT_NEAR(a.at(1), 75, 1e-9);
  EXPECT_NEAR(a.at(0), 40, 1e-9);
  EXPECT_NEAR(total_area(pieces), 215, 1e-9);
  EXPECT_EQ(stats.polygons, 3u);
  EXPECT_EQ(stats.pieces, pieces.size());
  EXPECT_GE(stats.clips, 2u);  // A clips B and C; C's outside part is clipped by B's outline
  // Back to front: the nearest rectangle's piece comes last.
  EXPECT_EQ(pieces.back().id, 2u);
}

TEST(WeilerAtherton, TwoCrossingQuadsEachShowHalf) {
  VisibilityInput in;
  in.width = 16;
  in.height = 16;
  // The same square [2,12]², one tilted in depth one way along x, the other the opposite way:
  // they cross at x = 7, where both depths are 0.5, so each is in front on one half (50 px²).
  add_polygon(in, {{2, 2, 0.3}, {12, 2, 0.7}, {12, 12, 0.7}, {2, 12, 0.3}});
  add_polygon(in, {{2, 2, 0.7}, {12, 2, 0.3}, {12, 12, 0.3}, {2, 12, 0.7}});
  VisibilityStats stats;
  const std::vector<VisiblePiece> pieces = weiler_atherton_pieces(in, stats);
  const auto a = area_by_id(pieces);
  EXPECT_NEAR(a.at(0), 50, 1e-9);
  EXPECT_NEAR(a.at(1), 50, 1e-9);
  for (const VisiblePiece& p : pieces)
    for (Vec2 v : p.outline) EXPECT_TRUE(p.id == 0 ? v.x >= 7 - 1e-9 : v.x <= 7 + 1e-9) << p.id << ": " << v.x;
  EXPECT_GE(stats.depth, 1u);  // the part in front of the clip polygon needed a subdivision
}

TEST(WeilerAtherton, ACyclicOverlapIsResolvedByRecursiveSubdivision) {
  VisibilityInput in;
  in.width = 64;
  in.height = 64;
  // Three strips, each over the next and under the previous (no order of whole polygons paints
  // them): strip k runs along one side of a triangle and is nearer at its start than its end.
  add_polygon(in, {{4, 10, 0.9}, {60, 10, 0.1}, {60, 20, 0.1}, {4, 20, 0.9}});
  add_polygon(in, {{50, 4, 0.9}, {60, 4, 0.9}, {30, 60, 0.1}, {20, 60, 0.1}});
  add_polygon(in, {{34, 60, 0.9}, {44, 60, 0.9}, {8, 4, 0.1}, {-2, 4, 0.1}});
  VisibilityStats stats;
  const std::vector<VisiblePiece> pieces = weiler_atherton_pieces(in, stats);
  // Every point of every piece: the polygon owning it is the nearest one there (checked at each
  // piece's centroid, by the planes of the input).
  for (const VisiblePiece& p : pieces) {
    Vec2 c{0, 0};
    for (Vec2 v : p.outline) c = c + v;
    c = c * (1.0 / static_cast<double>(p.outline.size()));
    double best = -INFINITY;
    std::uint32_t nearest = kNoPolygon;
    for (std::size_t i = 0; i < in.polygon_count(); ++i) {
      std::vector<Vec2> outline;
      for (const Vec3& v : in.polygon(i)) outline.push_back({v.x, v.y});
      if (!point_in_polygon(outline, c)) continue;
      double abc[3];
      ASSERT_TRUE(polygon_depth_plane(in, i, abc));
      const double z = abc[0] * c.x + abc[1] * c.y + abc[2];
      if (z > best) best = z, nearest = static_cast<std::uint32_t>(i);
    }
    EXPECT_EQ(p.id, nearest) << "piece centroid " << c.x << "," << c.y;
  }
  EXPECT_GT(pieces.size(), 3u);
}

// The union of the polygons' areas measured independently: the fraction of a fine grid of sample
// points inside any polygon (even-odd test on the input outlines).
double union_area_by_sampling(const VisibilityInput& in, int per_pixel) {
  std::vector<std::vector<Vec2>> outlines;
  for (std::size_t i = 0; i < in.polygon_count(); ++i) {
    std::vector<Vec2> o;
    for (const Vec3& v : in.polygon(i)) o.push_back({v.x, v.y});
    outlines.push_back(o);
  }
  std::size_t inside = 0;
  const double step = 1.0 / per_pixel;
  for (double y = step / 2; y < in.height; y += step)
    for (double x = step / 2; x < in.width; x += step)
      for (const auto& o : outlines)
        if (point_in_polygon(o, {x, y})) {
          ++inside;
          break;
        }
  return static_cast<double>(inside) * step * step;
}

TEST(WeilerAtherton, PiecesTileTheUnionOfRandomPolygonsWithoutOverlap) {
  std::mt19937 rng(1977);
  std::uniform_real_distribution<double> pos(12, 28), unit(0, 1);  // (all inside the 40 × 40 image)
  for (int round = 0; round < 6; ++round) {
    VisibilityInput in;
    in.width = 40;
    in.height = 40;
    for (int k = 0; k < 5 + 2 * round; ++k) {
      const double a = unit(rng) * 0.02 - 0.01, b = unit(rng) * 0.02 - 0.01, c = 0.2 + 0.6 * unit(rng);
      const double cx = pos(rng), cy = pos(rng), r = 3 + 8 * unit(rng), phase = 6.283 * unit(rng);
      const int corners = 3 + k % 3;
      std::vector<Vec3> v;
      for (int i = 0; i < corners; ++i) {
        const double ang = phase + 6.283185307 * i / corners, x = cx + r * std::cos(ang), y = cy + r * std::sin(ang);
        v.push_back({x, y, a * x + b * y + c});
      }
      add_polygon(in, v);
    }
    VisibilityStats stats;
    const std::vector<VisiblePiece> pieces = weiler_atherton_pieces(in, stats);
    // Sum of the pieces = the union: together with every piece lying inside its polygon this
    // means no two pieces overlap.  Sampling at 1/32 pixel: the error is about the perimeter
    // times the sample spacing.
    const double sampled = union_area_by_sampling(in, 32);
    EXPECT_NEAR(total_area(pieces), sampled, 0.01 * sampled) << "round " << round;
  }
}

TEST(WeilerAtherton, DegenerateCoplanarAndSliverPolygonsStayBounded) {
  VisibilityInput in;
  in.width = 32;
  in.height = 32;
  add_polygon(in, {{5, 5, 0.5}, {5, 5, 0.5}, {5, 5, 0.5}});            // one point
  add_polygon(in, {{1, 1, 0.5}, {10, 10, 0.6}, {20, 20, 0.7}});        // collinear
  add_rect(in, 2, 2, 20, 20, 0.5);                                      // 2: a square ...
  add_rect(in, 2, 2, 20, 20, 0.5);                                      // 3: ... and its exact copy
  add_rect(in, 10, 10, 28, 28, 0.5);                                    // 4: coplanar, overlapping
  for (int k = 0; k < 40; ++k)                                          // slivers 1e-7 wide
    add_polygon(in, {{1.0 + k * 0.7, 0, 0.8}, {1.0 + k * 0.7 + 1e-7, 0, 0.8}, {1.0 + k * 0.7 + 1e-7, 31, 0.8}});
  VisibilityStats stats;
  const std::vector<VisiblePiece> pieces = weiler_atherton_pieces(in, stats);
  const auto a = area_by_id(pieces);
  // Coplanar: the first polygon in the list wins (the z-buffer's tie rule), so the square shows
  // whole, its copy not at all, and the third square what the first leaves: 324 − 100.
  EXPECT_NEAR(a.at(2), 324, 1e-3);
  EXPECT_EQ(a.count(3), 0u);
  EXPECT_NEAR(a.at(4), 224, 1e-3);
  EXPECT_EQ(a.count(0), 0u);
  EXPECT_EQ(a.count(1), 0u);
  EXPECT_LT(pieces.size(), 200u);
  std::vector<std::uint32_t> ids;
  weiler_atherton_visibility(in, ids, stats);
  EXPECT_EQ(ids.size(), 32u * 32u);
}

TEST(WeilerAtherton, WorkBeyondTheLimitsIsAnErrorNamingTheMethod) {
  VisibilityInput in;
  in.width = 64;
  in.height = 64;
  for (int k = 0; k < 30; ++k) add_rect(in, k, k, k + 20, k + 20, 0.1 + 0.02 * k);
  WeilerAthertonLimits limits;
  limits.max_clips = 10;
  VisibilityStats stats;
  try {
    weiler_atherton_pieces(in, stats, limits);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "visibility");
    EXPECT_NE(std::string(e.what()).find("more than 10 clips"), std::string::npos) << e.what();
  }
  limits = {};
  limits.max_pieces = 5;
  EXPECT_THROW(weiler_atherton_pieces(in, stats, limits), Error);
  limits = {};
  VisibilityStats ok;
  EXPECT_NO_THROW(weiler_atherton_pieces(in, ok, limits));
  EXPECT_GT(ok.clips, 10u);
}

}  // namespace
}  // namespace softgfx
