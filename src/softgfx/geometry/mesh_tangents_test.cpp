// Tangents from texture coordinates against u directions known by hand: a quad whose u runs along
// a chosen edge, a sheared mapping (∂p/∂u is not the gradient of u), a cylinder whose u is the
// longitude, Gram–Schmidt against a tilted normal, and degenerate uvs (no tangent).
#include <softgfx/geometry/mesh_tangents.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

using Tri = std::array<std::uint32_t, 3>;

void expect_dir(Vec3f got, Vec3 want, double tol = 1e-6) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

// The quad [0, 2] × [0, 1] in the x–z plane (normal +y), u = z/1, v = x/2: u runs along +z.
TEST(MeshTangents, QuadWithUAlongAnEdge) {
  const std::vector<Vec3f> p{{0, 0, 0}, {2, 0, 0}, {2, 0, 1}, {0, 0, 1}};
  const std::vector<Vec3f> n(4, Vec3f{0, 1, 0});
  std::vector<Vec2f> uv;
  for (const Vec3f& q : p) uv.push_back({q.z, q.x / 2});
  const std::vector<Tri> tris{{0, 2, 1}, {0, 3, 2}};
  const std::vector<Vec3f> t = uv_tangents(p, n, uv, tris);
  ASSERT_EQ(t.size(), 4u);
  for (const Vec3f& ti : t) expect_dir(ti, {0, 0, 1});
}

// u = x + z, v = z on the same plane: p = (u − v, 0, v), so ∂p/∂u = +x (while ∇u is (1, 0, 1)/√2).
TEST(MeshTangents, ShearedMappingGivesDpDuNotTheGradient) {
  const std::vector<Vec3f> p{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  const std::vector<Vec3f> n(4, Vec3f{0, 1, 0});
  std::vector<Vec2f> uv;
  for (const Vec3f& q : p) uv.push_back({q.x + q.z, q.z});
  const std::vector<Vec3f> t = uv_tangents(p, n, uv, std::vector<Tri>{{0, 2, 1}, {0, 3, 2}});
  for (const Vec3f& ti : t) expect_dir(ti, {1, 0, 0});
  // Mirrored u (u = −x − z): the opposite direction.
  for (Vec2f& q : uv) q.x = -q.x;
  for (const Vec3f& ti : uv_tangents(p, n, uv, std::vector<Tri>{{0, 2, 1}, {0, 3, 2}})) expect_dir(ti, {-1, 0, 0});
}

// A cylinder of radius 1 about y: x = cos φ, z = sin φ, u = φ/2π, v = y.  At every vertex the
// tangent is ∂p/∂φ normalised, (−sin φ, 0, cos φ): the two chords about a vertex are symmetric.
TEST(MeshTangents, CylinderTangentIsTheLongitude) {
  const int seg = 24;
  std::vector<Vec3f> p, n;
  std::vector<Vec2f> uv;
  for (int i = 0; i <= seg; ++i)  // the seam's column twice (u = 0 and u = 1)
    for (int j = 0; j < 2; ++j) {
      const double phi = 2 * std::numbers::pi * i / seg;
      p.push_back({float(std::cos(phi)), float(j), float(std::sin(phi))});
      n.push_back({float(std::cos(phi)), 0, float(std::sin(phi))});
      uv.push_back({float(double(i) / seg), float(j)});
    }
  std::vector<Tri> tris;
  for (std::uint32_t i = 0; i < seg; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    tris.push_back({a, c, b});
    tris.push_back({b, c, d});
  }
  const std::vector<Vec3f> t = uv_tangents(p, n, uv, tris);
  for (int i = 0; i <= seg; ++i) {
    // (The seam's vertices see one segment only, the chord at φ ± Δ/2: Gram–Schmidt against the
    // normal leaves exactly the longitude there too.)
    const double phi = 2 * std::numbers::pi * i / seg;
    for (int j = 0; j < 2; ++j) expect_dir(t[static_cast<std::size_t>(2 * i + j)], {-std::sin(phi), 0, std::cos(phi)}, 2e-6);
  }
}

// Gram–Schmidt: with the normal tilted toward u's direction the tangent stays ⊥ n, in the plane
// of n and ∂p/∂u: t = normalize(x̂ − n(n·x̂)).
TEST(MeshTangents, OrthogonalToTheVertexNormal) {
  const std::vector<Vec3f> p{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  const Vec3 tilted = normalize(Vec3(0.5, 1, 0));
  const std::vector<Vec3f> n(3, to_float(tilted));
  const std::vector<Vec2f> uv{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Vec3f> t = uv_tangents(p, n, uv, std::vector<Tri>{{0, 2, 1}});
  const Vec3 want = normalize(Vec3(1, 0, 0) - tilted * tilted.x);
  for (const Vec3f& ti : t) {
    expect_dir(ti, want);
    EXPECT_NEAR(dot(Vec3(ti.x, ti.y, ti.z), tilted), 0, 1e-6);
  }
}

// Collinear uvs give no u direction: zero tangents (the renderer's default frame then), never NaN.
TEST(MeshTangents, DegenerateUvsGiveNoTangent) {
  const std::vector<Vec3f> p{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {5, 5, 5}};
  const std::vector<Vec3f> n(4, Vec3f{0, 1, 0});
  const std::vector<Vec2f> uv{{0, 0}, {1, 1}, {2, 2}, {0, 0}};
  const std::vector<Vec3f> t = uv_tangents(p, n, uv, std::vector<Tri>{{0, 2, 1}});
  for (const Vec3f& ti : t) EXPECT_EQ(ti, Vec3f{});
}

}  // namespace
}  // namespace softgfx
