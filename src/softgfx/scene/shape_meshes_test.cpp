// The generated shapes' meshes against their definitions: the sphere's vertices on the sphere with
// the outward unit normal and (u, v) from the angles, its faces counterclockwise seen from outside
// and closing the surface; the parallelogram's corners, normal and texture coordinates.
#include <softgfx/scene/shape_meshes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace softgfx {
namespace {

TEST(ShapeMeshes, SphereVerticesLieOnTheSphereWithOutwardNormalsAndAngleTexcoords) {
  SphereShape s;
  s.center = {1, -2, 0.5};
  s.radius = 2.5;
  const int S = 12, R = 6;
  const Mesh m = sphere_mesh(s, S);
  ASSERT_EQ(m.positions.size(), static_cast<std::size_t>((R + 1) * (S + 1)));
  ASSERT_EQ(m.face_count(), static_cast<std::size_t>(R * S));
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 d = m.positions[v] - s.center;
    EXPECT_NEAR(length(d), s.radius, 1e-12);
    EXPECT_NEAR(length(m.normals[v]), 1, 1e-12);
    EXPECT_NEAR(dot(d / s.radius, m.normals[v]), 1, 1e-12);
    // v = 1 − θ/π with cos θ = n.y; u = φ/2π with the seam column at u = 1.
    const int i = static_cast<int>(v) / (S + 1), j = static_cast<int>(v) % (S + 1);
    EXPECT_DOUBLE_EQ(m.texcoords[v].x, double(j) / S);
    EXPECT_NEAR(m.texcoords[v].y, 1 - std::acos(std::clamp(m.normals[v].y, -1.0, 1.0)) / std::numbers::pi, 1e-12);
    EXPECT_LE(i, R);
  }
  // Every face's Newell normal points away from the centre.
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto c = m.face(f);
    Vec3 n{0, 0, 0}, mid{0, 0, 0};
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec3 a = m.positions[c[k]], b = m.positions[c[(k + 1) % c.size()]];
      n = n + cross(a, b);
      mid = mid + a / double(c.size());
    }
    EXPECT_GT(dot(n, mid - s.center), 0) << "face " << f;
  }
  EXPECT_EQ(sphere_u_directions(S).size(), m.texcoords.size());
}

TEST(ShapeMeshes, QuadCornersNormalAndTexcoords) {
  QuadShape q;
  q.corner = {1, 2, 3};
  q.edge1 = {2, 0, 0};
  q.edge2 = {0, 0, -3};
  const Mesh m = quad_mesh(q);
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2].x, 3);
  EXPECT_EQ(m.positions[2].y, 2);
  EXPECT_EQ(m.positions[2].z, 0);
  // edge1 × edge2 = (2,0,0) × (0,0,−3) = (0, 6, 0): up.
  for (const Vec3& n : m.normals) {
    EXPECT_EQ(n.x, 0);
    EXPECT_EQ(n.y, 1);
    EXPECT_EQ(n.z, 0);
  }
  EXPECT_EQ(m.texcoords[1].x, 1);
  EXPECT_EQ(m.texcoords[1].y, 0);
  EXPECT_EQ(m.face_count(), 1u);
}

}  // namespace
}  // namespace softgfx
