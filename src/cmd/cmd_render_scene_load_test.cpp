// render's scene loading as the user meets it: a bare OBJ/PLY renders with a fitted camera and a
// default light; a scene's warnings reach stderr even when the scene then fails; an unlit scene is
// said to render black.
#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"

#include <softgfx/image/image_io.h>

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;

class RenderSceneLoad : public testing::ScratchDirTest {};

// Non-black pixels, and whether any lies on the image border (the object cut by the frame).
std::pair<int, bool> lit_pixels(const Image& img) {
  int lit = 0;
  bool on_border = false;
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i) {
      const Rgba& p = img.at(i, j);
      if (p.r + p.g + p.b > 0) {
        ++lit;
        on_border = on_border || i == 0 || j == 0 || i == img.width() - 1 || j == img.height() - 1;
      }
    }
  return {lit, on_border};
}

TEST_F(RenderSceneLoad, ObjFileRendersWithAFittedCameraAndALight) {
  // A closed tetrahedron far from the origin and of an odd size: only a fitted camera sees it.
  const std::string obj = write("tet.obj",
                                "v 100 50 -20\nv 104 50 -20\nv 100 56 -20\nv 100 50 -12\n"
                                "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  for (const char* method : {"raster", "raytrace"}) {
    auto r = run_cli({"render", obj, "--method", method, "--width", "80", "--height", "60", "-o", path("t.png"), "--quiet"});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    const auto [lit, on_border] = lit_pixels(read_image(path("t.png")));
    EXPECT_GT(lit, 80 * 60 / 20) << method << ": the mesh should fill a good part of the image";
    EXPECT_FALSE(on_border) << method << ": the mesh should lie inside the image";
  }
}

TEST_F(RenderSceneLoad, PlyFileRendersToo) {
  const std::string ply = write("q.ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  auto r = run_cli({"render", ply, "--width", "40", "--height", "30", "-o", path("p.png"), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(lit_pixels(read_image(path("p.png"))).first, 0);
}

TEST_F(RenderSceneLoad, MalformedObjIsExitTwoNotAJsonError) {
  auto r = run_cli({"render", write("bad.obj", "v 0 0 0\nf 1 2 3\n"), "-o", path("b.png")});
  ASSERT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err.find("JSON"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out of range (1 vertex defined so far)"), std::string::npos) << r.err;
  r = run_cli({"render", write("bad2.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), "-o", path("b.png")});
  EXPECT_NE(r.err.find("(2 vertices defined so far)"), std::string::npos) << r.err;
}

TEST_F(RenderSceneLoad, WarningsAreShownWhenTheSceneThenFails) {
  // "radus" is unknown (a warning, and the likely cause); the scene then fails on its material.
  const std::string scene =
      write("s.json", R"({"objects": [{"type": "sphere", "radus": 2, "material": "nosuch"}]})");
  auto r = run_cli({"render", scene, "-o", path("s.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("softgfx: warning: " + scene + ": objects[0].radus"), std::string::npos) << r.err;
  const auto error_at = r.err.find("softgfx: error: ");
  ASSERT_NE(error_at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n', error_at), r.err.size() - 1) << "the error is the last line: " << r.err;
  EXPECT_NE(r.err.find("unknown material 'nosuch'"), std::string::npos) << r.err;
}

TEST_F(RenderSceneLoad, UnlitSceneWarnsThatItWillBeBlack) {
  const std::string dark = write("dark.json", R"({"objects": [{"type": "sphere"}]})");
  auto r = run_cli({"render", dark, "--width", "16", "--height", "12", "-o", path("d.png"), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("softgfx: warning: " + dark + ": the scene has no lights, no ambient light"), std::string::npos)
      << r.err;
  // An ambient term (or a light, or an emitter) is light enough.
  for (const char* lit : {R"({"ambient": [0.2, 0.2, 0.2], "objects": [{"type": "sphere"}]})",
                          R"({"lights": [{"type": "point", "position": [0, 0, 5]}], "objects": [{"type": "sphere"}]})",
                          R"({"materials": {"lamp": {"emission": [1, 1, 1]}}, "objects": [{"type": "sphere", "material": "lamp"}]})"}) {
    r = run_cli({"render", write("lit.json", lit), "--width", "16", "--height", "12", "-o", path("l.png"), "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("no lights"), std::string::npos) << lit << "\n" << r.err;
  }
}

TEST_F(RenderSceneLoad, UnlitSceneDoesNotWarnForWireframe) {
  // A wireframe draws edges, never shading: a scene without light is no reason to warn.  The same
  // scene still warns for the shading methods (--json lists the warnings too).
  const std::string dark = write("dark.json", R"({"objects": [{"type": "sphere"}]})");
  auto r = run_cli({"render", dark, "--method", "wireframe", "--width", "16", "--height", "12", "-o", path("w.png"),
                    "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("no lights"), std::string::npos) << r.err;
  r = run_cli({"render", dark, "--method", "wireframe", "--width", "16", "--height", "12", "-o", path("w.png"),
               "--quiet", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("no lights"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("no lights"), std::string::npos) << r.err;
  for (const char* method : {"raster", "raytrace"}) {
    r = run_cli({"render", dark, "--method", method, "--width", "16", "--height", "12", "-o", path("s.png"), "--quiet"});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    EXPECT_NE(r.err.find("softgfx: warning: " + dark + ": the scene has no lights"), std::string::npos) << method << ": " << r.err;
  }
}

TEST_F(RenderSceneLoad, RelativeMissingFileNamesTheAbsolutePathAndTheReason) {
  const auto old = std::filesystem::current_path();
  std::filesystem::current_path(dir_);
  auto r = run_cli({"render", "missing.json", "-o", "m.png"});
  std::filesystem::current_path(old);
  ASSERT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: cannot read 'missing.json' (" + (dir_ / "missing.json").string() +
                       "): No such file or directory\n");
}

TEST_F(RenderSceneLoad, UnwritableRelativeOutputNamesTheAbsolutePath) {
  const auto old = std::filesystem::current_path();
  std::filesystem::current_path(dir_);
  auto r = run_cli({"render", "--scene", "cornell", "-o", "nodir/x.png"});
  std::filesystem::current_path(old);
  ASSERT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find("'nodir/x.png' (" + (dir_ / "nodir/x.png").string() + ")"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace softgfx::cli
