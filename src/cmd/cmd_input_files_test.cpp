// Input files that are not what they claim, through the commands: PLY files with an element
// declared twice or a Blender header line, and paths naming a FIFO, a device or a directory as
// scene, mesh, material library, texture or SVG.  Each is one stderr line and the contract's
// status (2 malformed, 1 unreadable), promptly: nothing may block on a FIFO or read /dev/zero.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd/cli_test_util.h"

namespace softgfx::cli {
namespace {

using testing::CliResult;
using testing::is_contract_error;
using testing::run_cli;

// The issue's file: 'vertex' declared again after the faces (4 vertices, then 1).
const char* kTwoVertexElements =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 2\nproperty list uchar int vertex_indices\nelement vertex 1\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n5 5 5\n";

class InputFilesCli : public testing::ScratchDirTest {
 protected:
  std::string scene_with_mesh(const std::string& mesh) {
    return write("s.json", R"({"image": {"width": 16, "height": 12}, "objects": [{"type": "mesh", "file": ")" + mesh +
                               R"("}]})");
  }
  // Runs the command on another thread; should it block on a FIFO (the fault guarded against),
  // the FIFO gets a writer that closes at once, which unblocks it, and the test fails instead of
  // hanging.  A hang detector, not a speed assertion.
  CliResult run_without_hanging(const std::vector<std::string>& args, const std::string& fifo) {
    auto pending = std::async(std::launch::async, [args] { return run_cli(args); });
    if (pending.wait_for(std::chrono::seconds(30)) != std::future_status::ready) {
      ADD_FAILURE() << "blocked on " << fifo;
      for (int k = 0; k < 100 && pending.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready; ++k) {
        const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) ::close(fd);
      }
    }
    return pending.get();
  }
  std::string fifo(const std::string& name) {
    const std::string p = path(name);
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
    return p;
  }
};

