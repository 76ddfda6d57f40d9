#include <softgfx/shading/materials.h>

#include <cstddef>

#include <softgfx/util/error.h>

namespace softgfx {

void check_material_indices(const Scene& scene) {
  for (const SceneObject& o : scene.objects)
    if (o.material >= scene.materials.size()) fail(kMaterialIndexOutOfRange);
}

TextureSampler material_texture(const Scene& scene, const Material& m) {
  if (m.texture < 0 || static_cast<std::size_t>(m.texture) >= scene.textures.size()) return {};
  const Texture& t = scene.textures[static_cast<std::size_t>(m.texture)];
  if (t.image.empty()) return {};
  return TextureSampler(t.image, m.wrap);
}

template <typename T> MaterialTable<T> prepare_materials(const Scene& scene) {
  check_material_indices(scene);
  MaterialTable<T> table;
  table.surfaces.reserve(scene.materials.size());
  table.textures.reserve(scene.materials.size());
  for (const Material& m : scene.materials) {
    table.surfaces.push_back(surface_params<T>(m, scene.ambient));
    table.textures.push_back(material_texture(scene, m));
  }
  table.object_material.reserve(scene.objects.size());
  for (const SceneObject& o : scene.objects) table.object_material.push_back(o.material);
  return table;
}

template MaterialTable<float> prepare_materials<float>(const Scene& scene);
template MaterialTable<double> prepare_materials<double>(const Scene& scene);

}  // namespace softgfx
