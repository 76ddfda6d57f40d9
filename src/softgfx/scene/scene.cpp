// Scene queries: materials by name, world-space bounds of objects, and the camera fitting the
// scene format promises for omitted fields (near/far around the bounds, the orthographic window,
// an eye that sees everything).
#include <softgfx/scene/scene.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unordered_map>

#include <softgfx/geometry/teapot.h>
#include <softgfx/image/image_io.h>
#include <softgfx/math/angle.h>
#include <softgfx/math/portable_tan.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/error.h>
#include <softgfx/util/overloaded.h>

namespace softgfx {
namespace {


void add_box_corners(MeshBounds& b, const Mat4& m, Vec3 lo, Vec3 hi) {
  for (int k = 0; k < 8; ++k)
    b.add(apply_affine(m, {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z}));
}

// A view matrix that tolerates the degenerate cases (eye at the target, up along the view):
// fitting must not fail where validation reports the real problem with its JSON path.
std::optional<Mat4> try_view(const SceneCamera& c) {
  try {
    return look_at(c.eye, c.target, c.twist_deg, c.up);
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace

const char* shape_name(const Shape& shape) {
  return std::visit(Overloaded{[](const MeshShape&) { return "mesh"; }, [](const SphereShape&) { return "sphere"; },
                               [](const QuadShape&) { return "quad"; }, [](const BoxShape&) { return "box"; },
                               [](const TeapotShape&) { return "teapot"; },
                               [](const BezierShape&) { return "bezier"; }},
                    shape);
}

std::optional<std::uint32_t> Scene::find_material(std::string_view material_name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == material_name) return static_cast<std::uint32_t>(i);
  return std::nullopt;
}

std::uint32_t Scene::add_material(Material m) {
  if (auto i = find_material(m.name)) {
    materials[*i] = std::move(m);
    return *i;
  }
  materials.push_back(std::move(m));
  return static_cast<std::uint32_t>(materials.size() - 1);
}

std::vector<SceneObject> split_by_mesh_materials(Scene& scene, const SceneObject& object, const std::string& texture_dir) {
  const MeshShape* shape = std::get_if<MeshShape>(&object.shape);
  if (!shape || !shape->mesh || shape->face_material) return {object};
  const Mesh& mesh = *shape->mesh;
  // The materials the faces use, in index order, and whether some face has none.
  std::vector<bool> used(mesh.materials.size(), false);
  bool unassigned = mesh.face_materials.size() < mesh.face_count();
  for (std::uint32_t m : mesh.face_materials) {
    if (m < used.size()) used[m] = true;
    else unassigned = true;
  }
  if (std::find(used.begin(), used.end(), true) == used.end()) return {object};

  // Prepared once for all parts (see MeshParts), and names looked up in hash maps: with one
  // material per face, linear searches per part made the split quadratic.
  const std::shared_ptr<const MeshParts> prepared = make_mesh_parts(shape->mesh, shape->crease_angle_deg);
  std::unordered_map<std::string, std::uint32_t> material_of, texture_of;
  for (std::uint32_t i = 0; i < scene.materials.size(); ++i) material_of.try_emplace(scene.materials[i].name, i);
  for (std::uint32_t i = 0; i < scene.textures.size(); ++i) texture_of.try_emplace(scene.textures[i].path, i);
  std::vector<SceneObject> parts;
  auto part = [&](std::uint32_t face_material, std::uint32_t material, const std::string& label) {
    SceneObject p = object;
    std::get<MeshShape>(p.shape).face_material = face_material;
    std::get<MeshShape>(p.shape).parts = prepared;
    p.material = material;
    p.name = object.name + " (" + label + ")";
    parts.push_back(std::move(p));
  };
  if (unassigned) part(kNoIndex, object.material, "faces without usemtl");
  for (std::uint32_t i = 0; i < used.size(); ++i) {
    if (!used[i]) continue;
    const MeshMaterial& mm = mesh.materials[i];
    const std::string name = shape->file + ":" + mm.name;
    std::optional<std::uint32_t> index;
    if (auto it = material_of.find(name); it != material_of.end()) index = it->second;
    if (!index) {
      Material m;
      m.name = name;
      m.color = {mm.kd.x, mm.kd.y, mm.kd.z};
      m.ks = std::max({mm.ks.x, mm.ks.y, mm.ks.z});
      if (mm.ns > 0) m.shininess = mm.ns;
      m.transmit = std::clamp(1 - mm.d, 0.0, 1.0);
      if (!mm.map_kd.empty()) {
        const std::filesystem::path file = std::filesystem::path(mm.map_kd).is_absolute()
                                               ? std::filesystem::path(mm.map_kd)
                                               : std::filesystem::path(texture_dir) / mm.map_kd;
        const std::string path = file.string();
        auto known = texture_of.find(path);
        if (known == texture_of.end()) {
          scene.textures.push_back({path, read_image(path)});
          known = texture_of.emplace(path, static_cast<std::uint32_t>(scene.textures.size() - 1)).first;
        }
        m.texture = static_cast<int>(known->second);
      }
      index = static_cast<std::uint32_t>(scene.materials.size());
      material_of.emplace(name, *index);
      scene.materials.push_back(std::move(m));  // a new name: what add_material does, without its search
    }
    part(i, *index, "usemtl " + mm.name);
  }
  return parts;
}

MeshBounds world_bounds(const SceneObject& object) {
  MeshBounds b;
  const Mat4& m = object.transform;
  std::visit(Overloaded{
                 [&](const MeshShape& s) {
                   // A share of the mesh: the whole mesh's bounds, read with it (camera fit, shadow frusta).
                   if (s.share) b = s.share->world_bounds;
                   else if (s.mesh)
                     for (Vec3 p : s.mesh->positions) b.add(apply_affine(m, p));
                 },
                 [&](const SphereShape& s) {
                   const Vec3 r{s.radius, s.radius, s.radius};
                   add_box_corners(b, m, s.center - r, s.center + r);
                 },
                 [&](const QuadShape& s) {
                   for (Vec3 p : {s.corner, s.corner + s.edge1, s.corner + s.edge2, s.corner + s.edge1 + s.edge2})
                     b.add(apply_affine(m, p));
                 },
                 [&](const BoxShape& s) { add_box_corners(b, m, s.min, s.max); },
                 // A Bézier patch lies in the convex hull of its control points.
                 [&](const TeapotShape&) {
                   for (const BezierPatch& patch : teapot_patches())
                     for (Vec3 p : patch.control_points()) b.add(apply_affine(m, p));
                 },
                 [&](const BezierShape& s) {
                   for (const BezierPatch& patch : s.patches)
                     for (Vec3 p : patch.control_points()) b.add(apply_affine(m, p));
                 }},
             object.shape);
  return b;
}

MeshBounds world_bounds(const Scene& scene) {
  MeshBounds b;
  // The parts of a split mesh (one object per MTL material) have the same mesh and transform,
  // hence the same bounds: each mesh counts once, not once per material (M times its positions).
  const Mesh* last_mesh = nullptr;
  const Mat4* last_transform = nullptr;
  for (const SceneObject& o : scene.objects) {
    const auto* shape = std::get_if<MeshShape>(&o.shape);
    if (shape && shape->mesh) {
      if (shape->mesh.get() == last_mesh && o.transform == *last_transform) continue;
      last_mesh = shape->mesh.get();
      last_transform = &o.transform;
    }
    const MeshBounds ob = world_bounds(o);
    if (!ob.empty()) {
      b.add(ob.lo);
      b.add(ob.hi);
    }
  }
  return b;
}

void fit_eye_and_target(Scene& scene, bool fit_eye, bool fit_target) {
  if (!fit_eye && !fit_target) return;
  SceneCamera& c = scene.camera;
  const MeshBounds b = world_bounds(scene);
  const Vec3 centre = b.empty() ? Vec3{0, 0, 0} : b.center();
  double radius = b.empty() ? 1.0 : 0.5 * length(b.extent());
  if (!(radius > 0)) radius = 1.0;
  if (fit_target) c.target = centre;
  if (fit_eye) {
    // Along +z (the usual front view, x right and y up on screen), or along +y when up is z.
    Vec3 away{0, 0, 1};
    if (std::abs(dot(normalize(c.up), away)) > 0.99) away = {0, 1, 0};
    const double half = radians(std::clamp(c.fov_y_deg, 1.0, 179.0)) / 2;
    const double dist = (radius + length(centre - c.target)) / portable_sin(half) * 1.05;  // (portable: as in the playground)
    c.eye = c.target + away * dist;
  }
}

void fit_camera(Scene& scene) { scene.camera = fitted_camera(scene); }

Camera camera_for(const Scene& scene, int width, int height) {
  const bool resolved = scene.camera.near > 0 && scene.camera.far > scene.camera.near &&
                        (scene.camera.projection == SceneProjection::Perspective || scene.camera.height > 0);
  const SceneCamera c = resolved ? scene.camera : fitted_camera(scene);
  const CameraPose pose{c.eye, c.target, c.up, c.twist_deg};
  const double aspect = double(width) / double(height);
  if (c.projection == SceneProjection::Orthographic) return Camera::orthographic(pose, c.height, aspect, c.near, c.far);
  return Camera::perspective_fov(pose, c.fov_y_deg, aspect, c.near, c.far);
}

SceneCamera fitted_camera(const Scene& scene) {
  SceneCamera c = scene.camera;
  if (c.height == 0) c.height = 2 * length(c.target - c.eye) * portable_tan(radians(c.fov_y_deg) / 2);
  if (c.near != 0 && c.far != 0) {
    if (!(c.far > c.near)) fail("camera.far must be greater than camera.near");
    return c;
  }
  // Depths z_v of the bounds' corners.
  double zmin = 1e300, zmax = -1e300;
  const MeshBounds b = world_bounds(scene);
  const std::optional<Mat4> view = try_view(c);
  if (!b.empty() && view)
    for (int k = 0; k < 8; ++k) {
      const Vec3 p{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
      const double z = apply_affine(*view, p).z;
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
  double fit_near = 0.1, fit_far = 1000;
  if (zmax > 0) {
    const double margin = 0.01 * (zmax - zmin) + 1e-3 * zmax;
    fit_far = zmax + margin;
    fit_near = std::max(zmin - margin, fit_far * 1e-4);
  }
  if (c.near == 0 && c.far == 0) {
    c.near = fit_near;
    c.far = fit_far;
  } else if (c.near == 0) {
    c.near = fit_near < c.far ? fit_near : c.far * 1e-3;
  } else {
    c.far = fit_far > c.near ? fit_far : c.near * 1e3;
  }
  if (!(c.far > c.near)) fail("camera.far must be greater than camera.near");
  return c;
}

}  // namespace softgfx
