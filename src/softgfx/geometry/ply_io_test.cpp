// PLY: hand-written ASCII and hand-assembled binary files (both byte orders, written here byte
// by byte, independent of the writer), round trips through the writer in all three encodings,
// malformed headers and bodies, bounded counts, and fuzzing.
#include <softgfx/geometry/ply_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <random>

#include <softgfx/geometry/half_edge.h>
#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

const char* kAsciiCube =
    "ply\n"
    "format ascii 1.0\n"
    "comment the unit cube, quads counterclockwise from outside\n"
    "element vertex 8\n"
    "property float x\nproperty float y\nproperty float z\n"
    "element face 6\n"
    "property list uchar int vertex_indices\n"
    "end_header\n"
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

std::string ply_error(const std::string& bytes) {
  try {
    parse_ply(bytes, "t.ply");
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
    return e.what();
  }
  return "";
}

TEST(Ply, AsciiCube) {
  const Mesh m = parse_ply(kAsciiCube, "cube.ply");
  ASSERT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.positions[7], (Vec3{1, 1, 1}));
  ASSERT_EQ(m.face_count(), 6u);
  EXPECT_EQ(m.face(3)[1], 6u);
  const TopologyReport r = analyse_topology(m);
  EXPECT_EQ(r.euler, 2);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.genus, 0);
}

// Appends a value's bytes in the given order, whatever this machine's order.
template <typename T>
void put(std::string& out, T v, bool big) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  const bool host_big = std::endian::native == std::endian::big;
  if (big != host_big) std::reverse(b, b + sizeof b);
  out.append(reinterpret_cast<const char*>(b), sizeof b);
}

std::string binary_triangle(bool big) {
  // One triangle with float positions, uchar colours and an extra element the reader skips.
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                  "element face 1\nproperty uchar flags\nproperty list uchar uint vertex_indices\n"
                  "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const float p[3][3] = {{0, 0, 0}, {1.5f, 0, 0}, {0, -2.25f, 1}};
  for (int i = 0; i < 3; ++i) {
    for (float c : p[i]) put(s, c, big);
    for (unsigned char c : {static_cast<unsigned char>(255), static_cast<unsigned char>(51 * i), static_cast<unsigned char>(0)})
      s.push_back(static_cast<char>(c));
  }
  s.push_back(7);  // flags
  s.push_back(3);
  for (std::uint32_t i : {0u, 1u, 2u}) put(s, i, big);
  put(s, std::int32_t{0}, big);
  put(s, std::int32_t{1}, big);
  return s;
}

TEST(Ply, BinaryBothByteOrdersByHand) {
  for (bool big : {false, true}) {
    const Mesh m = parse_ply(binary_triangle(big), "tri.ply");
    ASSERT_EQ(m.positions.size(), 3u) << big;
    EXPECT_EQ(m.positions[1], (Vec3{1.5, 0, 0})) << big;
    EXPECT_EQ(m.positions[2], (Vec3{0, -2.25, 1})) << big;
    ASSERT_EQ(m.colors.size(), 3u);
    EXPECT_EQ(m.colors[0], (Vec3{1, 0, 0}));
    EXPECT_NEAR(m.colors[2].y, 102.0 / 255.0, 1e-15);
    ASSERT_EQ(m.face_count(), 1u);
    EXPECT_EQ(std::vector<std::uint32_t>(m.face(0).begin(), m.face(0).end()), (std::vector<std::uint32_t>{0, 1, 2}));
  }
}

