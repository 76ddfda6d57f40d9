#include <softgfx/radiosity/display.h>

#include <algorithm>
#include <memory>

namespace softgfx::radiosity {

double automatic_exposure(const RadiosityResult& result, std::size_t object_count) {
  double brightest = 0;
  for (std::size_t v = 0; v < result.vertex_radiosity.size(); ++v)
    if (result.patches.vertex_object[v] < object_count)
      brightest = std::max(brightest, result.vertex_radiosity[v].max_component());
  return brightest > 0 ? 1 / brightest : 1.0;
}

Scene display_scene(const Scene& scene, const RadiosityResult& result, double exposure) {
  Scene out;
  out.name = scene.name;
  out.camera = scene.camera;
  out.image = scene.image;
  Material unlit;
  unlit.name = "radiosity";
  unlit.ka = unlit.kd = unlit.ks = 0;
  out.add_material(unlit);

  auto mesh = std::make_shared<Mesh>();
  const PatchSet& set = result.patches;
  mesh->positions = set.vertices;
  mesh->colors.reserve(set.vertices.size());
  for (const Color& b : result.vertex_radiosity) {
    const Color c = b * exposure;
    mesh->colors.push_back({c.r, c.g, c.b});
  }
  for (const Patch& p : set.patches)
    mesh->add_face(std::span<const std::uint32_t>(p.corners.data(), static_cast<std::size_t>(p.polygon.count)));
  MeshShape shape;
  shape.mesh = std::move(mesh);
  shape.crease_angle_deg = 0;  // (normals are not used for baked radiance)
  shape.baked_radiance = true;
  SceneObject object;
  object.shape = std::move(shape);
  object.name = "radiosity patches";
  out.objects.push_back(std::move(object));
  return out;
}

}  // namespace softgfx::radiosity
