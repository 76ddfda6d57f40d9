// The share reader: a share of a hand-made OBJ (streamed) and PLY (read whole) holds the whole
// mesh's faces with their positions and the whole mesh's normals (corner_normals of the whole
// file, bit for bit), the shares of K ranks cover the mesh, and bad input is the whole reader's
// one-line error.
#include <softgfx/geometry/mesh_share.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <softgfx/geometry/closed_surface.h>
#include <softgfx/geometry/obj_io.h>
#include <softgfx/geometry/ply_io.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

// A cube of 8 shared vertices as 6 quads, a fan-split pentagon roof on top sharing two of its
// vertices, a two-corner face (no triangles) and a triangle with texture coordinates nowhere:
// shares cut through quads, the creased vertices differ from the smooth ones.
const char* const kShareObj =
    "# share test\n"
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
    "v -1 -1 1\nv 1 -1 1 0.5 0.25 0\nv 1 1 1\nv -1 1 1\n"
    "v 0 2 0\nv 0.5 2.5 0.5\n"
    "o cube\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\n"
    "g side\n"
    "f 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
    "f 1 2\n"
    "s 1\n"
    "f 8 7 9 10 -7\n"
    "f -1 -2 -3\n";

void expect_same_share(const MeshShare& a, const MeshShare& b) {
  EXPECT_EQ(a.first_face, b.first_face);
  EXPECT_EQ(a.end_face, b.end_face);
  EXPECT_EQ(a.first_triangle, b.first_triangle);
  EXPECT_EQ(a.file_position, b.file_position);
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.colors, b.mesh.colors);
  EXPECT_EQ(a.mesh.texcoords, b.mesh.texcoords);
  EXPECT_EQ(a.mesh.normals, b.mesh.normals);
  EXPECT_EQ(a.mesh.face_offsets, b.mesh.face_offsets);
  EXPECT_EQ(a.mesh.position_indices, b.mesh.position_indices);
  EXPECT_EQ(a.mesh.texcoord_indices, b.mesh.texcoord_indices);
  EXPECT_EQ(a.mesh.normal_indices, b.mesh.normal_indices);
  EXPECT_EQ(a.whole.triangles, b.whole.triangles);
  EXPECT_EQ(a.whole.drawn_triangles, b.whole.drawn_triangles);
  EXPECT_EQ(a.whole.faces, b.whole.faces);
}

// The share holds faces [first_face, end_face) of `whole`, corner by corner: the same positions
// and colours, and each corner the normal corner_normals(whole) gives it (or the file's own).
void expect_faces_of_whole(const MeshShare& s, const Mesh& whole, const VertexNormalOptions& options) {
  const CornerNormals cn = corner_normals(whole, options);
  ASSERT_EQ(s.mesh.face_count(), s.end_face - s.first_face);
  for (std::size_t i = 0; i < s.mesh.face_count(); ++i) {
    const std::size_t f = s.first_face + i;
    ASSERT_EQ(s.mesh.face_size(i), whole.face_size(f));
    for (std::uint32_t k = 0; k < whole.face_size(f); ++k) {
      const std::uint32_t c = s.mesh.face_begin(i) + k, wc = whole.face_begin(f) + k;
      EXPECT_EQ(s.file_position[s.mesh.position_indices[c]], whole.position_indices[wc]);
      EXPECT_EQ(s.mesh.corner_position(c), whole.corner_position(wc));
      if (!whole.colors.empty()) {
        EXPECT_EQ(s.mesh.colors[s.mesh.position_indices[c]], whole.colors[whole.position_indices[wc]]);
      }
      const Vec3 n = s.mesh.normals[s.mesh.normal_indices[c]];
      const Vec3 expected = s.whole.own_normals ? whole.normals[whole.normal_indices[wc]] : cn.normals[cn.index(whole, wc)];
      EXPECT_EQ(n, expected) << "face " << f << " corner " << k;  // bit for bit
    }
  }
}

