// Radiosity display through the raster pipeline (see display.h).
#include <softgfx/radiosity/display.h>

#include <algorithm>
#include <memory>
#include <span>
#include <string>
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

namespace {

Material unlit_material(std::string name) {
  Material unlit;
  unlit.name = std::move(name);
  unlit.ka = unlit.kd = unlit.ks = 0;
  return unlit;
}

// The mesh of the patches `patches` (indices into set.patches) over the vertices they use, in the
// order they first use them, with baked vertex radiance exposure · B.
SceneObject patch_object(const RadiosityResult& result, std::span<const std::uint32_t> patches, double exposure,
                         std::uint32_t material, std::string name) {
  const PatchSet& set = result.patches;
  auto mesh = std::make_shared<Mesh>();
  std::vector<std::uint32_t> local(set.vertices.size(), kNoIndex);
  std::vector<std::uint32_t> corners;
  for (std::uint32_t pi : patches) {
    const Patch& p = set.patches[pi];
    corners.clear();
    for (int k = 0; k < p.polygon.count; ++k) {
      const std::uint32_t v = p.corners[static_cast<std::size_t>(k)];
      if (local[v] == kNoIndex) {
        local[v] = static_cast<std::uint32_t>(mesh->positions.size());
        mesh->positions.push_back(set.vertices[v]);
        const Color c = result.vertex_radiosity[v] * exposure;
        mesh->colors.push_back({c.r, c.g, c.b});
      }
      corners.push_back(local[v]);
    }
    mesh->add_face(corners);
  }
  MeshShape shape;
  shape.mesh = std::move(mesh);
  shape.crease_angle_deg = 0;  // (normals are not used for baked radiance)
  shape.baked_radiance = true;
  SceneObject object;
  object.shape = std::move(shape);
  object.material = material;
  object.name = std::move(name);
  return object;
}

}  // namespace

Scene display_scene(const Scene& scene, const RadiosityResult& result, double exposure, DisplayMaterials materials) {
  Scene out;
  out.name = scene.name;
  out.camera = scene.camera;
  out.image = scene.image;
  out.add_material(unlit_material("radiosity"));
  const PatchSet& set = result.patches;
  if (materials == DisplayMaterials::Unlit) {
    auto mesh = std::make_shared<Mesh>();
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
  // Specular: the patches grouped by source object (counting sort, each group in patch order),
  // the light patches last.
  const std::size_t groups = scene.objects.size() + 1;
  auto group_of = [&](const Patch& p) { return p.object < scene.objects.size() ? std::size_t(p.object) : groups - 1; };
  std::vector<std::uint32_t> start(groups + 1, 0), order(set.patches.size());
  for (const Patch& p : set.patches) ++start[group_of(p) + 1];
  for (std::size_t g = 0; g < groups; ++g) start[g + 1] += start[g];
  std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> specular_of(scene.materials.size(), kNoIndex);  // per source material
  for (std::size_t i = 0; i < set.patches.size(); ++i) order[next[group_of(set.patches[i])]++] = static_cast<std::uint32_t>(i);
  for (std::size_t g = 0; g < groups; ++g) {
    if (start[g] == start[g + 1]) continue;
    const std::span<const std::uint32_t> patches(order.data() + start[g], start[g + 1] - start[g]);
    std::uint32_t material = 0;  // the light patches and the objects without specular terms
    std::string name = "radiosity light patches";
    if (g + 1 < groups) {
      const SceneObject& source = scene.objects[g];
      const Material& m = scene.materials.at(source.material);
      name = "radiosity patches of " + source.name;
      if ((m.reflect > 0 || m.transmit > 0) && specular_of[source.material] == kNoIndex) {
        Material specular = unlit_material("radiosity " + m.name);
        specular.reflect = m.reflect;
        specular.transmit = m.transmit;
        specular.ior = m.ior;
        specular_of[source.material] = static_cast<std::uint32_t>(out.materials.size());
        out.materials.push_back(std::move(specular));  // (names may repeat: no lookup by name here)
      }
      if (specular_of[source.material] != kNoIndex) material = specular_of[source.material];
    }
    out.objects.push_back(patch_object(result, patches, exposure, material, std::move(name)));
  }
  return out;
}

}  // namespace softgfx::radiosity
