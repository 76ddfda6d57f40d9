// The JSON scene reader: a walk over the document that reads each field with its default,
// checks it, and names its JSON path in every message.  Unknown keys are collected as warnings,
// once per (section, key), with the nearest known key as a suggestion.
#include <softgfx/scene/scene_json.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include <softgfx/color/rgb_spectrum.h>
#include <softgfx/geometry/mesh_io.h>
#include <softgfx/geometry/mesh_share.h>
#include <softgfx/image/image_io.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/math/transform_expr.h>
#include <softgfx/scene/gltf_scene.h>
#include <softgfx/scene/mesh_scene.h>
#include <softgfx/scene/detail/scene_json_reader.h>
#include <softgfx/scene/scene_spectra.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>
#include <softgfx/util/input_file.h>

namespace softgfx {
namespace {

using scene_json_reader::at_index;
using scene_json_reader::join;
using scene_json_reader::json;
using scene_json_reader::KeyList;
using scene_json_reader::kMaxCoordinate;
using scene_json_reader::path_key;
using scene_json_reader::Range;
using scene_json_reader::Reader;

// ---- Sections ----------------------------------------------------------------------------------

struct CameraGiven {
  bool eye = false, target = false;
};

CameraGiven read_camera(Reader& r, const json& root, Scene& scene) {
  CameraGiven given;
  const json* jc = r.find(root, "camera");
  if (!jc) return given;
  const json& c = r.object(*jc, "camera");
  r.check_keys(c, "camera", "camera", {"eye", "target", "up", "twist", "fov_y", "projection", "height", "near", "far"});
  SceneCamera& cam = scene.camera;
  given.eye = r.find(c, "eye") != nullptr;
  given.target = r.find(c, "target") != nullptr;
  cam.eye = r.vec3(c, "camera", "eye", cam.eye);
  cam.target = r.vec3(c, "camera", "target", cam.target);
  cam.up = r.direction(c, "camera", "up", cam.up);
  cam.twist_deg = r.number(c, "camera", "twist", cam.twist_deg);
  if (const json* f = r.find(c, "fov_y")) {
    cam.fov_y_deg = f->is_number() ? f->get<double>() : -1;
    if (!(cam.fov_y_deg > 0 && cam.fov_y_deg < 180))
      r.error("camera.fov_y", "must be an angle between 0 and 180 degrees (exclusive)");
  }
  cam.projection = r.choice(c, "camera", "projection", cam.projection,
                            {{"perspective", SceneProjection::Perspective},
                             {"orthographic", SceneProjection::Orthographic}});
  cam.height = r.number(c, "camera", "height", 0, Range::Positive);
  cam.near = r.number(c, "camera", "near", 0, Range::Positive);
  cam.far = r.number(c, "camera", "far", 0, Range::Positive);
  if (cam.near > 0 && cam.far > 0 && !(cam.far > cam.near)) r.error("camera.far", "must be greater than camera.near");
  return given;
}

void read_image_section(Reader& r, const json& root, Scene& scene) {
  const json* ji = r.find(root, "image");
  if (!ji) return;
  const json& im = r.object(*ji, "image");
  r.check_keys(im, "image", "image", {"width", "height", "background"});
  scene.image.width = r.integer(im, "image", "width", scene.image.width, 1, Image::kMaxSide);
  scene.image.height = r.integer(im, "image", "height", scene.image.height, 1, Image::kMaxSide);
  scene.image.background = r.color(im, "image", "background", scene.image.background);
}

// A light's "spectrum": SPEC (as `softgfx spectrum` reads it), its luminance that of D65 times the
// luminance of the light's colour (Y of its linear sRGB, 1 for white); `color` becomes the
// spectrum's linear sRGB for RGB renders (scene_spectra.h).
RadianceSpectrum read_light_spectrum(Reader& r, const json& js, const std::string& path, Light& light) {
  const std::string text = r.string(js, path);
  try {
    return scaled_radiance_spectrum(parse_spectrum_spec(text, "spectrum"), light.color);
  } catch (const Error& e) {
    r.error(path, e.what());
  }
}

void read_lights(Reader& r, const json& root, Scene& scene, SceneSpectra& spectra) {
  const json* jl = r.find(root, "lights");
  if (!jl) return;
  if (!jl->is_array()) r.error("lights", "must be an array");
  static const KeyList all = {"type", "color", "position", "direction", "attenuation", "exponent", "cutoff",
                              "corner", "edge1", "edge2", "samples", "spectrum"};
  for (std::size_t i = 0; i < jl->size(); ++i) {
    const std::string path = at_index("lights", i);
    const json& jo = r.object((*jl)[i], path);
    Light light;
    const json* jt = r.find(jo, "type");
    if (!jt) r.error(join(path, "type"), "is required (point, directional, spot or area)");
    light.type = r.choice(jo, path, "type", LightType::Point,
                          {{"point", LightType::Point}, {"directional", LightType::Directional},
                           {"spot", LightType::Spot}, {"area", LightType::Area}});
    light.color = r.color(jo, path, "color", light.color);
    switch (light.type) {
      case LightType::Point:
        r.check_keys(jo, path, "lights", {"type", "color", "position", "attenuation", "spectrum"}, all, "point light");
        break;
      case LightType::Directional:
        r.check_keys(jo, path, "lights", {"type", "color", "direction", "spectrum"}, all, "directional light");
        light.direction = r.direction(jo, path, "direction", light.direction);
        break;
      case LightType::Spot:
        r.check_keys(jo, path, "lights",
                     {"type", "color", "position", "direction", "attenuation", "exponent", "cutoff", "spectrum"}, all,
                     "spot light");
        light.direction = r.direction(jo, path, "direction", light.direction);
        light.exponent = r.number(jo, path, "exponent", light.exponent, Range::NonNegative);
        light.cutoff_deg = r.number(jo, path, "cutoff", light.cutoff_deg, Range::NonNegative);
        if (light.cutoff_deg > 180) r.error(join(path, "cutoff"), "must be an angle from 0 to 180 degrees");
        break;
      case LightType::Area:
        r.check_keys(jo, path, "lights", {"type", "color", "corner", "edge1", "edge2", "attenuation", "samples", "spectrum"},
                     all, "area light");
        light.corner = r.vec3(jo, path, "corner", light.corner);
        light.edge1 = r.vec3(jo, path, "edge1", light.edge1);
        light.edge2 = r.vec3(jo, path, "edge2", light.edge2);
        if (length_squared(cross(light.edge1, light.edge2)) == 0)
          r.error(path, "edge1 and edge2 must span a rectangle (they are parallel or zero)");
        light.samples = r.integer(jo, path, "samples", light.samples, 1, 64);
        break;
    }
    if (light.type == LightType::Point || light.type == LightType::Spot)
      light.position = r.vec3(jo, path, "position", light.position);
    if (light.type != LightType::Directional)
      if (const json* ja = r.find(jo, "attenuation")) light.attenuation = r.vec3(*ja, join(path, "attenuation"), Range::NonNegative);
    if (const json* js = r.find(jo, "spectrum")) {
      spectra.lights.resize(scene.lights.size() + 1);
      spectra.lights.back() = read_light_spectrum(r, *js, join(path, "spectrum"), light);
    }
    scene.lights.push_back(light);
  }
}

// Ward's "alpha": [αx, αy] (positive slopes), Ashikhmin–Shirley's "exponents": [nu, nv]
// (non-negative), the "tangent" direction they share.
void read_anisotropy(Reader& r, const json& jo, const std::string& path, Material& m) {
  auto pair = [&](const char* key, Range range, double& a, double& b) {
    const json* j = r.find(jo, key);
    if (!j) return;
    const std::string p = join(path, key);
    if (!j->is_array() || j->size() != 2) r.error(p, "must be an array of 2 numbers");
    a = r.number((*j)[0], at_index(p, 0), range);
    b = r.number((*j)[1], at_index(p, 1), range);
  };
  pair("alpha", Range::Positive, m.alpha_x, m.alpha_y);
  pair("exponents", Range::NonNegative, m.nu, m.nv);
  if (r.find(jo, "tangent")) m.tangent = r.direction(jo, path, "tangent", m.tangent);
}

// "ior": a number, or {"cauchy": [A, B]} (n(λ) = A + B/λ², λ in µm; A > 0, B ≥ 0): dispersive in
// spectral ray tracing, n_d (587.56 nm) otherwise.
void read_ior(Reader& r, const json& jo, const std::string& path, Material& m, MaterialSpectra& ms) {
  const json* j = r.find(jo, "ior");
  if (!j) return;
  const std::string p = join(path, "ior");
  if (!j->is_object()) {
    m.ior = r.number(*j, p, Range::Positive);
    return;
  }
  r.check_keys(*j, p, "ior", {"cauchy"});
  const json* jc = r.find(*j, "cauchy");
  const std::string pc = join(p, "cauchy");
  if (!jc || !jc->is_array() || jc->size() != 2)
    r.error(pc, "must be an array of 2 numbers [A, B] (n = A + B/λ², λ in µm)");
  ms.cauchy = true;
  ms.cauchy_a = r.number((*jc)[0], at_index(pc, 0), Range::Positive);
  ms.cauchy_b = r.number((*jc)[1], at_index(pc, 1), Range::NonNegative);
  m.ior = cauchy_ior_d(ms.cauchy_a, ms.cauchy_b);
}

// "reflectance": [[λ, ρ], ...] (λ in nm strictly increasing, 0 ≤ ρ ≤ 1), piecewise linear, its end
// values held beyond the first and last points; `color` becomes its linear sRGB under D65.
void read_reflectance(Reader& r, const json& j, const std::string& path, Material& m, MaterialSpectra& ms) {
  constexpr std::size_t kMaxPoints = 10000;
  if (!j.is_array() || j.empty()) r.error(path, "must be an array of [wavelength nm, reflectance] pairs");
  if (j.size() > kMaxPoints) r.error(path, "has more than " + std::to_string(kMaxPoints) + " points");
  std::vector<SpectralPoint> points;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string pi = at_index(path, i);
    if (!j[i].is_array() || j[i].size() != 2) r.error(pi, "must be a pair [wavelength nm, reflectance]");
    const double nm = r.number(j[i][0], at_index(pi, 0), Range::Positive);
    const double rho = r.number(j[i][1], at_index(pi, 1), Range::Unit);
    if (!points.empty() && nm <= points.back().nm) r.error(at_index(pi, 0), "wavelengths must increase strictly");
    points.push_back({nm, rho});
  }
  // (The observer's tables run from 360 to 830 nm: points at 300 and 900 nm hold the end values.)
  if (points.front().nm > 300) points.insert(points.begin(), {300, points.front().value});
  if (points.back().nm < 900) points.push_back({900, points.back().value});
  auto s = std::make_shared<const Spectrum>(Spectrum::table(std::move(points)));
  m.color = reflectance_to_rgb([&](double nm) { return s->at(nm); });
  ms.reflectance = std::move(s);
}

void read_materials(Reader& r, const json& root, Scene& scene, SceneSpectra& spectra) {
  const json* jm = r.find(root, "materials");
  if (!jm) return;
  if (!jm->is_object()) r.error("materials", "must be an object mapping names to materials");
  std::map<std::string, int> texture_of;  // resolved path → index into scene.textures
  for (const auto& [name, value] : jm->items()) {
    const std::string path = "materials." + path_key(name);
    const json& jo = r.object(value, path);
    r.check_keys(jo, path, "materials",
                 {"color", "ka", "kd", "ks", "shininess", "model", "roughness", "reflect", "transmit", "ior",
                  "emission", "texture", "wrap", "alpha", "exponents", "tangent", "reflectance"});
    Material m;
    m.name = name;
    m.color = r.color(jo, path, "color", m.color);
    m.ka = r.number(jo, path, "ka", m.ka, Range::NonNegative);
    m.kd = r.number(jo, path, "kd", m.kd, Range::NonNegative);
    m.ks = r.number(jo, path, "ks", m.ks, Range::NonNegative);
    m.shininess = r.number(jo, path, "shininess", m.shininess, Range::NonNegative);
    m.model = r.choice(jo, path, "model", m.model,
                       {{"phong", ReflectionModel::Phong}, {"blinn", ReflectionModel::Blinn},
                        {"cook-torrance", ReflectionModel::CookTorrance}, {"ward", ReflectionModel::Ward},
                        {"ashikhmin-shirley", ReflectionModel::AshikhminShirley}});
    m.roughness = r.number(jo, path, "roughness", m.roughness, Range::Positive);
    read_anisotropy(r, jo, path, m);
    m.reflect = r.number(jo, path, "reflect", m.reflect, Range::Unit);
    m.transmit = r.number(jo, path, "transmit", m.transmit, Range::Unit);
    MaterialSpectra ms;
    read_ior(r, jo, path, m, ms);
    if (const json* jr = r.find(jo, "reflectance")) read_reflectance(r, *jr, join(path, "reflectance"), m, ms);
    if (ms.cauchy || ms.reflectance) spectra.materials[name] = ms;
    m.emission = r.color(jo, path, "emission", m.emission);
    m.wrap = r.choice(jo, path, "wrap", m.wrap, {{"repeat", TextureWrap::Repeat}, {"clamp", TextureWrap::Clamp}});
    if (const json* jt = r.find(jo, "texture")) {
      const std::string tpath = join(path, "texture");
      const std::string file = r.resolve(r.string(*jt, tpath));
      auto [it, inserted] = texture_of.try_emplace(file, static_cast<int>(scene.textures.size()));
      if (inserted) {
        try {
          scene.textures.push_back({file, read_image(file)});
        } catch (const Error& e) {
          if (e.kind() == ErrorKind::Io) r.error_io(tpath, e.what());
          r.error(tpath, e.what());
        }
      }
      m.texture = it->second;
    }
    scene.materials.push_back(std::move(m));
  }
}

Mat4 read_transform(Reader& r, const json& jo, std::string_view path) {
  const json* jt = r.find(jo, "transform");
  if (!jt) return Mat4::identity();
  const std::string p = join(path, "transform");
  const std::string text = r.string(*jt, p);
  Mat4 m;
  try {
    m = parse_transform_3d(text);
  } catch (const Error& e) {
    r.error(p, e.what());
  }
  if (m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
    r.error(p, "must be affine (no projection terms)");
  const double det = determinant(m);
  if (!std::isfinite(det) || std::abs(det) < 1e-300) r.error(p, "must be invertible (it flattens the object)");
  return m;
}

BezierPatch read_patch(Reader& r, const json& jo, std::string_view path) {
  const json* js = r.find(jo, "size");
  const std::string spath = join(path, "size");
  if (!js) r.error(spath, "is required: [degree in u, degree in v]");
  if (!js->is_array() || js->size() != 2) r.error(spath, "must be [degree in u, degree in v]");
  const int m = r.integer((*js)[0], at_index(spath, 0), 1, kMaxPatchDegree);
  const int n = r.integer((*js)[1], at_index(spath, 1), 1, kMaxPatchDegree);
  const json* jp = r.find(jo, "points");
  const std::size_t need = static_cast<std::size_t>((m + 1) * (n + 1));
  const std::string ppath = join(path, "points");
  if (!jp) r.error(ppath, "is required");
  if (!jp->is_array() || jp->size() != need)
    r.error(ppath, "must be an array of " + std::to_string(need) + " points [x, y, z] for size [" +
                       std::to_string(m) + ", " + std::to_string(n) + "]");
  std::vector<Vec3> points;
  for (std::size_t k = 0; k < need; ++k) points.push_back(r.vec3((*jp)[k], at_index(ppath, k)));
  return BezierPatch(m, n, std::move(points));
}

// A glTF mesh object's file, read whole (its warnings and errors named by the object's path); its
// cameras and lights belong to the file as a scene of its own, not to a scene that includes it.
std::shared_ptr<const GltfScene> load_gltf_object(Reader& r, const std::string& file, const std::string& path) {
  std::shared_ptr<const GltfScene> g;
  try {
    g = std::make_shared<const GltfScene>(read_gltf(r.resolve(file)));
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Io) r.error_io(path, e.what());
    r.error(path, e.what());
  }
  for (const std::string& n : g->warnings) r.warn(path + ": " + n);
  if (g->camera || !g->lights.empty())
    r.warn(path + ": the file's cameras and lights are not used in a scene (the scene file gives them)");
  return g;
}

class MeshCache {
 public:
  std::shared_ptr<const Mesh> load(Reader& r, const std::string& file, const std::string& path) {
    const std::string resolved = r.resolve(file);
    if (auto it = meshes_.find(resolved); it != meshes_.end()) return it->second;
    std::vector<std::string> notes;
    std::shared_ptr<const Mesh> mesh;
    try {
      mesh = std::make_shared<const Mesh>(load_mesh(resolved, &notes));
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::Io) r.error_io(path, e.what());
      r.error(path, e.what());
    }
    for (std::string& n : notes) r.warn(path + ": " + n);
    meshes_.emplace(resolved, mesh);
    return mesh;
  }

