// Scene files from other tools end to end: STL and OFF through mesh info, wireframe and render;
// glTF rendered as a scene of its own and as a mesh object of a JSON scene; `-o FILE.exr` read
// back with the OpenEXR library and compared with the PFM outputs of the same render; bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include "cmd/cli_test_util.h"
#include <softgfx/geometry/detail/gltf_test_util.h>
#include <softgfx/image/image_io.h>
#include <softgfx/scene/scene_json.h>

namespace softgfx::cli::testing {
namespace {

using nlohmann::json;

const char* kCubeOff =
    "OFF\n8 6 12\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

// The unit cube as an ASCII STL: each quad of kCubeOff as two triangles, corners written out.
std::string cube_stl() {
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& q : quads)
    for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s << "facet normal 0 0 0\nouter loop\n";
      for (int v : t) s << "vertex " << p[v][0] << " " << p[v][1] << " " << p[v][2] << "\n";
      s << "endloop\nendfacet\n";
    }
  s << "endsolid cube\n";
  return s.str();
}

class FormatsTest : public ScratchDirTest {};

TEST_F(FormatsTest, StlAndOffCubesAreClosedMeshesThatRender) {
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"cube.stl", cube_stl()}, {"cube.off", kCubeOff}}) {
    const std::string file = write(name, text);
    const json info = run_json({"mesh", "info", file});
    EXPECT_EQ(info["vertices"], 8) << name;
    EXPECT_EQ(info["closed"], true) << name;
    EXPECT_EQ(info["oriented"], true) << name;
    EXPECT_EQ(info["euler"], 2) << name;
    EXPECT_EQ(info["triangles"], 12) << name;
    if (!image_files_available()) continue;
    const json r = run_json({"render", file, "-o", path(name + ".png"), "--width", "40", "--height", "30"});
    EXPECT_EQ(r["triangles"], 12) << name;
    const Image img = load_image_file(path(name + ".png"));
    const Rgba c = img.row(15)[20];  // the cube fills the middle of the fitted view
    EXPECT_GT(c.r + c.g + c.b, 0.1f) << name;
    const CliResult w = run_cli({"wireframe", file, "-o", path(name + ".wire.png"), "--width", "40", "--height", "30"});
    EXPECT_EQ(w.status, 0) << w.err;
  }
}

// A quad of two triangles facing +z (x, y in [−1, 1]) with one material of base colour
// (1, 0.5, 0.25), metallic 0, and a camera 4 in front of it looking at it.
test::GltfBuilder quad_with_camera() {
  test::GltfBuilder b;
  const int pos = b.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3", 3);
  const int idx = b.accessor(b.view(test::bytes_of(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3})), 5123, 6, "SCALAR");
  b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"material", 0}}})}}});
  b.doc["materials"] = json::array({{{"name", "orange"},
                                     {"pbrMetallicRoughness",
                                      {{"baseColorFactor", {1, 0.5, 0.25, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 0.5}}}}});
  b.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
  b.doc["nodes"] = json::array({{{"mesh", 0}}, {{"camera", 0}, {"translation", {0, 0, 4}}}});
  b.doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
  return b;
}

TEST_F(FormatsTest, GlbRendersWithItsCameraAndADefaultLight) {
  if (!image_files_available()) GTEST_SKIP();
  const std::string file = path("quad.glb");
  std::ofstream(file, std::ios::binary) << quad_with_camera().glb();
  const CliResult r = run_cli({"render", file, "-o", path("quad.png"), "--width", "40", "--height", "30", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.json()["triangles"], 2);
  EXPECT_NE(r.err.find("no KHR_lights_punctual lights: a default light is used"), std::string::npos) << r.err;
  const Image img = load_image_file(path("quad.png"));
  const Rgba c = img.row(15)[20];
  // The quad's colour is (1, 0.5, 0.25): lit, red above green above blue, in that ratio (the
  // diffuse and ambient terms scale the channels alike; the dielectric highlight is grey).
  EXPECT_GT(c.r, c.g);
  EXPECT_GT(c.g, c.b);
  EXPECT_GT(c.b, 0.0f);
  const Rgba corner = img.row(0)[0];  // outside the quad (it spans 2 of the 2·4·tan(0.4) = 3.38 visible)
  EXPECT_EQ(corner.r + corner.g + corner.b, 0.0f);
  // mesh info reads the same file: 4 vertices, 2 triangles, one open boundary loop.
  const json info = run_json({"mesh", "info", file});
  EXPECT_EQ(info["faces"], 2);
  EXPECT_EQ(info["boundary_loops"], 1);
}

TEST_F(FormatsTest, GltfMeshObjectInAJsonSceneTakesItsMaterials) {
  std::ofstream(path("quad.gltf")) << quad_with_camera().gltf();
  const std::string scene = write("s.json", R"JSON({"camera": {"eye": [0, 0, 5]},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],
    "objects": [{"type": "mesh", "file": "quad.gltf", "transform": "translate(0,1,0)"}]})JSON");
  const SceneLoad s = load_scene(scene);
  ASSERT_EQ(s.scene.objects.size(), 1u);  // one part: the faces of material "orange"
  const Material& m = s.scene.materials[s.scene.objects[0].material];
  EXPECT_EQ(m.name, "quad.gltf:orange");
  EXPECT_EQ(m.model, ReflectionModel::CookTorrance);
  EXPECT_EQ(m.color.g, 0.5);
  EXPECT_DOUBLE_EQ(m.roughness, 0.25);  // roughness² of 0.5
  const MeshBounds b = world_bounds(s.scene);
  EXPECT_NEAR(b.hi.y, 2, 1e-12);  // the object's transform applies on top of the file's nodes
  bool told = false;
  for (const std::string& w : s.warnings) told = told || w.find("cameras and lights are not used") != std::string::npos;
  EXPECT_TRUE(told);
}

