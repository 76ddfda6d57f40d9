#include <softgfx/scene/mesh_scene.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// The eight corners of a box.
std::vector<Vec3> corners(const MeshBounds& b) {
  std::vector<Vec3> out;
  for (int k = 0; k < 8; ++k)
    out.push_back({k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z});
  return out;
}

void expect_frames(const Scene& scene, const MeshBounds& b, int w, int h) {
  const Camera cam = camera_for(scene, w, h);
  for (const Vec3& c : corners(b)) {
    const auto r = cam.world_to_raster(c, w, h);
    ASSERT_TRUE(r) << "a corner is behind the eye";
    EXPECT_GE(r->x, 0) << w << "x" << h;
    EXPECT_LE(r->x, w);
    EXPECT_GE(r->y, 0);
    EXPECT_LE(r->y, h);
    EXPECT_GE(r->z, cam.near());  // between the clipping planes
    EXPECT_LE(r->z, cam.far());
  }
}

TEST(MeshScene, CameraFramesTheWholeBoundingBoxForAnyAspect) {
  MeshBounds b;
  b.add({-3, 0, 1});
  b.add({5, 0.5, 2});  // long and flat
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{640, 480}, {100, 400}, {800, 100}}) {
    Scene s;
    s.image.width = w;
    s.image.height = h;
    s.camera = camera_framing_bounds(b, 45, double(w) / h);
    SceneObject o;
    o.shape = BoxShape{b.lo, b.hi};
    s.add_material(Material{});
    s.objects.push_back(o);
    fit_camera(s);
    expect_frames(s, b, w, h);
    // The box's centre is the target: it projects to the image centre.
    const auto c = camera_for(s, w, h).world_to_raster(b.center(), w, h);
    EXPECT_NEAR(c->x, w / 2.0, 1e-9);
    EXPECT_NEAR(c->y, h / 2.0, 1e-9);
  }
}

TEST(MeshScene, ObjFileBecomesALitSceneThatSeesIt) {
  const auto dir = std::filesystem::temp_directory_path() / "softgfx_mesh_scene_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "tet.OBJ").string();  // the extension in any case
  std::ofstream(file) << "v 0 0 0\nv 2 0 0\nv 0 3 0\nv 0 0 4\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  ASSERT_TRUE(is_mesh_file(file));
  EXPECT_FALSE(is_mesh_file("scene.json"));
  const SceneLoad l = load_scene(file);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(l.scene.objects.size(), 1u);
  EXPECT_FALSE(l.scene.lights.empty());
  EXPECT_GT(l.scene.ambient.r, 0);
  MeshBounds b;
  b.add({0, 0, 0});
  b.add({2, 3, 4});
  expect_frames(l.scene, b, l.scene.image.width, l.scene.image.height);
}

TEST(MeshScene, MissingMeshIsAnIoError) {
  try {
    scene_from_mesh_file("/nonexistent/softgfx/m.obj");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 1);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/softgfx/m.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace softgfx
