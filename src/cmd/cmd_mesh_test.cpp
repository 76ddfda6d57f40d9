// softgfx mesh info, in-process: the contract's JSON fields on small hand-written OBJ and PLY
// files whose numbers are counted by hand, errors and exit statuses.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <softgfx/geometry/mesh_io.h>

#include "cmd/cli.h"
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR, SOFTGFX_TEST_BINARY

namespace softgfx::cli {
namespace {

namespace fs = std::filesystem;

struct MeshCliDir {
  fs::path path;
  MeshCliDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("softgfx_meshcli_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~MeshCliDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path / name).string();
    write_file_atomically(p, text);
    return p;
  }
};

struct MeshRun {
  int status;
  std::string out, err;
};

MeshRun mesh_info(const std::string& file, bool json = true) {
  std::ostringstream out, err;
  std::vector<std::string> args{"mesh", "info", file};
  if (json) args.push_back("--json");
  const int s = run(args, out, err);
  return {s, out.str(), err.str()};
}

TEST(MeshInfoCli, ContractFieldsForAnOpenBoxWithExtras) {
  // examples/meshes/open_box.obj: a unit cube without its top (5 quads), plus vertex 9 unused
  // and a degenerate face "f 1 2 1".  By hand: V = 8, E = 12, F = 5, χ = 1; the 4 top edges
  // are the boundary, one loop; a disc: g = (2·1 − 1 − 1)/2 = 0.
  const std::string f = std::string(SOFTGFX_SOURCE_DIR) + "/examples/meshes/open_box.obj";
  const MeshRun r = mesh_info(f);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["edges"], 12);
  EXPECT_EQ(j["faces"], 5);
  EXPECT_EQ(j["euler"], 1);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["boundary_edges"], 4);
  EXPECT_EQ(j["boundary_loops"], 1);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  EXPECT_EQ(j["unreferenced_vertices"], 1);
  EXPECT_EQ(j["degenerate_faces"], 1);
  EXPECT_EQ(j["oriented"], true);
  EXPECT_EQ(j["closed"], false);
  EXPECT_EQ(j["genus"], 0);
  // Exactly one JSON object, one line.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

TEST(MeshInfoCli, GenusNullForNonManifoldPly) {
  // Two triangles sharing only vertex 0 (a bowtie), in ASCII PLY.
  const std::string f = std::string(SOFTGFX_SOURCE_DIR) + "/examples/meshes/bowtie.ply";
  const MeshRun r = mesh_info(f);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 5);
  EXPECT_EQ(j["edges"], 6);
  EXPECT_EQ(j["euler"], 1);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["boundary_loops"], 1);
  EXPECT_TRUE(j["genus"].is_null());
  EXPECT_EQ(j["non_manifold_vertices"], 1);
}

TEST(MeshInfoCli, TextOutput) {
  MeshCliDir dir;
  const std::string f = dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const MeshRun r = mesh_info(f, false);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("euler (V - E + F)      1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("genus                  0"), std::string::npos) << r.out;
}

TEST(MeshInfoCli, Errors) {
  MeshCliDir dir;
  // Missing file: I/O, status 1.
  MeshRun r = mesh_info((dir.path / "none.obj").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err.rfind("softgfx: error: cannot read ", 0), 0u) << r.err;
  // Malformed line: status 2, names file:line.
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n");
  r = mesh_info(bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("bad.obj:4: "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // Unknown format, and missing argument.
  r = mesh_info(dir.write("x.3ds", "solid\n"));
  EXPECT_EQ(r.status, 2);
  std::ostringstream out, err;
  EXPECT_EQ(run({"mesh", "info"}, out, err), 2);
  EXPECT_EQ(run({"mesh", "info", "a.obj", "b.obj"}, out, err), 2);
}

TEST(MeshInfoCli, DocumentedExamplesPrintWhatTheDocsShow) {
  // Every "$ softgfx ..." line of the console blocks in docs/mesh.md, run from the source tree:
  // its output must be the lines that follow it.
  const std::string root = std::string(SOFTGFX_SOURCE_DIR) + "/";
  std::ifstream in(root + "docs/mesh.md");
  ASSERT_TRUE(in) << "docs/mesh.md";
  std::vector<std::pair<std::string, std::string>> examples;  // command, expected output
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      inside = line == "```console";
      continue;
    }
    if (!inside) continue;
    if (line.rfind("$ softgfx ", 0) == 0) examples.push_back({line.substr(10), ""});
    else if (!examples.empty()) examples.back().second += line + "\n";
  }
  ASSERT_GE(examples.size(), 3u);
  for (const auto& [command, expected] : examples) {
    std::vector<std::string> args;
    std::istringstream words(command);
    for (std::string w; words >> w;) args.push_back(w.rfind("examples/", 0) == 0 ? root + w : w);
    std::ostringstream out, err;
    ASSERT_EQ(run(args, out, err), 0) << command << ": " << err.str();
    std::string got = out.str();
    for (std::size_t at; (at = got.find(root)) != std::string::npos;) got.erase(at, root.size());
    EXPECT_EQ(got, expected) << command;
  }
}

}  // namespace
}  // namespace softgfx::cli

