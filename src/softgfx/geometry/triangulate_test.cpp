// Triangulation of huge non-convex faces: one OBJ face of 100 000 corners once took O(n²) ear
// tests per pass (19 s to ray trace); the grid of reflex corners makes it near-linear.  The
// results are checked exactly: n − 2 triangles, all counterclockwise, covering the polygon's area.
#include <softgfx/geometry/mesh.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

// A comb in the plane z = 0, counterclockwise seen from +z: a base 0 … T × 0 … 1 and T spikes of
// height 9 on top.  2T + 3 corners, area T + 4.5·T.
Mesh comb(int teeth) {
  Mesh m;
  std::vector<std::uint32_t> face;
  face.push_back(m.add_vertex({0, 0, 0}));
  face.push_back(m.add_vertex({static_cast<double>(teeth), 0, 0}));
  for (int k = teeth; k >= 0; --k) {
    face.push_back(m.add_vertex({static_cast<double>(k), 1, 0}));
    if (k > 0) face.push_back(m.add_vertex({k - 0.5, 10, 0}));
  }
  m.add_face(face);
  return m;
}

// A star of `points` spikes (radii 1 and 0.5), counterclockwise: 2·points corners.
Mesh star(int points) {
  Mesh m;
  std::vector<std::uint32_t> face;
  const int n = 2 * points;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / n, r = k % 2 ? 0.5 : 1.0;
    face.push_back(m.add_vertex({r * std::cos(a), r * std::sin(a), 0}));
  }
  m.add_face(face);
  return m;
}

// Sum of the triangles' signed areas (z = 0 plane), and the smallest of them.
void areas(const Mesh& m, const Triangulation& t, double& sum, double& smallest) {
  sum = 0;
  smallest = 1e300;
  for (const auto& c : t.corners) {
    const Vec3 a = m.corner_position(c[0]), b = m.corner_position(c[1]), d = m.corner_position(c[2]);
    const double area = 0.5 * ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x));
    sum += area;
    smallest = std::min(smallest, area);
  }
}

TEST(Triangulate, HugeCombIsCutIntoEars) {
  for (int teeth : {3, 1000, 50000}) {
    const Mesh m = comb(teeth);
    const Triangulation t = triangulate(m);
    const std::size_t n = m.corner_count();
    ASSERT_EQ(t.corners.size(), n - 2) << teeth;
    double sum = 0, smallest = 0;
    areas(m, t, sum, smallest);
    EXPECT_NEAR(sum, 5.5 * teeth, 1e-9 * teeth) << teeth;
    EXPECT_GE(smallest, 0.0) << teeth << ": a clockwise triangle lies outside the polygon";
  }
}

TEST(Triangulate, HugeStarIsCutIntoEars) {
  const int points = 50000;  // 100 000 corners
  const Mesh m = star(points);
  const Triangulation t = triangulate(m);
  ASSERT_EQ(t.corners.size(), m.corner_count() - 2);
  double sum = 0, smallest = 0;
  areas(m, t, sum, smallest);
  // 2·points triangles (centre, outer, inner): each ½·1·0.5·sin(π/points).
  const double expected = 2 * points * 0.5 * 1.0 * 0.5 * std::sin(3.14159265358979323846 / points);
  EXPECT_NEAR(sum, expected, 1e-9);
  EXPECT_GE(smallest, -1e-15);
}

}  // namespace
}  // namespace softgfx
