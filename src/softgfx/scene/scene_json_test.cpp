// The scene reader: defaults, every section of the contract's example, errors that name the JSON
// path, warnings for unknown keys (once each), file references, and fuzzing (mutated JSON either
// loads or throws softgfx::Error, never anything else).
#include <softgfx/scene/scene_json.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <softgfx/image/image_io.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// The contract's example scene without its mesh object (meshes are tested with a file below).
const char* kExample = R"j({
  "camera": {"eye": [0,1,5], "target": [0,1,0], "up": [0,1,0], "twist": 0, "fov_y": 45},
  "image": {"width": 640, "height": 480, "background": [0,0,0]},
  "ambient": [0.1, 0.1, 0.1],
  "lights": [
    {"type": "point", "position": [2,4,3], "color": [1,1,1], "attenuation": [1,0,0]},
    {"type": "directional", "direction": [-1,-1,-1], "color": [1,1,1]},
    {"type": "spot", "position": [0,4,0], "direction": [0,-1,0], "exponent": 8, "cutoff": 40, "color": [1,1,1]},
    {"type": "area", "corner": [-0.5,3.9,-0.5], "edge1": [1,0,0], "edge2": [0,0,1], "color": [10,10,10]}
  ],
  "materials": {
    "white": {"color": [0.8,0.8,0.8], "ka": 1, "kd": 1, "ks": 0.3, "shininess": 32,
              "model": "phong", "reflect": 0, "transmit": 0, "ior": 1.5, "emission": [0,0,0]}
  },
  "objects": [
    {"type": "sphere", "center": [0,1,0], "radius": 1, "material": "white"},
    {"type": "quad", "corner": [-1,0,-1], "edge1": [2,0,0], "edge2": [0,0,2], "material": "white"}
  ]
})j";

SceneLoad parse(const std::string& text) { return parse_scene(text, "scene.json"); }

// The message of the Error the text raises ("" when it loads).
std::string error_of(const std::string& text, ErrorKind* kind = nullptr) {
  try {
    parse(text);
  } catch (const Error& e) {
    if (kind) *kind = e.kind();
    return e.what();
  }
  return "";
}

TEST(SceneJson, EmptyObjectTakesTheDefaults) {
  const SceneLoad l = parse("{}");
  const Scene& s = l.scene;
  EXPECT_TRUE(l.warnings.empty());
  EXPECT_EQ(s.image.width, 640);
  EXPECT_EQ(s.image.height, 480);
  EXPECT_EQ(s.image.background, (Color{0, 0, 0}));
  EXPECT_EQ(s.ambient, (Color{0, 0, 0}));
  EXPECT_EQ(s.camera.up, (Vec3{0, 1, 0}));
  EXPECT_EQ(s.camera.twist_deg, 0);
  EXPECT_EQ(s.camera.fov_y_deg, 45);
  EXPECT_EQ(s.camera.projection, SceneProjection::Perspective);
  // Nothing to fit around: near 0.1, far 1000, and the eye in front of the origin.
  EXPECT_EQ(s.camera.near, 0.1);
  EXPECT_EQ(s.camera.far, 1000);
  EXPECT_EQ(s.camera.target, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.camera.eye.x, 0);
  EXPECT_GT(s.camera.eye.z, 0);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.objects.empty());
}

