// The one scene preparation (tessellate.h): prepare_scene is every object's tessellation in order,
// AnalyticShapes::Keep leaves spheres, quads and boxes without triangles but with the closedness
// their tessellation has, and world_polygons is the object's polygons under its transform.
#include <softgfx/scene/tessellate.h>

#include <gtest/gtest.h>

#include <softgfx/scene/builtin_scenes.h>

namespace softgfx {
namespace {

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  return a.positions == b.positions && a.normals == b.normals && a.uvs == b.uvs && a.colors == b.colors &&
         a.triangles == b.triangles && a.material == b.material && a.closed == b.closed;
}

TEST(PreparedScene, EveryObjectsTessellationInOrder) {
  for (const BuiltinSceneInfo& info : builtin_scenes()) {
    const Scene scene = builtin_scene(info.name);
    const PreparedScene all = prepare_scene(scene);
    const PreparedScene kept = prepare_scene(scene, {}, AnalyticShapes::Keep);
    ASSERT_EQ(all.meshes.size(), scene.objects.size()) << info.name;
    ASSERT_EQ(kept.meshes.size(), scene.objects.size()) << info.name;
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      const TriangleMesh own = tessellate(o);
      EXPECT_EQ(all.meshes[i].object, i);
      EXPECT_TRUE(same_mesh(all.meshes[i], own)) << info.name << " " << o.name;
      triangles += own.triangles.size();
      if (is_analytic(o)) {
        EXPECT_TRUE(kept.meshes[i].triangles.empty() && kept.meshes[i].positions.empty()) << o.name;
        EXPECT_EQ(kept.meshes[i].closed, own.closed) << info.name << " " << o.name;
        EXPECT_EQ(kept.meshes[i].material, o.material);
      } else {
        EXPECT_TRUE(same_mesh(kept.meshes[i], own)) << info.name << " " << o.name;
      }
    }
    EXPECT_EQ(all.triangle_count(), triangles);
  }
}

TEST(PreparedScene, AnalyticShapesAndTheirClosedness) {
  SceneObject sphere, quad, box, teapot;
  sphere.shape = SphereShape{{0, 0, 0}, 1};
  quad.shape = QuadShape{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  box.shape = BoxShape{{0, 0, 0}, {1, 1, 1}};
  teapot.shape = TeapotShape{};
  EXPECT_TRUE(is_analytic(sphere) && is_analytic(quad) && is_analytic(box));
  EXPECT_FALSE(is_analytic(teapot));
  // Solids are closed, a quad is open (seen from both sides), by the tessellation's own rule.
  EXPECT_TRUE(prepare_object(sphere, {}, AnalyticShapes::Keep).closed);
  EXPECT_TRUE(prepare_object(box, {}, AnalyticShapes::Keep).closed);
  EXPECT_FALSE(prepare_object(quad, {}, AnalyticShapes::Keep).closed);
  EXPECT_FALSE(prepare_object(teapot, TessellationLevels{8, 4}, AnalyticShapes::Keep).triangles.empty());
}

TEST(PreparedScene, WorldPolygonsAreTheObjectsPolygonsUnderItsTransform) {
  SceneObject quad;
  quad.shape = QuadShape{{0, 0, 0}, {2, 0, 0}, {0, 3, 0}};
  quad.transform = Mat4{{{{1, 0, 0, 5}, {0, 1, 0, -1}, {0, 0, 1, 2}, {0, 0, 0, 1}}}};
  const Mesh m = world_polygons(quad);
  ASSERT_EQ(m.face_count(), 1u);  // one quad, not two triangles
  ASSERT_EQ(m.positions.size(), 4u);
  // The corners (0,0,0), (2,0,0), (2,3,0), (0,3,0) moved by (5, −1, 2).
  EXPECT_EQ(m.positions[0], (Vec3{5, -1, 2}));
  EXPECT_EQ(m.positions[2], (Vec3{7, 2, 2}));
  Scene scene;
  scene.objects = {quad, quad};
  EXPECT_EQ(world_mesh(scene).face_count(), 2u);
}

}  // namespace
}  // namespace softgfx
