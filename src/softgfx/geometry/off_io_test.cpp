// OFF: hand-written files of each vertex layout (plain, N, C, ST), tokens spread over lines
// with comments, the closed cube's topology, and malformed input.
#include <softgfx/geometry/off_io.h>

#include <gtest/gtest.h>

#include <softgfx/geometry/half_edge.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

std::string off_error(const std::string& text) {
  try {
    parse_off(text, "t.off");
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_status(), 2);
    return e.what();
  }
  return "";
}

TEST(OffIo, CubeIsClosedAndCommentsAndLineBreaksAreAllowed) {
  const std::string text =
      "OFF\n# the unit cube\n8 6 12\n"
      "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1  # last vertex\n"
      "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6\n 7 3\n4 0 4 6 2\n4 1 3 7 5 0.5 0.5 0.5\n";
  std::vector<std::string> warnings;
  const Mesh m = parse_off(text, "cube.off", &warnings);
  EXPECT_EQ(m.vertex_count(), 8u);
  ASSERT_EQ(m.face_count(), 6u);
  EXPECT_EQ(m.face(3)[3], 3u);
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.euler, 8 - 12 + 6);
  ASSERT_EQ(warnings.size(), 1u);  // the face colour on the last face
  EXPECT_NE(warnings[0].find("face colours"), std::string::npos);
}

TEST(OffIo, NormalsColoursAndTexcoords) {
  const Mesh n = parse_off("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "n.off");
  ASSERT_EQ(n.normals.size(), 3u);
  EXPECT_EQ(n.normals[1].z, 1.0);
  EXPECT_TRUE(n.has_normals());
  EXPECT_EQ(n.normal_indices[2], 2u);
  const Mesh c = parse_off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 51 255\n3 0 1 2\n", "c.off");
  ASSERT_EQ(c.colors.size(), 3u);
  EXPECT_DOUBLE_EQ(c.colors[0].x, 1.0);
  EXPECT_DOUBLE_EQ(c.colors[2].z, 0.2);  // 51 / 255
  const Mesh f = parse_off("COFF\n3 1 0\n0 0 0 0.5 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n", "f.off");
  EXPECT_DOUBLE_EQ(f.colors[0].x, 0.5);  // already in [0, 1]
  const Mesh st = parse_off("STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n", "s.off");
  ASSERT_TRUE(st.has_texcoords());
  EXPECT_EQ(st.texcoords[2].y, 1.0);
}

TEST(OffIo, MalformedFilesNameTheLine) {
  EXPECT_NE(off_error("PLY\n").find("t.off:1: not an OFF file"), std::string::npos);
  EXPECT_NE(off_error("OFF BINARY\n1 0 0\n").find("binary OFF"), std::string::npos);
  EXPECT_NE(off_error("4OFF\n").find("4OFF and nOFF (not 3D) are not read"), std::string::npos);
  EXPECT_NE(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n").find("t.off:6: a vertex index must be from 0 to 2"),
            std::string::npos);
  EXPECT_NE(off_error("OFF\n3 1 0\n0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n").find("t.off:4:"), std::string::npos);
  EXPECT_NE(off_error("OFF\n3 1 0\n0 0 0\n").find("do not fit"), std::string::npos);
  EXPECT_NE(off_error("OFF\n2000000000 1 0\n0 0 0\n").find("do not fit"), std::string::npos);
  EXPECT_NE(off_error("OFF\n1 0 0\n0 0 0\n5\n").find("unexpected text after the last face"), std::string::npos);
  EXPECT_NE(off_error("OFF\n1 1 0\n0 0 0\n").find("ends where"), std::string::npos);
}

}  // namespace
}  // namespace softgfx