TEST(SceneJson, ContractExampleLoadsEveryField) {
  const SceneLoad l = parse(kExample);
  EXPECT_TRUE(l.warnings.empty()) << l.warnings.front();
  const Scene& s = l.scene;
  EXPECT_EQ(s.camera.eye, (Vec3{0, 1, 5}));
  EXPECT_EQ(s.camera.target, (Vec3{0, 1, 0}));
  EXPECT_EQ(s.ambient, Color::gray(0.1));
  ASSERT_EQ(s.lights.size(), 4u);
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  EXPECT_EQ(s.lights[0].position, (Vec3{2, 4, 3}));
  EXPECT_EQ(s.lights[0].attenuation, (Vec3{1, 0, 0}));
  EXPECT_EQ(s.lights[1].type, LightType::Directional);
  EXPECT_EQ(s.lights[1].direction, (Vec3{-1, -1, -1}));
  EXPECT_EQ(s.lights[2].type, LightType::Spot);
  EXPECT_EQ(s.lights[2].exponent, 8);
  EXPECT_EQ(s.lights[2].cutoff_deg, 40);
  EXPECT_EQ(s.lights[3].type, LightType::Area);
  EXPECT_EQ(s.lights[3].corner, (Vec3{-0.5, 3.9, -0.5}));
  EXPECT_EQ(s.lights[3].color, Color::gray(10));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "white");
  EXPECT_EQ(s.materials[0].ks, 0.3);
  ASSERT_EQ(s.objects.size(), 2u);
  const auto* sphere = std::get_if<SphereShape>(&s.objects[0].shape);
  ASSERT_NE(sphere, nullptr);
  EXPECT_EQ(sphere->center, (Vec3{0, 1, 0}));
  EXPECT_EQ(sphere->radius, 1);
  const auto* quad = std::get_if<QuadShape>(&s.objects[1].shape);
  ASSERT_NE(quad, nullptr);
  EXPECT_EQ(quad->edge1, (Vec3{2, 0, 0}));
  EXPECT_EQ(s.objects[1].material, 0u);
  // near/far fitted around the bounds: the eye is at z = 5 looking along −z, the scene spans
  // z ∈ [−1, 1] (sphere and quad), so view depths run from 4 to 6; margin 0.01·2 + 0.001·6.
  EXPECT_NEAR(s.camera.near, 4 - 0.026, 1e-12);
  EXPECT_NEAR(s.camera.far, 6 + 0.026, 1e-12);
}

TEST(SceneJson, MaterialAndLightDefaults) {
  const SceneLoad l = parse(R"j({"materials": {"m": {}}, "lights": [{"type": "point"}, {"type": "spot"}],
                                 "objects": [{"type": "sphere"}]})j");
  const Material& m = l.scene.materials.at(0);
  EXPECT_EQ(m.color, (Color{1, 1, 1}));
  EXPECT_EQ(m.ka, 1);
  EXPECT_EQ(m.kd, 1);
  EXPECT_EQ(m.ks, 0);
  EXPECT_EQ(m.shininess, 32);
  EXPECT_EQ(m.model, ReflectionModel::Phong);
  EXPECT_EQ(m.roughness, 0.3);
  EXPECT_EQ(m.reflect, 0);
  EXPECT_EQ(m.transmit, 0);
  EXPECT_EQ(m.ior, 1.5);
  EXPECT_EQ(m.emission, (Color{0, 0, 0}));
  EXPECT_EQ(m.texture, -1);
  const Light& point = l.scene.lights.at(0);
  EXPECT_EQ(point.color, (Color{1, 1, 1}));
  EXPECT_EQ(point.attenuation, (Vec3{1, 0, 0}));
  const Light& spot = l.scene.lights.at(1);
  EXPECT_EQ(spot.exponent, 1);
  EXPECT_EQ(spot.cutoff_deg, 90);
  // An object without a material gets "default", with every default value.
  const Scene& s = l.scene;
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[s.objects[0].material].name, "default");
  EXPECT_EQ(s.materials[s.objects[0].material].kd, 1);
  const auto& sphere = std::get<SphereShape>(s.objects[0].shape);
  EXPECT_EQ(sphere.radius, 1);
  EXPECT_EQ(sphere.center, (Vec3{0, 0, 0}));
}

TEST(SceneJson, OrthographicWindowDefaultsToWhatThePerspectiveSees) {
  // height = 2·|target − eye|·tan(fov_y/2) = 2·10·tan 45° = 20.
  const SceneLoad l = parse(R"j({"camera": {"eye": [0,0,10], "target": [0,0,0], "fov_y": 90,
                                           "projection": "orthographic"}})j");
  EXPECT_EQ(l.scene.camera.projection, SceneProjection::Orthographic);
  EXPECT_NEAR(l.scene.camera.height, 20, 1e-12);
  EXPECT_EQ(parse(R"j({"camera": {"projection": "orthographic", "height": 3}})j").scene.camera.height, 3);
}

