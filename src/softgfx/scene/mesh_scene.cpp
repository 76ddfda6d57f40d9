#include <softgfx/scene/mesh_scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>

#include <softgfx/geometry/mesh_io.h>
#include <softgfx/math/angle.h>
#include <softgfx/math/portable_inverse_trig.h>
#include <softgfx/math/portable_tan.h>

namespace softgfx {

bool is_mesh_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off";
}

SceneCamera camera_framing_bounds(const MeshBounds& bounds, double fov_y_deg, double aspect, Vec3 up) {
  SceneCamera c;
  c.up = up;
  c.fov_y_deg = fov_y_deg;
  const Vec3 centre = bounds.empty() ? Vec3{0, 0, 0} : bounds.center();
  double radius = bounds.empty() ? 1.0 : 0.5 * length(bounds.extent());
  if (!(radius > 0)) radius = 1.0;
  // The half-angles of the view: vertical fov_y/2, horizontal atan(aspect · tan(fov_y/2)); the
  // sphere fits the narrower one when the eye is radius / sin(half) from its centre.  (Portable
  // atan, tan and sin: the same camera natively and in the playground.)
  const double half_y = radians(std::clamp(fov_y_deg, 1.0, 179.0)) / 2;
  const double half_x = portable_atan(std::max(aspect, 1e-6) * portable_tan(half_y));
  const double half = std::min(half_y, half_x);
  Vec3 away = normalize(Vec3{0.35, 0.45, 1});
  if (std::abs(dot(normalize(up), Vec3{0, 0, 1})) > 0.99) away = normalize(Vec3{0.35, 1, 0.45});
  c.target = centre;
  c.eye = centre + away * (radius / portable_sin(half) * 1.05);
  return c;
}

SceneLoad scene_from_mesh_file(const std::string& path) {
  SceneLoad out;
  Scene& scene = out.scene;
  scene.name = path;
  std::vector<std::string> notes;
  auto mesh = std::make_shared<const Mesh>(load_mesh(path, &notes));
  for (std::string& n : notes) out.warnings.push_back(path + ": " + n);

  Material m;
  m.name = "default";
  m.color = {0.8, 0.8, 0.8};
  m.ks = 0.2;
  SceneObject obj;
  MeshShape shape;
  shape.file = path;
  shape.mesh = mesh;
  // Hard edges where faces meet at more than 60° (a box stays a box), smooth shading across the
  // gentler angles of a curved surface (a scanned model); a scene file can choose otherwise.
  shape.crease_angle_deg = kMeshSceneCreaseAngle;
  obj.shape = shape;
  obj.material = scene.add_material(m);
  obj.name = std::filesystem::path(path).filename().string();
  // The mesh's own MTL materials, as a scene object without a material gets them.
  for (SceneObject& part : split_by_mesh_materials(scene, obj, std::filesystem::path(path).parent_path().string()))
    scene.objects.push_back(std::move(part));

  scene.ambient = {0.15, 0.15, 0.15};
  scene.camera = camera_framing_bounds(world_bounds(scene), scene.camera.fov_y_deg,
                                       double(scene.image.width) / double(scene.image.height));
  // A key light travelling from behind the eye's upper left toward the target.
  const Vec3 view = normalize(scene.camera.target - scene.camera.eye);
  const Vec3 right = normalize(cross(view, scene.camera.up));
  const Vec3 upv = cross(right, view);
  Light key;
  key.type = LightType::Directional;
  key.direction = normalize(view + right * 0.5 - upv * 0.7);
  key.color = {0.9, 0.9, 0.9};
  scene.lights.push_back(key);
  fit_camera(scene);
  return out;
}

}  // namespace softgfx
