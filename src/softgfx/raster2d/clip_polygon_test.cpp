#include <softgfx/raster2d/clip_polygon.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/raster2d/convex_hull.h>
#include <softgfx/raster2d/orient2d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// Independent area of A ∩ B: integrate over x the length of the vertical cut through both.  The
// cut length is linear between consecutive breakpoints (vertex abscissae and edge crossings), so
// the midpoint rule is exact on every piece.
std::vector<std::pair<double, double>> cut(const Polygon2& p, double x) {
  std::vector<double> ys;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    if ((a.x <= x) != (b.x <= x)) ys.push_back(a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x));
  }
  std::sort(ys.begin(), ys.end());
  std::vector<std::pair<double, double>> iv;
  for (std::size_t i = 0; i + 1 < ys.size(); i += 2) iv.push_back({ys[i], ys[i + 1]});
  return iv;
}

double intersection_area(const Polygon2& a, const Polygon2& b) {
  std::vector<double> xs;
  for (const Vec2& v : a) xs.push_back(v.x);
  for (const Vec2& v : b) xs.push_back(v.x);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Vec2 p = a[i], r = a[(i + 1) % a.size()] - p, q = b[j], s = b[(j + 1) % b.size()] - q;
      const double den = r.x * s.y - r.y * s.x;
      if (den == 0) continue;
      const double t = ((q.x - p.x) * s.y - (q.y - p.y) * s.x) / den;
      const double u = ((q.x - p.x) * r.y - (q.y - p.y) * r.x) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) xs.push_back(p.x + t * r.x);
    }
  std::sort(xs.begin(), xs.end());
  double area = 0;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    if (xs[k + 1] <= xs[k]) continue;
    const double x = 0.5 * (xs[k] + xs[k + 1]);
    const auto ia = cut(a, x), ib = cut(b, x);
    double len = 0;
    for (auto [a0, a1] : ia)
      for (auto [b0, b1] : ib) len += std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
    area += len * (xs[k + 1] - xs[k]);
  }
  return area;
}

Polygon2 rect_poly(const Rect2& w) { return {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}}; }

double total_area(const std::vector<Polygon2>& ps) {
  double s = 0;
  for (const auto& p : ps) s += signed_area(p);
  return s;
}

// A random simple polygon: star-shaped about a centre, vertices at sorted angles.
Polygon2 random_star(std::mt19937_64& rng, int n, double cx, double cy, double rmin, double rmax, bool on_grid) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> ang;
  for (int k = 0; k < n; ++k) ang.push_back(u(rng) * 2 * M_PI);
  std::sort(ang.begin(), ang.end());
  Polygon2 p;
  for (double a : ang) {
    const double r = rmin + (rmax - rmin) * u(rng);
    Vec2 v{cx + r * std::cos(a), cy + r * std::sin(a)};
    if (on_grid) v = {std::round(v.x), std::round(v.y)};
    p.push_back(v);
  }
  return p;
}

TEST(SutherlandHodgman, HandWorkedTriangle) {
  // Triangle (−2,0),(6,0),(2,4) against [0,4]²: its sides x = y − 2 and x = 6 − y cut the
  // square's top corners off as right triangles with legs 2, so the area is 16 − 2 − 2 = 12,
  // with vertices (0,0),(4,0),(4,2),(2,4),(0,2).
  const Polygon2 tri{{-2, 0}, {6, 0}, {2, 4}};
  const Polygon2 r = sutherland_hodgman(tri, Rect2{0, 0, 4, 4});
  EXPECT_NEAR(signed_area(r), 12, 1e-12);
  EXPECT_EQ(r.size(), 5u);
  for (const Vec2& p : r) {
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, 4);
    EXPECT_GE(p.y, 0);
    EXPECT_LE(p.y, 4);
  }
}

