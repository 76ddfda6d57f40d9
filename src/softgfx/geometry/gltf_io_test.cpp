// glTF: files assembled by hand (detail/gltf_test_util.h) covering the specification's cases —
// TRS and matrix nodes in a hierarchy, instancing, the three triangle modes, every index type,
// normalized texture coordinates, interleaved views, sparse accessors, mirrored nodes, the .glb
// container — with positions and normals checked against transforms worked out by hand; and
// malformed files (ranges, indices, cycles, types, missing buffers) and unsupported parts.
#include <softgfx/geometry/gltf_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <softgfx/geometry/detail/gltf_test_util.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

using nlohmann::json;
using test::GltfBuilder;
using test::bytes_of;

const double kS = std::sqrt(0.5);  // sin 45° = cos 45°: the quaternion of a 90° turn

void expect_near(Vec3 a, Vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
  EXPECT_NEAR(a.z, b.z, 1e-6);
}

// The triangle (1,0,0), (0,1,0), (0,0,0) (counterclockwise seen from +z) as mesh 0.
GltfBuilder triangle_file(json node) {
  GltfBuilder b;
  const int pos = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 0}, "VEC3", 3);
  const int idx = b.accessor(b.view(bytes_of(std::vector<std::uint16_t>{0, 1, 2})), 5123, 3, "SCALAR");
  b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}})}}});
  node["mesh"] = 0;
  b.doc["nodes"] = json::array({node});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  b.doc["scene"] = 0;
  return b;
}

GltfScene parse(const std::string& text) { return parse_gltf(text, "t.gltf", ""); }

std::string gltf_error(const std::string& text, int status = 2) {
  try {
    parse(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), status) << e.what();
    return e.what();
  }
  return "";
}

TEST(GltfIo, TranslationRotationScaleApplyAsTRS) {
  // T(10,0,0) · R_z(90°) · S(2): (1,0,0) → (2,0,0) → (0,2,0) → (10,2,0); (0,1,0) → (8,0,0).
  const GltfScene g =
      parse(triangle_file({{"translation", {10, 0, 0}}, {"rotation", {0, 0, kS, kS}}, {"scale", {2, 2, 2}}}).gltf());
  ASSERT_EQ(g.mesh.face_count(), 1u);
  ASSERT_EQ(g.mesh.vertex_count(), 3u);
  expect_near(g.mesh.positions[0], {10, 2, 0});
  expect_near(g.mesh.positions[1], {8, 0, 0});
  expect_near(g.mesh.positions[2], {10, 0, 0});
  EXPECT_FALSE(g.mesh.has_normals());  // none in the file: the scene computes them
  EXPECT_TRUE(g.warnings.empty());
  EXPECT_FALSE(g.camera);
}

TEST(GltfIo, HierarchyOfMatrixAndTrsNodesWithInstancing) {
  GltfBuilder b = triangle_file({});
  // nodes[0]: matrix (column-major) translating by (0,5,0), child nodes[1] scaling x by 3 and
  // drawing mesh 0; nodes[2], a second root, draws mesh 0 again; nodes[3] is in no scene.
  b.doc["nodes"] = json::array({{{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1}}, {"children", {1}}},
                                {{"scale", {3, 1, 1}}, {"mesh", 0}},
                                {{"mesh", 0}},
                                {{"mesh", 0}, {"translation", {0, 0, 100}}}});
  b.doc["scenes"] = json::array({{{"nodes", {0, 2}}}});
  const GltfScene g = parse(b.gltf());
  ASSERT_EQ(g.mesh.face_count(), 2u);
  expect_near(g.mesh.positions[0], {3, 5, 0});  // (1,0,0) scaled by 3, then up by 5
  expect_near(g.mesh.positions[1], {0, 6, 0});
  expect_near(g.mesh.positions[3], {1, 0, 0});  // the untransformed instance
  EXPECT_EQ(g.mesh.face(1)[0], 3u);
}