TEST(SceneJson, ReflectionModelsAndColoursByNumber) {
  const SceneLoad l = parse(R"j({"ambient": 0.25, "materials": {"a": {"model": "blinn"},
      "b": {"model": "cook-torrance", "roughness": 0.1, "color": [0.1, 0.2, 0.3]}}})j");
  EXPECT_EQ(l.scene.ambient, Color::gray(0.25));
  EXPECT_EQ(l.scene.materials[0].model, ReflectionModel::Blinn);
  EXPECT_EQ(l.scene.materials[1].model, ReflectionModel::CookTorrance);
  EXPECT_EQ(l.scene.materials[1].roughness, 0.1);
  EXPECT_EQ(l.scene.materials[1].color, (Color{0.1, 0.2, 0.3}));
}

TEST(SceneJson, ErrorsNameTheJsonPath) {
  struct Case {
    const char* json;
    const char* message;
  };
  const Case cases[] = {
      {R"j({"objects": [{"type": "sphere"}, {"type": "sphere"}, {"type": "sphere", "radius": -1}]})j",
       "scene.json: objects[2].radius: must be a positive number"},
      {R"j({"objects": [{"type": "sphere", "radius": "big"}]})j", "scene.json: objects[0].radius: must be a positive number"},
      {R"j({"objects": [{"type": "sphere", "radius": 2e6}]})j", "scene.json: objects[0].radius: must be at most 1e6 in magnitude"},
      {R"j({"objects": [{"type": "sphere", "center": [0, 1]}]})j", "scene.json: objects[0].center: must be an array of 3 numbers"},
      {R"j({"objects": [{"type": "sphere", "center": [0, null, 1]}]})j", "scene.json: objects[0].center[1]: must be a number"},
      {R"j({"objects": [{"type": "cone"}]})j",
       "scene.json: objects[0].type: must be one of mesh, sphere, quad, box, teapot, bezier"},
      {R"j({"objects": [{"radius": 1}]})j",
       "scene.json: objects[0].type: is required (mesh, sphere, quad, box, teapot or bezier)"},
      {R"j({"objects": [{"type": "sphere", "material": "gold"}]})j",
       "scene.json: objects[0].material: unknown material 'gold' (the scene defines none)"},
      {R"j({"materials": {"w": {}}, "objects": [{"type": "sphere", "material": "gold"}]})j",
       "scene.json: objects[0].material: unknown material 'gold' (defined: w)"},
      {R"j({"objects": [{"type": "mesh"}]})j", "scene.json: objects[0].file: is required (an OBJ, PLY, STL, OFF or glTF file)"},
      {R"j({"objects": [{"type": "quad", "edge1": [1, 0, 0], "edge2": [2, 0, 0]}]})j",
       "scene.json: objects[0]: edge1 and edge2 must span a parallelogram (they are parallel or zero)"},
      {R"j({"objects": [{"type": "box", "min": [0, 0, 0], "max": [1, 0, 1]}]})j",
       "scene.json: objects[0].max: must exceed min in every coordinate"},
      {R"j({"objects": [{"type": "sphere", "transform": "perspective(2)"}]})j",
       "scene.json: objects[0].transform: must be affine (no projection terms)"},
      {R"j({"objects": [{"type": "sphere", "transform": "scale(1,0,1)"}]})j",
       "scene.json: objects[0].transform: must be invertible (it flattens the object)"},
      {R"j({"objects": [{"type": "sphere", "transform": 5}]})j", "scene.json: objects[0].transform: must be a string"},
      {R"j({"objects": [{"type": "sphere", "tessellation": 2}]})j",
       "scene.json: objects[0].tessellation: must be a whole number from 3 to 1024"},
      {R"j({"objects": [{"type": "bezier", "size": [1, 1], "points": [[0,0,0], [1,0,0], [0,0,1]]}]})j",
       "scene.json: objects[0].points: must be an array of 4 points [x, y, z] for size [1, 1]"},
      {R"j({"objects": {"type": "sphere"}})j", "scene.json: objects: must be an array"},
      {R"j({"image": {"width": 0}})j", "scene.json: image.width: must be a whole number from 1 to 16384"},
      {R"j({"image": {"height": 20000}})j", "scene.json: image.height: must be a whole number from 1 to 16384"},
      {R"j({"image": {"width": 64.5}})j", "scene.json: image.width: must be a whole number from 1 to 16384"},
      {R"j({"image": {"background": [0, -1, 0]}})j", "scene.json: image.background[1]: must be a non-negative number"},
      {R"j({"camera": {"fov_y": 180}})j", "scene.json: camera.fov_y: must be an angle between 0 and 180 degrees (exclusive)"},
      {R"j({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})j", "scene.json: camera.target: must differ from camera.eye"},
      {R"j({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}})j",
       "scene.json: camera.up: must not be parallel to the view direction (target − eye)"},
      {R"j({"camera": {"up": [0, 0, 0]}})j", "scene.json: camera.up: must not be the zero vector"},
      {R"j({"camera": {"near": 2, "far": 1}})j", "scene.json: camera.far: must be greater than camera.near"},
      {R"j({"camera": {"projection": "fisheye"}})j", "scene.json: camera.projection: must be one of perspective, orthographic"},
      {R"j({"lights": [{"position": [0, 1, 0]}]})j", "scene.json: lights[0].type: is required (point, directional, spot or area)"},
      {R"j({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})j",
       "scene.json: lights[0].direction: must not be the zero vector"},
      {R"j({"lights": [{"type": "spot", "cutoff": 200}]})j", "scene.json: lights[0].cutoff: must be an angle from 0 to 180 degrees"},
      {R"j({"lights": [{"type": "point", "attenuation": [1, -0.5, 0]}]})j",
       "scene.json: lights[0].attenuation[1]: must be a non-negative number"},
      {R"j({"lights": [{"type": "area", "edge1": [1, 0, 0], "edge2": [3, 0, 0]}]})j",
       "scene.json: lights[0]: edge1 and edge2 must span a rectangle (they are parallel or zero)"},
      {R"j({"materials": {"w": {"kd": -0.5}}})j", "scene.json: materials.w.kd: must be a non-negative number"},
      {R"j({"materials": {"w": {"transmit": 1.5}}})j", "scene.json: materials.w.transmit: must be a number from 0 to 1"},
      {R"j({"materials": {"w": {"roughness": 0}}})j", "scene.json: materials.w.roughness: must be a positive number"},
      {R"j({"materials": {"w": {"model": "lambert"}}})j",
       "scene.json: materials.w.model: must be one of phong, blinn, cook-torrance, ward, ashikhmin-shirley"},
      {R"j({"materials": {"my gold": {"wrap": "mirror"}}})j",
       "scene.json: materials.\"my gold\".wrap: must be one of repeat, clamp"},
      {R"j([1, 2, 3])j", "scene.json: a scene must be a JSON object ({...})"},
  };
  for (const Case& c : cases) {
    ErrorKind kind = ErrorKind::Io;
    EXPECT_EQ(error_of(c.json, &kind), c.message) << c.json;
    EXPECT_EQ(kind, ErrorKind::BadInput) << c.json;
  }
}

