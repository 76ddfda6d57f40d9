#include <softgfx/geometry/bezier_surface.h>

#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/geometry/detail/curve_test_util.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using testing::expect_near;

BezierPatch random_patch(std::mt19937& rng, int m, int n) {
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Vec3> cp;
  for (int k = 0; k < (m + 1) * (n + 1); ++k) cp.push_back({u(rng), u(rng), u(rng)});
  return BezierPatch(m, n, cp);
}

// A dome-like patch whose side u = 0 is one point (the apex), as at the teapot's lid and bottom.
// The second row lies in the horizontal plane of the apex, so the surface is tangent to that
// plane there (like the top of the teapot's knob); `drop` > 0 tilts it into a cone instead.
BezierPatch apex_patch(double drop = 0) {
  std::vector<Vec3> cp;
  const Vec3 apex{0, 2, 0};
  for (int j = 0; j < 4; ++j) cp.push_back(apex);
  for (int i = 1; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double a = j * 0.5, r = i * 0.5;  // radians around, radius outward
      cp.push_back({r * std::cos(a), 2 - (i - 1) * 0.5 - drop * r, -r * std::sin(a)});
    }
  return BezierPatch(3, 3, cp);
}

TEST(BezierSurface, BilinearHandValueAndCorners) {
  // Degree 1 × 1 over (0,0,0), (0,1,0) / (1,0,0), (1,1,1): the centre is the average (1/2, 1/2, 1/4).
  const BezierPatch p(1, 1, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 1}});
  expect_near(p.evaluate(0.5, 0.5), {0.5, 0.5, 0.25}, 1e-15, "centre");
  // At (u, v) = (1/4, 1/2): x = u, y = v, z = u·v.
  expect_near(p.evaluate(0.25, 0.5), {0.25, 0.5, 0.125}, 1e-15, "(1/4, 1/2)");
  // The contract's layout: P[i·(N+1) + j], i along u.
  const BezierPatch q(1, 2, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 5}});
  EXPECT_EQ(q.evaluate(1, 0), Vec3(0, 1, 0));
  EXPECT_EQ(q.evaluate(0, 1), Vec3(2, 0, 0));
  EXPECT_EQ(q.evaluate(1, 1), Vec3(2, 1, 5));
}

TEST(BezierSurface, DeCasteljauAgreesWithTheBernsteinSum) {
  std::mt19937 rng(1);
  for (auto [m, n] : {std::pair{3, 3}, {2, 4}, {1, 5}, {0, 3}, {4, 0}}) {
    const BezierPatch p = random_patch(rng, m, n);
    for (double u = 0; u <= 1; u += 0.125)
      for (double v = 0; v <= 1; v += 0.125)
        expect_near(p.evaluate(u, v), p.evaluate_bernstein(u, v), 1e-12,
                    "degree " + std::to_string(m) + "," + std::to_string(n));
  }
}

TEST(BezierSurface, BoundaryCurvesAreTheBoundaryRowsCurves) {
  std::mt19937 rng(2);
  const BezierPatch p = random_patch(rng, 3, 2);
  const BezierCurve row0({p.control(0, 0), p.control(0, 1), p.control(0, 2)});
  const BezierCurve col2({p.control(0, 2), p.control(1, 2), p.control(2, 2), p.control(3, 2)});
  for (double t = 0; t <= 1; t += 0.1) {
    expect_near(p.evaluate(0, t), row0.evaluate(t), 1e-12, "u = 0");
    expect_near(p.evaluate(t, 1), col2.evaluate(t), 1e-12, "v = 1");
    expect_near(p.curve_at_u(0.3).evaluate(t), p.evaluate(0.3, t), 1e-12, "iso-curve u = 0.3");
    expect_near(p.curve_at_v(0.6).evaluate(t), p.evaluate(t, 0.6), 1e-12, "iso-curve v = 0.6");
  }
  EXPECT_EQ(p.evaluate(0, 0), p.control(0, 0));
  EXPECT_EQ(p.evaluate(1, 1), p.control(3, 2));
}

