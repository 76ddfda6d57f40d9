// glTF scenes: materials mapped onto cook-torrance, embedded textures decoded through a scratch
// file (the image readers take paths), cameras and punctual lights converted to the scene's.
#include <softgfx/scene/gltf_scene.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include <unistd.h>

#include <softgfx/geometry/mesh_io.h>
#include <softgfx/image/image_io.h>
#include <softgfx/math/angle.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/scene/mesh_scene.h>
#include <softgfx/util/error.h>

namespace softgfx {

namespace {

// A file in $TMPDIR holding bytes for a reader that takes a path; removed when destroyed.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& bytes) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/softgfx-texture-XXXXXX";
    fd_ = mkstemp(path_.data());
    if (fd_ < 0) fail_io("cannot create a scratch file for an embedded texture in " + path_);
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) fail_io("cannot write a scratch file for an embedded texture");
      done += static_cast<std::size_t>(n);
    }
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() {
    if (fd_ >= 0) ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

bool readable_image_bytes(const std::string& b) {
  return (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) ||
         (b.size() >= 2 && b[0] == 'P' && std::string_view("6352Ff").find(b[1]) != std::string_view::npos);
}

// The image, or nothing (with a warning) for a format the project does not read.
std::optional<Image> load_texture(const GltfImage& img, std::vector<std::string>& warnings) {
  if (!img.path.empty()) {
    const std::string ext = std::filesystem::path(img.path).extension().string();
    if (ext == ".jpg" || ext == ".jpeg" || ext == ".JPG" || ext == ".JPEG") {
      warnings.push_back(img.key + ": JPEG textures are not read (the base colour factor alone is used)");
      return std::nullopt;
    }
    return read_image(img.path);
  }
  if (!readable_image_bytes(img.bytes)) {
    warnings.push_back(img.key + ": embedded " + (img.mime_type.empty() ? std::string("image") : img.mime_type.substr(0, 32)) +
                       " textures are not read (only PNG; the base colour factor alone is used)");
    return std::nullopt;
  }
  const ScratchFile file(img.bytes);
  try {
    return read_image(file.path());
  } catch (const Error& e) {
    // The message names the scratch file; name the image instead.
    std::string what = e.what();
    if (const auto at = what.find(file.path()); at != std::string::npos) what.replace(at, file.path().size(), img.key);
    throw Error(what, e.kind());
  }
}

Light default_key_light(const SceneCamera& c) {
  const Vec3 view = normalize(c.target - c.eye);
  const Vec3 right = normalize(cross(view, c.up));
  const Vec3 upv = cross(right, view);
  Light key;
  key.type = LightType::Directional;
  key.direction = normalize(view + right * 0.5 - upv * 0.7);
  key.color = {0.9, 0.9, 0.9};
  return key;
}

Light scene_light(const GltfLight& g) {
  Light l;
  l.color = {g.color.x * g.intensity, g.color.y * g.intensity, g.color.z * g.intensity};
  l.position = g.position;
  l.direction = g.direction;
  l.attenuation = {0, 0, 1};  // the inverse-square law: f_at = min(1, 1/d²)
  switch (g.type) {
    case GltfLight::Type::Directional: l.type = LightType::Directional; break;
    case GltfLight::Type::Point: l.type = LightType::Point; break;
    case GltfLight::Type::Spot: {
      l.type = LightType::Spot;
      l.cutoff_deg = degrees(g.outer_cone);
      // Warn's (cos θ)^e is 1/2 midway between the cone angles: e = ln ½ / ln cos θ_mid.
      const double mid = 0.5 * (g.inner_cone + g.outer_cone);
      const double c = portable_cos(mid);  // (portable: the same exponent in the playground)
      l.exponent = mid > 1e-6 && c > 0 ? std::clamp(std::log(0.5) / std::log(c), 0.0, 1000.0) : 1.0;
      break;
    }
  }
  return l;
}

}  // namespace

