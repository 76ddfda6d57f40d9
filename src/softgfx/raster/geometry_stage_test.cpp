#include <softgfx/raster/geometry_stage.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/camera.h>
#include <softgfx/util/parallel.h>

namespace softgfx {
namespace {

constexpr int kW = 160, kH = 120;

Camera test_camera() {
  return Camera::perspective_fov({{1.5, 2, 6}, {0, 0.5, 0}, {0, 1, 0}, 10}, 50, double(kW) / kH, 0.5, 40);
}

// The unit cube [−1, 1]³, twelve triangles counterclockwise from outside.
struct Cube {
  std::vector<Vec3f> positions{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  std::vector<std::array<std::uint32_t, 3>> triangles{{0, 3, 2}, {0, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                                      {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
};

std::size_t polygon_count(const ScreenPolygonList& list) {
  std::size_t n = 0;
  for (const auto& p : list.parts) n += p.polygons.size();
  return n;
}

TEST(GeometryStage, ProjectsLikeTheCamera) {
  const Camera cam = test_camera();
  const ViewTransform view = view_transform(cam, kW, kH);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  std::vector<Vec3f> pts;
  for (int i = 0; i < 200; ++i) pts.push_back({u(rng), u(rng), u(rng)});
  const std::vector<std::array<std::uint32_t, 3>> none;
  const GeometryMesh mesh{pts, none, true};
  ThreadPool pool(2);
  ScreenPolygonList list;
  run_geometry_stage({&mesh, 1}, view, {}, {}, pool, list);
  ASSERT_EQ(list.vertices.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto r = cam.world_to_raster(to_double(pts[i]), kW, kH);
    ASSERT_TRUE(r.has_value());
    const ScreenVertex& v = list.vertices[i];
    if (v.outcode != 0) continue;
    EXPECT_NEAR(v.x, r->x, 2e-3) << "vertex " << i;
    EXPECT_NEAR(v.y, r->y, 2e-3) << "vertex " << i;
    EXPECT_NEAR(v.depth, 1.0 / r->z, 1e-6) << "vertex " << i;  // ζ = 1/z_v
    EXPECT_NEAR(v.clip.w, r->z, 1e-5 * r->z) << "vertex " << i;
  }
}

TEST(GeometryStage, CullsTheBackHalfOfAClosedCube) {
  const Cube cube;
  const ViewTransform view = view_transform(test_camera(), kW, kH);
  ThreadPool pool(1);
  ScreenPolygonList list;
  GeometryMesh mesh{cube.positions, cube.triangles, true};
  run_geometry_stage({&mesh, 1}, view, {}, {}, pool, list);
  // The eye (1.5, 2, 6) sees the faces x = 1, y = 1 and z = 1: 6 triangles, the other 6 are back faces.
  EXPECT_EQ(list.stats().culled, 6u);
  EXPECT_EQ(polygon_count(list), 6u);
  for (const auto& part : list.parts)
    for (const auto& poly : part.polygons) {
      EXPECT_FALSE(poly.flags & ScreenPolygon::kBackFacing);
      // The survivors are the faces the notes' test calls front faces.
      const auto& t = cube.triangles[poly.triangle];
      EXPECT_FALSE(is_back_face(cube.positions[t[0]], cube.positions[t[1]], cube.positions[t[2]], Vec3f{1.5f, 2, 6}))
          << "triangle " << poly.triangle;
    }
  // Without culling the back faces stay, flagged.
  mesh.cull_back_faces = false;
  run_geometry_stage({&mesh, 1}, view, {}, {}, pool, list);
  EXPECT_EQ(polygon_count(list), 12u);
  int back = 0;
  for (const auto& part : list.parts)
    for (const auto& poly : part.polygons) back += (poly.flags & ScreenPolygon::kBackFacing) ? 1 : 0;
  EXPECT_EQ(back, 6);
}

TEST(GeometryStage, NothingBehindTheEyeReachesTheList) {
  // Camera at the origin looking down +z (z_v = world z); near 0.5.
  const Camera cam = Camera::perspective_fov({{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0}, 60, 1.0, 0.5, 20);
  const ViewTransform view = view_transform(cam, 64, 64);
  const std::vector<Vec3f> pts{
      // 0-2: wholly behind the eye (z < 0), would project inside the window after the division.
      {-1, -1, -3}, {1, -1, -3}, {0, 1, -3},
      // 3-5: crossing the near plane and the eye's plane.
      {-0.2f, -0.2f, -2}, {0.2f, -0.2f, -2}, {0, 0.2f, 4},
      // 6-8: wholly in front.
      {-1, -1, 5}, {1, -1, 5}, {0, 1, 5}};
  // Front faces for an eye on −z... orientation is irrelevant: culling is off.
  const std::vector<std::array<std::uint32_t, 3>> tris{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  const GeometryMesh mesh{pts, tris, false};
  ThreadPool pool(2);
  ScreenPolygonList list;
  run_geometry_stage({&mesh, 1}, view, {}, {}, pool, list);
  const GeometryStats s = list.stats();
  EXPECT_EQ(s.outside, 1u);  // the triangle behind the eye: wholly outside the near plane
  EXPECT_EQ(s.clipped, 1u);
  ASSERT_EQ(polygon_count(list), 2u);
  const auto& part = list.parts[0];
  EXPECT_EQ(part.polygons[0].triangle, 1u);
  EXPECT_TRUE(part.polygons[0].flags & ScreenPolygon::kClipped);
  for (const auto& poly : part.polygons)
    for (std::uint32_t c = 0; c < poly.count; ++c) {
      const ScreenVertex& v = list.vertex(part, part.corners[poly.first + c]);
      EXPECT_GE(v.clip.w, 0.5f * (1 - 1e-5f)) << "polygon " << poly.triangle;  // w = z_v ≥ near
      EXPECT_LE(v.depth, 2.0f * (1 + 1e-5f));                                    // ζ ≤ 1/near
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
    }
}

TEST(GeometryStage, TheListDoesNotDependOnTheThreadCount) {
  // A big random soup crossing every plane.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-8, 8);
  std::vector<Vec3f> pts;
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (std::uint32_t i = 0; i < 30000; ++i) {
    pts.push_back({u(rng), u(rng), u(rng)});
    if (i % 3 == 2) tris.push_back({i - 2, i - 1, i});
  }
  const GeometryMesh mesh{pts, tris, true};
  const ViewTransform view = view_transform(test_camera(), kW, kH);
  GeometryOptions opt;
  opt.attribute_count = 2;
  const VertexProgram vp = [&](std::size_t, std::size_t first, std::size_t count, float* out) {
    for (std::size_t i = 0; i < count; ++i) out[2 * i] = pts[first + i].x, out[2 * i + 1] = pts[first + i].y;
  };
  ScreenPolygonList a, b;
  ThreadPool one(1), four(4);
  run_geometry_stage({&mesh, 1}, view, opt, vp, one, a);
  run_geometry_stage({&mesh, 1}, view, opt, vp, four, b);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  EXPECT_GT(a.stats().clipped, 100u);
  EXPECT_GT(a.stats().culled, 1000u);
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    EXPECT_EQ(a.parts[p].corners, b.parts[p].corners);
    EXPECT_EQ(a.parts[p].attributes, b.parts[p].attributes);
    ASSERT_EQ(a.parts[p].vertices.size(), b.parts[p].vertices.size());
    for (std::size_t v = 0; v < a.parts[p].vertices.size(); ++v) {
      EXPECT_EQ(a.parts[p].vertices[v].x, b.parts[p].vertices[v].x);
      EXPECT_EQ(a.parts[p].vertices[v].depth, b.parts[p].vertices[v].depth);
    }
  }
}

TEST(GeometryStage, ViewSpacePlaneOfATriangle) {
  const Cube cube;
  const Camera cam = test_camera();
  const ViewTransform view = view_transform(cam, kW, kH);
  const GeometryMesh mesh{cube.positions, cube.triangles, true};
  // Triangle 2 lies on z = 1 with outward normal +z; the eye at (1.5, 2, 6) is 5 in front of it.
  const Vec4 pl = view_space_plane(mesh, 2, view);
  const Vec3 eye_view = apply_affine(view.world_to_view, Vec3{1.5, 2, 6});  // the origin
  EXPECT_NEAR(pl.x * eye_view.x + pl.y * eye_view.y + pl.z * eye_view.z + pl.w, 5.0, 1e-9);
  const Vec3 on = apply_affine(view.world_to_view, Vec3{0.3, -0.2, 1});
  EXPECT_NEAR(pl.x * on.x + pl.y * on.y + pl.z * on.z + pl.w, 0.0, 1e-9);
}

}  // namespace
}  // namespace softgfx