// For K = 1 … 5: each rank's share [⌊rT/K⌋, ⌊(r+1)T/K⌋), streamed and cut from the whole mesh.
void check_shares(const std::string& text, const VertexNormalOptions& options, bool expect_streamed) {
  ObjReadOptions ro;
  ro.load_materials = false;
  const Mesh whole = parse_obj(text, "t.obj", ro);
  const std::size_t t = triangle_count(whole);
  for (std::size_t k = 1; k <= 5; ++k) {
    std::size_t covered_faces = 0, covered_triangles = 0, owned_end = 0;
    std::vector<ShareClosure> closures;
    for (std::size_t r = 0; r < k; ++r) {
      SCOPED_TRACE("K = " + std::to_string(k) + ", rank " + std::to_string(r));
      const std::size_t first = t * r / k, end = t * (r + 1) / k;
      const MeshShare s = parse_obj_share(text, "t.obj", first, end, options);
      EXPECT_EQ(s.whole.streamed, expect_streamed);
      EXPECT_EQ(s.whole.triangles, t);
      EXPECT_EQ(s.whole.positions, whole.positions.size());
      expect_same_share(s, mesh_share_of(whole, first, end, options));
      expect_faces_of_whole(s, whole, options);
      // The owned faces follow the previous share's, within the kept ones.
      if (s.owned_first_face < s.owned_end_face) {  // (a share may own none: a quad cut twice)
        EXPECT_EQ(s.owned_first_face, owned_end);
        owned_end = s.owned_end_face;
      }
      EXPECT_TRUE(s.owned_first_face == s.owned_end_face ||
                  (s.owned_first_face >= s.first_face && s.owned_end_face <= s.end_face));
      closures.push_back(s.closure);
      // The share's faces hold its triangles: [first_triangle, first_triangle + theirs) ⊇ [first, end).
      const std::size_t held = triangle_count(s.mesh);
      if (first < end) {
        EXPECT_LE(s.first_triangle, first);
        EXPECT_GE(s.first_triangle + held, end);
        // Contiguous with the previous share's (a polygon cut by the boundary is in both).
        EXPECT_LE(s.first_face, covered_faces);
        EXPECT_LE(s.first_triangle, covered_triangles);
        covered_faces = std::max(covered_faces, s.end_face);
        covered_triangles = std::max(covered_triangles, s.first_triangle + held);
      } else {
        EXPECT_EQ(s.mesh.face_count(), 0u);
      }
    }
    // The union: every face (the last face of each mesh here holds triangles).
    EXPECT_EQ(covered_triangles, t);
    EXPECT_EQ(covered_faces, whole.face_count());
    EXPECT_EQ(owned_end, whole.face_count());  // the owned faces partition the mesh
    EXPECT_EQ(closed_from_shares(closures), is_closed_surface(whole));
  }
}

TEST(MeshShare, SharesOfAnObjAreTheWholeMeshsFacesWithItsSmoothNormals) {
  check_shares(kShareObj, {NormalWeighting::Area, 180.0}, true);
}

TEST(MeshShare, TheSharesClosureFactsAddUpToTheWholeMeshsClosedness) {
  // The cube of kShareObj alone is closed; with its roof and the extra faces it is not.
  const std::string cube =
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  ASSERT_TRUE(is_closed_surface(parse_obj(cube, "c.obj")));
  check_shares(cube, {}, true);
  // The same cube with the top face on copies of two of its vertices (-0 for 0 nowhere matters
  // here; equal values weld): still closed, as the whole test says.
  const std::string split =
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nv 1 1 -1\nv -1 1 -1\nf 9 10 8 7\nf 4 1 5 8\n";
  ASSERT_TRUE(is_closed_surface(parse_obj(split, "s.obj")));
  check_shares(split, {}, true);
  ASSERT_FALSE(is_closed_surface(parse_obj(std::string(kShareObj), "t.obj")));
}

TEST(MeshShare, SharesKeepTheWholeMeshsCreasedAndAngleWeightedNormals) {
  check_shares(kShareObj, {NormalWeighting::Area, 30.0}, true);
  check_shares(kShareObj, {NormalWeighting::Angle, 60.0}, true);
}

