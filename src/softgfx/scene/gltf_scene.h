// glTF files as scenes: `softgfx render model.glb` (the file's first camera or one fitted to its
// bounds, its KHR_lights_punctual lights or a default light) and the materials of a glTF mesh
// object in a JSON scene.  The metallic-roughness material maps onto the `cook-torrance` model:
//   color = baseColorFactor.rgb (× the base colour texture), ka = 1, kd = 1 − metallic,
//   ks = 1, roughness (Beckmann slope m) = max(0.02, roughness²) (glTF's α = roughness², as
//   its reference BRDF uses it), Schlick's F0 = 0.04 + (luminance(baseColor) − 0.04)·metallic
//   given through ior = (1 + √F0)/(1 − √F0) (F0 = 0.04 is ior 1.5), transmit = 1 − alpha for
//   alphaMode BLEND, emission = emissiveFactor.
// Invariants: every glTF material a mesh's faces use is in the scene under "FILE:NAME" (the name
// split_by_mesh_materials looks up), with its texture loaded.
#pragma once

#include <string>

#include <softgfx/geometry/gltf_io.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/scene_json.h>

namespace softgfx {

// The cook-torrance material of a glTF material (without its texture).
Material gltf_material(const GltfMaterial& g);

// Adds the materials of `gltf` as "FILE:NAME" (`file` as the mesh object names it), decoding the
// base colour textures (PNG, PPM or PFM files or embedded bytes; other formats such as JPEG are
// one warning each and leave the base colour factor alone).  Errors: an external texture that
// cannot be read (ErrorKind::Io) or a malformed image.
void add_gltf_materials(Scene& scene, const std::string& file, const GltfScene& gltf, std::vector<std::string>& warnings);

// The scene of a .gltf/.glb file: its triangles with their materials (faces without one grey,
// as a bare mesh's), normals flat where the file gives none (the specification's rule), the first
// camera (its aspectRatio sets the image width for a height of 480) or camera_framing_bounds,
// the KHR_lights_punctual lights (colour × intensity; point and spot lights fall off as
// 1/d², a spot's cone becomes Warn's cutoff = outerConeAngle with the exponent that halves the
// light midway between the cone angles) or, with a warning, mesh_scene.h's default light;
// ambient 0.15.
SceneLoad scene_from_gltf_file(const std::string& path);

}  // namespace softgfx