TEST(SutherlandHodgman, ContainedDisjointAndTouching) {
  const Rect2 w{0, 0, 10, 10};
  const Polygon2 inner{{1, 1}, {2, 1}, {2, 3}};
  EXPECT_EQ(sutherland_hodgman(inner, w), inner);
  EXPECT_TRUE(sutherland_hodgman(Polygon2{{11, 0}, {12, 0}, {12, 1}}, w).empty());
  // Touching the window along its right edge only: no area left.
  EXPECT_TRUE(sutherland_hodgman(Polygon2{{10, 0}, {12, 0}, {12, 1}, {10, 1}}, w).empty());
  // The window inside the polygon: the window itself.
  EXPECT_NEAR(signed_area(sutherland_hodgman(Polygon2{{-5, -5}, {15, -5}, {15, 15}, {-5, 15}}, w)), 100, 1e-12);
  EXPECT_THROW(sutherland_hodgman(Polygon2{{0, 0}, {1, 1}}, w), Error);
}

TEST(SutherlandHodgman, RandomAreasMatchIntegration) {
  std::mt19937_64 rng(5);
  const Rect2 w{-1, -2, 3, 2.5};
  const Polygon2 wp = rect_poly(w);
  for (int it = 0; it < 500; ++it) {
    const Polygon2 s = random_star(rng, 3 + it % 12, 1, 0, 0.5, 4, it % 3 == 0);
    if (!is_simple(s) || signed_area(s) == 0) continue;
    const Polygon2 r = sutherland_hodgman(s, w);
    EXPECT_NEAR(std::fabs(signed_area(r)), intersection_area(s, wp), 1e-9) << "iteration " << it;
    for (const Vec2& p : r) EXPECT_TRUE(p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax) << it;
  }
}

TEST(SutherlandHodgman, ConvexClipEitherOrientation) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int it = 0; it < 300; ++it) {
    Polygon2 clip;
    for (int k = 0; k < 6; ++k) {
      const double a = 2 * M_PI * (k + 0.8 * u(rng)) / 6;
      clip.push_back({2 * std::cos(a), 1.5 * std::sin(a)});
    }
    if (it % 2) std::reverse(clip.begin(), clip.end());
    const Polygon2 s = random_star(rng, 3 + it % 9, 0.5, 0.2, 0.3, 3, false);
    if (!is_simple(s)) continue;
    const Polygon2 r = sutherland_hodgman(s, clip);
    EXPECT_NEAR(std::fabs(signed_area(r)), intersection_area(s, clip), 1e-9) << "iteration " << it;
  }
  EXPECT_THROW(sutherland_hodgman(Polygon2{{0, 0}, {1, 0}, {0, 1}},
                                  Polygon2{{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}),
               Error);
}

TEST(WeilerAtherton, OverlappingSquares) {
  const Polygon2 a{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, b{{2, 2}, {6, 2}, {6, 6}, {2, 6}};
  const auto r = weiler_atherton(a, b);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), 4, 1e-12);
  EXPECT_EQ(r[0].size(), 4u);
  for (const Vec2& p : r[0]) {
    EXPECT_TRUE(p.x == 2 || p.x == 4) << p.x;
    EXPECT_TRUE(p.y == 2 || p.y == 4) << p.y;
  }
}

TEST(WeilerAtherton, ConcaveGivesSeveralPolygons) {
  // A U (two arms x∈[0,1] and x∈[3,4], joined below y=1) cut by the bar 2 ≤ y ≤ 3.
  const Polygon2 u{{0, 0}, {4, 0}, {4, 4}, {3, 4}, {3, 1}, {1, 1}, {1, 4}, {0, 4}};
  const Polygon2 bar{{-1, 2}, {5, 2}, {5, 3}, {-1, 3}};
  const auto r = weiler_atherton(u, bar);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(signed_area(r[0]), 1, 1e-12);
  EXPECT_NEAR(signed_area(r[1]), 1, 1e-12);
  // Clockwise inputs give the same region.
  Polygon2 ucw(u.rbegin(), u.rend()), barcw(bar.rbegin(), bar.rend());
  EXPECT_NEAR(total_area(weiler_atherton(ucw, barcw)), 2, 1e-12);
  EXPECT_NEAR(total_area(weiler_atherton(bar, u)), 2, 1e-12);
}

