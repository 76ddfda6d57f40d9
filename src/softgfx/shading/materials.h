// Material preparation, one rule for every renderer: the scene's materials become the reflection
// models' parameters (SurfaceParams, reflection.h) and the texture each one samples, and every
// object's material index is checked once against them — an index naming no material is an
// Error, never a silent fallback to material 0.  Invariant of a MaterialTable:
// object_material[i] < surfaces.size() == textures.size().
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/scene/scene.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/shading/texture.h>

namespace softgfx {

// The rasterizer's message, kept for every renderer (scenes from load_scene()/builtin_scene()
// never have such an index; a scene built in code may).
inline constexpr const char* kMaterialIndexOutOfRange = "mesh material index out of range";

// Throws Error(kMaterialIndexOutOfRange) when an object of `scene` names no material.
void check_material_indices(const Scene& scene);

// The texture material m samples: empty when it has none, or when its texture index names no
// texture of the scene or an empty image.
TextureSampler material_texture(const Scene& scene, const Material& m);

// The scene's materials ready for shading in T (float: the rasterizer, double: the ray tracer).
template <typename T> struct MaterialTable {
  std::vector<SurfaceParams<T>> surfaces;      // per material
  std::vector<TextureSampler> textures;        // per material (empty: untextured)
  std::vector<std::uint32_t> object_material;  // per scene object: its index into the two above
};

// check_material_indices(scene), then the table.  Instantiated for float and double.
template <typename T> MaterialTable<T> prepare_materials(const Scene& scene);

}  // namespace softgfx