 private:
  std::map<std::string, std::shared_ptr<const Mesh>> meshes_;
};

enum class Kind { Mesh, Sphere, Quad, Box, Teapot, Bezier };

// The files whose share the streaming reader reads (geometry/mesh_share.h): OBJ and PLY.
bool is_share_format(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".obj" || ext == ".ply";
}

// A mesh object's file only counted (load_scene_for_shares): its summary under the object's
// transform, or, where the streaming reader would read it whole or it has MTL materials, nullopt.
std::optional<MeshFileShare> count_mesh_share(Reader& r, const std::string& file, const Mat4& transform,
                                              const std::string& path) {
  const std::string resolved = r.resolve(file);
  MeshFileSummary summary;
  try {
    summary = summarize_mesh_file(resolved, transform);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Io) r.error_io(path, e.what());
    r.error(path, e.what());
  }
  if (!summary.streamed || summary.materials) return std::nullopt;
  MeshFileShare share;
  share.path = resolved;
  share.object_triangles = summary.drawn_triangles;
  share.world_bounds = summary.world_bounds;
  return share;
}

void read_objects(Reader& r, const json& root, Scene& scene, bool mesh_shares) {
  const json* jo_all = r.find(root, "objects");
  if (!jo_all) return;
  if (!jo_all->is_array()) r.error("objects", "must be an array");
  static const KeyList all = {"type",   "material", "transform", "tessellation", "file",   "crease_angle",
                              "center", "radius",   "corner",    "edge1",        "edge2",  "min",
                              "max",    "size",     "points",    "patches"};
  auto keys = [&](const json& jo, const std::string& path, const char* kind, const KeyList& own) {
    KeyList known = {"type", "material", "transform", "tessellation"};
    known.insert(known.end(), own.begin(), own.end());
    r.check_keys(jo, path, "objects", known, all, kind);
  };
  MeshCache cache;
  std::optional<std::uint32_t> default_material;
  for (std::size_t i = 0; i < jo_all->size(); ++i) {
    const std::string path = at_index("objects", i);
    const json& jo = r.object((*jo_all)[i], path);
    if (!r.find(jo, "type")) r.error(join(path, "type"), "is required (mesh, sphere, quad, box, teapot or bezier)");
    const Kind kind = r.choice(jo, path, "type", Kind::Mesh,
                               {{"mesh", Kind::Mesh}, {"sphere", Kind::Sphere}, {"quad", Kind::Quad},
                                {"box", Kind::Box}, {"teapot", Kind::Teapot}, {"bezier", Kind::Bezier}});
    SceneObject obj;
    obj.name = path;
    std::shared_ptr<const GltfScene> gltf;  // a glTF mesh object's file
    bool counted_only = false;               // a mesh file whose share is read later
    switch (kind) {
      case Kind::Mesh: {
        keys(jo, path, "mesh", {"file", "crease_angle"});
        const json* jf = r.find(jo, "file");
        if (!jf) r.error(join(path, "file"), "is required (an OBJ, PLY, STL, OFF or glTF file)");
        MeshShape s;
        s.file = r.string(*jf, join(path, "file"));
        s.crease_angle_deg = r.number(jo, path, "crease_angle", s.crease_angle_deg, Range::NonNegative);
        if (s.crease_angle_deg > 180) r.error(join(path, "crease_angle"), "must be an angle from 0 to 180 degrees");
        if (is_gltf_file(s.file)) {
          // A glTF file: its default scene's triangles, flat where it gives no normals (the
          // specification's rule) unless crease_angle says otherwise; its materials below.
          if (!r.find(jo, "crease_angle")) s.crease_angle_deg = 0;
          gltf = load_gltf_object(r, s.file, join(path, "file"));
          s.mesh = std::make_shared<const Mesh>(gltf->mesh);
        } else if (mesh_shares && r.find(jo, "material") && is_share_format(s.file)) {
          counted_only = true;  // (counted below, once the transform is known)
          s.mesh = std::make_shared<const Mesh>();
        } else {
          s.mesh = cache.load(r, s.file, join(path, "file"));
        }
        obj.shape = std::move(s);
        break;
      }
      case Kind::Sphere: {
        keys(jo, path, "sphere", {"center", "radius"});
        SphereShape s;
        s.center = r.vec3(jo, path, "center", s.center);
        s.radius = r.number(jo, path, "radius", s.radius, Range::Positive);
        obj.shape = s;
        break;
      }
      case Kind::Quad: {
        keys(jo, path, "quad", {"corner", "edge1", "edge2"});
        QuadShape s;
        s.corner = r.vec3(jo, path, "corner", s.corner);
        s.edge1 = r.vec3(jo, path, "edge1", s.edge1);
        s.edge2 = r.vec3(jo, path, "edge2", s.edge2);
        if (length_squared(cross(s.edge1, s.edge2)) == 0)
          r.error(path, "edge1 and edge2 must span a parallelogram (they are parallel or zero)");
        obj.shape = s;
        break;
      }
      case Kind::Box: {
        keys(jo, path, "box", {"min", "max"});
        BoxShape s;
        s.min = r.vec3(jo, path, "min", s.min);
        s.max = r.vec3(jo, path, "max", s.max);
        if (!(s.max.x > s.min.x && s.max.y > s.min.y && s.max.z > s.min.z))
          r.error(join(path, "max"), "must exceed min in every coordinate");
        obj.shape = s;
        break;
      }
      case Kind::Teapot:
        keys(jo, path, "teapot", {});
        obj.shape = TeapotShape{};
        break;
      case Kind::Bezier: {
        keys(jo, path, "bezier", {"size", "points", "patches"});
        BezierShape s;
        if (const json* jp = r.find(jo, "patches")) {
          const std::string ppath = join(path, "patches");
          if (r.find(jo, "points") || r.find(jo, "size"))
            r.error(path, "give either size and points (one patch) or patches, not both");
          if (!jp->is_array() || jp->empty()) r.error(ppath, "must be a non-empty array of patches");
          for (std::size_t k = 0; k < jp->size(); ++k) {
            const std::string kpath = at_index(ppath, k);
            const json& jk = r.object((*jp)[k], kpath);
            r.check_keys(jk, kpath, "patches", {"size", "points"});
            s.patches.push_back(read_patch(r, jk, kpath));
          }
        } else {
          s.patches.push_back(read_patch(r, jo, path));
        }
        obj.shape = std::move(s);
        break;
      }
    }
    const bool sphere = kind == Kind::Sphere;
    obj.tessellation = r.integer(jo, path, "tessellation", 0, sphere ? 3 : 1, sphere ? 1024 : 128);
    obj.transform = read_transform(r, jo, path);
    if (counted_only) {
      MeshShape& s = std::get<MeshShape>(obj.shape);
      s.share = count_mesh_share(r, s.file, obj.transform, join(path, "file"));
      if (!s.share) s.mesh = cache.load(r, s.file, join(path, "file"));
    }
    if (const json* jm = r.find(jo, "material")) {
      const std::string mname = r.string(*jm, join(path, "material"));
      const std::optional<std::uint32_t> mi = scene.find_material(mname);
      if (!mi) {
        std::string known;
        for (const Material& m : scene.materials) known += (known.empty() ? "" : ", ") + m.name;
        r.error(join(path, "material"),
                "unknown material '" + mname + "'" + (known.empty() ? " (the scene defines none)" : " (defined: " + known + ")"));
      }
      obj.material = *mi;
    } else {
      // No material: the one called "default", or a material with every default value.
      if (!default_material) {
        default_material = scene.find_material("default");
        if (!default_material) {
          Material m;
          m.name = "default";
          default_material = scene.add_material(m);
        }
      }
      obj.material = *default_material;
      // A mesh without a scene material takes the materials of its MTL library (usemtl), map_Kd
      // textures included: one object per material, the faces without one keeping the default.
      if (kind == Kind::Mesh) {
        const std::string file = r.resolve(std::get<MeshShape>(obj.shape).file);
        std::vector<SceneObject> parts;
        try {
          if (gltf) {
            std::vector<std::string> notes;
            add_gltf_materials(scene, std::get<MeshShape>(obj.shape).file, *gltf, notes);
            for (const std::string& n : notes) r.warn(join(path, "file") + ": " + n);
          }
          parts = split_by_mesh_materials(scene, obj, std::filesystem::path(file).parent_path().string());
        } catch (const Error& e) {
          if (e.kind() == ErrorKind::Io) r.error_io(join(path, "file"), e.what());
          r.error(join(path, "file"), e.what());
        }
        for (SceneObject& p : parts) scene.objects.push_back(std::move(p));
        continue;
      }
    }
    scene.objects.push_back(std::move(obj));
  }
}