TEST(GltfIo, StripsFansAndEveryIndexType) {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 0, 0}, "VEC3", 3);
  const int u8 = b.accessor(b.view(bytes_of(std::vector<std::uint8_t>{0, 1, 2})), 5121, 3, "SCALAR");
  const int u32 = b.accessor(b.view(bytes_of(std::vector<std::uint32_t>{0, 1, 3, 2})), 5125, 4, "SCALAR");
  b.doc["meshes"] = json::array({{{"primitives", json::array({
                                      {{"attributes", {{"POSITION", pos}}}, {"mode", 5}},                  // strip, no indices
                                      {{"attributes", {{"POSITION", pos}}}, {"mode", 6}, {"indices", u32}},  // fan
                                      {{"attributes", {{"POSITION", pos}}}, {"indices", u8}},               // triangles
                                  })}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}});
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  const GltfScene g = parse(b.gltf());
  // Strip of 5: n − 2 = 3 triangles {v_i, v_{i+1+i%2}, v_{i+2−i%2}}; fan of 4: 2 triangles
  // {v_{i+1}, v_{i+2}, v_0}; plus one; each primitive has its own 5 vertices.
  ASSERT_EQ(g.mesh.face_count(), 6u);
  ASSERT_EQ(g.mesh.vertex_count(), 15u);
  auto face = [&](std::size_t f) {
    const auto v = g.mesh.face(f);
    return std::array<std::uint32_t, 3>{v[0], v[1], v[2]};
  };
  EXPECT_EQ(face(0), (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(face(1), (std::array<std::uint32_t, 3>{1, 3, 2}));
  EXPECT_EQ(face(2), (std::array<std::uint32_t, 3>{2, 3, 4}));
  EXPECT_EQ(face(3), (std::array<std::uint32_t, 3>{5 + 1, 5 + 3, 5 + 0}));
  EXPECT_EQ(face(4), (std::array<std::uint32_t, 3>{5 + 3, 5 + 2, 5 + 0}));
  EXPECT_EQ(face(5), (std::array<std::uint32_t, 3>{10, 11, 12}));
}

TEST(GltfIo, NormalizedTexcoordsAreFlippedToABottomLeftOrigin) {
  GltfBuilder b = triangle_file({});
  const int uv8 = b.accessor(b.view(bytes_of(std::vector<std::uint8_t>{255, 0, 0, 255, 51, 102, 0, 0})), 5121, 3, "VEC2", true);
  const int uv16 = b.accessor(b.view(bytes_of(std::vector<std::uint16_t>{65535, 0, 0, 65535, 13107, 26214})), 5123, 3,
                              "VEC2", true);
  const int uvf = b.floats({0.25f, 0.75f, 0, 0, 1, 1}, "VEC2", 2);
  json prim = b.doc["meshes"][0]["primitives"][0];
  json p8 = prim, p16 = prim, pf = prim;
  p8["attributes"]["TEXCOORD_0"] = uv8;
  p16["attributes"]["TEXCOORD_1"] = uv16;  // the set the material names
  p16["material"] = 0;
  pf["attributes"]["TEXCOORD_0"] = uvf;
  b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}}}});
  b.doc["textures"] = json::array({{{"source", 0}}});
  b.doc["images"] = json::array({{{"uri", "tex.png"}}});
  b.doc["meshes"][0]["primitives"] = json::array({p8, p16, pf});
  const GltfScene g = parse_gltf(b.gltf(), "t.gltf", "models");
  ASSERT_EQ(g.mesh.texcoords.size(), 9u);
  // u8: c/255 → (1,0), (0,1), (0.2,0.4); v flipped: (1,1), (0,0), (0.2,0.6).
  EXPECT_DOUBLE_EQ(g.mesh.texcoords[0].x, 1.0);
  EXPECT_DOUBLE_EQ(g.mesh.texcoords[0].y, 1.0);
  EXPECT_DOUBLE_EQ(g.mesh.texcoords[1].y, 0.0);
  EXPECT_NEAR(g.mesh.texcoords[2].x, 0.2, 1e-12);
  EXPECT_NEAR(g.mesh.texcoords[2].y, 0.6, 1e-12);
  // u16: c/65535 (13107 = 65535/5, 26214 = 2·65535/5).
  EXPECT_NEAR(g.mesh.texcoords[5].x, 0.2, 1e-12);
  EXPECT_NEAR(g.mesh.texcoords[5].y, 0.6, 1e-12);
  EXPECT_NEAR(g.mesh.texcoords[6].y, 0.25, 1e-7);  // float (0.25, 0.75) → (0.25, 0.25)
  ASSERT_EQ(g.mesh.face_materials.size(), 3u);
  EXPECT_EQ(g.mesh.face_materials[0], kNoIndex);
  EXPECT_EQ(g.mesh.face_materials[1], 0u);
  ASSERT_EQ(g.materials.size(), 1u);
  ASSERT_EQ(g.images.size(), 1u);
  EXPECT_EQ(g.images[0].path, (std::filesystem::path("models") / "tex.png").string());
  EXPECT_EQ(g.materials[0].base_color_image, 0);
  EXPECT_EQ(g.materials[0].name, "material 0");
}

