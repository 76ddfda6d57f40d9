#include <softgfx/radiosity/form_factor.h>

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/math/angle.h>  // kPi

#include <softgfx/radiosity/hemicube.h>
#include <softgfx/radiosity/ray_form_factor.h>
#include <softgfx/util/error.h>

namespace softgfx::radiosity {
namespace {


// Hottel's crossed closed forms, as catalogued by Howell ("A Catalog of Radiation Heat Transfer
// Configuration Factors", configurations C-11 and C-14; Siegel & Howell, Thermal Radiation Heat
// Transfer, appendix C).
// Two parallel coaxial a × b rectangles at distance c.
double parallel_rectangles(double a, double b, double c) {
  const double x = a / c, y = b / c;
  const double x1 = std::sqrt(1 + x * x), y1 = std::sqrt(1 + y * y);
  return 2 / (kPi * x * y) *
         (std::log(std::sqrt((1 + x * x) * (1 + y * y) / (1 + x * x + y * y))) + x * y1 * std::atan(x / y1) +
          y * x1 * std::atan(y / x1) - x * std::atan(x) - y * std::atan(y));
}
// From a w × l rectangle to an h × l rectangle perpendicular to it along their common edge l.
double perpendicular_rectangles(double w, double h, double l) {
  const double W = w / l, H = h / l, W2 = W * W, H2 = H * H, s = std::sqrt(W2 + H2);
  const double log_term = std::log((1 + W2) * (1 + H2) / (1 + W2 + H2)) +
                          W2 * std::log(W2 * (1 + W2 + H2) / ((1 + W2) * (W2 + H2))) +
                          H2 * std::log(H2 * (1 + H2 + W2) / ((1 + H2) * (H2 + W2)));
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - s * std::atan(1 / s) + 0.25 * log_term) / (kPi * W);
}
// From a differential area to a parallel a × b rectangle at distance c with one corner above it
// (Howell B-3); a centred rectangle is four of them.
double point_to_corner_rectangle(double a, double b, double c) {
  const double A = a / c, B = b / c, A1 = std::sqrt(1 + A * A), B1 = std::sqrt(1 + B * B);
  return (A / A1 * std::atan(B / A1) + B / B1 * std::atan(A / B1)) / (2 * kPi);
}

// The rectangle [x0, x1] × [y0, y1] in the plane z, facing +z (up) or −z (down).
Quad horizontal(double x0, double x1, double y0, double y1, double z, bool up) {
  if (up) return {Vec3{x0, y0, z}, Vec3{x1, y0, z}, Vec3{x1, y1, z}, Vec3{x0, y1, z}};
  return {Vec3{x0, y0, z}, Vec3{x0, y1, z}, Vec3{x1, y1, z}, Vec3{x1, y0, z}};
}

Quad reversed(const Quad& q) { return {q[0], q[3], q[2], q[1]}; }

TEST(FormFactor, ParallelCoaxialRectanglesMatchHottel) {
  struct Case {
    double a, b, c;
  } cases[] = {{1, 1, 1}, {2, 1, 1}, {1, 3, 0.5}, {0.2, 0.3, 2}, {5, 5, 0.25}};
  for (const Case& k : cases) {
    const Quad from = horizontal(0, k.a, 0, k.b, 0, true);
    const Quad to = horizontal(0, k.a, 0, k.b, k.c, false);
    const double expected = parallel_rectangles(k.a, k.b, k.c);
    EXPECT_NEAR(analytic_form_factor(from, to), expected, 1e-10 * expected) << k.a << " x " << k.b << " at " << k.c;
  }
  // The textbook value for unit squares one apart.
  EXPECT_NEAR(parallel_rectangles(1, 1, 1), 0.19982, 5e-6);
}

TEST(FormFactor, PerpendicularRectanglesSharingAnEdgeMatchHottel) {
  struct Case {
    double w, h, l;
  } cases[] = {{1, 1, 1}, {2, 1, 1}, {1, 2, 3}, {0.5, 4, 1}, {3, 0.25, 0.5}};
  for (const Case& k : cases) {
    // Floor [0, w] × [0, l] facing +z; wall at x = 0, y ∈ [0, l], z ∈ [0, h], facing +x.
    const Quad floor = horizontal(0, k.w, 0, k.l, 0, true);
    const Quad wall{Vec3{0, 0, 0}, Vec3{0, k.l, 0}, Vec3{0, k.l, k.h}, Vec3{0, 0, k.h}};
    const double expected = perpendicular_rectangles(k.w, k.h, k.l);
    EXPECT_NEAR(analytic_form_factor(floor, wall), expected, 1e-9 * expected) << k.w << ", " << k.h << ", " << k.l;
  }
  EXPECT_NEAR(perpendicular_rectangles(1, 1, 1), 0.20004, 5e-6);
}

TEST(FormFactor, PointToParallelRectangleMatchesClosedForm) {
  for (double c : {0.1, 0.5, 1.0, 3.0}) {
    const Quad from = horizontal(-0.1, 0.1, -0.2, 0.2, 0, true);  // centre at the origin
    const Quad to = horizontal(-1, 1, -0.5, 0.5, c, false);
    const double expected = 4 * point_to_corner_rectangle(1, 0.5, c);
    EXPECT_NEAR(point_form_factor(from, to), expected, 1e-13) << "distance " << c;
    // A receiver much larger than its distance approaches the whole hemisphere.
  }
  EXPECT_NEAR(point_polygon_form_factor({0, 0, 0}, {0, 0, 1}, horizontal(-1e4, 1e4, -1e4, 1e4, 1, false)), 1.0, 1e-4);
}

// Direct midpoint-rule integration of cos θ_i cos θ_j / (π r²) over the receiver: a second method.
double brute_point_factor(Vec3 x, Vec3 n, const Quad& q, int cells) {
  const Vec3 nj = polygon_normal(q);
  double sum = 0;
  for (const SamplePoint& s : quad_sample_points(q, cells)) {
    const Vec3 d = s.position - x;
    const double r2 = dot(d, d);
    const double ci = dot(n, d) / std::sqrt(r2), cj = -dot(nj, d) / std::sqrt(r2);
    if (ci > 0 && cj > 0) sum += ci * cj / (kPi * r2) * s.weight;
  }
  return sum;
}

TEST(FormFactor, PolygonPartlyBehindTheTangentPlaneIsClippedFirst) {
  // A wall at x = 1 reaching below the point's plane: only its upper half counts.
  const Quad wall{Vec3{1, -1, -1}, Vec3{1, -1, 1}, Vec3{1, 1, 1}, Vec3{1, 1, -1}};  // faces −x
  ASSERT_LT(dot(polygon_normal(wall), Vec3{1, 0, 0}), 0);
  const Quad upper{Vec3{1, -1, 0}, Vec3{1, -1, 1}, Vec3{1, 1, 1}, Vec3{1, 1, 0}};
  const double f = point_polygon_form_factor({0, 0, 0}, {0, 0, 1}, wall);
  EXPECT_NEAR(f, point_polygon_form_factor({0, 0, 0}, {0, 0, 1}, upper), 1e-15);
  EXPECT_NEAR(f, brute_point_factor({0, 0, 0}, {0, 0, 1}, upper, 1000), 2e-5);
  // Tilted receivers straddling the plane, against the brute-force integral of the whole quad.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 c{u(rng) * 2, u(rng) * 2, 0.5 + u(rng) * 0.4};
    const Vec3 e1{u(rng), u(rng), u(rng)}, e2{u(rng), u(rng), u(rng)};
    Quad q{c - e1 - e2, c + e1 - e2, c + e1 + e2, c - e1 + e2};
    if (dot(polygon_normal(q), c) > 0) q = reversed(q);  // turned toward the origin
    if (polygon_area(q) < 0.1) continue;
    EXPECT_NEAR(point_polygon_form_factor({0, 0, 0}, {0, 0, 1}, q), brute_point_factor({0, 0, 0}, {0, 0, 1}, q, 800),
                2e-4)
        << "trial " << trial;
  }
}