TEST(BezierSurface, LiesInTheConvexHullOfItsNet) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  const BezierPatch p = random_patch(rng, 3, 3);
  for (int k = 0; k < 30; ++k) {
    const Vec3 w = normalize(Vec3{g(rng), g(rng), g(rng)});
    double hull = -1e300;
    for (const Vec3& q : p.control_points()) hull = std::max(hull, dot(q, w));
    for (double u = 0; u <= 1; u += 0.1)
      for (double v = 0; v <= 1; v += 0.1) EXPECT_LE(dot(p.evaluate(u, v), w), hull + 1e-12);
  }
}

TEST(BezierSurface, PartialDerivativesMatchDifferences) {
  std::mt19937 rng(4);
  const BezierPatch p = random_patch(rng, 3, 2);
  const double h = 1e-5;
  for (double u = 0.1; u < 1; u += 0.2)
    for (double v = 0.1; v < 1; v += 0.2) {
      expect_near(p.du(u, v), (p.evaluate(u + h, v) - p.evaluate(u - h, v)) / (2 * h), 1e-6, "P_u");
      expect_near(p.dv(u, v), (p.evaluate(u, v + h) - p.evaluate(u, v - h)) / (2 * h), 1e-6, "P_v");
      expect_near(p.duv(u, v), (p.du(u, v + h) - p.du(u, v - h)) / (2 * h), 1e-5, "P_uv");
    }
}

TEST(BezierSurface, NormalOfAPlaneAndOfATransposedPatch) {
  // u along x, v along y in z = 0: P_u × P_v = +z.
  std::vector<Vec3> cp;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cp.push_back({double(i), double(j) + 0.1 * i * i, 0});
  const BezierPatch p(2, 2, cp);
  expect_near(p.normal(0.3, 0.7), {0, 0, 1}, 1e-15, "plane");
  expect_near(p.transposed().normal(0.7, 0.3), {0, 0, -1}, 1e-15, "transposed");
  expect_near(p.transposed().evaluate(0.7, 0.3), p.evaluate(0.3, 0.7), 1e-15, "transposed point");
}

TEST(BezierSurface, NormalAtACollapsedSideIsTheLimitOfNearbyNormals) {
  const BezierPatch p = apex_patch();
  for (double v = 0; v <= 1; v += 0.25) {
    const Vec3 at = p.normal(0, v), nearby = p.normal(1e-6, v);
    EXPECT_NEAR(length(at), 1, 1e-12) << "v " << v;
    EXPECT_LT(length(at - nearby), 1e-5) << "v " << v;
    // Tangent to the apex's horizontal plane: the limit normal is vertical whatever v.
    EXPECT_NEAR(std::fabs(at.y), 1, 1e-9) << "v " << v;
  }
  // A cone has no tangent plane at its apex: the limit depends on the direction v of approach,
  // and is still the limit of the nearby normals.
  const BezierPatch cone = apex_patch(1.0);
  for (double v = 0; v <= 1; v += 0.25) {
    EXPECT_LT(length(cone.normal(0, v) - cone.normal(1e-7, v)), 1e-5) << "v " << v;
    EXPECT_LT(std::fabs(cone.normal(0, v).y), 0.99) << "v " << v;
  }
  // The same side taken as v = 1 of the transposed and reversed net.
  const BezierPatch t = p.transposed();
  const Vec3 n = t.normal(0.5, 0);
  EXPECT_LT(length(n - t.normal(0.5, 1e-6)), 1e-5);
}

