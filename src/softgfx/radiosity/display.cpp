// Radiosity display through the raster pipeline (see display.h).
#include <softgfx/radiosity/display.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

namespace softgfx::radiosity {

double automatic_exposure(const RadiosityResult& result, std::size_t object_count) {
  // The 95th percentile by area of the reflecting patches' brightest channel shows at 1: a small
  // hot spot (a block's top under the light) may clip, the large surfaces keep their gradients.
  std::vector<std::pair<double, double>> value_area;
  double total = 0;
  for (std::size_t i = 0; i < result.patches.patches.size(); ++i) {
    const Patch& p = result.patches.patches[i];
    if (p.object >= object_count) continue;
    value_area.emplace_back(result.radiosity[i].max_component(), p.area);
    total += p.area;
  }
  std::sort(value_area.begin(), value_area.end());
  double covered = 0;
  for (const auto& [value, area] : value_area) {
    covered += area;
    if (covered >= kExposurePercentile * total) return value > 0 ? 1 / value : 1.0;
  }
  return 1.0;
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