TEST(MeshShare, FileNormalsAndTextureCoordinatesAtEveryCornerAreKept) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
      "vn 0 0 1\nvn 0 0.6 0.8\n"
      "f 1/1/1 2/2/1 3/3/2 4/4/2\nf 2/2/1 5/5/2 3/3/1\nf -5/-5/-2 -3/-3/-1 -2/-2/-2\n";
  check_shares(text, {}, true);
  const MeshShare s = parse_obj_share(text, "t.obj", 2, 3);
  EXPECT_TRUE(s.whole.uvs);
  EXPECT_TRUE(s.whole.own_normals);
  EXPECT_EQ(s.first_face, 1u);  // triangle 2 is face 1's (face 0, a quad, holds 0 and 1)
  EXPECT_EQ(s.mesh.texcoords, (std::vector<Vec2>{{1, 0}, {1, 1}, {0.5, 0.5}}));
}

TEST(MeshShare, MaterialsAndOtherStatementsAreReadWholeWithTheSameShare) {
  const std::string text = std::string(kShareObj) + "usemtl red\nf 1 2 3\nl 1 2\n";
  check_shares(text, {}, false);
}

TEST(MeshShare, AFileIsStreamedInChunksAsTextIs) {
  // A grid of 120 × 120 quads (over 1 MiB of text: several chunks, lines cut at their edges).
  std::string text;
  const int n = 120;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      text += "v " + std::to_string(i * 0.125) + " " + std::to_string(j * 0.0625) + " " +
              std::to_string(((i * 7 + j * 3) % 11) * 0.01) + "    # a padded comment\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 2) + " " +
              std::to_string(a + n + 1) + "\r\n";
    }
  ASSERT_GT(text.size(), std::size_t{1} << 20);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "softgfx_mesh_share_grid.obj";
  std::ofstream(path, std::ios::binary) << text;
  const Mesh whole = read_obj(path.string());
  const std::size_t t = triangle_count(whole);
  for (std::size_t r = 0; r < 3; ++r) {
    const MeshShare s = read_mesh_share(path.string(), t * r / 3, t * (r + 1) / 3);
    EXPECT_TRUE(s.whole.streamed);
    expect_same_share(s, parse_obj_share(text, "grid.obj", t * r / 3, t * (r + 1) / 3));
    expect_faces_of_whole(s, whole, {NormalWeighting::Area, 180.0});
    EXPECT_LT(s.mesh.positions.size(), whole.positions.size() / 2);  // a third and its border
  }
  const MeshFileSummary sum = summarize_mesh_file(path.string());
  EXPECT_EQ(sum.positions, static_cast<std::size_t>((n + 1) * (n + 1)));
  EXPECT_EQ(sum.faces, static_cast<std::size_t>(n * n));
  EXPECT_EQ(sum.triangles, static_cast<std::size_t>(2 * n * n));
  EXPECT_EQ(sum.bounds.hi.x, n * 0.125);
  std::filesystem::remove(path);
}

TEST(MeshShare, APlyShareIsTheWholeMeshsFaces) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n3 1 2 4\n";
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "softgfx_mesh_share.ply";
  std::ofstream(path, std::ios::binary) << ply;
  const Mesh whole = parse_ply(ply, "t.ply");
  for (std::size_t r = 0; r < 2; ++r) {
    const MeshShare s = read_mesh_share(path.string(), 2 * r, 2 * r + 2);
    EXPECT_FALSE(s.whole.streamed);
    EXPECT_EQ(s.whole.triangles, 4u);
    expect_faces_of_whole(s, whole, {NormalWeighting::Area, 180.0});
  }
  EXPECT_EQ(read_mesh_share(path.string(), 0, 2).end_face, 1u);  // the quad alone
  std::filesystem::remove(path);
}