TEST(WeilerAtherton, NoIntersectionsContainmentAndDisjoint) {
  const Polygon2 big{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, small{{2, 2}, {3, 2}, {3, 5}};
  auto r = weiler_atherton(big, small);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), 1.5, 1e-12);
  r = weiler_atherton(small, big);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), 1.5, 1e-12);
  EXPECT_TRUE(weiler_atherton(small, Polygon2{{20, 20}, {21, 20}, {21, 21}}).empty());
  // The same polygon twice: itself.
  r = weiler_atherton(big, big);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), 100, 1e-12);
}

TEST(WeilerAtherton, DegenerateContacts) {
  const Polygon2 sq{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  // Sharing an edge from outside: the regions only touch, nothing of positive area.
  EXPECT_TRUE(weiler_atherton(sq, Polygon2{{4, 0}, {8, 0}, {8, 4}, {4, 4}}).empty());
  // Touching at one vertex.
  EXPECT_TRUE(weiler_atherton(sq, Polygon2{{4, 4}, {6, 4}, {6, 6}}).empty());
  // A diamond whose left vertex lies on the square's right edge, from outside: a contact point.
  const Polygon2 diamond{{4, 2}, {6, 0}, {8, 2}, {6, 4}};
  EXPECT_TRUE(weiler_atherton(sq, diamond).empty());
  // A diamond through two of the square's corners, with a vertex on its centre: the left half of
  // the diamond (area 4) is inside.
  const Polygon2 diamond_in{{2, 2}, {4, 0}, {6, 2}, {4, 4}};
  auto r = weiler_atherton(sq, diamond_in);
  EXPECT_NEAR(total_area(r), 4, 1e-12);
  // Inside, sharing part of an edge (same direction after orientation).
  r = weiler_atherton(sq, Polygon2{{1, 0}, {3, 0}, {3, 2}, {1, 2}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), 4, 1e-12);
  // A clip polygon that touches itself is not simple.
  const Polygon2 bow_clip{{0, 0}, {4, 0}, {2, 2}, {4, 4}, {0, 4}, {2, 2}};
  EXPECT_THROW(weiler_atherton(sq, bow_clip), Error);  // touches itself: not simple
  // Vertices of the subject on the band's boundary lines.
  const Polygon2 hourglass_subject{{0, 0}, {4, 0}, {2.5, 2}, {4, 4}, {0, 4}, {1.5, 2}};
  const Polygon2 band{{-1, 1.5}, {5, 1.5}, {5, 2.5}, {-1, 2.5}};
  r = weiler_atherton(hourglass_subject, band);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(total_area(r), intersection_area(hourglass_subject, band), 1e-12);
}

TEST(WeilerAtherton, RejectsSelfIntersecting) {
  const Polygon2 bowtie{{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  EXPECT_THROW(weiler_atherton(bowtie, Polygon2{{0, 0}, {1, 0}, {0, 1}}), Error);
  EXPECT_THROW(weiler_atherton(Polygon2{{0, 0}, {1, 0}, {0, 1}}, Polygon2{{0, 0}, {1, 0}}), Error);
  // Beyond the vertex limit: an error at once, not a quadratic wait.
  Polygon2 big;
  for (std::size_t k = 0; k <= kMaxWeilerAthertonVertices; ++k) {
    const double a = 2 * M_PI * static_cast<double>(k) / (kMaxWeilerAthertonVertices + 1);
    big.push_back({std::cos(a), std::sin(a)});
  }
  EXPECT_THROW(weiler_atherton(big, Polygon2{{0, 0}, {1, 0}, {0, 1}}), Error);
  // Two perpendicular combs of 1000 long teeth meet in millions of points: an error once the
  // classification work would pass its bound, before the memory for the pieces is spent.
  const int k = 1000, top = 2 * k;
  Polygon2 comb{{0, 0}, {2.0 * k - 1, 0}};
  for (int i = k - 1; i >= 0; --i) {
    comb.push_back({2.0 * i + 1, double(top)});
    comb.push_back({2.0 * i, double(top)});
    if (i > 0) {
      comb.push_back({2.0 * i, 1});
      comb.push_back({2.0 * i - 1, 1});
    }
  }
  ASSERT_TRUE(is_simple(comb));
  Polygon2 transposed;
  for (const Vec2& v : comb) transposed.push_back({v.y, v.x});
  EXPECT_THROW(weiler_atherton(comb, transposed), Error);
}

TEST(WeilerAtherton, RandomPolygonsAreaAndMembership) {
  std::mt19937_64 rng(123);
  std::uniform_real_distribution<double> u(0, 1);
  int tested = 0;
  for (int it = 0; it < 600; ++it) {
    const bool grid = it % 2 == 0;  // integer vertices make shared vertices and edges likely
    const double s = grid ? 6 : 1;
    const Polygon2 a = random_star(rng, 3 + it % 10, 0, 0, 0.3 * s, 2 * s, grid);
    const Polygon2 b = random_star(rng, 3 + (it / 3) % 10, 0.7 * s * u(rng), 0.5 * s * u(rng), 0.3 * s, 2 * s, grid);
    if (!is_simple(a) || !is_simple(b)) continue;
    ++tested;
    const auto r = weiler_atherton(a, b);
    EXPECT_NEAR(total_area(r), intersection_area(a, b), 1e-9 * s * s) << "iteration " << it;
    for (const auto& p : r) {
      EXPECT_TRUE(is_simple(p)) << "iteration " << it;
      EXPECT_GT(signed_area(p), 0) << "iteration " << it;
    }
    // Points well away from every boundary are in the result exactly when they are in both.
    for (int k = 0; k < 50; ++k) {
      const Vec2 q{(u(rng) * 4 - 2) * s, (u(rng) * 4 - 2) * s};
      if (distance_to_boundary(a, q) < 1e-6 * s || distance_to_boundary(b, q) < 1e-6 * s) continue;
      bool in_r = false;
      for (const auto& p : r) in_r = in_r || point_in_polygon(p, q);
      EXPECT_EQ(in_r, point_in_polygon(a, q) && point_in_polygon(b, q)) << "iteration " << it << " point " << q.x << "," << q.y;
    }
  }
  EXPECT_GT(tested, 200);
}

TEST(WeilerAtherton, ThinConvexPolygonsOverlappingAlongAnEdge) {
  // Two slivers whose edges run within 1e-13 px of each other: the subject's edge from
  // (400.87…, 137.14…) to (395.45…, 136.79…) lies just inside the clip's long edge, and its
  // rounded midpoint falls just outside.  Both polygons are convex, so the intersection is one
  // convex polygon, of the area that Sutherland–Hodgman and the integration give.
  const Polygon2 s{{395.3515625, 136.55078125},
                   {404.296875, 136.41796875},
                   {400.87224350299527, 137.14116271196215},
                   {395.45475198544779, 136.78962432867689}};
  const Polygon2 c{{393.21875, 136.64453125}, {403.45703125, 136.75}, {404.35546875, 137.3671875}};
  const auto r = weiler_atherton(s, c);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(signed_area(r[0]), intersection_area(s, c), 1e-9);
  EXPECT_NEAR(signed_area(r[0]), signed_area(sutherland_hodgman(s, c)), 1e-9);
  EXPECT_GT(signed_area(r[0]), 1.8);
}

TEST(WeilerAtherton, VertexJustOffAnEdge) {
  // The clip's first vertex is put on the subject's bottom edge by rounded arithmetic, so it lies
  // an ulp or so to one side: both clip edges at it cross that edge (or neither does) within
  // 1e-16 of each other, and their rounded crossing points may coincide with the vertex or come
  // in the wrong order along the edge.  The intersection is still one polygon of the right area.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0, 1);
  for (int it = 0; it < 400; ++it) {
    const Polygon2 a{{-8.84 + u(rng), 0.01 * u(rng)}, {-8.5 + u(rng), -0.1}, {-6.3, 0.24 + u(rng)}, {-8.9, 0.3}};
    const Polygon2 sa = convex_hull(a);
    if (sa.size() < 3) continue;
    const Vec2 on_edge = sa[0] + (sa[1] - sa[0]) * (0.2 + 0.6 * u(rng));
    const Polygon2 b = convex_hull({on_edge, {2.7, 0.003 * u(rng)}, {0.3, 0.33}, {-3.0, 0.55 * u(rng) + 0.2}});
    if (b.size() < 3) continue;
    const auto r = weiler_atherton(sa, b);
    const Polygon2 sh = sutherland_hodgman(sa, b);
    const double expected = sh.empty() ? 0.0 : signed_area(sh);
    EXPECT_NEAR(total_area(r), expected, 1e-12) << "iteration " << it;
    EXPECT_NEAR(total_area(r), intersection_area(sa, b), 1e-9) << "iteration " << it;
    EXPECT_LE(r.size(), 1u) << "iteration " << it;
  }
}

TEST(WeilerAtherton, RandomConvexPairsHaveSutherlandHodgmansArea) {
  // For two convex polygons Sutherland–Hodgman is exact in topology (one half-plane at a time,
  // each decided by the exact predicate), so Weiler–Atherton must give one convex polygon of the
  // same area, or nothing where that is empty.  The pairs: free coordinates, the rasterizer's
  // 1/256-px grid (shared vertices and vertices on edges), quarter-pixel grids, slivers (edges
  // nearly parallel, crossings ill-conditioned) and a vertex within rounding of an edge.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(0, 1);
  int overlapping = 0;
  for (int it = 0; it < 20000; ++it) {
    const int mode = it % 5;
    const double grid = mode == 1 ? 256 : mode == 3 ? 4 : 0;
    const double rx = mode == 2 ? 10 : 5, ry = mode == 2 ? 0.5 : 5;
    auto point = [&](double cx, double cy) {
      Vec2 v{cx + rx * (2 * u(rng) - 1), cy + ry * (2 * u(rng) - 1)};
      if (grid > 0) v = {std::round(v.x * grid) / grid, std::round(v.y * grid) / grid};
      return v;
    };
    std::vector<Vec2> pa, pb;
    const int na = 3 + it % 5, nb = 3 + (it / 5) % 5;
    for (int k = 0; k < na; ++k) pa.push_back(point(0, 0));
    const double cx = 3 * u(rng), cy = 0.5 * u(rng);
    for (int k = 0; k < nb; ++k) pb.push_back(point(cx, cy));
    const Polygon2 a = convex_hull(pa);
    if (a.empty()) continue;
    // Mode 4: a vertex of b on an edge of a by rounded arithmetic (an ulp or so off it).
    if (mode == 4) pb[0] = a[0] + (a[1] - a[0]) * u(rng);
    const Polygon2 b = convex_hull(pb);
    if (b.empty()) continue;
    const auto r = weiler_atherton(a, b);
    const Polygon2 sh = sutherland_hodgman(a, b);
    const double expected = sh.empty() ? 0.0 : signed_area(sh);
    overlapping += expected > 0;
    EXPECT_NEAR(total_area(r), expected, 1e-9 * (1 + expected)) << "iteration " << it;
    EXPECT_LE(r.size(), 1u) << "iteration " << it;
    for (const auto& p : r) EXPECT_GT(signed_area(p), 0) << "iteration " << it;
  }
  EXPECT_GT(overlapping, 8000);
}

}  // namespace
}  // namespace softgfx
