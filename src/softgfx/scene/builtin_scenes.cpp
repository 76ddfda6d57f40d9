// The built-in scenes (see builtin_scenes.h).  The Cornell box uses the published corner
// coordinates unchanged (its walls are not exact parallelograms, so they are polygon meshes);
// each polygon is listed counterclockwise seen from inside the box, so the normals face inward.
#include <softgfx/scene/builtin_scenes.h>

#include <cmath>
#include <map>
#include <memory>

#include <softgfx/color/cornell_spectra.h>
#include <softgfx/color/rgb_spectrum.h>
#include <softgfx/math/angle.h>
#include <softgfx/math/portable_inverse_trig.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/scene/scene_spectra.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// A mesh from polygons given by their corners; equal corners share a vertex, so blocks are closed.
std::shared_ptr<const Mesh> polygon_mesh(const std::vector<std::vector<Vec3>>& polygons) {
  auto mesh = std::make_shared<Mesh>();
  std::map<std::array<double, 3>, std::uint32_t> index_of;
  for (const auto& poly : polygons) {
    std::vector<std::uint32_t> face;
    for (Vec3 p : poly) {
      auto [it, inserted] = index_of.try_emplace({p.x, p.y, p.z}, 0);
      if (inserted) it->second = mesh->add_vertex(p);
      face.push_back(it->second);
    }
    mesh->add_face(face);
  }
  return mesh;
}

SceneObject mesh_object(std::string name, std::shared_ptr<const Mesh> mesh, std::uint32_t material,
                        double crease_angle_deg = 180) {
  SceneObject o;
  o.name = std::move(name);
  o.shape = MeshShape{"", std::move(mesh), crease_angle_deg};
  o.material = material;
  return o;
}

SceneObject shape_object(std::string name, Shape shape, std::uint32_t material, Mat4 transform = Mat4::identity()) {
  SceneObject o;
  o.name = std::move(name);
  o.shape = std::move(shape);
  o.material = material;
  o.transform = transform;
  return o;
}

Material diffuse(std::string name, Color color) {
  Material m;
  m.name = std::move(name);
  m.color = color;
  return m;
}

Material shiny(std::string name, Color color, double ks, double shininess) {
  Material m = diffuse(std::move(name), color);
  m.ks = ks;
  m.shininess = shininess;
  return m;
}

// A scene with its camera and image set: the common start of the built-in scenes.
Scene staged(std::string name, Vec3 eye, Vec3 target, double fov_y_deg, SceneImage image) {
  Scene s;
  s.name = std::move(name);
  s.camera.eye = eye;
  s.camera.target = target;
  s.camera.fov_y_deg = fov_y_deg;
  s.image = image;
  return s;
}

// The photographer's two lights: a point key light and a directional fill.
void add_key_and_fill(Scene& s, Vec3 key_position, Color key_color, Vec3 fill_direction, Color fill_color) {
  Light key;
  key.position = key_position;
  key.color = key_color;
  Light fill;
  fill.type = LightType::Directional;
  fill.direction = fill_direction;
  fill.color = fill_color;
  s.lights.push_back(key);
  s.lights.push_back(fill);
}

// A block of the Cornell box: its top face (counterclockwise seen from above) and the four sides
// from the published table, closed underneath by the top's footprint on the floor.
std::shared_ptr<const Mesh> cornell_block(const std::vector<Vec3>& top, const std::vector<std::vector<Vec3>>& sides) {
  std::vector<std::vector<Vec3>> faces{top};
  faces.insert(faces.end(), sides.begin(), sides.end());
  std::vector<Vec3> bottom;
  for (auto it = top.rbegin(); it != top.rend(); ++it) bottom.push_back({it->x, 0.0, it->z});
  faces.push_back(bottom);
  return polygon_mesh(faces);
}