void check_camera_frame(Reader& r, const Scene& scene) {
  const SceneCamera& c = scene.camera;
  if (length_squared(c.target - c.eye) == 0) r.error("camera.target", "must differ from camera.eye");
  const Vec3 dir = normalize(c.target - c.eye);
  if (length_squared(cross(dir, normalize(c.up))) < 1e-20)
    r.error("camera.up", "must not be parallel to the view direction (target − eye)");
}

// "line L, column C" of a byte offset, for JSON syntax errors.
std::string line_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: " prefix,
// and without the "; last read: '...'" that quotes the text: a scene path naming some other file
// must not have that file's text echoed (the line and column say where).
std::string json_message(const std::string& what) {
  std::string s = what;
  if (auto p = s.find("] "); p != std::string::npos && s.rfind("[json.exception", 0) == 0) s = s.substr(p + 2);
  if (auto p = s.find(": "); p != std::string::npos && s.rfind("parse error", 0) == 0) s = s.substr(p + 2);
  if (auto p = s.find("; last read: '"); p != std::string::npos) {
    const auto expected = s.find("'; expected ", p);
    s.erase(p, expected == std::string::npos ? std::string::npos : expected + 1 - p);
  }
  return s;
}

}  // namespace

namespace {

// A scene that shows objects with no light on them renders black: say so (a light or an ambient
// term forgotten, or misspelt and warned about above).
void warn_if_unlit(const Scene& scene, const std::string& name, std::string& warning) {
  if (scene.objects.empty() || !scene.lights.empty()) return;
  if (scene.ambient.r > 0 || scene.ambient.g > 0 || scene.ambient.b > 0) return;
  for (const SceneObject& o : scene.objects) {
    const Color& e = scene.materials[o.material].emission;
    if (e.r > 0 || e.g > 0 || e.b > 0) return;  // radiosity lights the scene from its emitters
  }
  warning = name + ": the scene has no lights, no ambient light and nothing emitting: shaded renders will be "
                   "black (add \"lights\" or \"ambient\")";
}

// Fills `out` as it reads, so the warnings found before an error are there when it is thrown.
void parse_scene_into(SceneLoad& out, SceneSpectra& spectra, std::string_view text, const std::string& name,
                      const std::string& base_dir, bool mesh_shares = false) {
  json root;
  try {
    root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    fail(name + ":" + line_column(text, e.byte > 0 ? e.byte - 1 : 0) + ": malformed JSON: " + json_message(e.what()));
  } catch (const json::exception& e) {
    fail(name + ": malformed JSON: " + json_message(e.what()));
  }
  Reader r(name, base_dir, out.warnings);
  if (!root.is_object()) fail(name + ": a scene must be a JSON object ({...})");
  r.check_keys(root, "", "", {"camera", "image", "ambient", "lights", "materials", "objects"});
  Scene& scene = out.scene;
  scene.name = name;
  const CameraGiven given = read_camera(r, root, scene);
  read_image_section(r, root, scene);
  scene.ambient = r.color(root, "", "ambient", scene.ambient);
  read_lights(r, root, scene, spectra);
  read_materials(r, root, scene, spectra);
  read_objects(r, root, scene, mesh_shares);
  fit_eye_and_target(scene, !given.eye, !given.target);
  check_camera_frame(r, scene);
  try {
    fit_camera(scene);
  } catch (const Error& e) {
    fail(name + ": " + e.what());
  }
  warn_if_unlit(scene, name, out.unlit_warning);
}

}  // namespace