// A grid of quads over a bumpy sheet, with per-vertex normals, texture coordinates and colours
// when asked (what format_ply writes per vertex).
Mesh bumpy_grid(int n, bool attributes) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.add_vertex({i * 0.25, j * 0.5, ((i * 7 + j * 3) % 5) * 0.1});
      if (attributes) {
        m.normals.push_back(normalize(Vec3{0.1 * i, 0.2, 1.0}));
        m.texcoords.push_back({double(i) / n, double(j) / n});
        m.colors.push_back({i / 255.0, j / 255.0, 1.0});
      }
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (n + 1) + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(n) + 2, d = a + static_cast<std::uint32_t>(n) + 1;
      if ((i + j) % 3 == 0) {
        m.add_face({a, b, c});
        m.add_face({a, c, d});
      } else {
        m.add_face({a, b, c, d});
      }
    }
  if (attributes) {
    m.normal_indices = m.position_indices;
    m.texcoord_indices = m.position_indices;
  }
  return m;
}

TEST(MeshShare, ABinaryPlyIsStreamedWithTheSameShares) {
  for (const PlyFormat format : {PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian})
    for (const bool attributes : {false, true}) {
      const std::string bytes = format_ply(bumpy_grid(9, attributes), format);
      const std::filesystem::path path = std::filesystem::temp_directory_path() / "softgfx_mesh_share_grid.ply";
      std::ofstream(path, std::ios::binary) << bytes;
      const Mesh whole = parse_ply(bytes, "grid.ply");
      const std::size_t t = triangle_count(whole);
      for (std::size_t k = 1; k <= 4; ++k) {
        std::vector<ShareClosure> closures;
        for (std::size_t r = 0; r < k; ++r) {
          SCOPED_TRACE("K = " + std::to_string(k) + ", rank " + std::to_string(r) + (attributes ? ", attributes" : ""));
          const MeshShare s = read_mesh_share(path.string(), t * r / k, t * (r + 1) / k, {NormalWeighting::Area, 30.0});
          EXPECT_TRUE(s.whole.streamed);
          EXPECT_EQ(s.whole.own_normals, attributes);
          EXPECT_EQ(s.whole.uvs, attributes);
          expect_same_share(s, mesh_share_of(whole, t * r / k, t * (r + 1) / k, {NormalWeighting::Area, 30.0}));
          expect_faces_of_whole(s, whole, {NormalWeighting::Area, 30.0});
          closures.push_back(s.closure);
        }
        EXPECT_EQ(closed_from_shares(closures), is_closed_surface(whole));
      }
      const MeshFileSummary sum = summarize_mesh_file(path.string());
      EXPECT_TRUE(sum.streamed);
      EXPECT_EQ(sum.positions, 100u);
      EXPECT_EQ(sum.triangles, t);
      std::filesystem::remove(path);
    }
}

TEST(MeshShare, AMalformedBinaryPlyIsTheWholeReadersError) {
  std::string bytes = format_ply(bumpy_grid(3, false), PlyFormat::BinaryLittleEndian);
  bytes.resize(bytes.size() - 5);  // the last face cut short
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "softgfx_mesh_share_cut.ply";
  std::ofstream(path, std::ios::binary) << bytes;
  std::string whole_message;
  try {
    read_ply(path.string());
  } catch (const Error& e) {
    whole_message = e.what();
  }
  ASSERT_FALSE(whole_message.empty());
  try {
    read_mesh_share(path.string(), 0, 4);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), whole_message);
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  std::filesystem::remove(path);
}

TEST(MeshShare, BadInputIsTheWholeReadersOneLineError) {
  for (const std::string& text : {std::string("v 0 0 0\nv 1 0 0\nf 1 2 3\n"), std::string("v 0 0\n"),
                                 std::string("v 0 0 0\nf 1/ 1 1\n"), std::string("frobnicate\n"),
                                 std::string("v 0 0 0\nv 1 1 1\nv 1 0 0\nf 1 2 0\n")}) {
    std::string whole_message;
    try {
      parse_obj(text, "bad.obj");
    } catch (const Error& e) {
      whole_message = e.what();
    }
    ASSERT_FALSE(whole_message.empty()) << text;
    try {
      parse_obj_share(text, "bad.obj", 0, 1);
      ADD_FAILURE() << "no error for " << text;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), whole_message);
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
  try {
    read_mesh_share("/nonexistent/softgfx/mesh.obj", 0, 1);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
  }
}

}  // namespace
}  // namespace softgfx