TEST(GltfIo, InterleavedViewAndNormalsTurnWithTheNode) {
  GltfBuilder b;
  // One view, stride 24: x y z nx ny nz per vertex; normals (0,0,1).
  const std::vector<float> v = {1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  const int view = b.view(bytes_of(v), 24);
  const int pos = b.accessor(view, 5126, 3, "VEC3");
  const int nrm = b.accessor(view, 5126, 3, "VEC3", false, 12);
  b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}})}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}, {"rotation", {kS, 0, 0, kS}}}});  // 90° about x
  b.doc["scenes"] = json::array({{{"nodes", {0}}}});
  const GltfScene g = parse(b.gltf());
  ASSERT_TRUE(g.mesh.has_normals());
  // R_x(90°): (x, y, z) → (x, −z, y): the normal (0,0,1) → (0,−1,0), the point (0,1,0) → (0,0,1).
  expect_near(g.mesh.normals[0], {0, -1, 0});
  expect_near(g.mesh.positions[1], {0, 0, 1});
}

TEST(GltfIo, SparseAccessorReplacesElements) {
  GltfBuilder b = triangle_file({});
  const int iv = b.view(bytes_of(std::vector<std::uint8_t>{2, 0, 0, 0}));
  const int vv = b.view(bytes_of(std::vector<float>{0, 0, 7}));
  b.doc["accessors"][0]["sparse"] = {{"count", 1},
                                     {"indices", {{"bufferView", iv}, {"componentType", 5121}}},
                                     {"values", {{"bufferView", vv}}}};
  const GltfScene g = parse(b.gltf());
  expect_near(g.mesh.positions[0], {1, 0, 0});
  expect_near(g.mesh.positions[2], {0, 0, 7});
}

TEST(GltfIo, MirroringNodeKeepsTheFrontFacingOut) {
  const GltfScene g = parse(triangle_file({{"scale", {-1, 1, 1}}}).gltf());
  // The file's triangle faces +z; mirrored in x it must still face +z (its winding reversed).
  const auto f = g.mesh.face(0);
  const Vec3 a = g.mesh.positions[f[0]], b = g.mesh.positions[f[1]], c = g.mesh.positions[f[2]];
  EXPECT_GT(cross(b - a, c - a).z, 0);
}

TEST(GltfIo, GlbContainerReadsTheSameAsJson) {
  const GltfBuilder b = triangle_file({{"translation", {1, 2, 3}}});
  const GltfScene from_json = parse(b.gltf());
  const GltfScene from_glb = parse_gltf(b.glb(), "t.glb", "");
  ASSERT_EQ(from_glb.mesh.vertex_count(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(from_glb.mesh.positions[i], from_json.mesh.positions[i]);
  expect_near(from_glb.mesh.positions[2], {1, 2, 3});
}

TEST(GltfIo, CameraAndPunctualLights) {
  GltfBuilder b = triangle_file({});
  b.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", 2}}}}});
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"] = {{"KHR_lights_punctual",
                          {{"lights", json::array({{{"type", "spot"}, {"color", {1, 0.5, 0}}, {"intensity", 4},
                                                    {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}}})}}}};
  b.doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 10}}});
  b.doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"rotation", {kS, 0, 0, kS}},
                            {"translation", {0, 3, 0}}});
  b.doc["scenes"][0]["nodes"] = {0, 1, 2};
  const GltfScene g = parse(b.gltf());
  ASSERT_TRUE(g.camera);
  expect_near(g.camera->eye, {0, 0, 10});
  expect_near(g.camera->forward, {0, 0, -1});
  EXPECT_NEAR(g.camera->yfov_deg, 0.5 * 180 / 3.14159265358979323846, 1e-9);
  EXPECT_EQ(g.camera->aspect, 2);
  ASSERT_EQ(g.lights.size(), 1u);
  EXPECT_EQ(g.lights[0].type, GltfLight::Type::Spot);
  expect_near(g.lights[0].position, {0, 3, 0});
  expect_near(g.lights[0].direction, {0, 1, 0});  // −z turned 90° about x: (0, −(−1), 0)
  EXPECT_EQ(g.lights[0].intensity, 4);
  EXPECT_TRUE(g.warnings.empty()) << g.warnings[0];
}