namespace softgfx::cli {
namespace {

nlohmann::json mesh_elements(const std::string& file) {
  std::ostringstream out, err;
  const int s = run({"mesh", "info", file, "--elements", "--json"}, out, err);
  EXPECT_EQ(s, 0) << err.str();
  return nlohmann::json::parse(out.str());
}

using MeshEdgeList = std::vector<std::vector<int>>;
MeshEdgeList mesh_edge_list(const nlohmann::json& a) { return a.get<MeshEdgeList>(); }

TEST(MeshInfoCli, ElementsListTheOpenBoxRim) {
  // open_box.obj lacks the face z = 1 (file vertices 5 6 8 7, 0-based 4 5 7 6): its four sides
  // are the one boundary loop; no edge has three faces.
  const auto j = mesh_elements(std::string(SOFTGFX_SOURCE_DIR) + "/examples/meshes/open_box.obj");
  ASSERT_EQ(j["boundary_loop_edges"].size(), 1u);
  EXPECT_EQ(mesh_edge_list(j["boundary_loop_edges"][0]), (MeshEdgeList{{4, 5}, {4, 6}, {5, 7}, {6, 7}}));
  EXPECT_TRUE(j["non_manifold_edge_list"].empty());
  EXPECT_EQ(j["boundary_loops"], 1);  // the counts stay as they were
}

TEST(MeshInfoCli, ElementsListAnEdgeWithThreeTriangles) {
  // Three triangles on the edge 0-1 (apexes 2, 3, 4): it is non-manifold; the six other edges
  // have one face each and meet at 0 and 1, so they form one loop.
  const MeshCliDir d;
  const std::string f = d.write("fin.obj",
                                "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\n"
                                "f 1 2 3\nf 2 1 4\nf 1 2 5\n");
  const auto j = mesh_elements(f);
  EXPECT_EQ(mesh_edge_list(j["non_manifold_edge_list"]), (MeshEdgeList{{0, 1}}));
  ASSERT_EQ(j["boundary_loop_edges"].size(), 1u);
  EXPECT_EQ(mesh_edge_list(j["boundary_loop_edges"][0]), (MeshEdgeList{{0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {1, 4}}));
  // Two separate triangles: two loops of three edges, each its own.
  const auto two = mesh_elements(d.write("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\nf 4 5 6\n"));
  ASSERT_EQ(two["boundary_loop_edges"].size(), 2u);
  EXPECT_EQ(mesh_edge_list(two["boundary_loop_edges"][0]), (MeshEdgeList{{0, 1}, {0, 2}, {1, 2}}));
  EXPECT_EQ(mesh_edge_list(two["boundary_loop_edges"][1]), (MeshEdgeList{{3, 4}, {3, 5}, {4, 5}}));
}

TEST(MeshInfoCli, ElementsOnlyWhenAsked) {
  const MeshRun r = mesh_info(std::string(SOFTGFX_SOURCE_DIR) + "/examples/meshes/open_box.obj");
  EXPECT_EQ(r.out.find("boundary_loop_edges"), std::string::npos);
}

}  // namespace
}  // namespace softgfx::cli
