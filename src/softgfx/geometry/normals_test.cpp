// Normals of planar and non-planar polygons (cross product vs Newell), plane equations worked
// by hand, and vertex normals with and without creases.
#include <softgfx/geometry/normals.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <softgfx/geometry/mesh_primitives.h>

namespace softgfx {
namespace {

void expect_vec(Vec3 got, Vec3 want, double tol, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

TEST(Normals, TriangleByHand) {
  // (1,0,0), (0,1,0), (0,0,1): P1P2 × P1P3 = (−1,1,0) × (−1,0,1) = (1,1,1); unit (1,1,1)/√3.
  // Plane x + y + z − 1 = 0 scaled: A = B = C = 1/√3, D = −1/√3.
  const std::vector<Vec3> t{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double s = 1 / std::sqrt(3.0);
  expect_vec(cross_product_normal(t), {s, s, s}, 1e-15, "cross");
  expect_vec(newell_normal(t), {s, s, s}, 1e-15, "newell");
  // Newell's vector is twice the area: area = √3/2, so |(A,B,C)| = √3.
  EXPECT_NEAR(length(newell_vector(t)), std::sqrt(3.0), 1e-15);
  const PlaneEquation p = plane_equation(t);
  EXPECT_NEAR(p.d, -s, 1e-15);
  for (Vec3 q : t) EXPECT_NEAR(p.distance(q), 0.0, 1e-15);
  EXPECT_NEAR(p.distance({0, 0, 0}), -s, 1e-15);  // the origin is behind the front side
}

TEST(Normals, NewellProjectedAreas) {
  // Newell's A, B, C are twice the signed areas of the projections on yOz, xOz, xOy.  The unit
  // square in z = 2 (counterclockwise from +z) projects to area 1 on xOy and to segments on
  // the others: (0, 0, 2).
  const std::vector<Vec3> sq{{0, 0, 2}, {1, 0, 2}, {1, 1, 2}, {0, 1, 2}};
  expect_vec(newell_vector(sq), {0, 0, 2}, 1e-15, "square");
  const PlaneEquation p = plane_equation(sq);
  expect_vec(p.normal, {0, 0, 1}, 1e-15, "square normal");
  EXPECT_NEAR(p.d, -2.0, 1e-15);  // z − 2 = 0
  // Clockwise: the normal flips.
  const std::vector<Vec3> cw{sq[3], sq[2], sq[1], sq[0]};
  expect_vec(cross_product_normal(cw), {0, 0, -1}, 1e-15, "clockwise");
}

TEST(Normals, CollinearFirstVerticesChooseOthers) {
  // The first three vertices are collinear (the notes: "choose other vertices"); the polygon
  // is the triangle (0,0,0), (2,0,0), (0,2,0) with an extra vertex on the first side.
  const std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  expect_vec(cross_product_normal(p), {0, 0, 1}, 1e-15, "cross");
  const std::vector<Vec3> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  expect_vec(cross_product_normal(line), {0, 0, 0}, 0, "collinear");
  expect_vec(newell_normal(line), {0, 0, 0}, 0, "collinear newell");
}

TEST(Normals, ConcavePolygonCrossProductFollowsWinding) {
  // An L-shaped hexagon in z = 0, counterclockwise: at the reflex corner (1,1) three
  // consecutive vertices give the wrong sign, but the extreme vertex is convex.
  const std::vector<Vec3> l2{{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  expect_vec(cross_product_normal(l2), {0, 0, 1}, 1e-15, "L");
  expect_vec(newell_normal(l2), {0, 0, 1}, 1e-15, "L newell");
  // Newell's C is twice the area 3 of the L.
  EXPECT_NEAR(newell_vector(l2).z, 6.0, 1e-14);
  // The naive first three vertices (2,1), (1,1), (1,2) meet at the reflex corner:
  // (−1,0,0) × (−1,1,0) = (0,0,−1), the wrong side.
  EXPECT_LT(cross(l2[1] - l2[0], l2[2] - l2[0]).z, 0);
}

TEST(Normals, NonPlanarQuadNewellVsCrossProduct) {
  // A skew quad: (0,0,0), (1,0,0), (1,1,h), (0,1,0).  Newell by hand:
  //   A = Σ (y_i − y_j)(z_i + z_j): edges (1,0,0)→(1,1,h): (0−1)(0+h) = −h; (1,1,h)→(0,1,0): 0;
  //       others 0  → A = −h.
  //   B = Σ (z_i − z_j)(x_i + x_j): (1,0,0)→(1,1,h): (0−h)(2) = −2h; (1,1,h)→(0,1,0): (h)(1) = h → B = −h.
  //   C = Σ (x_i − x_j)(y_i + y_j) = 2 (the unit square's projection).
  // The cross product at the extreme vertex (0,0,0) uses (1,0,0) and (0,1,0): (0,0,1), which
  // ignores the raised corner; Newell tilts toward it.
  const double h = 0.5;
  const std::vector<Vec3> q{{0, 0, 0}, {1, 0, 0}, {1, 1, h}, {0, 1, 0}};
  expect_vec(newell_vector(q), {-h, -h, 2}, 1e-15, "newell vector");
  expect_vec(cross_product_normal(q), {0, 0, 1}, 1e-15, "cross");
  // Newell's plane passes through the centroid c = (½, ½, h/4); the corners alternate sides.
  // By hand with n = (−h, −h, 2)/L, L = √(2h² + 4): q0 − c = (−½, −½, −h/4) gives
  // (½h + ½h − ½h)/L = h/(2L); likewise q2 gives +h/(2L) and q1, q3 give −h/(2L).
  const PlaneEquation p = plane_equation(q);
  const double e = h / (2 * std::sqrt(2 * h * h + 4));
  EXPECT_NEAR(p.distance(q[0]), e, 1e-15);
  EXPECT_NEAR(p.distance(q[1]), -e, 1e-15);
  EXPECT_NEAR(p.distance(q[2]), e, 1e-15);
  EXPECT_NEAR(p.distance(q[3]), -e, 1e-15);
}

TEST(Normals, NewellInvariantUnderTranslationAndStartVertex) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    // A random planar convex polygon: points on an ellipse in a random plane.
    const Vec3 a = normalize(Vec3{u(rng), u(rng), u(rng)});
    const Vec3 b = normalize(cross(a, Vec3{u(rng), u(rng), u(rng)}));
    const Vec3 o{1e3 * u(rng), 1e3 * u(rng), 1e3 * u(rng)};
    std::vector<Vec3> poly;
    const int n = 3 + trial % 7;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * std::numbers::pi * k / n;
      poly.push_back(o + a * (2 * std::cos(t)) + b * std::sin(t));
    }
    // Expected: normal a × b (counterclockwise in the (a, b) frame), area of the inscribed
    // n-gon of the ellipse = 2·1 · (n/2) sin(2π/n).
    const Vec3 want = cross(a, b);
    expect_vec(newell_normal(poly), want, 1e-9, "trial " + std::to_string(trial));
    expect_vec(cross_product_normal(poly), want, 1e-9, "trial " + std::to_string(trial));
    EXPECT_NEAR(0.5 * length(newell_vector(poly)), 2.0 * n / 2 * std::sin(2 * std::numbers::pi / n), 1e-9)
        << "trial " << trial;
    std::rotate(poly.begin(), poly.begin() + 1, poly.end());
    expect_vec(newell_normal(poly), want, 1e-9, "rotated, trial " + std::to_string(trial));
  }
}

TEST(VertexNormals, CubeCornersSmoothAndCreased) {
  Mesh m = make_box({-1, -1, -1}, {1, 1, 1});
  // Smooth: every corner of the cube sees three equal-area, equal-angle (90°) faces: the
  // normal is the diagonal (±1, ±1, ±1)/√3.
  for (NormalWeighting w : {NormalWeighting::Area, NormalWeighting::Angle}) {
    const auto vn = vertex_normals(m, w);
    for (std::size_t v = 0; v < 8; ++v)
      expect_vec(vn[v], normalize(m.positions[v]), 1e-15, "vertex " + std::to_string(v));
  }
  // Crease 60° < 90°: each corner keeps its face's normal; 6 faces × 4 corners, but corners of
  // the same vertex on different faces differ: 24 distinct normals, each an axis.
  compute_vertex_normals(m, {NormalWeighting::Angle, 60.0});
  EXPECT_EQ(m.normals.size(), 24u);
  const auto fn = face_normals(m);
  for (std::size_t f = 0; f < 6; ++f)
    for (std::uint32_t c = m.face_begin(f); c < m.face_offsets[f + 1]; ++c)
      expect_vec(m.normals[m.normal_indices[c]], fn[f], 1e-15, "corner " + std::to_string(c));
  // Crease 100° > 90°: smooth again, one normal per vertex.
  compute_vertex_normals(m, {NormalWeighting::Area, 100.0});
  EXPECT_EQ(m.normals.size(), 8u);
  m.validate();
}

TEST(VertexNormals, AngleVersusAreaWeighting) {
  // A vertex at the origin shared by a large triangle in z = 0 (corner angle 90°, area 50) and
  // a small one in x = 0 (corner angle 45°, area 0.5).
  //   area-weighted:  50·(0,0,1) + 0.5·(1,0,0)  →  normalize(0.5, 0, 50)
  //   angle-weighted: (π/2)(0,0,1) + (π/4)(1,0,0) →  normalize(1, 0, 2)
  Mesh m;
  m.add_vertex({0, 0, 0});
  m.add_vertex({10, 0, 0});
  m.add_vertex({0, 10, 0});
  m.add_vertex({0, 1, 1});
  m.add_vertex({0, 0, 1});
  m.add_face({0, 1, 2});  // normal +z, angle 90° at 0
  m.add_face({0, 3, 4});  // in x = 0: (0,1,1) × (0,0,1) = (1,0,0), angle 45° at 0
  expect_vec(vertex_normals(m, NormalWeighting::Area)[0], normalize(Vec3{0.5, 0, 50}), 1e-15, "area");
  expect_vec(vertex_normals(m, NormalWeighting::Angle)[0], normalize(Vec3{1, 0, 2}), 1e-15, "angle");
}

TEST(VertexNormals, SmoothTriangleListFromTheDefinition) {
  // A bumpy grid of triangles (a count that is no multiple of four, one of zero area, positions
  // that no face uses, at the start, between and at the end): each used vertex's normal is
  // normalize(Σ area_f · n_f) over its faces, n_f = normalize((b − a) × (c − a)), area_f =
  // |(b − a) × (c − a)| / 2, computed here straight from that definition.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> h(-0.3, 0.3);
  const int cells = 7;
  Mesh m;
  m.positions.push_back({9, 9, 9});  // unused
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(1 + 2 * (i * (cells + 1) + j)); };
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j) {
      m.positions.push_back({double(i), double(j), h(rng)});
      m.positions.push_back({-1, -1, -1});  // unused
    }
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      if (i + j != 5) m.add_face({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  m.add_face({at(0, 0), at(0, 0), at(1, 1)});  // zero area: adds nothing
  ASSERT_NE(m.face_count() % 4, 0u);
  std::vector<Vec3> sum(m.positions.size());
  std::vector<bool> used(m.positions.size(), false);
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    const Vec3 c = cross(m.positions[face[1]] - m.positions[face[0]], m.positions[face[2]] - m.positions[face[0]]);
    const double len = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
    for (const std::uint32_t v : face) {
      used[v] = true;
      if (len > 0) sum[v] += c / len * (0.5 * len);
    }
  }
  const CornerNormals cn = corner_normals(m, {NormalWeighting::Area, 180});
  ASSERT_FALSE(cn.position_normal.empty());  // the smooth path: one normal per position
  std::size_t count = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    if (!used[v]) {
      EXPECT_EQ(cn.position_normal[v], kNoIndex) << v;
      continue;
    }
    ASSERT_EQ(cn.position_normal[v], count) << "numbered in vertex order";
    const double len = std::sqrt(length_squared(sum[v]));
    expect_vec(cn.normals[count++], sum[v] / len, 1e-14, "vertex " + std::to_string(v));
  }
  EXPECT_EQ(cn.normals.size(), count);
}

TEST(VertexNormals, TorusNormalsPointAwayFromCoreCircle) {
  // On a fine torus the smooth vertex normal approximates the surface normal, the direction
  // from the nearest point of the core circle (radius R in z = 0) to the vertex.
  const double R = 2, r = 0.5;
  Mesh m = make_torus(48, 32, R, r);
  const auto vn = vertex_normals(m, NormalWeighting::Angle);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 p = m.positions[v];
    const Vec3 core = normalize(Vec3{p.x, p.y, 0}) * R;
    EXPECT_GT(dot(vn[v], normalize(p - core)), 0.9999) << "vertex " << v;
  }
}

}  // namespace
}  // namespace softgfx
