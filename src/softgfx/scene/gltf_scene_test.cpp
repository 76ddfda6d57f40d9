// glTF scenes: the metallic-roughness → cook-torrance mapping checked against the formulas of
// gltf_scene.h, and a hand-made file rendered directly: its camera (aspectRatio → width), its
// punctual lights converted (a spot's exponent halves the light midway between its cone angles),
// and the default light with its warning when the file has none.
#include <softgfx/scene/gltf_scene.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <softgfx/geometry/detail/gltf_test_util.h>
#include <softgfx/image/image_io.h>
#include <softgfx/util/detail/scratch_dir_test_util.h>
#include <softgfx/util/input_file.h>

namespace softgfx {
namespace {

using nlohmann::json;

TEST(GltfScene, MetallicRoughnessMapsOntoCookTorrance) {
  GltfMaterial g;
  g.base_color = {0.5, 0.5, 0.5};
  g.metallic = 0;
  g.roughness = 0.5;
  Material m = gltf_material(g);
  EXPECT_EQ(m.model, ReflectionModel::CookTorrance);
  EXPECT_EQ(m.kd, 1.0);
  EXPECT_EQ(m.ks, 1.0);
  EXPECT_DOUBLE_EQ(m.roughness, 0.25);
  // A dielectric: F0 = 0.04 = ((ior − 1)/(ior + 1))², ior 1.5.
  EXPECT_NEAR(m.ior, 1.5, 1e-12);
  EXPECT_NEAR(std::pow((m.ior - 1) / (m.ior + 1), 2), 0.04, 1e-12);
  // A grey metal: no diffuse term, F0 = the base colour's luminance 0.5.
  g.metallic = 1;
  g.roughness = 0;
  m = gltf_material(g);
  EXPECT_EQ(m.kd, 0.0);
  EXPECT_EQ(m.roughness, 0.02);
  EXPECT_NEAR(std::pow((m.ior - 1) / (m.ior + 1), 2), 0.5, 1e-12);
  g.blend = true;
  g.alpha = 0.25;
  g.emissive = {2, 0, 0};
  m = gltf_material(g);
  EXPECT_EQ(m.transmit, 0.75);
  EXPECT_EQ(m.emission.r, 2.0f);
}

std::string write_file(const TestScratchDir& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir.path(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

test::GltfBuilder triangle() {
  test::GltfBuilder b;
  const int pos = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3", 3);
  b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  return b;
}

TEST(GltfScene, CameraAndLightsOfTheFile) {
  const TestScratchDir scratch;
  test::GltfBuilder b = triangle();
  b.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.5}, {"zfar", 50}, {"aspectRatio", 2}}}}});
  b.doc["extensions"] = {{"KHR_lights_punctual",
                          {{"lights", json::array({{{"type", "spot"}, {"intensity", 3}, {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}},
                                                   {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 2}}})}}}};
  b.doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 10}}});
  b.doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 5, 0}}});
  b.doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}, {"translation", {1, 2, 3}}});
  b.doc["scenes"][0]["nodes"] = {0, 1, 2, 3};
  const SceneLoad s = scene_from_gltf_file(write_file(scratch, "softgfx_gltf_scene.gltf", b.gltf()));
  EXPECT_TRUE(s.warnings.empty());
  const SceneCamera& c = s.scene.camera;
  EXPECT_EQ(c.eye, (Vec3{0, 0, 10}));
  EXPECT_EQ(c.target, (Vec3{0, 0, 9}));
  EXPECT_NEAR(c.fov_y_deg, 0.5 * 180 / 3.14159265358979323846, 1e-12);
  EXPECT_EQ(c.near, 0.5);
  EXPECT_EQ(c.far, 50);
  EXPECT_EQ(s.scene.image.width, 960);  // 480 · aspectRatio 2
  ASSERT_EQ(s.scene.lights.size(), 2u);
  const Light& spot = s.scene.lights[0];
  EXPECT_EQ(spot.type, LightType::Spot);
  EXPECT_EQ(spot.position, (Vec3{0, 5, 0}));
  EXPECT_NEAR(spot.direction.z, -1, 1e-12);
  EXPECT_NEAR(spot.cutoff_deg, 0.5 * 180 / 3.14159265358979323846, 1e-12);
  EXPECT_NEAR(std::pow(std::cos(0.3), spot.exponent), 0.5, 1e-12);  // half the light midway
  EXPECT_EQ(spot.color.r, 3.0f);
  const Light& point = s.scene.lights[1];
  EXPECT_EQ(point.type, LightType::Point);
  EXPECT_EQ(point.attenuation, (Vec3{0, 0, 1}));  // 1/d²
  EXPECT_EQ(point.color.g, 1.0f);                 // 0.5 · intensity 2
}

