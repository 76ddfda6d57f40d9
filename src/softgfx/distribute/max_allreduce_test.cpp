// max_allreduce with ranks as threads, K = 1 … 7 (powers of two and folds), against the maximum
// taken directly over every rank's array; and arrays of other lengths are an Error, not a hang.
#include <softgfx/distribute/max_allreduce.h>

#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <softgfx/distribute/thread_world.h>
#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

// Rank r's array: values from a small set (ties across ranks) and −∞ (an empty texel).
std::vector<float> rank_values(int rank, std::size_t n) {
  std::mt19937 rng(1234u + static_cast<unsigned>(rank));
  std::uniform_int_distribution<int> pick(0, 5);
  std::vector<float> v(n);
  for (float& x : v) {
    const int k = pick(rng);
    x = k == 0 ? -std::numeric_limits<float>::infinity() : 0.125f * static_cast<float>(k) - 0.3f;
  }
  return v;
}

TEST(MaxAllreduce, EveryRankGetsTheMaximumOverAllRanks) {
  const std::size_t n = 37;
  for (int k = 1; k <= 7; ++k) {
    std::vector<float> expected(n, -std::numeric_limits<float>::infinity());
    for (int r = 0; r < k; ++r) {
      const std::vector<float> v = rank_values(r, n);
      for (std::size_t i = 0; i < n; ++i) expected[i] = std::max(expected[i], v[i]);
    }
    std::vector<std::vector<float>> results(static_cast<std::size_t>(k));
    run_ranks(k, [&](Communicator& c) {
      std::vector<float> v = rank_values(c.rank(), n);
      max_allreduce(c, v);
      results[static_cast<std::size_t>(c.rank())] = v;
    });
    for (int r = 0; r < k; ++r)
      EXPECT_EQ(std::memcmp(results[static_cast<std::size_t>(r)].data(), expected.data(), n * sizeof(float)), 0)
          << "rank " << r << " of " << k;
  }
}

TEST(MaxAllreduce, ArraysOfOtherLengthsAreAnError) {
  EXPECT_THROW(run_ranks(3, [&](Communicator& c) {
                 std::vector<float> v(c.rank() == 1 ? 5 : 4, 0.0f);
                 max_allreduce(c, v);
               }),
               Error);
}

}  // namespace
}  // namespace softgfx::distribute