TEST(SceneJson, TransformErrorsKeepTheExpressionParsersColumn) {
  const std::string e = error_of(R"j({"objects": [{"type": "sphere", "transform": "translate(1,2) rotate_x(30)"}]})j");
  EXPECT_EQ(e.rfind("scene.json: objects[0].transform: transform: ", 0), 0u) << e;
}

TEST(SceneJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string e = error_of("{\n  \"image\": {\"width\": 10,,}\n}");
  EXPECT_EQ(e.rfind("scene.json:2:", 0), 0u) << e;
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  EXPECT_NE(error_of("").find("malformed JSON"), std::string::npos);
  EXPECT_NE(error_of("{\"a\": 1e999}").find("malformed JSON"), std::string::npos);
}

TEST(SceneJson, CommentsAreAllowed) {
  const SceneLoad l = parse("{ // a comment\n \"ambient\": 0.5 /* another */ }");
  EXPECT_EQ(l.scene.ambient, Color::gray(0.5));
}

TEST(SceneJson, UnknownKeysWarnOnceEach) {
  const SceneLoad l = parse(R"j({
    "lihgts": [],
    "camera": {"fov": 30},
    "objects": [{"type": "sphere", "raduis": 2}, {"type": "sphere", "raduis": 3}, {"type": "sphere", "foo": 1}],
    "lights": [{"type": "point", "cutoff": 20}, {"type": "point", "cutoff": 30}]
  })j");
  const std::vector<std::string> want = {
      "scene.json: lihgts: unknown key, ignored (did you mean 'lights'?)",
      "scene.json: camera.fov: unknown key, ignored (did you mean 'fov_y'?)",
      "scene.json: lights[0].cutoff: does not apply to a point light, ignored",
      "scene.json: objects[0].raduis: unknown key, ignored (did you mean 'radius'?)",
      "scene.json: objects[2].foo: unknown key, ignored",
  };
  EXPECT_EQ(l.warnings, want);
  // Unknown keys change nothing: the default radius stays.
  EXPECT_EQ(std::get<SphereShape>(l.scene.objects[0].shape).radius, 1);
}