Material gltf_material(const GltfMaterial& g) {
  Material m;
  m.name = g.name;
  m.model = ReflectionModel::CookTorrance;
  m.color = {g.base_color.x, g.base_color.y, g.base_color.z};
  m.ka = 1;
  m.kd = 1 - g.metallic;
  m.ks = 1;
  m.roughness = std::max(0.02, g.roughness * g.roughness);
  // Luminance with the Rec. 709 weights; a metal reflects about its own colour at normal incidence.
  const double lum = 0.2126 * g.base_color.x + 0.7152 * g.base_color.y + 0.0722 * g.base_color.z;
  const double f0 = std::clamp(0.04 + (lum - 0.04) * g.metallic, 0.0, 0.98);
  m.ior = (1 + std::sqrt(f0)) / (1 - std::sqrt(f0));
  m.transmit = g.blend ? std::clamp(1 - g.alpha, 0.0, 1.0) : 0.0;
  m.emission = {g.emissive.x, g.emissive.y, g.emissive.z};
  m.wrap = g.clamp ? TextureWrap::Clamp : TextureWrap::Repeat;
  return m;
}

void add_gltf_materials(Scene& scene, const std::string& file, const GltfScene& gltf, std::vector<std::string>& warnings) {
  std::unordered_map<int, int> texture_of;  // GltfScene::images → Scene::textures
  for (const GltfMaterial& g : gltf.materials) {
    Material m = gltf_material(g);
    m.name = file + ":" + g.name;
    if (g.base_color_image >= 0) {
      auto it = texture_of.find(g.base_color_image);
      if (it == texture_of.end()) {
        const GltfImage& img = gltf.images[static_cast<std::size_t>(g.base_color_image)];
        int index = -1;
        if (std::optional<Image> image = load_texture(img, warnings)) {
          index = static_cast<int>(scene.textures.size());
          scene.textures.push_back({img.path.empty() ? img.key : img.path, std::move(*image)});
        }
        it = texture_of.emplace(g.base_color_image, index).first;
      }
      m.texture = it->second;
    }
    scene.add_material(std::move(m));
  }
}

SceneLoad scene_from_gltf_file(const std::string& path) {
  SceneLoad out;
  Scene& scene = out.scene;
  scene.name = path;
  const GltfScene g = read_gltf(path);
  std::vector<std::string> notes = g.warnings;

  Material grey;
  grey.name = "default";
  grey.color = {0.8, 0.8, 0.8};
  grey.ks = 0.2;
  SceneObject obj;
  MeshShape shape;
  shape.file = path;
  shape.mesh = std::make_shared<const Mesh>(g.mesh);
  shape.crease_angle_deg = 0;  // flat where the file gives no normals, as glTF specifies
  obj.shape = shape;
  obj.material = scene.add_material(grey);
  obj.name = std::filesystem::path(path).filename().string();
  add_gltf_materials(scene, path, g, notes);
  for (SceneObject& part : split_by_mesh_materials(scene, obj, parent_directory(path)))
    scene.objects.push_back(std::move(part));
  scene.ambient = {0.15, 0.15, 0.15};

  if (g.camera) {
    const GltfCamera& c = *g.camera;
    SceneCamera& sc = scene.camera;
    sc.eye = c.eye;
    sc.target = c.eye + c.forward;
    sc.up = c.up;
    if (c.orthographic) {
      sc.projection = SceneProjection::Orthographic;
      sc.height = 2 * c.ymag;
    } else {
      sc.fov_y_deg = c.yfov_deg;
      if (c.aspect > 0)
        scene.image.width = std::clamp(static_cast<int>(std::lround(scene.image.height * c.aspect)), 1, Image::kMaxSide);
    }
    if (c.zfar > 0 && c.znear > 0) {
      sc.near = c.znear;
      sc.far = c.zfar;
    }
  } else {
    scene.camera = camera_framing_bounds(world_bounds(scene), scene.camera.fov_y_deg,
                                         double(scene.image.width) / double(scene.image.height));
  }
  bool ranged = false;
  for (const GltfLight& l : g.lights) {
    scene.lights.push_back(scene_light(l));
    ranged = ranged || l.range > 0;
  }
  if (ranged) notes.push_back("light range is not read (lights fall off as 1/d² without a cut-off)");
  if (g.lights.empty()) {
    notes.push_back("no KHR_lights_punctual lights: a default light is used");
    scene.lights.push_back(default_key_light(scene.camera));
  }
  for (const std::string& n : notes) out.warnings.push_back(path + ": " + n);
  fit_camera(scene);
  return out;
}

}  // namespace softgfx