TEST(Ply, RoundTripAllEncodings) {
  // A torus with per-vertex normals, texcoords and colours: every value must come back exactly
  // (doubles are written in full; colours as bytes k/255).
  Mesh m = make_torus(9, 6, 1.0 / 3, 0.1);
  m.normals.clear();
  m.texcoords.clear();
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    m.normals.push_back(normalize(m.positions[v]));
    m.texcoords.push_back({v * 0.1, 1.0 / (v + 1)});
    m.colors.push_back({(v % 256) / 255.0, 1.0, 0.0});
  }
  m.normal_indices = m.position_indices;
  m.texcoord_indices = m.position_indices;
  m.add_face({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});  // a big polygon too
  m.normal_indices.resize(m.corner_count());
  m.texcoord_indices.resize(m.corner_count());
  std::copy(m.position_indices.end() - 11, m.position_indices.end(), m.normal_indices.end() - 11);
  std::copy(m.position_indices.end() - 11, m.position_indices.end(), m.texcoord_indices.end() - 11);
  for (PlyFormat f : {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
    const Mesh back = parse_ply(format_ply(m, f), "rt.ply");
    EXPECT_EQ(back.positions, m.positions) << int(f);
    EXPECT_EQ(back.normals, m.normals) << int(f);
    EXPECT_EQ(back.texcoords, m.texcoords) << int(f);
    EXPECT_EQ(back.colors, m.colors) << int(f);
    EXPECT_EQ(back.face_offsets, m.face_offsets) << int(f);
    EXPECT_EQ(back.position_indices, m.position_indices) << int(f);
    EXPECT_EQ(back.normal_indices, m.position_indices) << int(f);
  }
}

TEST(Ply, FacesOver255CornersUseIntCounts) {
  Mesh m;
  std::vector<std::uint32_t> ring;
  for (int i = 0; i < 300; ++i) ring.push_back(m.add_vertex({std::cos(i * 0.02), std::sin(i * 0.02), 0}));
  m.add_face(ring);
  const std::string bytes = format_ply(m, PlyFormat::BinaryBigEndian);
  EXPECT_NE(bytes.find("property list int int vertex_indices"), std::string::npos);
  EXPECT_EQ(parse_ply(bytes, "big.ply").face_size(0), 300u);
}