TEST(SceneJson, TransformsAreParsedWithTheExpressionLanguage) {
  const SceneLoad l = parse(R"j({"objects": [{"type": "sphere", "transform": "translate(1,2,3) scale(2,2,2)"}]})j");
  const Mat4& m = l.scene.objects[0].transform;
  // translate · scale: p' = 2p + (1, 2, 3).
  const Vec3 p = apply_affine(m, {1, 1, 1});
  EXPECT_EQ(p, (Vec3{3, 4, 5}));
}

TEST(SceneJson, BezierPatches) {
  const SceneLoad l = parse(R"j({"objects": [
    {"type": "bezier", "size": [1, 1], "points": [[0,0,0], [0,0,1], [1,0,0], [1,0,1]]},
    {"type": "bezier", "patches": [{"size": [1, 2], "points": [[0,0,0],[0,1,1],[0,0,2],[1,0,0],[1,1,1],[1,0,2]]},
                                   {"size": [1, 1], "points": [[0,0,0], [0,0,1], [1,0,0], [1,0,1]]}]},
    {"type": "teapot"}
  ]})j");
  const auto& one = std::get<BezierShape>(l.scene.objects[0].shape);
  ASSERT_EQ(one.patches.size(), 1u);
  EXPECT_EQ(one.patches[0].degree_u(), 1);
  const auto& two = std::get<BezierShape>(l.scene.objects[1].shape);
  ASSERT_EQ(two.patches.size(), 2u);
  EXPECT_EQ(two.patches[0].degree_v(), 2);
  EXPECT_TRUE(std::holds_alternative<TeapotShape>(l.scene.objects[2].shape));
}

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("softgfx_scene_json_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "models");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

// The message of the I/O error (exit status 1) that loading `path` raises ("" and a failure when
// it loads or fails otherwise).
std::string io_error_of(const std::string& path) {
  try {
    load_scene(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io) << e.what();
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without an error";
  return "";
}

TEST_F(SceneFiles, MissingSceneFileIsAnIoError) {
  const std::string msg = io_error_of((dir_ / "nope.json").string());
  EXPECT_NE(msg.find("nope.json"), std::string::npos) << msg;
}

TEST_F(SceneFiles, MissingMeshIsAnIoErrorResolvedAgainstTheSceneDirectory) {
  const std::string scene = write("s.json", R"j({"objects": [{"type": "mesh", "file": "models/gone.obj"}]})j");
  const std::string msg = io_error_of(scene);
  EXPECT_EQ(msg.rfind(scene + ": objects[0].file: ", 0), 0u) << msg;
  EXPECT_NE(msg.find((dir_ / "models" / "gone.obj").string()), std::string::npos) << msg;
}

TEST_F(SceneFiles, MissingTextureIsAnIoError) {
  const std::string scene = write("t.json", R"j({"materials": {"wood": {"texture": "wood.png"}}})j");
  const std::string msg = io_error_of(scene);
  EXPECT_EQ(msg.rfind(scene + ": materials.wood.texture: ", 0), 0u) << msg;
}

TEST_F(SceneFiles, TexturesLoadOncePerFile) {
  Image tex(2, 3, Rgba{0.2f, 0.4f, 0.6f, 1});
  write_image(tex, (dir_ / "checker.ppm").string());
  const std::string scene = write("tex.json", R"j({"materials": {
    "a": {"texture": "checker.ppm"}, "b": {"texture": "checker.ppm", "wrap": "clamp"}, "c": {}}})j");
  const SceneLoad l = load_scene(scene);
  ASSERT_EQ(l.scene.textures.size(), 1u);
  EXPECT_EQ(l.scene.textures[0].image.width(), 2);
  EXPECT_EQ(l.scene.textures[0].image.height(), 3);
  EXPECT_EQ(l.scene.materials[0].texture, 0);
  EXPECT_EQ(l.scene.materials[1].texture, 0);
  EXPECT_EQ(l.scene.materials[1].wrap, TextureWrap::Clamp);
  EXPECT_EQ(l.scene.materials[2].texture, -1);
}

