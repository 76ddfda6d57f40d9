// The raster build's per-triangle data (raster_detail::mesh_data): face normals against the
// cross product worked per triangle, and the hybrid mode's curved flags against the criterion's
// definition (a vertex normal farther than the crease angle from the face normal), made only for
// hybrid shading.
#include <softgfx/render/detail/raster_layout.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/scene/tessellate.h>
#include <softgfx/util/error.h>

namespace softgfx::raster_detail {
namespace {

// Eleven triangles (no multiple of four) of three vertices each, and one more of zero area.  The
// vertex normals tilt from the face normal n by 5° (even triangles) or one of them by 40° (odd
// ones): toward u = the unit n × (b − a), i.e. n·cos θ + u·sin θ.
TriangleMesh layout_test_mesh() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  TriangleMesh tm;
  const double deg = 3.14159265358979 / 180;
  for (std::uint32_t t = 0; t < 11; ++t) {
    Vec3f p[3];
    for (Vec3f& q : p) q = {u(rng), u(rng), u(rng)};
    const Vec3 e1 = to_double(p[1] - p[0]), e2 = to_double(p[2] - p[0]);
    const Vec3 n = normalize(cross(e1, e2)), side = normalize(cross(n, e1));
    for (int k = 0; k < 3; ++k) {
      const double tilt = (t % 2 == 1 && k == 1 ? 40 : 5) * deg;
      tm.positions.push_back(p[k]);
      tm.normals.push_back(to_float(n * std::cos(tilt) + side * std::sin(tilt)));
    }
    tm.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  tm.positions.push_back({0.5f, 0.5f, 0.5f});
  tm.normals.push_back({0, 0, 1});
  tm.triangles.push_back({33, 33, 0});  // zero area: a zero normal
  return tm;
}

TEST(RasterLayout, FaceNormalsAreTheUnitCrossProducts) {
  const TriangleMesh tm = layout_test_mesh();
  const MeshData md = mesh_data(TriangleMesh(tm), std::nullopt, false);
  ASSERT_EQ(md.face_normals.size(), tm.triangles.size());
  for (std::size_t i = 0; i < tm.triangles.size(); ++i) {
    const auto& t = tm.triangles[i];
    const Vec3 a = to_double(tm.positions[t[0]]), b = to_double(tm.positions[t[1]]), c = to_double(tm.positions[t[2]]);
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    const Vec3 want = len > 0 ? n / len : Vec3{};
    EXPECT_NEAR(md.face_normals[i].x, want.x, 1e-6) << i;
    EXPECT_NEAR(md.face_normals[i].y, want.y, 1e-6) << i;
    EXPECT_NEAR(md.face_normals[i].z, want.z, 1e-6) << i;
  }
  EXPECT_EQ(md.face_normals.back(), Vec3f{});
}

TEST(RasterLayout, CurvedFlagsOnlyForHybridShading) {
  const TriangleMesh tm = layout_test_mesh();
  RasterOptions options;
  options.hybrid_crease_deg = 20;
  for (const ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
    options.shading = mode;
    EXPECT_FALSE(crease_cosine(options).has_value());
  }
  options.shading = ShadingMode::Hybrid;
  const std::optional<float> cos_crease = crease_cosine(options);
  ASSERT_TRUE(cos_crease.has_value());
  EXPECT_NEAR(*cos_crease, std::cos(20 * 3.14159265358979 / 180), 1e-6);
  const MeshData hybrid = mesh_data(TriangleMesh(tm), cos_crease, false);
  const MeshData plain = mesh_data(TriangleMesh(tm), std::nullopt, false);
  // Curved: some vertex normal makes more than the crease angle (20°) with the face normal —
  // the odd triangles, by construction.
  for (std::size_t i = 0; i + 1 < tm.triangles.size(); ++i) {
    EXPECT_EQ(hybrid.curved[i], i % 2 == 1 ? 1 : 0) << i;
    EXPECT_EQ(plain.curved[i], 0) << i;
  }
  EXPECT_EQ(plain.face_normals, hybrid.face_normals);
}

TEST(RasterLayout, VertexIndexOutOfRangeFails) {
  TriangleMesh tm = layout_test_mesh();
  tm.triangles[9][2] = 34;
  EXPECT_THROW(mesh_data(std::move(tm), std::nullopt, false), Error);
}

}  // namespace
}  // namespace softgfx::raster_detail
