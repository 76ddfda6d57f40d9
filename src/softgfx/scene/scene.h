// The scene data model: what every renderer (rasterizer, ray tracer, radiosity) reads.  A scene
// is a camera, an image description, ambient light, light sources, named materials and objects
// (analytic shapes, Bézier patches, the Utah teapot, indexed meshes), each object carrying its
// own object → world transform.  All coordinates are world space, right-handed, y up by habit.
// Invariants after load_scene()/builtin_scene(): every material index is valid, every camera
// field is resolved (near/far and the orthographic window fitted around the scene where the file
// left them out, 0 < near < far) and every referenced mesh and texture is loaded.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <softgfx/color/color.h>
#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/mesh.h>
#include <softgfx/image/image.h>
#include <softgfx/math/camera.h>
#include <softgfx/math/mat.h>
#include <softgfx/math/vec.h>
#include <softgfx/scene/named_spectra.h>

namespace softgfx {

// ---- Camera ------------------------------------------------------------------------------------

enum class SceneProjection { Perspective, Orthographic };

// The camera as a scene describes it (the viewing frame of the contract: z_v from eye to target,
// x_v = normalize(z_v × up), y_v = x_v × z_v, then the twist about z_v).
struct SceneCamera {
  Vec3 eye{0, 0, 5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double twist_deg = 0;
  double fov_y_deg = 45;  // full vertical angle (perspective)
  SceneProjection projection = SceneProjection::Perspective;
  double height = 0;  // orthographic view-window height; 0 = fit (see fit_camera)
  double near = 0;    // view-space depths z_v of the clipping planes; 0 = fit (see fit_camera)
  double far = 0;
};

// ---- Image -------------------------------------------------------------------------------------

struct SceneImage {
  int width = 640;
  int height = 480;
  Color background{0, 0, 0};
};

// ---- Lights ------------------------------------------------------------------------------------

enum class LightType { Point, Directional, Spot, Area };

// One light source.  Which fields matter depends on the type:
//   point:       position, color, attenuation
//   directional: direction (the way the light travels: l = −normalize(direction)), color
//   spot:        position, direction (the axis ŝ), exponent, cutoff_deg (half-angle), color,
//                attenuation — Warn's model
//   area:        the rectangle corner + u·edge1 + v·edge2 (u, v ∈ [0, 1]) emitting toward the side
//                edge1 × edge2 points to; it acts as point lights spread evenly over the rectangle
//                whose colours sum to `color` (samples × samples of them for the ray tracer),
//                attenuated by `attenuation`.
struct Light {
  LightType type = LightType::Point;
  Color color{1, 1, 1};
  Vec3 position{0, 0, 0};
  Vec3 direction{0, -1, 0};
  Vec3 attenuation{1, 0, 0};  // c1, c2, c3 of f_at = min(1, 1/(c1 + c2·d + c3·d²))
  double exponent = 1;
  double cutoff_deg = 90;
  Vec3 corner{0, 0, 0};
  Vec3 edge1{1, 0, 0};
  Vec3 edge2{0, 0, 1};
  int samples = 4;  // area lights: point lights per edge (samples² in all)