TEST_F(SceneFiles, MeshFileLoadsOnceAndRelativeToTheScene) {
  // A tetrahedron, counterclockwise seen from outside.
  write("models/tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string scene = write("m.json", R"j({"objects": [
    {"type": "mesh", "file": "models/tet.obj", "transform": "translate(5,0,0)"},
    {"type": "mesh", "file": "models/tet.obj"}]})j");
  const SceneLoad l = load_scene(scene);
  const auto& a = std::get<MeshShape>(l.scene.objects[0].shape);
  const auto& b = std::get<MeshShape>(l.scene.objects[1].shape);
  ASSERT_TRUE(a.mesh);
  EXPECT_EQ(a.mesh, b.mesh) << "the same file is read once";
  EXPECT_EQ(a.mesh->positions.size(), 4u);
  EXPECT_EQ(a.mesh->face_count(), 4u);
  EXPECT_EQ(a.file, "models/tet.obj");
}

TEST_F(SceneFiles, MeshWithoutAMaterialTakesItsMtlMaterialsAndTextures) {
  // A tetrahedron: one face without usemtl, two red, one textured; the library sits in a
  // subfolder and names its texture relative to itself.
  std::filesystem::create_directories(dir_ / "models" / "mats");
  write("models/mats/t.mtl",
        "newmtl red\nKd 1 0 0\nKs 0.5 0.2 0.1\nNs 10\nd 0.25\n"
        "newmtl tex\nKd 1 1 1\nmap_Kd tex.ppm\n");
  write_image(Image(2, 2, Rgba{0.2f, 0.4f, 0.6f, 1}), (dir_ / "models" / "mats" / "tex.ppm").string());
  write("models/tet.obj",
        "mtllib mats/t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\n"
        "usemtl red\nf 1 2 4\nf 1 4 3\nusemtl tex\nf 2 3 4\n");
  const SceneLoad l = load_scene(write("m.json", R"j({"objects": [{"type": "mesh", "file": "models/tet.obj"}]})j"));
  const Scene& s = l.scene;
  ASSERT_EQ(s.objects.size(), 3u);
  const std::uint32_t expect_parts[] = {kNoIndex, 0, 1};  // the faces without one, red, tex
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& shape = std::get<MeshShape>(s.objects[i].shape);
    ASSERT_TRUE(shape.face_material.has_value());
    EXPECT_EQ(*shape.face_material, expect_parts[i]);
  }
  EXPECT_EQ(s.materials[s.objects[0].material].name, "default");
  const Material& red = s.materials[s.objects[1].material];
  EXPECT_EQ(red.name, "models/tet.obj:red");
  EXPECT_EQ(red.color, (Color{1, 0, 0}));
  EXPECT_DOUBLE_EQ(red.ks, 0.5);
  EXPECT_DOUBLE_EQ(red.shininess, 10);
  EXPECT_DOUBLE_EQ(red.transmit, 0.75);
  EXPECT_EQ(red.texture, -1);
  const Material& tex = s.materials[s.objects[2].material];
  ASSERT_EQ(tex.texture, 0);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(std::filesystem::path(s.textures[0].path), dir_ / "models" / "mats" / "tex.ppm");
  EXPECT_NEAR(s.textures[0].image.at(1, 1).b, 0.6, 1e-3);
  // Each part draws its own faces; vertex normals and closedness are the whole mesh's.
  const std::size_t expect_triangles[] = {1, 2, 1};
  for (std::size_t i = 0; i < 3; ++i) {
    const TriangleMesh t = tessellate(s.objects[i]);
    EXPECT_EQ(t.triangles.size(), expect_triangles[i]) << i;
    EXPECT_TRUE(t.closed) << i;
  }
  EXPECT_EQ(tessellate(s.objects[0]).normals.front(), tessellate(s.objects[1]).normals.front());

  // A scene material overrides the MTL ones: one object.
  const SceneLoad one = load_scene(write("one.json", R"j({"materials": {"w": {}},
      "objects": [{"type": "mesh", "file": "models/tet.obj", "material": "w"}]})j"));
  ASSERT_EQ(one.scene.objects.size(), 1u);
  EXPECT_FALSE(std::get<MeshShape>(one.scene.objects[0].shape).face_material.has_value());
  EXPECT_EQ(tessellate(one.scene.objects[0]).triangles.size(), 4u);

  // A texture that cannot be read is an I/O error naming the mesh object.
  std::filesystem::remove(dir_ / "models" / "mats" / "tex.ppm");
  const std::string scene = write("gone.json", R"j({"objects": [{"type": "mesh", "file": "models/tet.obj"}]})j");
  const std::string msg = io_error_of(scene);
  EXPECT_EQ(msg.rfind(scene + ": objects[0].file: ", 0), 0u) << msg;
}

