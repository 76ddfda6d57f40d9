// Ranks (as threads) that each read only their share of a scene's mesh files prepare exactly the
// triangles a rank of the whole scene prepares: every kept triangle's corners, normals and
// per-triangle data bit for bit, the whole meshes' closedness and bounds, and about 1/K of the
// mesh files' faces held.
#include <softgfx/distribute/scene_share.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <softgfx/distribute/thread_world.h>
#include <softgfx/render/detail/draw_share.h>
#include <softgfx/scene/scene_json.h>
#include <softgfx/util/parallel.h>

namespace softgfx::distribute {
namespace {

// A closed torus of n × m quads (OBJ text) and an open hill of triangles with a crease (OBJ
// text, its peak a cone's tip): one closed and one open mesh, smooth and creased normals.
std::string scene_share_torus_obj(int n, int m) {
  std::string s;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      s += "v " + std::to_string((2 + 0.6 * std::cos(v)) * std::cos(u)) + " " + std::to_string(0.6 * std::sin(v)) + " " +
           std::to_string(-(2 + 0.6 * std::cos(v)) * std::sin(u)) + "\n";
    }
  auto at = [&](int i, int j) { return std::to_string((j % m) * n + (i % n) + 1); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) s += "f " + at(i, j) + " " + at(i + 1, j) + " " + at(i + 1, j + 1) + " " + at(i, j + 1) + "\n";
  return s;
}

std::string scene_share_cone_obj(int n) {
  std::string s = "v 0 1 0\n";
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    s += "v " + std::to_string(std::cos(a)) + " 0 " + std::to_string(std::sin(a)) + "\n";
  }
  for (int i = 0; i < n; ++i) s += "f 1 " + std::to_string((i + 1) % n + 2) + " " + std::to_string(i + 2) + "\n";
  return s;
}

TEST(SceneShare, RanksReadingSharesPrepareTheWholeScenesShareBitForBit) {
  const auto dir = std::filesystem::temp_directory_path() / "softgfx_scene_share_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "torus.obj") << scene_share_torus_obj(24, 12);
  std::ofstream(dir / "cone.obj") << scene_share_cone_obj(40);
  const std::string scene_file = (dir / "scene.json").string();
  std::ofstream(scene_file) << R"json({"camera": {"eye": [0, 3, 5], "target": [0, 0, 0]},
    "lights": [{"type": "point", "position": [1, 3, 1]}],
    "materials": {"clay": {"color": [0.8, 0.6, 0.4]}},
    "objects": [{"type": "sphere", "radius": 0.3, "material": "clay"},
                {"type": "mesh", "file": "torus.obj", "material": "clay", "transform": "scale(0.5, 0.5, 0.5)"},
                {"type": "mesh", "file": "cone.obj", "crease_angle": 30, "material": "clay",
                 "transform": "translate(0, 1, 0)"},
                {"type": "mesh", "file": "torus.obj", "material": "clay", "transform": "translate(0, -1, 0)"}]})json";
  const Scene whole = load_scene(scene_file).scene;
  RenderOptions options;
  ThreadPool pool(1);
  const RasterOptions ro = render_raster_options(options);
  const std::size_t mesh_triangles = 2 * 2 * 24 * 12 + 40;
  EXPECT_EQ(mesh_triangles_held(whole), mesh_triangles);
  for (int k = 1; k <= 4; ++k) {
    std::vector<std::size_t> held(static_cast<std::size_t>(k));
    std::size_t scene_triangles = 0;  // T (the sphere's and the meshes')
    run_ranks(k, [&](Communicator& c) {
      Scene mine = load_scene_for_shares(scene_file).scene;
      // Only counted at first: no mesh file's faces are held, and the bounds are already the whole's.
      EXPECT_EQ(mesh_triangles_held(mine), 0u);
      EXPECT_EQ(world_bounds(mine).lo, world_bounds(whole).lo);
      EXPECT_EQ(world_bounds(mine).hi, world_bounds(whole).hi);
      read_scene_share(c, mine, options);
      held[static_cast<std::size_t>(c.rank())] = mesh_triangles_held(mine);
      std::size_t total_whole = 0, total_mine = 0;
      ThreadPool rank_pool(1);
      const std::vector<raster_detail::MeshData> a =
          raster_detail::prepare_mesh_share(whole, ro, rank_pool, c.rank(), k, total_whole);
      const std::vector<raster_detail::MeshData> b =
          raster_detail::prepare_mesh_share(mine, ro, rank_pool, c.rank(), k, total_mine);
      EXPECT_EQ(total_mine, total_whole);
      if (c.rank() == 0) scene_triangles = total_whole;
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t m = 0; m < a.size(); ++m) {
        EXPECT_EQ(a[m].closed, b[m].closed) << "object " << m;
        ASSERT_EQ(a[m].triangles.size(), b[m].triangles.size()) << "object " << m << ", K " << k;
        EXPECT_EQ(a[m].face_normals, b[m].face_normals);
        EXPECT_EQ(a[m].curved, b[m].curved);
        for (std::size_t t = 0; t < a[m].triangles.size(); ++t)
          for (std::size_t v = 0; v < 3; ++v) {
            EXPECT_EQ(a[m].positions[a[m].triangles[t][v]], b[m].positions[b[m].triangles[t][v]]);
            EXPECT_EQ(a[m].normals[a[m].triangles[t][v]], b[m].normals[b[m].triangles[t][v]]);
          }
      }
    });
    // The shares' faces cover the meshes (a quad cut by a boundary is held by both ranks), each
    // at most its share of the scene's T and a cut quad's other triangle at either end.
    std::size_t sum = 0;
    for (std::size_t h : held) {
      sum += h;
      EXPECT_LE(h, (scene_triangles + static_cast<std::size_t>(k) - 1) / static_cast<std::size_t>(k) + 2) << "K " << k;
    }
    EXPECT_GE(sum, mesh_triangles);
    EXPECT_LE(sum, mesh_triangles + 3 * static_cast<std::size_t>(k));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace softgfx::distribute