TEST(BezierSurface, TessellationOfOnePatch) {
  std::mt19937 rng(5);
  const BezierPatch p = random_patch(rng, 3, 3);
  TessellationOptions o;
  o.segments_u = 4;
  o.segments_v = 6;
  const Mesh m = tessellate(p, o);
  EXPECT_EQ(m.vertex_count(), 5u * 7u);
  EXPECT_EQ(m.face_count(), 24u);
  EXPECT_NO_THROW(m.validate());
  for (std::size_t f = 0; f < m.face_count(); ++f) EXPECT_EQ(m.face_size(f), 4u) << "face " << f;
  for (const Vec3& n : m.normals) EXPECT_NEAR(length(n), 1, 1e-12);
  // Every vertex is on the surface at its texcoord.
  for (std::size_t c = 0; c < m.corner_count(); ++c) {
    const Vec2 uv = m.texcoords[m.texcoord_indices[c]];
    expect_near(m.corner_position(c), p.evaluate(uv.x, uv.y), 1e-12, "corner " + std::to_string(c));
  }
  // The first quad's winding agrees with the patch normal.
  const auto f0 = m.face(0);
  const Vec3 e = cross(m.positions[f0[1]] - m.positions[f0[0]], m.positions[f0[3]] - m.positions[f0[0]]);
  EXPECT_GT(dot(e, p.normal(0, 0)), 0);
}

TEST(BezierSurface, PatchesSharingAnEdgeShareItsVertices) {
  // Two patches side by side along v: the second's row... column j = 0 is the first's column j = 3,
  // traversed in the opposite u direction (so the evaluations round differently).
  std::mt19937 rng(6);
  const BezierPatch a = random_patch(rng, 3, 3);
  std::vector<Vec3> cp = random_patch(rng, 3, 3).control_points();
  for (int i = 0; i < 4; ++i) cp[static_cast<std::size_t>(i * 4)] = a.control(3 - i, 3);
  const BezierPatch b(3, 3, cp);
  const std::vector<BezierPatch> both{a, b};
  TessellationOptions o;
  o.segments_u = o.segments_v = 5;
  const Mesh m = tessellate(both, o);
  EXPECT_EQ(m.vertex_count(), 2u * 36u - 6u);
  // Count the faces on each undirected edge: the shared border's 5 edges have two.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto v = m.face(f);
    for (std::size_t k = 0; k < v.size(); ++k) {
      auto e = std::minmax(v[k], v[(k + 1) % v.size()]);
      ++uses[{e.first, e.second}];
    }
  }
  int twice = 0, once = 0;
  for (const auto& [e, n] : uses) (n == 2 ? twice : once) += 1;
  EXPECT_EQ(twice, 2 * 40 + 5);  // 60 edges per 5 × 5 grid, 40 inside; plus the shared border
  EXPECT_EQ(once, 2 * 3 * 5);       // the six outer borders
  const Mesh apart = tessellate(both, TessellationOptions{5, 5, false});
  EXPECT_EQ(apart.vertex_count(), 72u);
}

TEST(BezierSurface, ACollapsedSideBecomesTriangles) {
  const Mesh m = tessellate(apex_patch(), TessellationOptions{4, 4, true});
  EXPECT_EQ(m.vertex_count(), 1u + 4u * 5u);
  std::size_t triangles = 0;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto v = m.face(f);
    triangles += v.size() == 3;
    for (std::size_t k = 0; k < v.size(); ++k) EXPECT_NE(v[k], v[(k + 1) % v.size()]) << "face " << f;
  }
  EXPECT_EQ(triangles, 4u);
  for (const Vec3& n : m.normals) EXPECT_NEAR(length(n), 1, 1e-12);
}

TEST(BezierSurface, BadInputIsAnError) {
  EXPECT_THROW(BezierPatch(1, 1, {{0, 0, 0}}), Error);
  EXPECT_THROW(BezierPatch(-1, 1, {}), Error);
  EXPECT_THROW(BezierPatch(0, 0, {{INFINITY, 0, 0}}), Error);
  EXPECT_THROW((void)tessellate(apex_patch(), TessellationOptions{0, 4, true}), Error);
}

}  // namespace
}  // namespace softgfx
