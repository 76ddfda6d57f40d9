// The share reader's count of a mesh file's triangles against the tessellation's: what sort-last
// rendering deals its shares in (tessellated_triangle_count), learnt from the file's first pass.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>
#include <algorithm>
#include <span>

#include <softgfx/geometry/mesh_share.h>
#include <softgfx/geometry/obj_io.h>
#include <softgfx/geometry/ply_io.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/util/format.h>

namespace softgfx {
namespace {

std::size_t tessellation_count_of(const Mesh& m) {
  SceneObject o;
  o.shape = MeshShape{"", std::make_shared<const Mesh>(m)};
  return tessellated_triangle_count(o, {});
}

// Checks the streamed summary, the whole mesh's count and the tessellation's agree, and are `by_hand`.
void expect_drawn_counts(const std::string& text, std::size_t by_hand, bool streamed, const std::string& what) {
  const Mesh whole = parse_obj(text, "t.obj");
  const MeshShare s = parse_obj_share(text, "t.obj", 0, 0);
  EXPECT_EQ(s.whole.streamed, streamed) << what;
  EXPECT_EQ(s.whole.drawn_triangles, by_hand) << what;
  EXPECT_EQ(drawn_triangle_count(whole), by_hand) << what;
  EXPECT_EQ(tessellation_count_of(whole), by_hand) << what;
}

const char* const kDrawnCountPositions = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 0 0\n";

TEST(MeshShareCount, TrianglesWithTwoCornersAtOnePositionAreNotDrawn) {
  // Five faces, Σ(n − 2) = 5; the two with a corner repeated are not drawn (computed normals:
  // corners at one position are one vertex).
  expect_drawn_counts(std::string(kDrawnCountPositions) + "f 1 2 3\nf 2 4 3\nf 1 1 3\nf 2 5 5\nf 2 5 4\n", 3, true, "positions only");
}

TEST(MeshShareCount, TextureCoordinatesAtEveryCornerTellCornersApart) {
  const std::string vt = "vt 0 0\nvt 1 0\nvt 0 1\n";
  // Every corner has a texture coordinate: `f 1/1 1/2 3/3` has three vertices (drawn), `f 2/2
  // 2/2 4/3` two (not drawn).
  expect_drawn_counts(std::string(kDrawnCountPositions) + vt + "f 1/1 2/2 3/3\nf 1/1 1/2 3/3\nf 2/2 2/2 4/3\n", 2, true, "every uv");
  // One corner without one: texture coordinates are not taken, and only positions tell corners apart.
  expect_drawn_counts(std::string(kDrawnCountPositions) + vt + "f 1/1 2/2 3/3\nf 1/1 1/2 3/3\nf 2 5 4\n", 2, true, "some uv");
}

TEST(MeshShareCount, FileNormalsAtEveryCornerTellCornersApart) {
  const std::string vn = "vn 0 0 1\nvn 0 1 0\n";
  expect_drawn_counts(std::string(kDrawnCountPositions) + vn + "f 1//1 2//1 3//1\nf 1//1 1//2 3//1\nf 2//1 2//1 4//2\n", 2, true,
                "every normal");
}

TEST(MeshShareCount, PolygonsCountTheirTriangles) {
  // A quad and a pentagon (2 + 3 triangles) whose positions differ: all drawn, streamed.
  expect_drawn_counts(std::string(kDrawnCountPositions) + "f 1 2 4 3\nf 1 5 4 3 2\n", 5, true, "polygons");
  // A quad that repeats a position: its ear clipping decides, so the file is read whole. Its
  // triangles are (1 2 2) and one of three positions: one drawn, and the triangle beside it.
  expect_drawn_counts(std::string(kDrawnCountPositions) + "f 1 2 2 3\nf 2 5 4\n", 2, false, "repeated corner");
}

TEST(MeshShareCount, BinaryPlyCountsAsTheTessellation) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.add_face({0, 1, 2});
  m.add_face({1, 1, 3});  // not drawn
  m.add_face({1, 3, 2});
  m.add_face({0, 1, 3, 2});
  for (const bool normals : {false, true}) {
    if (normals) {
      m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
      m.normal_indices = m.position_indices;  // per vertex, as PLY holds them
    }
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "softgfx_mesh_share_count.ply";
    write_ply(m, path.string(), PlyFormat::BinaryLittleEndian);
    const MeshFileSummary s = summarize_mesh_file(path.string());
    std::filesystem::remove(path);
    EXPECT_TRUE(s.streamed);
    EXPECT_EQ(s.triangles, 5u);
    EXPECT_EQ(s.drawn_triangles, 4u) << normals;
    EXPECT_EQ(tessellation_count_of(m), 4u) << normals;
  }
}

// A mesh whose triangles are not all drawn, in shares counted as the tessellation draws them:
// with K shares, share r holds the faces of drawn triangles [⌊rD/K⌋, ⌊(r+1)D/K⌋), streamed as cut
// from the whole mesh, and the share's own mesh draws exactly its faces' drawn triangles.
TEST(MeshShareCount, SharesInDrawnTrianglesHoldTheirTriangles) {
  std::string text = "vt 0 0\nvt 1 0\nvt 0 1\n";
  const int n = 6;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) text += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
  auto at = [&](int i, int j) { return std::to_string(1 + j * (n + 1) + i); };
  std::size_t by_hand = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 3 == 0) {
        text += "f " + at(i, j) + "/1 " + at(i + 1, j) + "/2 " + at(i + 1, j + 1) + "/3 " + at(i, j + 1) + "/1\n";
        by_hand += 2;
      } else {
        text += "f " + at(i, j) + "/1 " + at(i + 1, j) + "/2 " + at(i + 1, j + 1) + "/3\n";
        // Every other cell's second triangle has two corners at one vertex (not drawn); the
        // rest, two corners at one position with two texture coordinates (drawn).
        text += "f " + at(i, j) + "/1 " + at(i + 1, j + 1) + "/3 " + at(i + 1, j + 1) + "/" + ((i % 2) ? "3" : "2") + "\n";
        by_hand += (i % 2) ? 1 : 2;
      }
    }
  const Mesh whole = parse_obj(text, "grid.obj");
  ASSERT_EQ(tessellation_count_of(whole), by_hand);
  const VertexNormalOptions normals{NormalWeighting::Area, 180.0};
  for (std::size_t k = 1; k <= 4; ++k) {
    std::size_t covered = 0;
    for (std::size_t r = 0; r < k; ++r) {
      const std::size_t first = by_hand * r / k, end = by_hand * (r + 1) / k;
      const MeshShare s = parse_obj_share(text, "grid.obj", first, end, normals, TriangleCounting::Drawn);
      const MeshShare cut = mesh_share_of(whole, first, end, normals, TriangleCounting::Drawn);
      EXPECT_TRUE(s.whole.streamed);
      EXPECT_EQ(s.whole.drawn_triangles, by_hand);
      EXPECT_EQ(s.first_face, cut.first_face) << k << " " << r;
      EXPECT_EQ(s.end_face, cut.end_face) << k << " " << r;
      EXPECT_EQ(s.first_triangle, cut.first_triangle) << k << " " << r;
      EXPECT_EQ(s.owned_first_face, cut.owned_first_face) << k << " " << r;
      EXPECT_EQ(s.owned_end_face, cut.owned_end_face) << k << " " << r;
      EXPECT_EQ(s.mesh.position_indices, cut.mesh.position_indices) << k << " " << r;
      // The whole mesh's drawn triangles of the share's faces, counted by tessellating those faces.
      Mesh faces;
      faces.positions = whole.positions;
      faces.texcoords = whole.texcoords;
      for (std::size_t f = s.first_face; f < s.end_face; ++f) {
        const std::uint32_t b = whole.face_begin(f), corners = whole.face_size(f);
        faces.add_face(whole.face(f), std::span<const std::uint32_t>(whole.texcoord_indices.data() + b, corners), {});
      }
      const std::size_t held = tessellation_count_of(faces);
      // The share's own mesh (its corners' normals the whole mesh's) draws the same triangles.
      EXPECT_EQ(tessellation_count_of(s.mesh), held) << k << " " << r;
      // Its faces hold its triangles: [first_triangle, first_triangle + held) ⊇ [first, end).
      if (end > first) {
        EXPECT_LE(s.first_triangle, first) << k << " " << r;
        EXPECT_GE(s.first_triangle + held, end) << k << " " << r;
        EXPECT_LE(s.first_triangle, covered) << k << " " << r;
        covered = std::max(covered, s.first_triangle + held);
      }
    }
    EXPECT_EQ(covered, by_hand) << k;
  }
}