// The channels of an EXR file, read with the OpenEXR library.
std::map<std::string, std::vector<float>> read_exr(const std::string& file, int& w, int& h) {
  Imf::InputFile in(file.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  w = dw.max.x - dw.min.x + 1;
  h = dw.max.y - dw.min.y + 1;
  std::map<std::string, std::vector<float>> out;
  Imf::FrameBuffer fb;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    auto& v = out[it.name()];
    v.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1.0f);
    fb.insert(it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float), sizeof(float) * w));
  }
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return out;
}

TEST_F(FormatsTest, ExrHoldsTheLinearColoursAndTheDepths) {
  if (!image_files_available()) GTEST_SKIP();
  for (const char* method : {"raster", "raytrace"}) {
    const std::string exr = path(std::string(method) + ".exr"), pfm = path("c.pfm"), depth = path("d.pfm");
    const std::vector<std::string> common = {"render", "--scene", "cornell", "--width", "24", "--height", "18", "--method", method};
    auto with = [&](std::vector<std::string> extra) {
      std::vector<std::string> a = common;
      a.insert(a.end(), extra.begin(), extra.end());
      return a;
    };
    ASSERT_EQ(run_cli(with({"-o", exr})).status, 0);
    ASSERT_EQ(run_cli(with({"-o", pfm, "--depth-out", depth})).status, 0);
    int w = 0, h = 0;
    const auto ch = read_exr(exr, w, h);
    ASSERT_EQ(w, 24);
    ASSERT_EQ(h, 18);
    ASSERT_EQ(ch.size(), 4u);  // B, G, R, Z
    const Image colour = read_pfm(pfm);
    int wd = 0, hd = 0;
    const std::vector<float> z = read_pfm_gray(depth, wd, hd);
    ASSERT_EQ(z.size(), 24u * 18u);
    int far = 0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * 24 + static_cast<std::size_t>(i);
        EXPECT_EQ(ch.at("R")[k], colour.row(j)[i].r) << method << " " << i << "," << j;
        EXPECT_EQ(ch.at("G")[k], colour.row(j)[i].g);
        EXPECT_EQ(ch.at("B")[k], colour.row(j)[i].b);
        EXPECT_EQ(ch.at("Z")[k], z[k]);
        far += std::isinf(z[k]) ? 1 : 0;
      }
    EXPECT_LT(far, 24 * 18);  // the room fills most of the view
  }
  // A wireframe has no depths: its EXR carries R, G, B only.
  int w = 0, h = 0;
  ASSERT_EQ(run_cli({"render", "--scene", "cornell", "--width", "16", "--height", "12", "--method", "wireframe", "-o",
                     path("w.exr")})
                .status,
            0);
  EXPECT_EQ(read_exr(path("w.exr"), w, h).count("Z"), 0u);
}

TEST_F(FormatsTest, BadFilesAreOneLineErrorsAndLeaveNoOutput) {
  const std::string out = path("never.png");
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"bad.glb", std::string("glTF\x02\0\0\0\xff\xff\0\0", 12)},
        {"bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"scenes\": [{\"nodes\": [5]}]}"},
        {"bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n"},
        {"bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"}}) {
    const std::string file = path(name);
    std::ofstream(file, std::ios::binary) << text;
    const CliResult r = run_cli({"render", file, "-o", out});
    EXPECT_TRUE(is_contract_error(r)) << name << ": " << r.status << " " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_TRUE(is_contract_error(run_cli({"mesh", "info", file}))) << name;
  }
}

}  // namespace
}  // namespace softgfx::cli::testing
