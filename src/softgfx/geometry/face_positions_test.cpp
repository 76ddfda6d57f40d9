#include <softgfx/geometry/face_positions.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(FacePositions, LeavesOutTheVerticesNoFaceUses) {
  // A triangle 0-2-3 of a mesh whose vertices 1 and 4 are named by no face.
  Mesh m;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{9, 9, 9}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{-7, 5, 3}}) m.add_vertex(p);
  m.add_face({0, 2, 3});
  const std::vector<Vec3> p = face_positions(m);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], (Vec3{0, 0, 0}));
  EXPECT_EQ(p[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(p[2], (Vec3{0, 1, 0}));
}

TEST(FacePositions, EachSharedPositionOnceAndNoneWithoutFaces) {
  Mesh m;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}) m.add_vertex(p);
  EXPECT_TRUE(face_positions(m).empty());  // vertices only: no face uses any
  m.add_face({0, 1, 2});
  m.add_face({0, 2, 3});  // 0 and 2 shared by both faces
  EXPECT_EQ(face_positions(m).size(), 4u);
}

}  // namespace
}  // namespace softgfx