TEST(Ply, PerCornerTexcoordList) {
  const Mesh m = parse_ply(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 6 0 0 1 0 0 1\n",
      "uv.ply");
  ASSERT_EQ(m.texcoords.size(), 3u);
  EXPECT_EQ(m.texcoords[2], (Vec2{0, 1}));
  EXPECT_EQ(m.texcoord_indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(Ply, MalformedHeadersAndBodies) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  struct Case {
    std::string bytes;
    std::string starts;  // expected start of the message
  };
  const std::vector<Case> cases = {
      {"plx\n", "t.ply: not a PLY file"},
      {"ply\nformat ascii 1.0\nelement vertex 0\n", "t.ply: the PLY header has no end_header"},
      {"ply\nformat ascii 2.0\nend_header\n", "t.ply:2: "},
      {"ply\nformat utf8 1.0\nend_header\n", "t.ply:2: "},
      {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", "t.ply:3: "},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", "t.ply:4: "},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "t.ply:3: "},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int v\nend_header\n", "t.ply:4: "},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n", "t.ply:4: "},
      {"ply\nelement vertex 0\nend_header\n", "t.ply: the PLY header has no format"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "t.ply: element 'vertex' needs"},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty int n\nend_header\n1\n", "t.ply: element 'face' has no vertex_indices"},
      {head + verts + "3 0 1 3\n", "t.ply:13: "},          // index out of range
      {head + verts + "3 0 1 -1\n", "t.ply:13: "},         // negative index
      {head + verts + "3 0 1\n", "t.ply:13: "},            // short list
      {head + verts + "3 0 1 2 5\n", "t.ply:13: "},        // extra value
      {head + verts + "3 0 1 2.5\n", "t.ply:13: "},        // not an integer
      {head + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "t.ply:11: "},
      {head + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "t.ply:11: "},
      {head + verts, "t.ply: element 'face' "},  // no room for the face: refused by the count check
      {head + verts + "\n\n\n\n", "t.ply: the file ends before all of element 'face'"},
      // Counts that the remaining bytes cannot hold are refused before allocation.
      {"ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n\x01\x02",
       "t.ply: element 'vertex' "},
      {"ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\nproperty float z\n"
       "end_header\n0 0 0\n",
       "t.ply: element 'vertex' "},
      {head + verts + "250 0 1 2\n", "t.ply:13: "},        // list count beyond the line
  };
  for (const Case& c : cases) {
    const std::string err = ply_error(c.bytes);
    ASSERT_FALSE(err.empty()) << "accepted: " << c.bytes;
    EXPECT_EQ(err.rfind(c.starts, 0), 0u) << err << "\nfor: " << c.bytes;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

// The file: a second 'vertex' element after the faces.  The faces were checked against
// the first (4 vertices) and the positions resized to the second (1), so a renderer indexed past
// the positions; now any element or property declared twice is refused at its line.
TEST(Ply, ElementOrPropertyDeclaredTwiceIsAnError) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 2\nproperty list uchar int vertex_indices\n";
  const std::string two_vertex = "ply\nformat ascii 1.0\nelement vertex 4\n" + xyz + faces + "element vertex 1\n" + xyz +
                                 "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n5 5 5\n";
  EXPECT_EQ(ply_error(two_vertex),
            "t.ply:9: the element of this name is declared a second time (first at line 3)");
  const std::string two_face = "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz + faces + "element face 1\n"
                               "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                               "3 0 1 2\n3 0 1 2\n3 0 1 2\n";
  EXPECT_EQ(ply_error(two_face), "t.ply:9: the element of this name is declared a second time (first at line 7)");
  // Any name, also one softgfx does not read.
  const std::string two_other = "ply\nformat ascii 1.0\nelement edge 0\nproperty int a\nelement edge 0\n"
                                "property int a\nend_header\n";
  EXPECT_EQ(ply_error(two_other), "t.ply:5: the element of this name is declared a second time (first at line 3)");
  const std::string two_x = "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz + "property float x\nend_header\n0 0 0 0\n";
  EXPECT_EQ(ply_error(two_x),
            "t.ply:7: the property of this name is declared a second time in its element (first at line 4)");
  // In a binary file the same.
  std::string bin = two_vertex;
  bin.replace(bin.find("ascii"), 5, "binary_little_endian");
  EXPECT_EQ(ply_error(bin).rfind("t.ply:9: the element of this name", 0), 0u) << ply_error(bin);
}

// Face indices name entries of the one 'vertex' element, whose count the header gives, so they
// are checked where they are read (file:line, or element and byte offset) even when the faces
// come first, and a file without vertices has no valid index at all.
TEST(Ply, FaceIndicesOutsideTheVertexElementNameTheirLine) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string face_first = "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                                 "element vertex 3\n" + xyz + "end_header\n3 0 1 3\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(ply_error(face_first), "t.ply:10: vertex index 3 out of range (3 vertices)");
  std::string ok = face_first;
  ok.replace(ok.find("3 0 1 3"), 7, "3 0 1 2");
  const Mesh m = parse_ply(ok, "t.ply");
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.position_indices, (std::vector<std::uint32_t>{0, 1, 2}));
  const std::string no_vertex = "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                                "end_header\n3 0 1 2\n";
  EXPECT_EQ(ply_error(no_vertex), "t.ply:6: vertex index 0 out of range (the file has no element 'vertex')");
  // An empty face list is fine without vertices.
  EXPECT_EQ(parse_ply("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0\n",
                      "t.ply").face_count(), 1u);
}

