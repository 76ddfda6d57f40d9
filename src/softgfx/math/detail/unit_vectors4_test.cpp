#include <softgfx/math/detail/unit_vectors4.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <softgfx/math/vec.h>

namespace softgfx {
namespace {

// Bitwise equality of doubles (a NaN equals a NaN; 0 and −0 differ).
bool same_bits4(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The vectors in lanes of four, run through make_unit4, against the scalar formula per vector:
// v / sqrt(v·v) where that length is > 0, else v itself (Kept) or zero (Zero).
template <detail::NotUnit kOther> void expect_unit4_scalar_bits(const std::vector<Vec3>& vs) {
  for (std::size_t first = 0; first + 4 <= vs.size(); first += 4) {
    detail::Vec3Lanes4 lanes;
    for (int k = 0; k < 4; ++k) lanes.x[k] = vs[first + k].x, lanes.y[k] = vs[first + k].y, lanes.z[k] = vs[first + k].z;
    detail::make_unit4<kOther>(lanes);
    for (int k = 0; k < 4; ++k) {
      const Vec3 v = vs[first + k];
      const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      const Vec3 want = len > 0 ? Vec3{v.x / len, v.y / len, v.z / len} : kOther == detail::NotUnit::Kept ? v : Vec3{};
      EXPECT_TRUE(same_bits4(lanes.length[k], len)) << first + k;
      EXPECT_TRUE(same_bits4(lanes.x[k], want.x) && same_bits4(lanes.y[k], want.y) && same_bits4(lanes.z[k], want.z))
          << "vector " << first + k << ": " << v.x << " " << v.y << " " << v.z;
      if (kOther == detail::NotUnit::Kept) {
        // Kept is normalize() itself.
        const Vec3 n = normalize(v);
        EXPECT_TRUE(same_bits4(lanes.x[k], n.x) && same_bits4(lanes.y[k], n.y) && same_bits4(lanes.z[k], n.z));
      }
    }
  }
}

std::vector<Vec3> unit4_test_vectors() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Vec3> vs;
  for (int i = 0; i < 400; ++i) vs.push_back({u(rng), u(rng), u(rng)});
  const double nan = std::numeric_limits<double>::quiet_NaN(), tiny = std::numeric_limits<double>::denorm_min();
  // Zero lengths, a NaN, an underflowing square (length 0 from a nonzero vector), huge and
  // axis-aligned ones, mixed into groups of four with ordinary ones.
  for (const Vec3 v : {Vec3{}, Vec3{-0.0, 0, 0}, Vec3{nan, 1, 0}, Vec3{tiny, 0, 0}, Vec3{1e-160, 1e-160, 0},
                       Vec3{1e150, -1e150, 1e150}, Vec3{0, 0, -5}, Vec3{3, 4, 0}}) {
    vs.push_back(v);
    vs.push_back({u(rng), u(rng), u(rng)});
  }
  while (vs.size() % 4 != 0) vs.push_back({1, 2, 3});
  return vs;
}

TEST(UnitVectors4, KeptIsTheScalarNormalizeBitForBit) { expect_unit4_scalar_bits<detail::NotUnit::Kept>(unit4_test_vectors()); }

TEST(UnitVectors4, ZeroGivesZeroWhereTheLengthIsNotPositive) {
  expect_unit4_scalar_bits<detail::NotUnit::Zero>(unit4_test_vectors());
  detail::Vec3Lanes4 lanes{{0, 3, std::numeric_limits<double>::quiet_NaN(), 0}, {0, 4, 0, 0}, {0, 0, 0, 2}, {}};
  detail::make_unit4<detail::NotUnit::Zero>(lanes);
  // By hand: (0,0,0) → 0; (3,4,0) → (0.6, 0.8, 0), length 5; NaN → 0; (0,0,2) → (0,0,1), length 2.
  EXPECT_EQ(lanes.x[0], 0.0);
  EXPECT_NEAR(lanes.x[1], 0.6, 1e-15);
  EXPECT_NEAR(lanes.y[1], 0.8, 1e-15);
  EXPECT_EQ(lanes.length[1], 5.0);
  EXPECT_EQ(lanes.x[2], 0.0);
  EXPECT_EQ(lanes.z[3], 1.0);
  EXPECT_EQ(lanes.length[3], 2.0);
}

}  // namespace
}  // namespace softgfx