Scene cornell_box() {
  // The published camera: 35 mm lens, 25 mm × 25 mm film → fov_y = 2·atan(12.5/35) ≈ 39.31°.
  Scene s = staged("cornell", {278, 273, -800}, {278, 273, 0}, degrees(2 * portable_atan(12.5 / 35.0)),
                   {512, 512, Color{0, 0, 0}});
  s.ambient = Color::gray(0.25);

  // Reflectances: common RGB approximations of the measured spectra.
  const std::uint32_t white = s.add_material(diffuse("white", {0.725, 0.71, 0.68}));
  const std::uint32_t red = s.add_material(diffuse("red", {0.63, 0.065, 0.05}));
  const std::uint32_t green = s.add_material(diffuse("green", {0.14, 0.45, 0.091}));
  Material lamp = diffuse("light", {0.78, 0.78, 0.78});
  lamp.emission = {1.0, 0.92, 0.8};
  const std::uint32_t light_material = s.add_material(lamp);

  auto wall = [&](const char* name, std::vector<Vec3> corners, std::uint32_t material) {
    s.objects.push_back(mesh_object(name, polygon_mesh({std::move(corners)}), material));
  };
  wall("floor", {{552.8, 0, 0}, {0, 0, 0}, {0, 0, 559.2}, {549.6, 0, 559.2}}, white);
  wall("ceiling", {{556, 548.8, 0}, {556, 548.8, 559.2}, {0, 548.8, 559.2}, {0, 548.8, 0}}, white);
  wall("back wall", {{549.6, 0, 559.2}, {0, 0, 559.2}, {0, 548.8, 559.2}, {556, 548.8, 559.2}}, white);
  wall("right wall", {{0, 0, 559.2}, {0, 0, 0}, {0, 548.8, 0}, {0, 548.8, 559.2}}, green);
  wall("left wall", {{552.8, 0, 0}, {549.6, 0, 559.2}, {556, 548.8, 559.2}, {556, 548.8, 0}}, red);

  // Blocks: flat faces (a crease angle below their 90° edges).
  s.objects.push_back(mesh_object(
      "short block",
      cornell_block({{130, 165, 65}, {82, 165, 225}, {240, 165, 272}, {290, 165, 114}},
                    {{{290, 0, 114}, {290, 165, 114}, {240, 165, 272}, {240, 0, 272}},
                     {{130, 0, 65}, {130, 165, 65}, {290, 165, 114}, {290, 0, 114}},
                     {{82, 0, 225}, {82, 165, 225}, {130, 165, 65}, {130, 0, 65}},
                     {{240, 0, 272}, {240, 165, 272}, {82, 165, 225}, {82, 0, 225}}}),
      white, 30));
  s.objects.push_back(mesh_object(
      "tall block",
      cornell_block({{423, 330, 247}, {265, 330, 296}, {314, 330, 456}, {472, 330, 406}},
                    {{{423, 0, 247}, {423, 330, 247}, {472, 330, 406}, {472, 0, 406}},
                     {{472, 0, 406}, {472, 330, 406}, {314, 330, 456}, {314, 0, 456}},
                     {{314, 0, 456}, {314, 330, 456}, {265, 330, 296}, {265, 0, 296}},
                     {{265, 0, 296}, {265, 330, 296}, {423, 330, 247}, {423, 0, 247}}}),
      white, 30));

  // The light in the ceiling opening (130 × 105 mm): an emitting quad 0.1 mm below the ceiling
  // (so it is drawn in front of it), and an area light 0.1 mm below that, facing down, so shadow
  // rays toward its sample points are not stopped by the quad.
  const Vec3 e1{0, 0, 105}, e2{-130, 0, 0};  // e1 × e2 = (0, −13650, 0): facing down
  s.objects.push_back(shape_object("light", QuadShape{{343, 548.7, 227}, e1, e2}, light_material));
  Light area;
  area.type = LightType::Area;
  area.corner = {343, 548.6, 227};
  area.edge1 = e1;
  area.edge2 = e2;
  area.color = {1.0, 0.86, 0.66};  // warm white
  s.lights.push_back(area);
  fit_camera(s);
  return s;
}

// The Cornell box with its measured spectra (color/cornell_spectra.h): the white, red and green
// reflectances and the light's emission (the area light and the emitting quad alike, at the
// luminance of the RGB box's light).  The scene's RGB colours are the spectra's under D65; the
// spectra are the scene's (Scene::spectra), and go to `spectra` too when asked for.
Scene cornell_spectral(SceneSpectra* spectra = nullptr) {
  Scene s = cornell_box();
  s.name = "cornell-spectral";
  SceneSpectra own;
  auto measured = [&](const char* name, const std::array<double, cornell::kRows>& table) {
    Material& m = s.materials[*s.find_material(name)];
    auto rho = std::make_shared<const Spectrum>(cornell::reflectance(table));
    m.color = reflectance_to_rgb([&](double nm) { return rho->at(nm); });
    own.materials[name].reflectance = std::move(rho);
  };
  measured("white", cornell::kWhite);
  measured("red", cornell::kRed);
  measured("green", cornell::kGreen);
  own.materials["light"].emission = scaled_radiance_spectrum(cornell::light(), s.materials[*s.find_material("light")].emission);
  for (std::size_t i = 0; i < s.lights.size(); ++i)
    if (s.lights[i].type == LightType::Area) {
      own.lights.resize(i + 1);
      own.lights[i] = scaled_radiance_spectrum(cornell::light(), s.lights[i].color);
    }
  if (spectra) *spectra = own;
  s.spectra = std::move(own);
  return s;
}