SceneWithSpectra parse_scene_with_spectra(std::string_view text, const std::string& name, const std::string& base_dir,
                                          std::vector<std::string>* warnings_on_error) {
  SceneWithSpectra out;
  try {
    parse_scene_into(out.load, out.load.scene.spectra, text, name, base_dir);
  } catch (const Error&) {
    if (warnings_on_error)
      warnings_on_error->insert(warnings_on_error->end(), out.load.warnings.begin(), out.load.warnings.end());
    throw;
  }
  out.spectra = out.load.scene.spectra;
  return out;
}

SceneLoad parse_scene(std::string_view text, const std::string& name, const std::string& base_dir,
                      std::vector<std::string>* warnings_on_error) {
  return parse_scene_with_spectra(text, name, base_dir, warnings_on_error).load;
}

SceneWithSpectra load_scene_with_spectra(const std::string& path, std::vector<std::string>* warnings_on_error) {
  // A bare mesh is a scene of its own: fitted camera, default light (scene/mesh_scene.h).
  if (is_mesh_file(path)) return {scene_from_mesh_file(path), {}};
  if (is_gltf_file(path)) return {scene_from_gltf_file(path), {}};
  // Regular files only (a directory, FIFO or device is an Io Error naming the path), at most
  // kMaxSceneFileBytes.
  const std::string text = read_input_file(path, kMaxSceneFileBytes, "a scene file");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene_with_spectra(text, path, dir, warnings_on_error);
}

SceneLoad load_scene(const std::string& path, std::vector<std::string>* warnings_on_error) {
  return load_scene_with_spectra(path, warnings_on_error).load;
}

}  // namespace softgfx

namespace softgfx {

SceneLoad load_scene_for_shares(const std::string& path, std::vector<std::string>* warnings_on_error) {
  if (is_mesh_file(path) || is_gltf_file(path)) return load_scene(path, warnings_on_error);
  const std::string text = read_input_file(path, kMaxSceneFileBytes, "a scene file");
  SceneLoad out;
  try {
    parse_scene_into(out, out.scene.spectra, text, path, std::filesystem::path(path).parent_path().string(), true);
  } catch (const Error&) {
    if (warnings_on_error) warnings_on_error->insert(warnings_on_error->end(), out.warnings.begin(), out.warnings.end());
    throw;
  }
  return out;
}

}  // namespace softgfx
