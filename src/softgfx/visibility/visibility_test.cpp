// The visibility methods against definitions: the id-buffer methods against a brute-force
// "nearest polygon at each pixel centre" on seeded random polygon soups; hand-worked cases for the
// A-buffer's lists, the BSP tree, Newell's splitting, the scan-line spans and Warnock's cases.
// (The methods against each other, through the renderer: render/visibility_methods_test.cpp.)
#include <softgfx/visibility/visibility.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <softgfx/visibility/visibility_test_polygons.h>
#include <softgfx/util/detail/enum_names_test_util.h>

#include <softgfx/util/error.h>
#include <softgfx/visibility/abuffer.h>
#include <softgfx/visibility/bsp_tree.h>
#include <softgfx/visibility/painters.h>
#include <softgfx/visibility/scanline_visibility.h>
#include <softgfx/visibility/warnock.h>
#include <softgfx/visibility/weiler_atherton_visibility.h>

namespace softgfx {
namespace {

TEST(Visibility, ParseAndNames) {
  for (Visibility v : {Visibility::ZBuffer, Visibility::ABuffer, Visibility::Painter, Visibility::Bsp, Visibility::ScanLine,
                       Visibility::Warnock, Visibility::WeilerAtherton})
    EXPECT_EQ(parse_visibility(to_string(v)), v);
  EXPECT_THROW(parse_visibility("zbufer"), Error);
  EXPECT_THROW(parse_visibility(""), Error);
}

TEST(ABuffer, ListsSortFrontToBackAndDropTheFarthestBeyondTheCap) {
  ABufferTile t;
  t.reset({0, 0, 2, 1}, 2);
  // Pixel (0, 0): three fragments, keys 0.2 (far), 0.5, 0.9 (near); cap 2 drops the 0.2 one.
  t.add(0, 0, 0.5f, 7, 0.5f);
  t.add(0, 0, 0.2f, 8, 1.0f);
  t.add(0, 0, 0.9f, 9, 0.25f);
  // Pixel (1, 0): equal keys sort by id (scene order); the first is opaque and hides the second.
  t.add(1, 0, 0.4f, 5, 1.0f);
  t.add(1, 0, 0.4f, 3, 1.0f);
  t.resolve();
  EXPECT_EQ(t.dropped(), 1u);
  EXPECT_EQ(t.fragments(), 5u);
  EXPECT_EQ(t.max_fragments(), 2u);
  int n = 0;
  const ABufferTile::Layer* l = t.layers(0, 0, n);
  ASSERT_EQ(n, 2);
  // w₀ = 0.25, w₁ = 0.5 · 0.75 = 0.375, T = 0.75 · 0.5 = 0.375.
  EXPECT_EQ(l[0].id, 9u);
  EXPECT_FLOAT_EQ(l[0].weight, 0.25f);
  EXPECT_TRUE(l[0].nearest);
  EXPECT_EQ(l[1].id, 7u);
  EXPECT_FLOAT_EQ(l[1].weight, 0.375f);
  EXPECT_FLOAT_EQ(t.transmittance(0, 0), 0.375f);
  l = t.layers(1, 0, n);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(l[0].id, 3u);
  EXPECT_EQ(l[0].weight, 1.0f);
  EXPECT_EQ(t.transmittance(1, 0), 0.0f);
}

// ---- The id-buffer methods on hand-made screen-space input ---------------------------------------

using testing::add_polygon;

// The definition: at each pixel centre the nearest polygon covering it (larger key), ties to the
// lower id; also the gap to the second nearest, to tell near ties.
void brute_force(const VisibilityInput& in, std::vector<std::uint32_t>& ids, std::vector<float>& gap) {
  ids.assign(static_cast<std::size_t>(in.width * in.height), kNoPolygon);
  gap.assign(ids.size(), INFINITY);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      float best = -INFINITY, second = -INFINITY;
      std::uint32_t id = kNoPolygon;
      for (std::size_t t = 0; t < in.triangles.size(); ++t) {
        if (!covers(in.triangles[t], x, y)) continue;
        const float z = depth_at(in.triangles[t], x, y);
        if (z > best || (z == best && in.owner[t] < id)) {
          if (id != in.owner[t]) second = best;
          best = z, id = in.owner[t];
        } else if (in.owner[t] != id) {
          second = std::max(second, z);
        }
      }
      const std::size_t i = static_cast<std::size_t>(y * in.width + x);
      ids[i] = id;
      gap[i] = best - second;
    }
}

using Method = void (*)(const VisibilityInput&, std::vector<std::uint32_t>&, VisibilityStats&);
void painter_method(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& s) { painters_visibility(in, ids, s); }
void weiler_atherton_method(const VisibilityInput& in, std::vector<std::uint32_t>& ids, VisibilityStats& s) {
  weiler_atherton_visibility(in, ids, s);
}
const std::pair<const char*, Method> kIdMethods[] = {{"painter", painter_method},
                                                     {"scanline", scanline_visibility},
                                                     {"warnock", warnock_visibility},
                                                     {"weiler-atherton", weiler_atherton_method}};

TEST(IdBufferMethods, MatchTheNearestPolygonOnRandomSoups) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> pos(-10, 70), depth(0.1, 1.0);
  for (int round = 0; round < 12; ++round) {
    VisibilityInput in;
    in.width = 61;
    in.height = 47;
    const int n = 4 + round * 3;
    for (int k = 0; k < n; ++k) {
      // Random triangles and quads, planar in (x, y, ζ) by construction (ζ = a·x + b·y + c).
      const double a = depth(rng) * 0.01 - 0.005, b = depth(rng) * 0.01 - 0.005, c = depth(rng);
      std::vector<Vec3> v;
      const double cx = pos(rng), cy = pos(rng), r = 5 + 20 * depth(rng);
      const int corners = k % 2 == 0 ? 3 : 4;
      const double phase = 6.283 * depth(rng);
      for (int i = 0; i < corners; ++i) {
        const double ang = phase + 6.283185307 * i / corners;
        const double x = cx + r * std::cos(ang), y = cy + r * std::sin(ang);
        v.push_back({x, y, a * x + b * y + c});
      }
      add_polygon(in, v);
    }
    std::vector<std::uint32_t> expected;
    std::vector<float> gap;
    brute_force(in, expected, gap);
    for (const auto& [name, method] : kIdMethods) {
      std::vector<std::uint32_t> ids;
      VisibilityStats stats;
      method(in, ids, stats);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        if (ids[i] == expected[i] || gap[i] < 1e-5f) continue;
        ADD_FAILURE() << name << " round " << round << ": pixel " << i % 61 << "," << i / 61 << " is " << ids[i]
                      << ", the nearest is " << expected[i];
        break;
      }
    }
  }
}

