// max_allreduce with ranks as threads, K = 1 … 7 (powers of two and folds), against the maximum
// taken directly over every rank's array, for lengths below and above K and arrays with long
// empty (−∞) stretches; the bytes a rank sends against Rabenseifner's 2·M·(1 − 1/p); and arrays
// of other lengths are an Error, not a hang.
#include <softgfx/distribute/max_allreduce.h>

#include <algorithm>
#include <cstdint>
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

// Rank r's array with the stretches of `rank_values` outside [n·r/(k+1), n·(r+2)/(k+1)) emptied:
// each rank's occluders cover a part of the map, as a share's do.
std::vector<float> rank_stretch(int rank, int k, std::size_t n) {
  std::vector<float> v = rank_values(rank, n);
  const std::size_t r = static_cast<std::size_t>(rank), kk = static_cast<std::size_t>(k) + 1;
  for (std::size_t i = 0; i < n; ++i)
    if (i < n * r / kk || i >= n * (r + 2) / kk) v[i] = -std::numeric_limits<float>::infinity();
  return v;
}

void expect_maximum_on_every_rank(int k, std::size_t n, std::vector<float> (*values_of)(int, int, std::size_t)) {
  std::vector<float> expected(n, -std::numeric_limits<float>::infinity());
  for (int r = 0; r < k; ++r) {
    const std::vector<float> v = values_of(r, k, n);
    for (std::size_t i = 0; i < n; ++i) expected[i] = std::max(expected[i], v[i]);
  }
  std::vector<std::vector<float>> results(static_cast<std::size_t>(k));
  run_ranks(k, [&](Communicator& c) {
    std::vector<float> v = values_of(c.rank(), k, n);
    max_allreduce(c, v);
    results[static_cast<std::size_t>(c.rank())] = v;
  });
  for (int r = 0; r < k; ++r) {
    ASSERT_EQ(results[static_cast<std::size_t>(r)].size(), n);
    EXPECT_TRUE(n == 0 || std::memcmp(results[static_cast<std::size_t>(r)].data(), expected.data(), n * sizeof(float)) == 0)
        << "rank " << r << " of " << k << ", length " << n;
  }
}

TEST(MaxAllreduce, EveryRankGetsTheMaximumOverAllRanks) {
  for (int k = 1; k <= 7; ++k)
    for (std::size_t n : {0, 1, 2, 3, 5, 37, 1000})
      expect_maximum_on_every_rank(k, n, [](int r, int, std::size_t len) { return rank_values(r, len); });
}

TEST(MaxAllreduce, EveryRankGetsTheMaximumOfArraysWithEmptyStretches) {
  for (int k = 1; k <= 7; ++k)
    for (std::size_t n : {3, 37, 1000}) expect_maximum_on_every_rank(k, n, rank_stretch);
}

// Rabenseifner's allreduce sends 2·M·(1 − 1/p) elements per rank of p (recursive doubling sent
// M·log₂ p: 2M at p = 4); the runs' headers (16 bytes each, one run per block of a dense array)
// and each block's length (8 bytes) come on top.  A rank whose array is empty but for an eighth
// sends at most that eighth twice over.
TEST(MaxAllreduce, ARankSendsTwiceItsShareOfTheArrayAtMost) {
  const std::size_t n = 4096, bytes = n * sizeof(float);
  std::vector<std::uint64_t> dense(4), sparse(4);
  run_ranks(4, [&](Communicator& c) {
    std::vector<float> v(n, 1.0f + static_cast<float>(c.rank()));
    const std::uint64_t before = c.bytes_sent();
    max_allreduce(c, v);
    dense[static_cast<std::size_t>(c.rank())] = c.bytes_sent() - before;
    EXPECT_EQ(v[0], 4.0f);
  });
  run_ranks(4, [&](Communicator& c) {
    std::vector<float> v(n, -std::numeric_limits<float>::infinity());
    std::fill(v.begin(), v.begin() + n / 8, 1.0f);
    const std::uint64_t before = c.bytes_sent();
    max_allreduce(c, v);
    sparse[static_cast<std::size_t>(c.rank())] = c.bytes_sent() - before;
  });
  for (int r = 0; r < 4; ++r) {
    EXPECT_LE(dense[static_cast<std::size_t>(r)], 2 * bytes * 3 / 4 + 4 * (16 + 8)) << "rank " << r;
    EXPECT_GE(dense[static_cast<std::size_t>(r)], 2 * bytes * 3 / 4) << "rank " << r;
    EXPECT_LE(sparse[static_cast<std::size_t>(r)], 2 * bytes / 8 + 4 * (16 + 8)) << "rank " << r;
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