TEST(FormFactor, BackSideGivesZero) {
  const Quad from = horizontal(0, 1, 0, 1, 0, true);
  const Quad to = horizontal(0, 1, 0, 1, 1, false);
  EXPECT_GT(analytic_form_factor(from, to), 0.19);
  EXPECT_EQ(analytic_form_factor(from, reversed(to)), 0.0);      // the receiver's back
  EXPECT_EQ(analytic_form_factor(reversed(from), to), 0.0);      // the source faces away
  EXPECT_EQ(point_form_factor(from, reversed(to)), 0.0);
  EXPECT_EQ(hemicube_form_factor(from, reversed(to), 64, 4, false), 0.0);
  EXPECT_EQ(ray_form_factor(from, reversed(to), 16, 4, false), 0.0);
}

TEST(FormFactor, CubeFacesFromOneFaceSumToOne) {
  // The inside of the unit cube, every face turned inward; from the floor.
  const Quad floor = horizontal(0, 1, 0, 1, 0, true);
  const Quad faces[5] = {
      horizontal(0, 1, 0, 1, 1, false),                                  // ceiling
      {Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 1, 1}, Vec3{0, 0, 1}},      // x = 0, facing +x
      {Vec3{1, 0, 0}, Vec3{1, 0, 1}, Vec3{1, 1, 1}, Vec3{1, 1, 0}},      // x = 1, facing −x
      {Vec3{0, 0, 0}, Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{1, 0, 0}},      // y = 0, facing +y
      {Vec3{0, 1, 0}, Vec3{1, 1, 0}, Vec3{1, 1, 1}, Vec3{0, 1, 1}},      // y = 1, facing −y
  };
  double analytic = 0, point = 0, hemi = 0;
  for (const Quad& f : faces) {
    analytic += analytic_form_factor(floor, f);
    point += point_form_factor(floor, f);
    hemi += hemicube_form_factor(floor, f, 32, 3, false);
  }
  EXPECT_NEAR(analytic, 1.0, 1e-10);
  EXPECT_NEAR(point, 1.0, 1e-13);
  EXPECT_NEAR(hemi, 1.0, 1e-12);  // every cell of every hemicube sees exactly one face
  // The floor itself and a coplanar neighbour get nothing.
  EXPECT_EQ(analytic_form_factor(floor, floor), 0.0);
  EXPECT_EQ(analytic_form_factor(floor, horizontal(1, 2, 0, 1, 0, true)), 0.0);
}

