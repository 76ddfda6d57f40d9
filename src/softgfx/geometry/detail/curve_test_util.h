// Helpers shared by the curve and surface tests: seeded random control points and a Vec3
// comparison that says which quantity differed.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/math/vec.h>

namespace softgfx::testing {

inline std::vector<Vec3> random_points(std::mt19937& rng, int n, double r = 5, bool planar = false) {
  std::uniform_real_distribution<double> u(-r, r);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    p.push_back({x, y, planar ? 0.0 : z});
  }
  return p;
}

inline void expect_near(Vec3 a, Vec3 b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace softgfx::testing
