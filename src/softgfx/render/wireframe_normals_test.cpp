#include <softgfx/render/wireframe_normals.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

void expect_near(Vec3 got, Vec3 want) {
  EXPECT_NEAR(got.x, want.x, 1e-15);
  EXPECT_NEAR(got.y, want.y, 1e-15);
  EXPECT_NEAR(got.z, want.z, 1e-15);
}

TEST(WireframeNormals, CentroidAndUnitNewellNormalByHand) {
  Mesh m;
  for (Vec3 p : {Vec3{0, 0, 2}, Vec3{2, 0, 2}, Vec3{2, 1, 2}, Vec3{0, 1, 2},  // a quad in z = 2, counterclockwise from +z
                 Vec3{0, 0, 0}, Vec3{0, 0, 3}, Vec3{0, 3, 0},                 // a triangle in x = 0
                 Vec3{1, 0, 0}, Vec3{2, 0, 0}})                               // with (0,0,0): collinear
    m.add_vertex(p);
  m.add_face({0, 1, 2, 3});
  m.add_face({4, 5, 6});
  m.add_face({4, 7, 8});
  const std::vector<NormalSegment> s = face_normal_segments(m, 0.5);
  ASSERT_EQ(s.size(), 2u);  // the collinear face has no normal
  // Quad: centroid (1, 0.5, 2), normal +z.
  EXPECT_EQ(s[0].face, 0u);
  expect_near(s[0].from, {1, 0.5, 2});
  expect_near(s[0].to, {1, 0.5, 2.5});
  // Triangle: (b − a) × (c − a) = (0,0,3) × (0,3,0) = (−9, 0, 0), so n = −x; centroid (0, 1, 1).
  EXPECT_EQ(s[1].face, 1u);
  expect_near(s[1].from, {0, 1, 1});
  expect_near(s[1].to, {-0.5, 1, 1});
}

TEST(WireframeNormals, DrawsEachSegmentAsAWorldSegment) {
  // Orthographic from +z onto 8 × 8 pixels over [−4, 4]² (raster x = 4 + x, y = 4 − y): the
  // triangle's normal (−x, (0,0,3) × (0,4.5,0) = (−13.5, 0, 0)) from its centroid (0, 1.5, 1) to
  // (−2, 1.5, 1) runs along raster y = 2.5 (pixel row 2) from x = 4 to x = 2.
  Mesh m;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{0, 0, 3}, Vec3{0, 4.5, 0}}) m.add_vertex(p);
  m.add_face({0, 1, 2});
  Image img(8, 8, Rgba{1, 1, 1, 1});
  WireframeRenderer r(img, Camera::orthographic({{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 0}, 8, 1, 1, 20));
  const std::vector<NormalSegment> s = face_normal_segments(m, 2);
  ASSERT_EQ(s.size(), 1u);
  expect_near(s[0].from, {0, 1.5, 1});
  draw_normal_segments(r, s, Rgba{0, 0, 0, 1});
  EXPECT_EQ(r.stats().segments, 1u);
  EXPECT_EQ(r.stats().rejected, 0u);
  int inked = 0, off_row = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      if (!(img.at(x, y) == Rgba{1, 1, 1, 1})) {
        ++inked;
        off_row += y != 2 || x < 2 || x > 4;
      }
  EXPECT_GE(inked, 2);
  EXPECT_EQ(off_row, 0);
}

}  // namespace
}  // namespace softgfx