TEST(IdBufferMethods, HandWorkedCases) {
  VisibilityInput in;
  in.width = 16;
  in.height = 8;
  // Polygon 0: the rectangle x ∈ [2, 10], y ∈ [1, 5] at depth 0.5; polygon 1: x ∈ [6, 14],
  // y ∈ [3, 7] nearer (0.8).  Pixel centres i + ½: polygon 0 covers columns 2..9, rows 1..4.
  add_polygon(in, {{2, 1, 0.5}, {10, 1, 0.5}, {10, 5, 0.5}, {2, 5, 0.5}});
  add_polygon(in, {{6, 3, 0.8}, {14, 3, 0.8}, {14, 7, 0.8}, {6, 7, 0.8}});
  auto expected = [](int x, int y) -> std::uint32_t {
    if (x >= 6 && x < 14 && y >= 3 && y < 7) return 1;
    if (x >= 2 && x < 10 && y >= 1 && y < 5) return 0;
    return kNoPolygon;
  };
  for (const auto& [name, method] : kIdMethods) {
    std::vector<std::uint32_t> ids;
    VisibilityStats stats;
    method(in, ids, stats);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 16; ++x) EXPECT_EQ(ids[static_cast<std::size_t>(y * 16 + x)], expected(x, y)) << name << " pixel " << x << "," << y;
    if (std::string(name) == "scanline") {
      // Each rectangle enters as two fan triangles split by its diagonal (polygon 0's from (2, 1)
      // to (10, 5), crossing row y + ½ at x = 2 + 2·(y + ½ − 1)), so a row of one rectangle has
      // two spans.  Row 3: polygon 0's triangles cover columns 2–6 and 7–9, polygon 1's 6 and
      // 7–13: crossings at 2, 6, 7, 10, 14 → four spans, two overlapped ([6, 7) and [7, 10)).
      // Row 4: 2–8 and 9; 6–8 and 9–13: crossings 2, 6, 9, 10, 14 → four spans, two overlapped.
      EXPECT_EQ(stats.spans, 2u + 2u + 4u + 4u + 2u + 2u);
      EXPECT_EQ(stats.depth_spans, 4u);
    }
    if (std::string(name) == "painter") {
      EXPECT_EQ(stats.splits, 0u);
      EXPECT_EQ(stats.pieces, 2u);
    }
  }
  // Warnock: nothing at all is one empty window; a polygon surrounding the whole screen in front
  // of another is decided at the root (case 3).
  VisibilityInput empty;
  empty.width = 16;
  empty.height = 8;
  std::vector<std::uint32_t> ids;
  VisibilityStats w;
  warnock_visibility(empty, ids, w);
  EXPECT_EQ(w.windows, 1u);
  EXPECT_EQ(w.empty, 1u);
  VisibilityInput cover = empty;
  // (One triangle, so that a single polygon surrounds the screen: a quad's two fan triangles would
  // each cover only half of it.)
  add_polygon(cover, {{-1, -1, 0.9}, {40, -1, 0.9}, {-1, 30, 0.9}});
  add_polygon(cover, {{3, 2, 0.4}, {9, 2, 0.4}, {9, 6, 0.4}});
  w = {};
  warnock_visibility(cover, ids, w);
  EXPECT_EQ(w.windows, 1u);
  EXPECT_EQ(w.surrounded, 1u);
  for (std::uint32_t id : ids) EXPECT_EQ(id, 0u);
}