// ---- Fuzzing ----------------------------------------------------------------------------------

// Parses and reports whether anything other than softgfx::Error escaped.
bool survives(const std::string& text) {
  try {
    parse(text);
  } catch (const Error&) {
  } catch (...) {
    return false;
  }
  return true;
}

TEST(SceneJsonFuzz, ByteMutationsAndTruncations) {
  const std::string base = kExample;
  std::mt19937 rng(12345);
  const std::string alphabet = "{}[]:,\"0123456789.-+eE \n\\/*abcxyz";
  for (int iter = 0; iter < 1500; ++iter) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !s.empty(); ++k) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        case 2: s.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        case 3: s.resize(at); break;
      }
    }
    EXPECT_TRUE(survives(s)) << "mutation " << iter << ": " << s;
  }
  for (std::size_t n = 0; n < base.size(); n += 7) EXPECT_TRUE(survives(base.substr(0, n))) << "truncated at " << n;
}

TEST(SceneJsonFuzz, ValuesReplacedByArbitraryJson) {
  const nlohmann::json base = nlohmann::json::parse(kExample);
  std::mt19937 rng(777);
  const std::vector<nlohmann::json> junk = {nullptr, true, -1, 0, 1e300, -1e300, 1e6, 3.5, "", "sphere", "point",
                                            nlohmann::json::array(), nlohmann::json::object(),
                                            nlohmann::json::array({1, 2}), nlohmann::json::array({1, 2, 3}),
                                            nlohmann::json::array({-1, 0, 1e7}), nlohmann::json::array({"a", "b", "c"}),
                                            nlohmann::json::parse(R"j({"type": "box"})j"),
                                            std::numeric_limits<std::int64_t>::max(), 17000, 0.5};
  // Every JSON pointer of the example: replace one or two of them at random.
  std::vector<nlohmann::json::json_pointer> pointers;
  const nlohmann::json flat = base.flatten();
  for (const auto& [path, value] : flat.items()) {
    nlohmann::json::json_pointer p(path);
    while (!p.empty()) {
      pointers.push_back(p);
      p = p.parent_pointer();
    }
  }
  for (int iter = 0; iter < 3000; ++iter) {
    nlohmann::json j = base;
    for (int k = 0; k < 1 + static_cast<int>(rng() % 2); ++k) {
      const auto& p = pointers[rng() % pointers.size()];
      if (j.contains(p)) j[p] = junk[rng() % junk.size()];
    }
    EXPECT_TRUE(survives(j.dump())) << "iteration " << iter << ": " << j.dump();
  }
}

TEST(SceneJsonFuzz, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  EXPECT_TRUE(survives(deep));
  EXPECT_TRUE(survives("{\"objects\": " + deep + "}"));
}

}  // namespace
}  // namespace softgfx