Scene teapot() {
  Scene s = staged("teapot", {6.5, 5.2, 8.5}, {0.2, 1.3, 0}, 36, {640, 480, Color{0.02, 0.02, 0.03}});
  s.ambient = {0.08, 0.08, 0.1};
  Material porcelain = shiny("porcelain", {0.85, 0.22, 0.12}, 0.6, 80);
  porcelain.kd = 0.9;
  porcelain.model = ReflectionModel::Blinn;
  const std::uint32_t glaze = s.add_material(porcelain);
  const std::uint32_t floor = s.add_material(shiny("table", {0.55, 0.5, 0.42}, 0.1, 8));
  // The floor faces up: edge1 × edge2 = (0,0,16) × (16,0,0) = (0, 256, 0).
  s.objects.push_back(shape_object("floor", QuadShape{{-8, 0, -8}, {0, 0, 16}, {16, 0, 0}}, floor));
  s.objects.push_back(shape_object("teapot", TeapotShape{}, glaze));
  add_key_and_fill(s, {-5, 9, 7}, {0.95, 0.9, 0.8}, {-1, -0.6, -0.4}, {0.2, 0.24, 0.3});
  fit_camera(s);
  return s;
}

Scene glass() {
  Scene s = staged("glass", {0, 2.4, 7.5}, {0, 0.9, 0}, 40, {640, 480, Color{0.55, 0.7, 0.9}});
  s.ambient = Color::gray(0.1);
  const std::uint32_t light_tile = s.add_material(diffuse("light tile", {0.9, 0.9, 0.88}));
  const std::uint32_t dark_tile = s.add_material(diffuse("dark tile", {0.12, 0.12, 0.14}));
  Material mirror = shiny("mirror", {0.1, 0.1, 0.1}, 0.8, 200);
  mirror.reflect = 0.85;
  const std::uint32_t mirror_m = s.add_material(mirror);
  Material glass_m = shiny("glass", {0.05, 0.05, 0.05}, 0.8, 300);
  glass_m.reflect = 0.1;
  glass_m.transmit = 0.85;
  glass_m.ior = 1.5;
  const std::uint32_t glass_i = s.add_material(glass_m);
  const std::uint32_t matte_i = s.add_material(shiny("matte orange", {0.9, 0.45, 0.1}, 0.3, 40));
  // A 10 × 10 checkerboard of unit tiles facing up, centred under the spheres.
  for (int i = 0; i < 10; ++i)
    for (int k = 0; k < 10; ++k)
      s.objects.push_back(shape_object("tile", QuadShape{{i - 5.0, 0, k - 6.0}, {0, 0, 1}, {1, 0, 0}},
                                       (i + k) % 2 == 0 ? light_tile : dark_tile));
  s.objects.push_back(shape_object("mirror sphere", SphereShape{{-1.3, 1, -0.5}, 1}, mirror_m));
  s.objects.push_back(shape_object("glass sphere", SphereShape{{1.1, 0.8, 0.8}, 0.8}, glass_i));
  s.objects.push_back(shape_object("orange sphere", SphereShape{{0.6, 0.45, -2.2}, 0.45}, matte_i));
  add_key_and_fill(s, {-4, 7, 5}, Color::gray(0.9), {1, -1, -0.5}, Color::gray(0.25));
  fit_camera(s);
  return s;
}

}  // namespace

const std::vector<BuiltinSceneInfo>& builtin_scenes() {
  static const std::vector<BuiltinSceneInfo> list = {
      {"cornell", "the Cornell box (published geometry in mm, area light, red and green walls, two blocks)"},
      {"teapot", "the Utah teapot on a floor, key and fill lights"},
      {"glass", "a mirror sphere and a glass sphere on a checkerboard floor (for the ray tracer)"},
      {"cornell-spectral", "the Cornell box with its measured reflectance and light spectra (render --spectral N)"},
  };
  return list;
}

bool is_builtin_scene(std::string_view name) {
  for (const BuiltinSceneInfo& s : builtin_scenes())
    if (s.name == name) return true;
  return false;
}

Scene builtin_scene(std::string_view name) {
  if (name == "cornell") return cornell_box();
  if (name == "teapot") return teapot();
  if (name == "glass") return glass();
  if (name == "cornell-spectral") return cornell_spectral();
  std::string known;
  for (const BuiltinSceneInfo& s : builtin_scenes()) known += (known.empty() ? "" : ", ") + s.name;
  fail("unknown scene '" + std::string(name) + "' (built-in scenes: " + known + ")");
}

SceneSpectra builtin_scene_spectra(std::string_view name) {
  SceneSpectra spectra;
  if (name == "cornell-spectral") cornell_spectral(&spectra);
  return spectra;
}

}  // namespace softgfx
