// Dynamic dealing of work items (image tiles, animation frames) over ranks: rank 0 keeps the
// list, answers each request with the next item and works on items itself between requests;
// every other rank asks, works, returns the result with its next request, until rank 0 says
// there is no more.  Faster ranks simply take more items (self-scheduling), and every result
// reaches rank 0's sink whichever rank made it.
// Invariant: each item 0 … count − 1 is worked exactly once and its result handed to the sink
// once; the sink sees results in the order they arrive (its job to place them).
#pragma once

#include <functional>

#include <softgfx/distribute/communicator.h>

namespace softgfx::distribute {

struct FarmStats {
  int items = 0;          // done by this rank
  double work_ms = 0;     // in work()
};

// Rank 0's sink is called with (item, result); on the other ranks it is not called.
void run_farm(Communicator& comm, int count, const std::function<Bytes(int item)>& work,
              const std::function<void(int item, Bytes result)>& sink, FarmStats* stats = nullptr);

// ---- Agreeing before the work ----------------------------------------------------------------

// A rank's failure: its message (as the CLI prints it after "error: ") and exit status.
struct RankFailure {
  int rank = 0;
  std::string message;
  int exit_status = 2;
};

// Every rank reports the outcome of its own preparation (nullopt: ready) and a fingerprint of
// what it was asked to do; rank 0 answers everyone with the first failure by rank (a rank whose
// fingerprint differs from rank 0's: "started with other arguments than rank 0").  Returns nullopt
// on every rank when all are ready, else the same failure on every rank, so that all stop cleanly.
std::optional<RankFailure> agree_ready(Communicator& comm, const std::optional<RankFailure>& mine,
                                       std::uint64_t fingerprint);

// Per-rank figures gathered at rank 0 in rank order (the others get an empty list): every rank
// calls it with one trivially copyable value.
template <typename T>
std::vector<T> gather_plain(Communicator& comm, const T& mine, int tag) {
  if (comm.rank() != 0) {
    BytesWriter w;
    w.put(mine);
    comm.send(0, tag, w.take());
    return {};
  }
  std::vector<T> all{mine};
  for (int r = 1; r < comm.size(); ++r) {
    const Bytes b = comm.receive(r, tag);
    BytesReader reader(b);
    all.push_back(reader.get<T>());
  }
  return all;
}

}  // namespace softgfx::distribute