  Vec3 area_center() const { return corner + (edge1 + edge2) * 0.5; }
  // The unit normal of an area light's emitting side (edge1 × edge2).
  Vec3 area_normal() const { return normalize(cross(edge1, edge2)); }
  // The centre of cell (i, j) of the samples × samples grid over an area light.
  Vec3 area_point(int i, int j) const {
    const double s = samples;
    return corner + edge1 * ((i + 0.5) / s) + edge2 * ((j + 0.5) / s);
  }
};

// ---- Materials ---------------------------------------------------------------------------------

// Which specular term a material uses (see shading/reflection.h).
enum class ReflectionModel { Phong, Blinn, CookTorrance, Ward, AshikhminShirley };
enum class TextureWrap { Repeat, Clamp };

struct Material {
  std::string name;
  Color color{1, 1, 1};  // diffuse (and ambient) reflectance O_d; multiplied by the texture
  double ka = 1;
  double kd = 1;
  double ks = 0;
  double shininess = 32;  // Phong/Blinn exponent n
  ReflectionModel model = ReflectionModel::Phong;
  double roughness = 0.3;  // Cook–Torrance: Beckmann slope m
  double alpha_x = 0.1, alpha_y = 0.1;  // Ward: RMS slopes along the tangent and the bitangent
  double nu = 100, nv = 100;            // Ashikhmin–Shirley: Phong exponents along them
  Vec3 tangent{0, 0, 0};                // anisotropy's x axis (projected onto the surface); 0: the object's u direction
  double reflect = 0;      // ray tracer: weight of the mirror ray
  double transmit = 0;     // ray tracer: weight of the refracted ray; A-buffer opacity = 1 − transmit
  double ior = 1.5;        // index of refraction (also gives Cook–Torrance's Fresnel F0)
  Color emission{0, 0, 0};
  int texture = -1;  // index into Scene::textures, −1 = none
  TextureWrap wrap = TextureWrap::Repeat;
};

// A texture image loaded from the file a material names.  Texture coordinates (u, v) put (0, 0)
// at the image's bottom-left corner and (1, 1) at its top-right (OBJ's convention).
struct Texture {
  std::string path;
  Image image;
};

// ---- Objects -----------------------------------------------------------------------------------

// An indexed mesh: loaded from `file` (OBJ/PLY), or built in memory (`file` empty).  Where the
// mesh has no normals of its own, vertex normals are the area-weighted mean of the faces around a
// vertex that lie within `crease_angle_deg` of each other (180 = smooth everywhere).
struct MeshParts;  // tessellate.h

// Sort-last rendering's share of a mesh file (distribute/scene_share.h): a MeshShape's `mesh`
// holds only the faces of some of the object's drawn triangles (geometry/mesh_share.h: the whole
// mesh's normals at every corner), and what preparing the share needs of the whole mesh is here.
struct MeshFileShare {
  std::string path;                   // the file as opened (resolved against the scene's folder)
  std::size_t first = 0;              // the mesh's first drawn triangle, of the whole object's
  std::size_t object_triangles = 0;   // the whole object's drawn triangles (tessellated_triangle_count)
  bool closed = false;                // is_closed_surface of the whole mesh (agreed by the ranks)
  MeshBounds world_bounds;            // of the whole mesh's positions under the object's transform
  bool read = false;                  // false: only counted so far (`mesh` is empty)
};

struct MeshShape {
  std::string file;
  std::shared_ptr<const Mesh> mesh;
  double crease_angle_deg = 180;
  // Only the mesh's faces of this MTL material (an index into mesh->materials; kNoIndex: the faces
  // without one); nullopt: every face.  Vertex normals and closedness are still those of the whole
  // mesh, so the parts of a split mesh (split_by_mesh_materials) join without seams.
  std::optional<std::uint32_t> face_material = std::nullopt;
  // Set by split_by_mesh_materials: the whole mesh prepared once for all of its parts (normals,
  // triangles grouped by material, closedness), so that each part costs only its own faces.
  std::shared_ptr<const MeshParts> parts = nullptr;
  // The mesh's vertex colours (Mesh::colors) are light already computed (a radiosity solution):
  // the rasterizer's Gouraud shading draws them as they are, interpolated, instead of shading.
  bool baked_radiance = false;
  // Set for sort-last's share of a mesh file; nullopt (every other path): `mesh` is the whole mesh.
  std::optional<MeshFileShare> share = std::nullopt;
};
struct SphereShape {
  Vec3 center{0, 0, 0};
  double radius = 1;
};
// The parallelogram corner + u·edge1 + v·edge2; its front faces edge1 × edge2.
struct QuadShape {
  Vec3 corner{-0.5, 0, -0.5};
  Vec3 edge1{0, 0, 1};
  Vec3 edge2{1, 0, 0};
};
// The axis-aligned box [min, max] (before the object's transform).
struct BoxShape {
  Vec3 min{-0.5, -0.5, -0.5};
  Vec3 max{0.5, 0.5, 0.5};
};
// The Utah teapot (Newell's 32 bicubic patches, geometry/teapot.h), y up, standing on y = 0.
struct TeapotShape {};
// Bézier surface patches (geometry/bezier_surface.h: degree m in u and n in v, control points
// row-major with i along u), normals along P_u × P_v.
struct BezierShape {
  std::vector<BezierPatch> patches;
};
inline constexpr int kMaxPatchDegree = 16;  // what a scene file may ask for

using Shape = std::variant<MeshShape, SphereShape, QuadShape, BoxShape, TeapotShape, BezierShape>;

struct SceneObject {
  Shape shape;
  std::uint32_t material = 0;           // index into Scene::materials
  Mat4 transform = Mat4::identity();    // object → world (affine)
  int tessellation = 0;                 // rasterizer subdivision: sphere segments / patch steps; 0 = default
  std::string name;                     // for messages: "objects[3]" or the built-in part's name
};

const char* shape_name(const Shape& shape);  // "mesh", "sphere", "quad", "box", "teapot", "bezier"

// ---- The scene ---------------------------------------------------------------------------------

struct Scene {
  std::string name;  // the file it came from, or the built-in scene's name
  SceneCamera camera;
  SceneImage image;
  Color ambient{0, 0, 0};
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<SceneObject> objects;
  std::vector<Texture> textures;
  // The spectra the scene names (spectrum, reflectance, Cauchy's ior: named_spectra.h), which
  // spectral renders read; its colours above are their RGB values.
  SceneSpectra spectra;