TEST(GltfScene, WithoutLightsADefaultLightAndAFittedCamera) {
  const TestScratchDir scratch;
  const SceneLoad s = scene_from_gltf_file(write_file(scratch, "softgfx_gltf_bare.glb", triangle().glb()));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("no KHR_lights_punctual lights: a default light is used"), std::string::npos);
  ASSERT_EQ(s.scene.lights.size(), 1u);
  EXPECT_EQ(s.scene.lights[0].type, LightType::Directional);
  // The fitted camera looks at the centre of the triangle's bounds.
  EXPECT_NEAR(s.scene.camera.target.x, 0.5, 1e-12);
  EXPECT_NEAR(s.scene.camera.target.y, 0.5, 1e-12);
  EXPECT_EQ(s.scene.image.width, 640);
}

TEST(GltfScene, EmbeddedPngTextureIsDecodedAndJpegIsAWarning) {
  const TestScratchDir scratch;
  // A 2×1 PNG written by the project's writer, embedded through a buffer view of a .glb.
  Image tex(2, 1);
  tex.row(0)[0] = {1, 0, 0, 1};
  tex.row(0)[1] = {0, 0, 1, 1};
  const std::string png_path = scratch.path("softgfx_gltf_tex.png");
  write_image(tex, png_path);
  const std::string png = read_input_file(png_path, 1 << 20, "a test image");
  test::GltfBuilder b = triangle();
  const int view = b.view(png);
  b.doc["images"] = json::array({{{"bufferView", view}, {"mimeType", "image/png"}}, {{"uri", "photo.jpg"}}});
  b.doc["textures"] = json::array({{{"source", 0}}, {{"source", 1}}});
  b.doc["materials"] = json::array({{{"name", "png"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                                    {{"name", "jpg"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}});
  json second = b.doc["meshes"][0]["primitives"][0];
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  second["material"] = 1;
  b.doc["meshes"][0]["primitives"].push_back(second);
  const std::string file = write_file(scratch, "softgfx_gltf_tex.glb", b.glb());
  const SceneLoad s = scene_from_gltf_file(file);
  ASSERT_EQ(s.scene.textures.size(), 1u);
  EXPECT_EQ(s.scene.textures[0].image.row(0)[0].r, 1.0f);
  EXPECT_EQ(s.scene.textures[0].image.row(0)[1].b, 1.0f);
  const std::optional<std::uint32_t> png_material = s.scene.find_material(file + ":png");
  ASSERT_TRUE(png_material);
  EXPECT_EQ(s.scene.materials[*png_material].texture, 0);
  const std::optional<std::uint32_t> jpg_material = s.scene.find_material(file + ":jpg");
  ASSERT_TRUE(jpg_material);
  EXPECT_EQ(s.scene.materials[*jpg_material].texture, -1);
  bool told = false;
  for (const std::string& w : s.warnings) told = told || w.find("JPEG textures are not read") != std::string::npos;
  EXPECT_TRUE(told);
}

}  // namespace
}  // namespace softgfx
