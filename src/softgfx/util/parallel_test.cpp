#include <softgfx/util/parallel.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 5}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (std::size_t count : {0u, 1u, 7u, 1000u}) {
      std::vector<std::atomic<int>> hits(count);
      std::atomic<bool> bad_worker{false};
      pool.parallel_for(count, [&](std::size_t i, int worker) {
        hits[i].fetch_add(1);
        if (worker < 0 || worker >= pool.size()) bad_worker = true;
      });
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(hits[i].load(), 1) << "threads " << threads << " index " << i;
      EXPECT_FALSE(bad_worker.load());
    }
  }
}

TEST(ThreadPool, ReusableAndRethrows) {
  ThreadPool pool(3);
  for (int round = 0; round < 50; ++round) {
    std::atomic<int> sum{0};
    pool.parallel_for(100, [&](std::size_t i, int) { sum += static_cast<int>(i); });
    EXPECT_EQ(sum.load(), 4950) << "round " << round;
  }
  EXPECT_THROW(pool.parallel_for(64, [](std::size_t i, int) {
                 if (i == 17) throw std::runtime_error("boom");
               }),
               std::runtime_error);
  // Still usable after an exception.
  std::atomic<int> n{0};
  pool.parallel_for(10, [&](std::size_t, int) { ++n; });
  EXPECT_EQ(n.load(), 10);
}

// Jobs back to back (the helpers still watching for the next one) and after a pause (the helpers
// asleep), small and large: every index once, and no worker id in use by two calls at a time
// (a helper that wakes after the caller has claimed every index must not join a later job's).
TEST(ThreadPool, JobsBackToBackAndAfterTheHelpersSleptKeepWorkersApart) {
  ThreadPool pool(3);
  std::atomic<int> in_use[3] = {0, 0, 0};
  for (int round = 0; round < 300; ++round) {
    if (round % 25 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::size_t count = static_cast<std::size_t>(round % 9 + 1) * (round % 2 == 0 ? 1u : 40u);
    std::vector<std::atomic<int>> hits(count);
    std::atomic<bool> shared_worker{false};
    pool.parallel_for(count, [&](std::size_t i, int worker) {
      if (in_use[worker].fetch_add(1) != 0) shared_worker = true;
      hits[i].fetch_add(1);
      if (i % 16 == 0) std::this_thread::yield();
      in_use[worker].fetch_sub(1);
    });
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << "round " << round << " index " << i;
    ASSERT_FALSE(shared_worker.load()) << "round " << round;
  }
}

TEST(ThreadPool, DefaultUsesTheHardware) {
  ThreadPool pool(0);
  EXPECT_EQ(pool.size(), hardware_threads());
  EXPECT_GE(hardware_threads(), 1);
}

}  // namespace
}  // namespace softgfx
