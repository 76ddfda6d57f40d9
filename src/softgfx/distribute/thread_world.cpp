// The in-process world: one mailbox per rank (a list of messages with their sender and tag)
// under one mutex, a condition variable to wake receivers, and an abort flag that wakes them all.
#include <softgfx/distribute/thread_world.h>

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

constexpr int kAnyRank = -1;

struct Envelope {
  int from = 0, tag = 0;
  Bytes data;
};

struct World {
  explicit World(int n) : mailboxes(static_cast<std::size_t>(n)) {}
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<std::deque<Envelope>> mailboxes;  // by receiver
  bool aborted = false;
  std::string why;
};

class ThreadRank final : public Communicator {
 public:
  ThreadRank(World& world, int rank) : world_(world), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(world_.mailboxes.size()); }

  void send(int to, int tag, std::span<const std::byte> data) override {
    if (to < 0 || to >= size()) fail("send to rank " + std::to_string(to) + " of " + std::to_string(size()));
    {
      std::lock_guard lock(world_.mutex);
      if (world_.aborted) aborted();
      world_.mailboxes[static_cast<std::size_t>(to)].push_back({rank_, tag, Bytes(data.begin(), data.end())});
    }
    count_sent(data.size());
    world_.arrived.notify_all();
  }

  Bytes receive(int from, int tag) override { return wait(from, tag).data; }
  Message receive_any(int tag) override { return wait(kAnyRank, tag); }

  std::optional<Message> poll(int tag) override {
    std::lock_guard lock(world_.mutex);
    if (world_.aborted) aborted();
    return take(kAnyRank, tag);
  }

  void abort(const std::string& why, int /*exit_status: the rethrown error's*/) override {
    {
      std::lock_guard lock(world_.mutex);
      if (!world_.aborted) world_.why = why;
      world_.aborted = true;
    }
    world_.arrived.notify_all();
  }

 private:
  // (The world's mutex is held.)
  std::optional<Message> take(int from, int tag) {
    std::deque<Envelope>& box = world_.mailboxes[static_cast<std::size_t>(rank_)];
    for (auto it = box.begin(); it != box.end(); ++it)
      if (it->tag == tag && (from == kAnyRank || it->from == from)) {
        Message m{it->from, std::move(it->data)};
        box.erase(it);
        return m;
      }
    return std::nullopt;
  }
  Message wait(int from, int tag) {
    std::unique_lock lock(world_.mutex);
    for (;;) {
      if (world_.aborted) aborted();
      if (std::optional<Message> m = take(from, tag)) return std::move(*m);
      world_.arrived.wait(lock);
    }
  }
  [[noreturn]] void aborted() const { fail("rank " + std::to_string(rank_) + " stopped: another rank failed: " + world_.why); }

  World& world_;
  int rank_;
};

}  // namespace

void run_ranks(int ranks, const std::function<void(Communicator&)>& body) {
  if (ranks < 1) fail("ranks: " + std::to_string(ranks) + " is not a whole number from 1");
  World world(ranks);
  std::mutex first_mutex;
  std::exception_ptr first;  // the rank that failed first (the others then fail as aborted)
  auto run = [&](int r) {
    ThreadRank comm(world, r);
    try {
      body(comm);
    } catch (const std::exception& e) {
      {
        std::lock_guard lock(first_mutex);
        if (!first) first = std::current_exception();
      }
      comm.abort("rank " + std::to_string(r) + ": " + e.what(), 2);
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(ranks - 1));
  for (int r = 1; r < ranks; ++r) threads.emplace_back(run, r);
  run(0);
  for (std::thread& t : threads) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace softgfx::distribute
