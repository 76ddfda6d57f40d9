// The hemicube's per-face trace: the faces' shares add up to F, and a target that fills the top
// face exactly is seen on all N × N top cells and nowhere else, with the closed-form factor.
#include <softgfx/radiosity/hemicube.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace softgfx::radiosity {
namespace {

TEST(HemicubeTrace, TargetFillingTheTopFace) {
  // From the centre of the square [−1, 1]² (normal +z) to the same square at height 1, facing
  // down: exactly the top face of the hemicube.  4 × Howell's B-3 with a = b = c = 1:
  // F = (2√2/π) atan(1/√2); the top cells' ΔF are exact, so their sum is that to rounding.
  const Quad from{Vec3{-1, -1, 0}, Vec3{1, -1, 0}, Vec3{1, 1, 0}, Vec3{-1, 1, 0}};
  const Quad to{Vec3{-1, -1, 1}, Vec3{-1, 1, 1}, Vec3{1, 1, 1}, Vec3{1, -1, 1}};
  const double exact = 2 * std::sqrt(2.0) / std::numbers::pi * std::atan(1 / std::sqrt(2.0));
  for (int n : {8, 33}) {
    HemicubeFaces faces;
    const double f = hemicube_form_factor(from, to, n, 1, true, &faces);
    EXPECT_NEAR(f, exact, 1e-12) << "N = " << n;
    EXPECT_EQ(faces[0].cells, static_cast<long long>(n) * n) << "N = " << n;
    EXPECT_NEAR(faces[0].factor, f, 1e-15) << "N = " << n;
    for (std::size_t k = 1; k < 5; ++k) {
      EXPECT_EQ(faces[k].cells, 0) << kHemicubeFaceNames[k];
      EXPECT_EQ(faces[k].factor, 0) << kHemicubeFaceNames[k];
    }
  }
}

TEST(HemicubeTrace, FaceSharesSumToTheFormFactor) {
  // The unit floor to the wall along its edge x = 0: seen on the top and on the side toward −x.
  const Quad floor{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  const Quad wall{Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 1, 1}, Vec3{0, 0, 1}};
  for (bool point : {true, false}) {
    HemicubeFaces faces;
    const double f = hemicube_form_factor(floor, wall, 32, 4, point, &faces);
    EXPECT_EQ(f, hemicube_form_factor(floor, wall, 32, 4, point)) << "the trace changes nothing";
    double sum = 0;
    long long cells = 0;
    for (const HemicubeFaceSum& s : faces) sum += s.factor, cells += s.cells;
    EXPECT_NEAR(sum, f, 1e-15) << "point " << point;
    EXPECT_GT(faces[0].cells, 0);
    EXPECT_GT(faces[2].cells, 0) << "the -a side (a = +x, the first edge's direction)";
    EXPECT_EQ(faces[1].cells, 0) << "nothing toward +x";
    EXPECT_LE(cells, (point ? 1 : 16) * (32 * 32 + 4 * 32 * 16));
    const TraceTable t = hemicube_face_table(faces, 32, point ? 1 : 16, f);
    ASSERT_EQ(t.rows.size(), 5u);
    EXPECT_EQ(as_text(t.at(2, "face")), "-a");
    EXPECT_EQ(as_integer(t.at(0, "cells")), 32 * 32);
    EXPECT_EQ(as_integer(t.at(3, "cells")), 32 * 16);
    EXPECT_EQ(as_integer(t.at(2, "covered")), faces[2].cells);
    EXPECT_EQ(as_real(*t.result("F")), f);
  }
}

}  // namespace
}  // namespace softgfx::radiosity
