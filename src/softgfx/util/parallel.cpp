#include <softgfx/util/parallel.h>

#include <chrono>

namespace softgfx {

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
// WebAssembly without threads (the playground): one thread, the caller; a pool asked for more
// runs every job inline, in the same order of results.
constexpr bool kThreads = false;
#else
constexpr bool kThreads = true;
#endif

namespace {

// How long a helper that finished a job keeps watching for the next one before it sleeps: the
// jobs of one task often follow each other within tens of microseconds (the BVH build's record
// pass, then its tree), and a sleeping thread takes a futex wake-up and, on a busy machine, its
// next time slice to start.  Short, so an idle pool costs next to nothing.
constexpr auto kSpin = std::chrono::microseconds(50);

void pool_cpu_relax() {
#if (defined(__x86_64__) || defined(__i386__)) && !defined(__EMSCRIPTEN__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

int hardware_threads() {
  if (!kThreads) return 1;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool::ThreadPool(int threads) {
  const int n = !kThreads ? 1 : threads <= 0 ? hardware_threads() : threads;
  helpers_.reserve(static_cast<std::size_t>(n - 1));
  for (int w = 1; w < n; ++w) helpers_.emplace_back([this, w] { helper_loop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_.store(true, std::memory_order_relaxed);
  }
  wake_.notify_all();
  for (auto& t : helpers_) t.join();
}

// Claims indices until none are left (or a worker failed) and runs them.
void ThreadPool::work(int worker) {
  for (;;) {
    const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i >= job_count_ || failed_.load(std::memory_order_relaxed)) return;
    try {
      job_call_(job_fn_, i, worker);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
}

void ThreadPool::helper_loop(int worker) {
  std::size_t seen = 0;
  for (;;) {
    // Watch for the next job a little while before sleeping (without the lock).
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int k = 0; generation_.load(std::memory_order_relaxed) == seen && !stop_.load(std::memory_order_relaxed); ++k) {
      pool_cpu_relax();
      if (k % 64 == 63 && std::chrono::steady_clock::now() > until) break;
    }
    std::unique_lock lock(mutex_);
    if (generation_.load(std::memory_order_relaxed) == seen && !stop_.load(std::memory_order_relaxed)) {
      ++sleeping_;
      wake_.wait(lock, [&] { return stop_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_relaxed) != seen; });
      --sleeping_;
    }
    if (stop_.load(std::memory_order_relaxed)) return;
    seen = generation_.load(std::memory_order_relaxed);
    if (!open_) continue;  // every index was claimed before this helper came: nothing to join
    ++joined_;
    lock.unlock();
    work(worker);
    lock.lock();
    if (--joined_ == 0 && !open_) done_.notify_one();
  }
}

void ThreadPool::run(std::size_t count, void* fn, Trampoline call) {
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    job_count_ = count;
    job_fn_ = fn;
    job_call_ = call;
    next_.store(0, std::memory_order_relaxed);
    failed_.store(false, std::memory_order_relaxed);
    error_ = nullptr;
    open_ = true;
    generation_.store(generation_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    wake = sleeping_ > 0;
  }
  // (A spinning helper sees the new generation and takes the lock; only sleepers need a wake-up.)
  if (wake) wake_.notify_all();
  // The caller works too, from the first index: the job does not wait for any helper to wake.
  work(0);
  std::exception_ptr error;
  {
    // Every index is claimed: close the job to latecomers, wait for the helpers that joined.
    std::unique_lock lock(mutex_);
    open_ = false;
    done_.wait(lock, [&] { return joined_ == 0; });
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace softgfx
