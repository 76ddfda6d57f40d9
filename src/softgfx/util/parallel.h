// A small fork-join thread pool: parallel_for(count, fn) runs fn(index, worker) for every index
// in [0, count), spread over the pool's workers (the calling thread is worker 0) and returns when
// all are done.  Indices are handed out dynamically, so WHICH worker runs an index varies from run
// to run; results are deterministic for any thread count as long as fn writes only to storage
// owned by its index (or merges per-index results afterwards in index order), which is how every
// caller in softgfx uses it.  No global state: each renderer owns its pool.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace softgfx {

// The number of hardware threads (at least 1).
int hardware_threads();

class ThreadPool {
 public:
  // threads ≤ 0 means hardware_threads(); the pool starts threads − 1 helper threads.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Workers including the caller: fn's `worker` argument lies in [0, size()).
  int size() const { return static_cast<int>(helpers_.size()) + 1; }

  // Runs fn(index, worker) for index in [0, count).  The first exception thrown by fn is rethrown
  // here after every started index has finished (the remaining indices are skipped).
  // Not reentrant: fn must not call parallel_for on the same pool.
  template <typename Fn>
  void parallel_for(std::size_t count, Fn&& fn) {
    using F = std::remove_reference_t<Fn>;
    if (count == 0) return;
    if (helpers_.empty() || count == 1) {
      for (std::size_t i = 0; i < count; ++i) fn(i, 0);
      return;
    }
    run(count, const_cast<void*>(static_cast<const void*>(&fn)),
        [](void* f, std::size_t i, int w) { (*static_cast<F*>(f))(i, w); });
  }

 private:
  using Trampoline = void (*)(void*, std::size_t, int);
  void run(std::size_t count, void* fn, Trampoline call);
  void work(int worker);
  void helper_loop(int worker);

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The current job: published under mutex_ with a new generation_, claimed index by index.
  // A helper joins it only while it is open_: the caller closes it once every index is claimed
  // and waits only for the helpers that joined, not for those still waking up.
  std::size_t job_count_ = 0;
  void* job_fn_ = nullptr;
  Trampoline job_call_ = nullptr;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
  std::atomic<std::size_t> generation_{0};  // also read without the lock by spinning helpers
  bool open_ = false;
  int joined_ = 0;    // helpers working on the current job
  int sleeping_ = 0;  // helpers waiting on wake_
  std::atomic<bool> stop_{false};
};

}  // namespace softgfx