// Blender 2.4x writes "Created by Blender3D 247 - www.blender.org, source file: ..." after the
// format line; other readers skip such lines, and so does softgfx, with one warning for all.
TEST(Ply, UnknownHeaderLinesAreSkippedWithOneWarning) {
  std::string blender = kAsciiCube;
  blender.insert(blender.find("comment"), "Created by Blender3D 247 - www.blender.org, source file: 'cube.blend'\n");
  std::vector<std::string> warnings;
  const Mesh m = parse_ply(blender, "t.ply", &warnings);
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.face_count(), 6u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "t.ply:3: skipped an unknown PLY header line (not comment, obj_info, element, property or "
                         "end_header)");
  // Several: still one warning, counting them, naming the first.
  std::string more = blender;
  more.insert(more.find("end_header"), "bogus 1 2\nanother\n");
  warnings.clear();
  EXPECT_EQ(parse_ply(more, "t.ply", &warnings).face_count(), 6u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("t.ply:3: skipped 3 unknown PLY header lines, the first", 0), 0u) << warnings[0];
  // Without a warnings list the file loads all the same.
  EXPECT_EQ(parse_ply(blender, "t.ply").positions.size(), 8u);
  // Malformed known lines are still refused.
  std::string bad = blender;
  bad.replace(bad.find("element face 6"), 14, "element face six");
  EXPECT_EQ(ply_error(bad).rfind("t.ply:9: expected a non-negative element count", 0), 0u) << ply_error(bad);
}

// Messages say where, never what: a path naming some other file must not have its text echoed.
TEST(Ply, ErrorsDoNotQuoteTheFile) {
  for (const std::string& bytes :
       {std::string("ply\nformat secret-format 1.0\nend_header\n"),
        std::string("ply\nformat ascii 1.0\nelement vertex 1\nproperty secret-type x\nend_header\n"),
        std::string("ply\nformat ascii 1.0\nelement vertex secret-count\nend_header\n"),
        std::string("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                    "end_header\n0 secret-number 0\n")}) {
    const std::string err = ply_error(bytes);
    ASSERT_FALSE(err.empty()) << bytes;
    EXPECT_EQ(err.find("secret"), std::string::npos) << err;
  }
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                      "end_header\n0 secret-number 0\n"),
            "t.ply:8: expected a finite number for a property (column 3)");
}

TEST(Ply, TruncatedBinaryNamesElementAndOffset) {
  const std::string full = binary_triangle(false);
  // The body: 3 vertices of 3·4 + 3 bytes (45), the face (flags, count, 3 uint = 14), the edge
  // (8).  A face count of 5 still fits the bytes left (20), so the face swallows the edge's
  // bytes and the edge element (element 0, starting at body offset 45 + 2 + 20) finds none.
  const std::size_t header = full.find("end_header\n") + 11;
  std::string five = full;
  five[header + 45 + 1] = 5;
  const std::string err = ply_error(five);
  EXPECT_NE(err.find("element 'edge' 0"), std::string::npos) << err;
  EXPECT_NE(err.find("byte offset " + std::to_string(header + 67)), std::string::npos) << err;
  // A corrupt list count (200 indices, 4 bytes each, with 20 bytes left).
  std::string bad = full;
  bad[header + 45 + 1] = static_cast<char>(200);
  EXPECT_NE(ply_error(bad).find("runs past the end"), std::string::npos) << ply_error(bad);
  EXPECT_NE(ply_error(bad).find("element 'face' 0"), std::string::npos) << ply_error(bad);
}

TEST(Ply, FuzzedInputNeverCrashes) {
  const std::string ascii = kAsciiCube;
  const std::string binary = binary_triangle(true);
  std::mt19937 rng(777);
  int errors = 0, parsed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::string t = trial % 2 ? ascii : binary;
    switch (trial % 3) {
      case 0: t.resize(rng() % (t.size() + 1)); break;
      case 1:
        for (int k = 0; k < 1 + int(rng() % 4); ++k) t[rng() % t.size()] = static_cast<char>(rng() % 256);
        break;
      default:
        for (int k = 0; k < 1 + int(rng() % 4); ++k) t[rng() % t.size()] = "0123456789 \n-.e"[rng() % 15];
        break;
    }
    try {
      const Mesh m = parse_ply(t, "fuzz.ply");
      m.validate();
      ++parsed;
    } catch (const Error& e) {
      ++errors;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.ply", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(errors, 100);
  EXPECT_GT(parsed, 100);
}

}  // namespace
}  // namespace softgfx