  // The index of the material called `name`, or nullopt.
  std::optional<std::uint32_t> find_material(std::string_view material_name) const;
  // Adds (or replaces) a material by name and returns its index.
  std::uint32_t add_material(Material m);
};

// A mesh object whose faces carry MTL materials (usemtl), as one object per material used: each
// part a MeshShape with face_material set, its scene material made from the MTL entry and added
// to `scene` once per mesh file (named "FILE:NAME"; Kd → color, Ks → ks (its largest component),
// Ns → shininess (32 when 0), 1 − d → transmit, ka = kd = 1, map_Kd → a texture read from
// `texture_dir`/map_Kd unless absolute); faces without a material keep `object.material`.  An
// object that is no mesh, or whose mesh has no face materials, is returned as it is.  Errors: a
// texture that cannot be read (ErrorKind::Io) or decoded.
std::vector<SceneObject> split_by_mesh_materials(Scene& scene, const SceneObject& object, const std::string& texture_dir);

// World-space bounds of one object (conservative for spheres under a transform: the transformed
// box around the sphere) and of the whole scene.
MeshBounds world_bounds(const SceneObject& object);
MeshBounds world_bounds(const Scene& scene);

// Resolves the camera fields left at 0: `height` (orthographic window) becomes the height the
// perspective view would see at the target's distance, 2·|target − eye|·tan(fov_y/2); `near` and
// `far` are fitted around the scene's bounds in view space (1% margin, near ≥ far·1e-4 > 0).
// An empty scene gets near 0.1 and far 1000.  Errors: far ≤ near once both are known.
void fit_camera(Scene& scene);
// The camera fit_camera would give the scene, leaving the scene as it is.
SceneCamera fitted_camera(const Scene& scene);
// The viewing pipeline's camera for a width × height image (math/camera.h): perspective with
// fov_y and aspect width/height, or orthographic with the window height; fields the scene left
// unresolved are fitted first.
Camera camera_for(const Scene& scene, int width, int height);

// Puts the eye in front of the scene (along +z from the centre of its bounds, far enough that the
// bounding sphere fits in the vertical field of view) and the target at the centre: what a scene
// file without camera.eye / camera.target gets.
void fit_eye_and_target(Scene& scene, bool fit_eye, bool fit_target);

}  // namespace softgfx
