// SceneGeometry::add_mesh (a mesh's vertex attributes shared by index) against adding the same
// triangles one at a time with their corners' attributes copied (add_triangle): the same hits and
// the same surface points, bit for bit, also where meshes with and without uvs or baked radiance
// are mixed (the attribute arrays padded with zeros for the vertices that lack them).
#include <softgfx/trace/scene_accel.h>

#include <gtest/gtest.h>

#include <random>

#include <softgfx/math/transform3d.h>
#include <softgfx/scene/tessellate.h>

namespace softgfx::trace {
namespace {

TriangleMesh sphere_mesh_at(Vec3 center, double radius, bool keep_uvs, bool radiance) {
  SceneObject obj;
  obj.shape = SphereShape{center, radius};
  obj.tessellation = 12;
  TriangleMesh tm = tessellate(obj);
  if (!keep_uvs) tm.uvs.clear();
  if (radiance)
    for (std::size_t v = 0; v < tm.positions.size(); ++v)
      tm.colors.push_back({0.001f * float(v), 0.5f, 1.0f - 0.002f * float(v)});
  return tm;
}

// The old way: every triangle with a copy of its corners' attributes.
void add_one_by_one(SceneGeometry& g, const TriangleMesh& tm, PrimTag tag) {
  const std::size_t nv = tm.positions.size();
  for (const auto& t : tm.triangles) {
    TriangleShading sh;
    sh.has_normals = tm.normals.size() == nv;
    sh.has_uvs = tm.uvs.size() == nv;
    sh.has_radiance = tm.colors.size() == nv;
    for (std::size_t k = 0; k < 3; ++k) {
      if (sh.has_normals) sh.normals[k] = tm.normals[t[k]];
      if (sh.has_uvs) sh.uvs[k] = tm.uvs[t[k]];
      if (sh.has_radiance) sh.radiance[k] = tm.colors[t[k]];
    }
    g.add_triangle(tm.positions[t[0]], tm.positions[t[1]], tm.positions[t[2]], tag, sh);
  }
}

TEST(SceneGeometryMesh, AddMeshGivesTheSurfacePointsOfTrianglesAddedOneByOne) {
  // A mesh with normals and radiance, a lone triangle with uvs only, a mesh with normals and uvs,
  // a lone triangle without attributes, a mesh with normals only.
  const TriangleMesh a = sphere_mesh_at({-2, 0, 0}, 1, false, true);
  const TriangleMesh b = sphere_mesh_at({0, 0, 0}, 0.8, true, false);
  const TriangleMesh c = sphere_mesh_at({2, 0, 0}, 0.9, false, false);
  ASSERT_EQ(a.colors.size(), a.positions.size());
  ASSERT_EQ(b.uvs.size(), b.positions.size());
  ASSERT_EQ(c.normals.size(), c.positions.size());
  TriangleShading lone_uv;
  lone_uv.has_uvs = true;
  lone_uv.uvs = {Vec2f{0.1f, 0.2f}, Vec2f{0.9f, 0.3f}, Vec2f{0.4f, 0.8f}};
  const std::array<Vec3f, 3> t1{Vec3f{-1, 1.5f, -0.5f}, Vec3f{1, 1.5f, -0.5f}, Vec3f{0, 2.5f, -0.5f}};
  const std::array<Vec3f, 3> t2{Vec3f{-1, -2.5f, -0.5f}, Vec3f{1, -2.5f, -0.5f}, Vec3f{0, -1.5f, -0.5f}};

  // The same primitives in the same order: the same tree, so even ties resolve alike.
  SceneGeometry shared, copied;
  shared.add_mesh(a, {0, true});
  add_one_by_one(copied, a, {0, true});
  copied.add_triangle(t1[0], t1[1], t1[2], {1, false}, lone_uv);
  shared.add_triangle(t1[0], t1[1], t1[2], {1, false}, lone_uv);
  shared.add_mesh(b, {2, true});
  add_one_by_one(copied, b, {2, true});
  shared.add_triangle(t2[0], t2[1], t2[2], {3, false});
  copied.add_triangle(t2[0], t2[1], t2[2], {3, false});
  shared.add_mesh(c, {4, true});
  add_one_by_one(copied, c, {4, true});
  ASSERT_EQ(shared.size(), copied.size());
  const SceneAccel as(std::move(shared)), ac(std::move(copied));

  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0, with_uv = 0, with_radiance = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec3f org{u(rng) * 4, u(rng) * 3, 6};
    const Vec3f target{u(rng) * 3.2f, u(rng) * 2.8f, 0};
    Ray rs{org, target - org}, rc = rs;
    Hit hs, hc;
    const bool hit = as.intersect(rs, hs);
    ASSERT_EQ(ac.intersect(rc, hc), hit) << "ray " << k;
    if (!hit) continue;
    ++hits;
    ASSERT_EQ(hs.t, hc.t) << "ray " << k;
    const SurfacePoint ps = as.surface(rs, hs), pc = ac.surface(rc, hc);
    ASSERT_EQ(ps.tag.object, pc.tag.object) << "ray " << k;
    EXPECT_TRUE(ps.position == pc.position) << "ray " << k;
    EXPECT_TRUE(ps.geometric_normal == pc.geometric_normal) << "ray " << k;
    EXPECT_TRUE(ps.shading_normal == pc.shading_normal) << "ray " << k;
    ASSERT_EQ(ps.has_uv, pc.has_uv) << "ray " << k;
    ASSERT_EQ(ps.has_radiance, pc.has_radiance) << "ray " << k;
    if (ps.has_uv) {
      ++with_uv;
      EXPECT_EQ(ps.uv.x, pc.uv.x) << "ray " << k;
      EXPECT_EQ(ps.uv.y, pc.uv.y) << "ray " << k;
    }
    if (ps.has_radiance) {
      ++with_radiance;
      EXPECT_TRUE(ps.radiance == pc.radiance) << "ray " << k;
    }
    // What each object has: radiance only on a, uvs on b and the lone uv triangle.
    EXPECT_EQ(ps.has_radiance, ps.tag.object == 0) << "ray " << k;
    EXPECT_EQ(ps.has_uv, ps.tag.object == 1 || ps.tag.object == 2) << "ray " << k;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(with_uv, 100);
  EXPECT_GT(with_radiance, 100);
}

TEST(SceneGeometryMesh, AMeshTakenOverGivesTheSurfacePointsOfTrianglesAddedOneByOne) {
  // add_mesh(TriangleMesh&&) moves the first mesh's vertex arrays in (normals, uvs and radiance
  // here) and copies the later ones (after a lone triangle with uvs only): the same surface points.
  TriangleMesh a = sphere_mesh_at({-1, 0, 0}, 1, true, true), b = sphere_mesh_at({1.2, 0, 0}, 0.8, false, false);
  ASSERT_EQ(a.uvs.size(), a.positions.size());
  TriangleShading lone_uv;
  lone_uv.has_uvs = true;
  lone_uv.uvs = {Vec2f{0.1f, 0.2f}, Vec2f{0.9f, 0.3f}, Vec2f{0.4f, 0.8f}};
  SceneGeometry taken, copied;
  add_one_by_one(copied, a, {0, true});
  copied.add_triangle({-1, 1.5f, -0.5f}, {1, 1.5f, -0.5f}, {0, 2.5f, -0.5f}, {1, false}, lone_uv);
  add_one_by_one(copied, b, {2, true});
  taken.add_mesh(std::move(a), {0, true});
  taken.add_triangle({-1, 1.5f, -0.5f}, {1, 1.5f, -0.5f}, {0, 2.5f, -0.5f}, {1, false}, lone_uv);
  taken.add_mesh(std::move(b), {2, true});
  ASSERT_EQ(taken.size(), copied.size());
  const SceneAccel at(std::move(taken)), ac(std::move(copied));

  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits[3] = {0, 0, 0};
  for (int k = 0; k < 3000; ++k) {
    const Vec3f org{u(rng) * 3, u(rng) * 3, 6};
    const Vec3f target{u(rng) * 2.2f, u(rng) * 2.6f, 0};
    Ray rt{org, target - org}, rc = rt;
    Hit ht, hc;
    const bool hit = at.intersect(rt, ht);
    ASSERT_EQ(ac.intersect(rc, hc), hit) << "ray " << k;
    if (!hit) continue;
    ASSERT_EQ(ht.t, hc.t) << "ray " << k;
    const SurfacePoint pt = at.surface(rt, ht), pc = ac.surface(rc, hc);
    ASSERT_EQ(pt.tag.object, pc.tag.object) << "ray " << k;
    ++hits[pt.tag.object];
    EXPECT_TRUE(pt.shading_normal == pc.shading_normal) << "ray " << k;
    ASSERT_EQ(pt.has_uv, pc.has_uv) << "ray " << k;
    ASSERT_EQ(pt.has_radiance, pc.has_radiance) << "ray " << k;
    if (pt.has_uv) {
      EXPECT_TRUE(pt.uv.x == pc.uv.x && pt.uv.y == pc.uv.y) << "ray " << k;
    }
    if (pt.has_radiance) {
      EXPECT_TRUE(pt.radiance == pc.radiance) << "ray " << k;
    }
    // uvs and radiance on the first mesh only, uvs on the lone triangle, neither on the second.
    EXPECT_EQ(pt.has_radiance, pt.tag.object == 0) << "ray " << k;
    EXPECT_EQ(pt.has_uv, pt.tag.object <= 1) << "ray " << k;
  }
  EXPECT_GT(hits[0], 300);
  EXPECT_GT(hits[1], 10);
  EXPECT_GT(hits[2], 150);
}

}  // namespace
}  // namespace softgfx::trace
