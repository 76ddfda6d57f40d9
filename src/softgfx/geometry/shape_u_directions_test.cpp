// The shapes' u directions against their parametrisations: a sphere's against the central
// difference of p(θ, φ) along φ, a box's per-face table against u × v = n, a patch's against a
// hand-derived ∂P/∂u and the central difference of P along u.
#include <softgfx/geometry/shape_u_directions.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <softgfx/geometry/teapot.h>

namespace softgfx {
namespace {

void expect_near_vec(Vec3 a, Vec3 b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(ShapeUDirections, SphereIsTheDerivativeAlongTheLongitude) {
  // p(θ, φ) = (sin θ cos φ, cos θ, −sin θ sin φ), the tessellation's UV sphere.
  auto p = [](double theta, double phi) {
    return Vec3{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
  };
  const double h = 1e-6;
  for (double theta : {0.3, 1.0, std::numbers::pi / 2, 2.5})
    for (double phi : {0.0, 0.7, 2.0, 3.5, 6.0}) {
      const Vec3 fd = normalize(p(theta, phi + h) - p(theta, phi - h));
      expect_near_vec(sphere_u_direction(phi), fd, 1e-8, "central difference");
      expect_near_vec(sphere_u_direction(phi), normalize(cross(Vec3{0, 1, 0}, p(theta, phi))), 1e-12, "ŷ × n");
    }
  // At the poles ∂p/∂φ = 0, but the direction is the limit along the meridian: still unit.
  EXPECT_NEAR(length(sphere_u_direction(1.0)), 1, 1e-15);
}

TEST(ShapeUDirections, BoxFacesHaveTheirUAxisToTheRightSeenFromOutside) {
  struct Face {
    int axis;
    double sign;
    Vec3 u, v;  // by hand: u to the right and v up, seen from outside (top: v = −z, bottom: v = +z)
  };
  const Face faces[] = {{2, 1, {1, 0, 0}, {0, 1, 0}},   {2, -1, {-1, 0, 0}, {0, 1, 0}},
                        {0, 1, {0, 0, -1}, {0, 1, 0}},  {0, -1, {0, 0, 1}, {0, 1, 0}},
                        {1, 1, {1, 0, 0}, {0, 0, -1}},  {1, -1, {1, 0, 0}, {0, 0, 1}}};
  for (const Face& f : faces) {
    Vec3 n;
    n[static_cast<std::size_t>(f.axis)] = f.sign;
    const std::string what = "axis " + std::to_string(f.axis) + " sign " + std::to_string(f.sign);
    EXPECT_EQ(box_face_u_direction(f.axis, f.sign), f.u) << what;
    EXPECT_EQ(box_face_u_direction(n), f.u) << what;
    EXPECT_EQ(box_face_u_direction(n * 0.9 + Vec3{0.05, 0.05, 0.05}), f.u) << what;  // a computed normal
    expect_near_vec(cross(f.u, f.v), n, 0, what + ": u × v = n");
  }
}

// P(u, v) = (u², v, u): controls along u (0, ·, 0), (0, ·, 0.5), (1, ·, 1), so ∂P/∂u = (2u, 0, 1).
BezierPatch parabolic_patch() {
  std::vector<Vec3> cp;
  const double x[3] = {0, 0, 1}, z[3] = {0, 0.5, 1};
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 1; ++j) cp.push_back({x[i], double(j), z[i]});
  return BezierPatch(2, 1, std::move(cp));
}

TEST(ShapeUDirections, PatchGridHasTheHandDerivedDerivative) {
  const BezierPatch patch = parabolic_patch();
  const TessellationOptions grid{4, 2, true};
  const std::vector<Vec3> t = tessellation_u_directions(std::span<const BezierPatch>(&patch, 1), grid);
  const Mesh m = tessellate(patch, grid);
  ASSERT_EQ(t.size(), m.texcoords.size());  // one per texture coordinate, in its order
  ASSERT_EQ(t.size(), 5u * 3u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double u = m.texcoords[k].x;
    expect_near_vec(t[k], normalize(Vec3{2 * u, 0, 1}), 1e-12, "texcoord " + std::to_string(k));
  }
}

TEST(ShapeUDirections, TeapotDirectionsAreUnitAndAlongU) {
  const std::vector<BezierPatch> patches = teapot_patches();
  const TessellationOptions grid{6, 6, true};
  const std::vector<Vec3> t = tessellation_u_directions(patches, grid);
  const Mesh m = tessellate(patches, grid);
  ASSERT_EQ(t.size(), m.texcoords.size());
  const std::size_t per_patch = 7 * 7;
  int collapsed = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_NEAR(length(t[k]), 1, 1e-12) << k;  // none left without a direction
    const BezierPatch& p = patches[k / per_patch];
    const double u = m.texcoords[k].x, v = m.texcoords[k].y;
    // One-sided at the borders: the difference stays inside the patch.
    const double h = 1e-5, u0 = std::max(u - h, 0.0), u1 = std::min(u + h, 1.0);
    const Vec3 d = p.evaluate(u1, v) - p.evaluate(u0, v);
    if (length(d) < 1e-9) {
      ++collapsed;  // a side collapsed to a point: the direction is the one just inside
      continue;
    }
    EXPECT_GT(dot(t[k], normalize(d)), 1 - 1e-6) << k;
  }
  EXPECT_LT(collapsed, static_cast<int>(t.size() / 10));
}

}  // namespace
}  // namespace softgfx