// The whole mesh's bounds under the object's transform, from the first pass (the camera's fit
// and the shadow maps need the whole mesh's, and a rank holds only its share): the bits of
// world_bounds of the object holding the whole mesh, streamed (OBJ, binary PLY) or read whole.
TEST(MeshShareCount, WorldBoundsAreTheObjectsBitForBit) {
  Mesh m;
  m.positions = {{0.1, -0.3, 0.7}, {1.3, 0.2, -0.4}, {-0.6, 1.1, 0.25}, {0.9, 0.8, 1.7}, {5, 5, 5}};  // the last one unused
  m.add_face({0, 1, 2});
  m.add_face({1, 3, 2});
  const Mat4 transform = translate3d(0.3, -2, 1.5) * rotate_y(37) * rotate_x(-21) * scale3d(1.7, 0.6, 2.2);
  auto world_bounds_of = [&](const Mesh& mesh) {
    SceneObject o;
    o.shape = MeshShape{"", std::make_shared<const Mesh>(mesh)};
    o.transform = transform;
    return world_bounds(o);
  };
  MeshBounds want = world_bounds_of(m);
  auto expect_bounds = [&](const MeshBounds& got, const std::string& what) {
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(got.lo[k], want.lo[k]) << what << " " << k;
      EXPECT_EQ(got.hi[k], want.hi[k]) << what << " " << k;
    }
  };
  // The rotated box of the object-space bounds is larger: the positions themselves are transformed.
  const MeshBounds local = bounds(m);
  EXPECT_FALSE(local.lo == want.lo && local.hi == want.hi);
  std::string obj;
  for (const Vec3& p : m.positions) obj += "v " + format_number(p.x) + " " + format_number(p.y) + " " + format_number(p.z) + "\n";
  const std::string faces = "f 1 2 3\nf 2 4 3\n";
  want = world_bounds_of(parse_obj(obj + faces, "t.obj"));  // (the positions as the text gives them)
  const MeshShare streamed = parse_obj_share(obj + faces, "t.obj", 0, 1, {NormalWeighting::Area, 180.0},
                                             TriangleCounting::Drawn, transform);
  EXPECT_TRUE(streamed.whole.streamed);
  expect_bounds(streamed.whole.world_bounds, "OBJ streamed");
  // A material statement: read whole, the share cut from it.
  const MeshShare whole = parse_obj_share(obj + "usemtl a\n" + faces, "t.obj", 1, 2, {NormalWeighting::Area, 180.0},
                                          TriangleCounting::Drawn, transform);
  EXPECT_FALSE(whole.whole.streamed);
  expect_bounds(whole.whole.world_bounds, "OBJ read whole");
  want = world_bounds_of(m);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "softgfx_mesh_share_bounds.ply";
  write_ply(m, path.string(), PlyFormat::BinaryLittleEndian);
  const MeshFileSummary ply = summarize_mesh_file(path.string(), transform);
  std::filesystem::remove(path);
  EXPECT_TRUE(ply.streamed);
  expect_bounds(ply.world_bounds, "PLY streamed");
}

}  // namespace
}  // namespace softgfx