TEST(GltfIo, UnsupportedPartsAreOneWarningEach) {
  GltfBuilder b = triangle_file({});
  json points = b.doc["meshes"][0]["primitives"][0];
  points["mode"] = 0;
  b.doc["meshes"][0]["primitives"].push_back(points);
  b.doc["meshes"][0]["primitives"].push_back(points);
  b.doc["extensionsUsed"] = {"EXT_made_up"};
  b.doc["nodes"].push_back({{"mesh", 0}});
  b.doc["scenes"][0]["nodes"] = {0, 1};
  const GltfScene g = parse(b.gltf());
  EXPECT_EQ(g.mesh.face_count(), 2u);
  ASSERT_EQ(g.warnings.size(), 2u);
  EXPECT_NE(g.warnings[0].find("EXT_made_up"), std::string::npos);
  EXPECT_NE(g.warnings[1].find("mode 0"), std::string::npos);
}

TEST(GltfIo, MalformedFilesAreErrorsNamingThePart) {
  GltfBuilder b = triangle_file({});
  b.doc["accessors"][0]["count"] = 4;  // 4 VEC3 floats = 48 bytes from a 36-byte view
  EXPECT_NE(gltf_error(b.gltf()).find("t.gltf: accessors[0]: reads bytes 0 + 48 of a buffer view of 36 bytes"),
            std::string::npos);
  b = triangle_file({});
  b.doc["bufferViews"][1]["byteLength"] = 4000;
  EXPECT_NE(gltf_error(b.gltf()).find("bufferViews[1]"), std::string::npos);
  b = triangle_file({});
  b.doc["accessors"][0]["count"] = 2;  // index 2 then names no vertex
  EXPECT_NE(gltf_error(b.gltf()).find("index 2 is out of range (2 vertices)"), std::string::npos);
  b = triangle_file({{"children", {0}}});
  EXPECT_NE(gltf_error(b.gltf()).find("nodes[0]: is reached twice"), std::string::npos);
  b = triangle_file({});
  b.doc["accessors"][1]["componentType"] = 5126;
  b.doc["accessors"][1]["count"] = 1;
  EXPECT_NE(gltf_error(b.gltf()).find("indices must be of an unsigned integer type"), std::string::npos);
  b = triangle_file({});
  b.doc["accessors"][0]["count"] = 4000000000LL;
  EXPECT_NE(gltf_error(b.gltf()).find("reads bytes 0 + 48000000000 of a buffer view of 36 bytes"), std::string::npos);
  b = triangle_file({});
  b.doc["accessors"][0].erase("bufferView");
  b.doc["accessors"][0]["count"] = 100000000;
  EXPECT_NE(gltf_error(b.gltf()).find("exceeds 4194304 for an accessor without a bufferView"), std::string::npos);
  b = triangle_file({});
  b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 1;  // a SCALAR accessor
  EXPECT_NE(gltf_error(b.gltf()).find("has 1 components per element"), std::string::npos);
  EXPECT_NE(gltf_error("{\"asset\": ").find("t.gltf: "), std::string::npos);
  EXPECT_NE(gltf_error(std::string("glTF\x02\0\0\0\x10\0\0\0xxxx", 16)).find("t.gltf: "), std::string::npos);
  // An external buffer that does not exist is an I/O failure (exit status 1).
  b = triangle_file({});
  json d = b.with_buffer(false);
  d["buffers"][0]["uri"] = "missing.bin";
  EXPECT_NE(gltf_error(d.dump(), 1).find("missing.bin"), std::string::npos);
}

}  // namespace
}  // namespace softgfx
