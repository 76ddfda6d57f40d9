// softgfx mesh share, in-process: the shares of K ranks of a hand-written OBJ cover its
// triangles and faces, an OBJ is streamed and a PLY read whole, and bad arguments or files are
// the contract's one-line errors.
#include <gtest/gtest.h>

#include "cmd/cli_test_util.h"
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR

namespace softgfx::cli {
namespace {

using testing::is_contract_error;
using testing::run_cli;
using testing::run_json;

class MeshShareCli : public testing::ScratchDirTest {};

// Two quads and a triangle: 5 triangles, 3 faces, 7 positions.
const char* const kQuads = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 0 0\nf 1 2 3 4\nf 2 5 6 3\nf 5 7 6\n";

TEST_F(MeshShareCli, TheRanksSharesCoverTheTriangles) {
  const std::string obj = write("quads.obj", kQuads);
  std::size_t next = 0;
  for (int r = 0; r < 2; ++r) {
    const nlohmann::json j = run_json({"mesh", "share", obj, "--rank", std::to_string(r), "--ranks", "2"});
    EXPECT_EQ(j["file_triangles"], 5);
    EXPECT_EQ(j["file_faces"], 3);
    EXPECT_EQ(j["file_positions"], 7);
    EXPECT_EQ(j["streamed"], true);
    EXPECT_EQ(j["triangles"][0], next);  // [⌊5r/2⌋, ⌊5(r+1)/2⌋): [0, 2) and [2, 5)
    next = j["triangles"][1];
    EXPECT_GT(j["peak_rss_bytes"].get<std::uint64_t>(), 0u);
  }
  EXPECT_EQ(next, 5u);
  // Rank 1's triangles 2 … 4 are those of the second quad and the triangle: faces 1 and 2, over
  // positions 2, 3, 5, 6, 7 (1-based: 2 5 6 3 and 5 7 6).
  const nlohmann::json j = run_json({"mesh", "share", obj, "--rank", "1", "--ranks", "2"});
  EXPECT_EQ(j["faces"], nlohmann::json::array({1, 3}));
  EXPECT_EQ(j["positions"], 5);
  const nlohmann::json w = run_json({"mesh", "share", obj, "--rank", "1", "--ranks", "2", "--whole"});
  EXPECT_EQ(w["faces"], j["faces"]);
  EXPECT_EQ(w["positions"], j["positions"]);
  const testing::CliResult text = run_cli({"mesh", "share", obj, "--rank", "1", "--ranks", "2"});
  EXPECT_EQ(text.status, 0);
  EXPECT_EQ(text.out, obj + ": rank 1 of 2: triangles 2 .. 5 of 5, faces 1 .. 3 of 3, 5 of 7 positions (streamed)\n");
}

TEST_F(MeshShareCli, APlyIsReadWhole) {
  const nlohmann::json j =
      run_json({"mesh", "share", std::string(SOFTGFX_SOURCE_DIR) + "/examples/meshes/bowtie.ply", "--ranks", "3"});
  EXPECT_EQ(j["streamed"], false);
}

TEST_F(MeshShareCli, BadArgumentsAndFilesAreOneLineErrors) {
  const std::string obj = write("quads.obj", kQuads);
  EXPECT_TRUE(is_contract_error(run_cli({"mesh", "share", obj, "--rank", "2", "--ranks", "2"})));
  EXPECT_TRUE(is_contract_error(run_cli({"mesh", "share", obj, "--ranks", "0"})));
  const std::string bad = write("bad.obj", "v 0 0 0\nf 1 2 3\n");
  const testing::CliResult r = run_cli({"mesh", "share", bad, "--ranks", "2"});
  EXPECT_TRUE(is_contract_error(r)) << r.err;
  EXPECT_NE(r.err.find("bad.obj:2: vertex index 2 out of range"), std::string::npos) << r.err;
  EXPECT_TRUE(is_contract_error(run_cli({"mesh", "share", path("missing.obj")}), 1));
}

}  // namespace
}  // namespace softgfx::cli