TEST(FormFactor, ReciprocityOfRandomPairs) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  int tested = 0;
  for (int trial = 0; trial < 30; ++trial) {
    auto random_quad = [&](Vec3 centre) {
      const Vec3 e1{u(rng), u(rng), u(rng)}, e2{u(rng), u(rng), u(rng)};
      const double s = 0.3 + 0.2 * u(rng);
      return Quad{centre - e1 - e2 * s, centre + e1 - e2, centre + e1 * s + e2, centre - e1 + e2};
    };
    Quad a = random_quad({u(rng), u(rng), u(rng)}), b = random_quad({u(rng) + 2, u(rng), u(rng)});
    try {
      check_quad(a, "a");
      check_quad(b, "b");
    } catch (const Error&) {
      continue;  // a random corner came out non-convex
    }
    const double ab = polygon_area(a) * analytic_form_factor(a, b);
    const double ba = polygon_area(b) * analytic_form_factor(b, a);
    EXPECT_NEAR(ab, ba, 1e-10 * std::max(ab, 1e-3)) << "trial " << trial;
    ++tested;
  }
  EXPECT_GT(tested, 5);
  // And for a pair that shares an edge and differs in size.
  const Quad floor = horizontal(0, 2, 0, 1, 0, true);
  const Quad wall{Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 1, 0.5}, Vec3{0, 0, 0.5}};
  EXPECT_NEAR(2 * analytic_form_factor(floor, wall), 0.5 * analytic_form_factor(wall, floor), 1e-10);
}

