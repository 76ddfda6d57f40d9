// STL: binary files assembled here byte by byte (headers that begin with "solid" included),
// ASCII files written by hand, welding checked through the topology of closed solids (a torus
// of genus 1 made of separate triangles must come back closed), and malformed input.
#include <softgfx/geometry/stl_io.h>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include <softgfx/geometry/half_edge.h>
#include <softgfx/geometry/mesh_primitives.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}
void put_f32(std::string& s, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}

// A binary STL of the mesh's triangles (each corner written out again, as STL does), with the
// given 80-byte header text.
std::string binary_stl(const Mesh& m, const std::string& header) {
  const Mesh t = triangulated(m);
  std::string s = header;
  s.resize(80, ' ');
  put_u32(s, static_cast<std::uint32_t>(t.face_count()));
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    for (int k = 0; k < 3; ++k) put_f32(s, 0);  // the normal (zeros, as many exporters write)
    for (std::uint32_t v : t.face(f)) {
      const Vec3 p = t.positions[v];
      put_f32(s, float(p.x));
      put_f32(s, float(p.y));
      put_f32(s, float(p.z));
    }
    s += std::string(2, '\0');
  }
  return s;
}

std::string stl_error(const std::string& bytes) {
  try {
    parse_stl(bytes, "t.stl");
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
    return e.what();
  }
  return "";
}

TEST(StlIo, BinaryCubeWhoseHeaderSaysSolidIsReadAsBinaryAndWelded) {
  const std::string bytes = binary_stl(make_box({0, 0, 0}, {1, 2, 3}), "solid cube exported by a CAD tool");
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_TRUE(is_binary_stl(bytes));
  const Mesh m = parse_stl(bytes, "cube.stl");
  // 12 triangles of 36 corners weld into the cube's 8 corners: V − E + F = 8 − 18 + 12 = 2.
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_EQ(m.face_count(), 12u);
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.euler, 2);
  EXPECT_EQ(r.genus, 0);
  const MeshBounds b = bounds(m);
  EXPECT_EQ(b.hi.y, 2.0);
  EXPECT_EQ(b.hi.z, 3.0);
}

TEST(StlIo, WeldedTorusHasGenusOne) {
  const Mesh torus = make_torus(12, 8, 2.0, 0.5);
  const Mesh m = parse_stl(binary_stl(torus, "torus"), "torus.stl");
  EXPECT_EQ(m.vertex_count(), 12u * 8u);
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.euler, 0);
  EXPECT_EQ(r.genus, 1);
}

TEST(StlIo, AsciiTetrahedronWithTwoSolidsAndSignedZeros) {
  const std::string text =
      "solid tet\n"
      "  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n      vertex 0 1 0\n      vertex 1 0 0\n"
      "    endloop\n  endfacet\n"
      "  facet normal 0 -1 0\n    outer loop\n      vertex -0 0 0\n      vertex 1 0 0\n      vertex 0 0 1\n"
      "    endloop\n  endfacet\n"
      "endsolid tet\n"
      "solid rest\r\n"
      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 1 1 1\nouter loop\nvertex 1e0 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
      "endsolid rest\n";
  EXPECT_FALSE(is_binary_stl(text));
  const Mesh m = parse_stl(text, "tet.stl");
  EXPECT_EQ(m.vertex_count(), 4u);  // "-0" and "1e0" name the same points as "0" and "1"
  EXPECT_EQ(m.face_count(), 4u);
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.euler, 2);
}

TEST(StlIo, MalformedFilesNameTheProblem) {
  EXPECT_NE(stl_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n").find("t.stl:4:"), std::string::npos);
  EXPECT_NE(stl_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n").find("at least 3"),
            std::string::npos);
  EXPECT_NE(stl_error("solid x\nfacet normal 0 0 1\n").find("ends inside a solid"), std::string::npos);
  EXPECT_NE(stl_error("solid x\nvertex 0 0 0\n").find("t.stl:2: expected 'facet' or 'endsolid'"), std::string::npos);
  EXPECT_NE(stl_error("hello").find("too short"), std::string::npos);
  // A binary header that declares more triangles than the file holds is no STL, and nothing
  // of the declared size is allocated.
  std::string big(80, 'x');
  put_u32(big, 0xffffffffu);
  big += std::string(50, '\0');
  const std::string e = stl_error(big);
  EXPECT_NE(e.find("4294967295 triangles"), std::string::npos) << e;
  // Non-finite coordinates.
  std::string inf = binary_stl(make_box({0, 0, 0}, {1, 1, 1}), "x");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&inf[84 + 50 * 3 + 12 + 4], &nan, 4);
  EXPECT_NE(stl_error(inf).find("t.stl: triangle 3: vertex 0 is not finite"), std::string::npos);
  // An empty binary file (no triangles) is a valid, empty mesh.
  std::string empty(80, ' ');
  put_u32(empty, 0);
  EXPECT_EQ(parse_stl(empty, "e.stl").face_count(), 0u);
}

}  // namespace
}  // namespace softgfx
