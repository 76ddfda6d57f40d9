// keep_triangle_share on two small meshes: the range counts triangles across meshes in order, the
// kept triangles keep their vertices' values (compacted in first-use order) and per-triangle data;
// and prepare_mesh_share against cutting the whole prepared scene.
#include <softgfx/render/detail/draw_share.h>

#include <gtest/gtest.h>

#include <softgfx/scene/scene_json.h>
#include <softgfx/util/parallel.h>
#include "softgfx_test_paths.h"  // SOFTGFX_SOURCE_DIR

namespace softgfx::raster_detail {
namespace {

MeshData strip(int triangles, float tag) {
  MeshData md;
  for (int v = 0; v < triangles + 2; ++v) {
    md.positions.push_back({static_cast<float>(v), tag, 0});
    md.normals.push_back({0, 0, tag});
  }
  for (int t = 0; t < triangles; ++t) {
    const auto u = static_cast<std::uint32_t>(t);
    md.triangles.push_back({u, u + 1, u + 2});
    md.face_normals.push_back({0, 0, static_cast<float>(t)});
    md.curved.push_back(static_cast<std::uint8_t>(t));
  }
  return md;
}

TEST(DrawShare, KeepsARangeOfTrianglesAcrossMeshes) {
  std::vector<MeshData> meshes{strip(3, 1), strip(2, 2)};
  // Triangles 0, 1, 2 are mesh 0's; 3, 4 mesh 1's.  [2, 4): mesh 0's last and mesh 1's first.
  keep_triangle_share(meshes, 2, 4);
  ASSERT_EQ(meshes[0].triangles.size(), 1u);
  EXPECT_EQ(meshes[0].triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  ASSERT_EQ(meshes[0].positions.size(), 3u);  // vertices 2, 3, 4 of the strip
  EXPECT_EQ(meshes[0].positions[0].x, 2.0f);
  EXPECT_EQ(meshes[0].positions[2].x, 4.0f);
  EXPECT_EQ(meshes[0].normals.size(), 3u);
  EXPECT_EQ(meshes[0].face_normals[0].z, 2.0f);
  EXPECT_EQ(meshes[0].curved[0], 2);
  ASSERT_EQ(meshes[1].triangles.size(), 1u);
  EXPECT_EQ(meshes[1].positions.size(), 3u);
  EXPECT_EQ(meshes[1].positions[0].x, 0.0f);
  EXPECT_EQ(meshes[1].positions[0].y, 2.0f);
}

TEST(DrawShare, AnEmptyShareKeepsTheMeshesButNoTriangles) {
  std::vector<MeshData> meshes{strip(3, 1), strip(2, 2)};
  const std::size_t before = mesh_bytes(meshes);
  keep_triangle_share(meshes, 5, 5);
  EXPECT_EQ(meshes.size(), 2u);
  for (const MeshData& md : meshes) {
    EXPECT_TRUE(md.triangles.empty());
    EXPECT_TRUE(md.positions.empty());
  }
  EXPECT_EQ(mesh_bytes(meshes), 0u);
  // 5 + 4 vertices × 2 Vec3f, 5 triangles × (3 indices + a face normal + a flag).
  EXPECT_EQ(before, 9 * 24 + 5 * (12 + 12 + 1));
}

// A share prepared alone is the whole prepared scene cut to the share, array for array, on a
// scene whose shares cut through meshes with computed normals (docs/scenes/depth-shares.json).
TEST(DrawShare, PreparingAShareAloneEqualsCuttingTheWholePreparedScene) {
  const Scene scene = load_scene(std::string(SOFTGFX_SOURCE_DIR) + "/docs/scenes/depth-shares.json").scene;
  RasterOptions o;
  o.shading = ShadingMode::Hybrid;
  ThreadPool pool(2);
  const std::vector<MeshData> whole = prepare_meshes(scene, o, pool);
  std::size_t t = 0;
  for (const MeshData& md : whole) t += md.triangles.size();
  for (int k = 1; k <= 5; ++k)
    for (int s = 0; s < k; ++s) {
      std::vector<MeshData> cut = whole;
      keep_triangle_share(cut, t * static_cast<std::size_t>(s) / static_cast<std::size_t>(k),
                          t * static_cast<std::size_t>(s + 1) / static_cast<std::size_t>(k));
      std::size_t total = 0;
      const std::vector<MeshData> alone = prepare_mesh_share(scene, o, pool, s, k, total);
      EXPECT_EQ(total, t);
      ASSERT_EQ(alone.size(), cut.size());
      for (std::size_t m = 0; m < cut.size(); ++m) {
        const std::string what = "mesh " + std::to_string(m) + ", share " + std::to_string(s) + " of " + std::to_string(k);
        EXPECT_EQ(alone[m].positions, cut[m].positions) << what;
        EXPECT_EQ(alone[m].normals, cut[m].normals) << what;
        EXPECT_EQ(alone[m].uvs, cut[m].uvs) << what;
        EXPECT_EQ(alone[m].triangles, cut[m].triangles) << what;
        EXPECT_EQ(alone[m].face_normals, cut[m].face_normals) << what;
        EXPECT_EQ(alone[m].curved, cut[m].curved) << what;
        EXPECT_EQ(alone[m].material, cut[m].material) << what;
        EXPECT_EQ(alone[m].closed, cut[m].closed) << what;
      }
    }
}

}  // namespace
}  // namespace softgfx::raster_detail