TEST(Hemicube, DeltaFormFactorsSumToOne) {
  for (int n : {2, 3, 16, 101}) {
    const Hemicube h(n);
    double sum = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) sum += h.top_delta(i, j);
    for (int j = 0; j < h.side_rows(); ++j)
      for (int i = 0; i < n; ++i) sum += 4 * h.side_delta(i, j);
    EXPECT_NEAR(sum, 1.0, 1e-12) << "N = " << n;
    // The textbook delta form factor ΔA / (π (x² + y² + 1)²) is the cell's exact value at its
    // centre, to O(ΔA²): for the top face's centre cell (x = y = 0) and a side cell.
    if (n == 101) {
      const double da = (2.0 / n) * (2.0 / n);
      EXPECT_NEAR(h.top_delta(50, 50), da / kPi, 2e-4 * da / kPi);
      const double z = (h.side_rows() - 0.5) / h.side_rows(), dz = 1.0 / h.side_rows();  // top row, y = 0
      const double side = z * (2.0 / n) * dz / (kPi * (z * z + 1) * (z * z + 1));
      EXPECT_NEAR(h.side_delta(50, h.side_rows() - 1), side, 1e-3 * side);
    }
  }
}

TEST(Hemicube, ConvergesToTheAnalyticValue) {
  const Quad from = horizontal(0, 1, 0, 1, 0, true);
  const Quad to{Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 1, 1}, Vec3{0, 0, 1}};
  const double exact = perpendicular_rectangles(1, 1, 1);
  const double point_exact = point_form_factor(from, to);
  double previous = 1;
  for (int n : {16, 64, 256}) {
    const double err = std::fabs(hemicube_form_factor(from, to, n, 8, false) - exact);
    EXPECT_LT(err, 0.6 * previous) << "N = " << n;
    previous = err;
    EXPECT_NEAR(hemicube_form_factor(from, to, n, 1, true), point_exact, 4.0 / n) << "N = " << n;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(RayFormFactor, ConvergesToTheAnalyticValueAndIsDeterministic) {
  const Quad from = horizontal(0, 1, 0, 1, 0, true);
  const Quad to = horizontal(0, 1, 0, 1, 1, false);
  const double exact = parallel_rectangles(1, 1, 1);
  const double coarse = std::fabs(ray_form_factor(from, to, 4, 4, false) - exact);
  const double fine = std::fabs(ray_form_factor(from, to, 64, 16, false) - exact);
  EXPECT_LT(fine, 2e-3);
  EXPECT_LT(fine, coarse);
  EXPECT_EQ(ray_form_factor(from, to, 16, 4, false), ray_form_factor(from, to, 16, 4, false));
  EXPECT_NEAR(ray_form_factor(from, to, 256, 1, true), point_form_factor(from, to), 2e-3);
  // Malley's rays: a huge receiver catches every ray.
  EXPECT_EQ(ray_point_form_factor({0, 0, 0}, {0, 0, 1}, horizontal(-1e6, 1e6, -1e6, 1e6, 1e-3, false), 32, 1), 1.0);
}

TEST(FormFactor, CheckQuadRejectsBadPatches) {
  const Quad good = horizontal(0, 1, 0, 1, 0, true);
  EXPECT_NO_THROW(check_quad(good, "--from"));
  EXPECT_NO_THROW(check_quad(reversed(good), "--from"));  // the other side is a patch too
  const Quad nonplanar{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0.1}, Vec3{0, 1, 0}};
  const Quad bowtie{Vec3{0, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  const Quad concave{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.2, 0.2, 0}, Vec3{0, 1, 0}};
  const Quad repeated{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  const Quad collinear{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{3, 0, 0}};
  const Quad straight{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 1, 0}};
  const Quad huge{Vec3{0, 0, 0}, Vec3{2e6, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  for (const Quad& q : {nonplanar, bowtie, concave, repeated, collinear, straight, huge}) {
    try {
      check_quad(q, "--to");
      ADD_FAILURE() << "accepted a bad quad starting " << q[1].x << "," << q[1].y << "," << q[2].z;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--to: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace softgfx::radiosity
