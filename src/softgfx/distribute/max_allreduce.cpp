// max_allreduce: the fold, recursive doubling (lower partner sends first, so blocking sends pair
// up), the fold's results handed back.
#include <softgfx/distribute/max_allreduce.h>

#include <algorithm>
#include <cstring>

#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

constexpr int kMaxFoldTag = 501, kMaxSwapTag = 502, kMaxResultTag = 503;

void send_values(Communicator& comm, int to, int tag, std::span<const float> values) {
  comm.send(to, tag, std::as_bytes(values));
}

void receive_max(Communicator& comm, int from, int tag, std::span<float> values) {
  const Bytes in = comm.receive(from, tag);
  if (in.size() != values.size_bytes()) fail("an array from another rank does not have this rank's length");
  const std::size_t n = values.size();
  for (std::size_t i = 0; i < n; ++i) {
    float v;
    std::memcpy(&v, in.data() + i * sizeof(float), sizeof(float));
    values[i] = std::max(values[i], v);
  }
}

}  // namespace

void max_allreduce(Communicator& comm, std::span<float> values) {
  const int k = comm.size(), rank = comm.rank();
  int p = 1;
  while (p * 2 <= k) p *= 2;
  if (rank >= p) {
    send_values(comm, rank - p, kMaxFoldTag, values);
    const Bytes in = comm.receive(rank - p, kMaxResultTag);
    if (in.size() != values.size_bytes()) fail("an array from another rank does not have this rank's length");
    if (!in.empty()) std::memcpy(values.data(), in.data(), in.size());
    return;
  }
  if (rank + p < k) receive_max(comm, rank + p, kMaxFoldTag, values);
  for (int bit = 1; bit < p; bit *= 2) {
    const int partner = rank ^ bit;
    if ((rank & bit) == 0) {
      send_values(comm, partner, kMaxSwapTag, values);
      receive_max(comm, partner, kMaxSwapTag, values);
    } else {
      receive_max(comm, partner, kMaxSwapTag, values);
      send_values(comm, partner, kMaxSwapTag, values);
    }
  }
  if (rank + p < k) send_values(comm, rank + p, kMaxResultTag, values);
}

}  // namespace softgfx::distribute