TEST(IdBufferMethods, PainterSplitsInterpenetratingPolygons) {
  // Two rectangles crossing along x = 8: polygon 0 goes from far (left) to near (right), polygon
  // 1 the other way, so each is in front on one side.
  VisibilityInput in;
  in.width = 16;
  in.height = 8;
  add_polygon(in, {{0, 0, 0.2}, {16, 0, 0.8}, {16, 8, 0.8}, {0, 8, 0.2}});
  add_polygon(in, {{0, 0, 0.8}, {16, 0, 0.2}, {16, 8, 0.2}, {0, 8, 0.8}});
  std::vector<std::uint32_t> ids;
  VisibilityStats s;
  painters_visibility(in, ids, s);
  EXPECT_GE(s.splits, 1u);
  EXPECT_EQ(s.unresolved, 0u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      EXPECT_EQ(ids[static_cast<std::size_t>(y * 16 + x)], x < 8 ? 1u : 0u) << "pixel " << x << "," << y;
}

TEST(IdBufferMethods, PainterTerminatesWithinItsWorkLimit) {
  // Many mutually crossing strips with a tiny work limit: it stops, paints everything, and says
  // how many overlaps it left.
  VisibilityInput in;
  in.width = 40;
  in.height = 40;
  for (int k = 0; k < 30; ++k) {
    const double z0 = (k % 2 == 0) ? 0.2 : 0.8, z1 = 1.0 - z0;
    add_polygon(in, {{0, k * 1.0, z0}, {40, k * 1.0 + 5, z1}, {40, k * 1.0 + 8, z1}, {0, k * 1.0 + 3, z0}});
  }
  std::vector<std::uint32_t> ids;
  VisibilityStats s;
  painters_visibility(in, ids, s, PainterLimits{0, 3});
  EXPECT_LE(s.splits + s.reorders, 3u);
  EXPECT_GE(s.pieces, 30u);
  EXPECT_GT(s.unresolved, 0u);
  // And with a limit on the pair tests: everything is still painted.
  s = {};
  PainterLimits few_tests;
  few_tests.max_tests = 10;
  painters_visibility(in, ids, s, few_tests);
  EXPECT_EQ(s.unresolved, 1u);
  EXPECT_GE(s.pieces, 30u);
  std::size_t painted = 0;
  for (std::uint32_t id : ids) painted += id != kNoPolygon ? 1 : 0;
  EXPECT_GT(painted, 40u * 30u) << "the strips cover most of the image";
}

// ---- The BSP tree ------------------------------------------------------------------------------

std::vector<Vec3> square(double z, double x0 = -1, double x1 = 1) { return {{x0, -1, z}, {x1, -1, z}, {x1, 1, z}, {x0, 1, z}}; }

TEST(BspTree, ParallelPolygonsNeedNoSplitAndSortByTheEye) {
  const std::vector<std::vector<Vec3>> polys = {square(0), square(1), square(2)};
  BspTree t;
  t.build(polys.size(), [&](std::size_t i) { return polys[i]; });
  EXPECT_EQ(t.splits(), 0u);
  EXPECT_EQ(t.fragments().size(), 3u);
  std::vector<std::uint32_t> order;
  auto sources = [&] {
    std::vector<std::uint32_t> s;
    for (std::uint32_t f : order) s.push_back(t.fragments()[f].source);
    return s;
  };
  t.back_to_front({0, 0, 10}, true, {}, order);
  EXPECT_EQ(sources(), (std::vector<std::uint32_t>{0, 1, 2}));
  t.back_to_front({0, 0, -10}, true, {}, order);
  EXPECT_EQ(sources(), (std::vector<std::uint32_t>{2, 1, 0}));
  t.back_to_front({0, 0, 1.5}, true, {}, order);  // between: the far ones on either side first
  const std::vector<std::uint32_t> s = sources();
  EXPECT_EQ(s.back() == 1 || s.back() == 2, true);
  EXPECT_EQ(s.size(), 3u);
  // A parallel projection looking along −z: the eye at +∞.
  t.back_to_front({}, false, {0, 0, -1}, order);
  EXPECT_EQ(sources(), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(BspTree, CrossingPolygonIsSplitIntoPiecesOnEachSide) {
  // The square z = 0 and the square x = 0 (in the y–z plane), crossing along the y axis.
  const std::vector<std::vector<Vec3>> polys = {square(0), {{0, -1, -1}, {0, -1, 1}, {0, 1, 1}, {0, 1, -1}}};
  BspTree t;
  t.build(polys.size(), [&](std::size_t i) { return polys[i]; });
  EXPECT_EQ(t.splits(), 1u);
  EXPECT_EQ(t.fragments().size(), 4u);  // two inputs, and the split one's two halves (the original stays in storage)
  std::vector<std::uint32_t> order;
  t.back_to_front({3, 0.5, 2}, true, {}, order);
  EXPECT_EQ(order.size(), 3u) << "the split polygon is drawn as its two halves";
  // Property: a fragment is never drawn before one that lies behind it on the eye's line of
  // sight — checked here as: every later fragment is not entirely behind an earlier one's plane
  // as the eye sees it.
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const std::span<const Vec3> a = t.fragment(order[i]), b = t.fragment(order[j]);
      // Plane of a: the eye's side positive.
      const Vec3 n = normalize(cross(a[1] - a[0], a[2] - a[0]));
      const double d = -dot(n, a[0]);
      const double eye_side = dot(n, Vec3{3, 0.5, 2}) + d;
      bool b_behind = true;
      for (const Vec3& p : b) b_behind &= (dot(n, p) + d) * eye_side < -1e-9;
      EXPECT_FALSE(b_behind) << "fragment " << order[j] << " is behind " << order[i] << " but drawn after it";
    }
}

TEST(BspTree, EveryPointOfASplitPolygonLiesInExactlyOneOfItsFragments) {
  // The same crossing squares: one is cut along the y axis into two halves.  A line through a
  // point of a polygon, crossing its plane, meets exactly one of the polygon's drawn fragments
  // there (points on the cut included: the halves are closed and open on the cut).
  const std::vector<std::vector<Vec3>> polys = {square(0), {{0, -1, -1}, {0, -1, 1}, {0, 1, 1}, {0, 1, -1}}};
  BspTree t;
  t.build(polys.size(), [&](std::size_t i) { return polys[i]; });
  ASSERT_EQ(t.splits(), 1u);
  std::size_t cut_fragments = 0;
  for (const double u : {-0.5, -0.25, 0.0, 0.25, 0.5})
    for (const double v : {-0.5, 0.0, 0.75}) {
      // Source 0 lies in z = 0 (points (u, v, 0)), source 1 in x = 0 (points (0, v, u)).
      const Vec3 a[2][2] = {{{u, v, -1}, {u, v, 1}}, {{-1, v, u}, {1, v, u}}};
      for (std::uint32_t source = 0; source < 2; ++source) {
        int hits = 0;
        for (std::uint32_t f : t.drawn_fragments()) {
          if (t.fragments()[f].source != source) continue;
          if (!t.cuts(f).empty()) ++cut_fragments;
          hits += t.line_meets_fragment(f, a[source][0], a[source][1]) ? 1 : 0;
        }
        EXPECT_EQ(hits, 1) << "source " << source << " at " << u << ", " << v;
      }
    }
  EXPECT_EQ(cut_fragments, 2u * 15u) << "the two halves of the split polygon, at every point";
  // A line parallel to the plane is not rejected (the caller has found the pixel on the polygon).
  for (std::uint32_t f : t.drawn_fragments()) {
    const Vec4& pl = t.plane(f);
    const Vec3 n{pl.x, pl.y, pl.z};
    const Vec3 along = std::fabs(n.x) > 0.5 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    EXPECT_TRUE(t.line_meets_fragment(f, Vec3{5, 5, 5}, Vec3{5, 5, 5} + along));
  }
}

TEST(BspTree, FragmentLimitIsAnError) {
  std::vector<std::vector<Vec3>> polys;
  for (int k = 0; k < 20; ++k) polys.push_back(square(k * 0.1 - 1, -2, 2));
  for (int k = 0; k < 20; ++k) polys.push_back({{k * 0.1 - 1, -1, -2}, {k * 0.1 - 1, -1, 2}, {k * 0.1 - 1, 1, 2}, {k * 0.1 - 1, 1, -2}});
  BspTree t;
  BspConfig c;
  c.max_fragments = 50;
  EXPECT_THROW(t.build(polys.size(), [&](std::size_t i) { return polys[i]; }, c), Error);
}

TEST(Visibility, NameTableRoundTripsAndErrorsNameTheField) {
  testing::expect_name_table_round_trips(kVisibilityNames,
                                         {Visibility::ZBuffer, Visibility::ABuffer, Visibility::Painter, Visibility::Bsp,
                                          Visibility::ScanLine, Visibility::Warnock, Visibility::WeilerAtherton},
                                         [](const std::string& t) { return parse_visibility(t); },
                                         [](Visibility v) { return to_string(v); });
  try {
    parse_visibility("zbufer");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "visibility");
    EXPECT_STREQ(e.what(), "visibility: unknown visibility method 'zbufer' (expected zbuffer, abuffer, painter, bsp, "
                           "scanline, warnock or weiler-atherton)");
  }
}

}  // namespace
}  // namespace softgfx
