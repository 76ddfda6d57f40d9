// glTF 2.0 (Khronos Group, "glTF 2.0 Specification"), `.gltf` (JSON with external or base64
// `data:` buffers) and `.glb` (the binary container), parsed by tinygltf and flattened here into
// one indexed mesh in the space of the default scene: every node of the scene's trees visited
// once, its world matrix the product of the `matrix` or T·R·S of the nodes from the root down,
// each triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; indexed or not) transformed by
// it (normals by the inverse transpose, the winding reversed under a negative determinant).
// Accessors of every component type the specification allows are read (normalized integers for
// texture coordinates, sparse accessors included), each range checked against its buffer view
// and buffer before it is read.  Texture coordinates are flipped to the bottom-left origin of the
// project's textures (v' = 1 − v).  What is not read (skins, morph targets, animations, other
// primitive modes, textures other than the base colour, extensions other than
// KHR_lights_punctual and KHR_materials_emissive_strength) is one warning each.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/mesh.h>

namespace softgfx {

// A metallic-roughness material (the specification's values; scene/gltf_scene.h maps them).
struct GltfMaterial {
  std::string name;  // unique in the file: the glTF name, else "material N" (N its index)
  Vec3 base_color{1, 1, 1};
  double alpha = 1;
  bool blend = false;  // alphaMode BLEND (MASK and OPAQUE draw opaque)
  double metallic = 1;
  double roughness = 1;
  Vec3 emissive{0, 0, 0};
  int base_color_image = -1;  // index into GltfScene::images, −1 = none
  bool clamp = false;         // the texture's sampler clamps (CLAMP_TO_EDGE) instead of repeating
};

// An image a material uses: an external file (path relative to the working directory) or the
// bytes of an embedded one (a data: URI or a buffer view); `key` names it uniquely.
struct GltfImage {
  std::string key;
  std::string path;
  std::string bytes;
  std::string mime_type;
};

// The first camera met in the default scene (depth first, children in order), in world space.
struct GltfCamera {
  Vec3 eye{0, 0, 0};
  Vec3 forward{0, 0, -1};  // the camera looks along its local −z ...
  Vec3 up{0, 1, 0};        // ... with +y up
  bool orthographic = false;
  double yfov_deg = 45;  // perspective
  double aspect = 0;     // 0 = not given
  double ymag = 0;       // orthographic: half the view's height
  double znear = 0, zfar = 0;  // zfar 0 = infinite
};

struct GltfLight {
  enum class Type { Directional, Point, Spot } type = Type::Point;
  std::string name;
  Vec3 color{1, 1, 1};
  double intensity = 1;   // candela (point, spot) or lux (directional)
  double range = 0;       // 0 = infinite
  double inner_cone = 0;  // spot: radians
  double outer_cone = 0.7853981633974483;
  Vec3 position{0, 0, 0};
  Vec3 direction{0, 0, -1};  // the way the light travels (the node's −z)
};

struct GltfScene {
  // Every triangle of the default scene; face_materials index `materials` (kNoIndex: the
  // primitive has none), mesh.materials are the same materials as MTL-like entries (kd = base
  // colour) for the tools that read only the mesh.
  Mesh mesh;
  std::vector<GltfMaterial> materials;
  std::vector<GltfImage> images;
  std::optional<GltfCamera> camera;
  std::vector<GltfLight> lights;  // KHR_lights_punctual lights placed by nodes
  std::vector<std::string> warnings;
};

// Limits on what a file may declare (a larger count is an Error before anything is allocated):
inline constexpr std::uint64_t kMaxGltfTriangles = std::uint64_t{1} << 26;  // after instancing
inline constexpr std::size_t kMaxGltfNodeDepth = 256;

// True for .gltf and .glb (case-insensitive).
bool is_gltf_file(const std::string& path);

// `bytes` is a .glb when it starts with the magic "glTF", else JSON; `base_dir` is what relative
// URIs are resolved against (an external buffer or image that cannot be read is ErrorKind::Io).
// Malformed files are Errors naming `name` and the JSON path ("meshes[0].primitives[1]: ...").
GltfScene parse_gltf(std::string_view bytes, const std::string& name, const std::string& base_dir);
GltfScene read_gltf(const std::string& path);

}  // namespace softgfx