// `mesh info` refused the file, but `render` crashed (segmentation fault) on it.
TEST_F(InputFilesCli, PlyWithTwoVertexElementsIsExitTwoInEveryCommand) {
  const std::string ply = write("two.ply", kTwoVertexElements);
  const std::string want =
      "softgfx: error: " + ply + ":9: the element of this name is declared a second time (first at line 3)\n";
  const CliResult info = run_cli({"mesh", "info", ply});
  EXPECT_TRUE(is_contract_error(info)) << info.err;
  EXPECT_EQ(info.err, want);
  const CliResult render = run_cli({"render", scene_with_mesh("two.ply"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(render)) << render.err;
  EXPECT_EQ(render.err, "softgfx: error: " + path("s.json") + ": objects[0].file: " + want.substr(16));
  EXPECT_FALSE(std::filesystem::exists(path("o.png")));
  const CliResult traced = run_cli({"render", path("s.json"), "--method", "raytrace", "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(traced)) << traced.err;
  // Faces naming vertices beyond the vertex element, faces first: file and line.
  write("far.ply",
        "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n3 0 1 7\n0 0 0\n1 0 0\n0 1 0\n");
  const CliResult far = run_cli({"render", scene_with_mesh("far.ply"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(far)) << far.err;
  EXPECT_NE(far.err.find("far.ply:10: vertex index 7 out of range (3 vertices)"), std::string::npos) << far.err;
}

TEST_F(InputFilesCli, BlenderPlyHeaderLineIsAWarning) {
  const std::string ply = write("blender.ply",
                                "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, source file: 'x.blend'\n"
                                "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const CliResult info = run_cli({"mesh", "info", ply, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(info.json()["faces"], 1);
  EXPECT_EQ(info.err, "softgfx: warning: " + ply +
                          ":3: skipped an unknown PLY header line (not comment, obj_info, element, property or "
                          "end_header)\n");
  const CliResult render = run_cli({"render", scene_with_mesh("blender.ply"), "-o", path("o.png")});
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_NE(render.err.find("blender.ply:3: skipped an unknown PLY header line"), std::string::npos) << render.err;
}

TEST_F(InputFilesCli, FifoAsSceneMeshOrSvgIsExitOneWithoutBlocking) {
  const std::string scene = fifo("scene.json");
  CliResult r = run_without_hanging({"render", scene, "-o", path("o.png")}, scene);
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: cannot read '" + scene +
                       "': not a regular file (it is a FIFO or pipe); only regular files are read\n");
  const std::string mesh = fifo("mesh.obj");
  r = run_without_hanging({"render", scene_with_mesh("mesh.obj"), "-o", path("o.png")}, mesh);
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find("objects[0].file: cannot read '" + mesh + "': not a regular file"), std::string::npos) << r.err;
  r = run_without_hanging({"mesh", "info", mesh}, mesh);
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  const std::string svg = fifo("d.svg");
  r = run_without_hanging({"render2d", svg, "-o", path("o.png")}, svg);
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find("cannot read '" + svg + "': not a regular file"), std::string::npos) << r.err;
  // A texture (read by the image decoders' reader).
  const std::string tex = fifo("t.png");
  write("tex.json", R"({"image": {"width": 8, "height": 8}, "materials": {"m": {"texture": "t.png"}},
                        "objects": [{"type": "sphere", "material": "m"}]})");
  r = run_without_hanging({"render", path("tex.json"), "-o", path("o.png")}, tex);
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find("cannot read '" + tex + "': not a regular file"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("o.png")));
}

// A mesh path that is a link to /dev/zero was read without end (memory grew until killed).
TEST_F(InputFilesCli, LinkToDevZeroIsExitOne) {
  std::filesystem::create_symlink("/dev/zero", path("zero.obj"));
  const CliResult r = run_cli({"render", scene_with_mesh("zero.obj"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(r, 1)) << r.err;
  EXPECT_NE(r.err.find("cannot read '" + path("zero.obj") + "': not a regular file (it is a character device)"),
            std::string::npos)
      << r.err;
  std::filesystem::create_symlink("/dev/zero", path("zero.json"));
  const CliResult s = run_cli({"render", path("zero.json"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(s, 1)) << s.err;
  // The same device as /dev/stdin would be when standard input is redirected from /dev/zero.
  const CliResult dev = run_cli({"render", "/dev/zero", "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(dev, 1)) << dev.err;
}

// A directory was "malformed JSON" (exit 2) as a scene and "the file has 9223372036854775807
// bytes" as an SVG; it cannot be read, so it is exit status 1 naming the path and the reason.
TEST_F(InputFilesCli, DirectoryIsAnIoError) {
  std::filesystem::create_directory(path("d.json"));
  const CliResult scene = run_cli({"render", path("d.json"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(scene, 1)) << scene.err;
  EXPECT_EQ(scene.err, "softgfx: error: cannot read '" + path("d.json") + "': Is a directory\n");
  std::filesystem::create_directory(path("d.svg"));
  const CliResult svg = run_cli({"render2d", path("d.svg"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(svg, 1)) << svg.err;
  EXPECT_EQ(svg.err, "softgfx: error: cannot read '" + path("d.svg") + "': Is a directory\n");
  std::filesystem::create_directory(path("d.obj"));
  const CliResult mesh = run_cli({"mesh", "info", path("d.obj")});
  EXPECT_TRUE(is_contract_error(mesh, 1)) << mesh.err;
  EXPECT_EQ(mesh.err, "softgfx: error: cannot read '" + path("d.obj") + "': Is a directory\n");
}

// A mesh path naming another file (here a scene) gets no text of that file echoed.
TEST_F(InputFilesCli, MeshErrorsDoNotEchoTheFile) {
  write("not_a_mesh.obj", "{\"secret\": \"value\"}\n");
  const CliResult r = run_cli({"mesh", "info", path("not_a_mesh.obj")});
  EXPECT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_EQ(r.err, "softgfx: error: " + path("not_a_mesh.obj") + ":1: unknown statement (not an OBJ keyword)\n");
  write("bad.json", "{\"objects\": secret}\n");
  const CliResult s = run_cli({"render", path("bad.json"), "-o", path("o.png")});
  EXPECT_TRUE(is_contract_error(s)) << s.err;
  EXPECT_EQ(s.err.find("secret"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("bad.json:1:13: malformed JSON"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace softgfx::cli
