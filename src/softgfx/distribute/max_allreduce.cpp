// max_allreduce: the fold, the reduce-scatter by recursive halving, the allgather by recursive
// doubling (lower partner sends first, so blocking sends pair up), the fold's results handed back;
// each message the non-empty runs of one block of the array.
#include <softgfx/distribute/max_allreduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <softgfx/util/error.h>

namespace softgfx::distribute {
namespace {

constexpr int kMaxFoldTag = 501, kMaxSwapTag = 502, kMaxResultTag = 503, kMaxGatherTag = 504;

// A block [begin, end) of the array.
struct MaxBlock {
  std::size_t begin = 0, end = 0;
};

bool is_max_identity(float v) { return v == -std::numeric_limits<float>::infinity(); }

// The block as runs: [block length, then per run: offset, length, its values], each run a
// stretch of the block whose elements are not −∞ (gaps of up to three −∞ stay inside a run:
// they cost less than a run's 16-byte header).
Bytes encode_max_runs(std::span<const float> values, MaxBlock block) {
  BytesWriter w;
  w.put<std::uint64_t>(block.end - block.begin);
  std::size_t i = block.begin;
  while (i < block.end) {
    while (i < block.end && is_max_identity(values[i])) ++i;
    if (i == block.end) break;
    std::size_t last = i;  // the run's last non-empty element
    for (std::size_t j = i + 1; j < block.end && j <= last + 4; ++j)
      if (!is_max_identity(values[j])) last = j;
    w.put<std::uint64_t>(i - block.begin);
    w.put_span(values.subspan(i, last + 1 - i));
    i = last + 1;
  }
  return w.take();
}

// Applies a message of encode_max_runs to the block: the maximum (`keep_max`) or a copy of the
// sender's final values (the rest of the block is then −∞).
void decode_max_runs(const Bytes& in, std::span<float> values, MaxBlock block, bool keep_max) {
  BytesReader r(in);
  if (r.get<std::uint64_t>() != block.end - block.begin)
    fail("an array from another rank does not have this rank's length");
  if (!keep_max) std::fill(values.begin() + static_cast<std::ptrdiff_t>(block.begin),
                           values.begin() + static_cast<std::ptrdiff_t>(block.end), -std::numeric_limits<float>::infinity());
  while (!r.done()) {
    const auto offset = r.get<std::uint64_t>();
    const std::vector<float> run = r.get_vector<float>();
    if (offset > block.end - block.begin || run.size() > block.end - block.begin - offset)
      fail("a message from another rank is truncated");
    float* to = values.data() + block.begin + offset;
    for (std::size_t i = 0; i < run.size(); ++i) to[i] = keep_max ? std::max(to[i], run[i]) : run[i];
  }
}

void send_block(Communicator& comm, int to, int tag, std::span<const float> values, MaxBlock block) {
  const Bytes out = encode_max_runs(values, block);
  comm.send(to, tag, out);
}

void receive_block(Communicator& comm, int from, int tag, std::span<float> values, MaxBlock block, bool keep_max) {
  decode_max_runs(comm.receive(from, tag), values, block, keep_max);
}

// Partners r and r ⊕ bit swap: r's `mine` goes out, the partner's `theirs` comes in.
void swap_blocks(Communicator& comm, int partner, int tag, std::span<float> values, MaxBlock mine, MaxBlock theirs,
                 bool keep_max) {
  if (comm.rank() < partner) {
    send_block(comm, partner, tag, values, mine);
    receive_block(comm, partner, tag, values, theirs, keep_max);
  } else {
    receive_block(comm, partner, tag, values, theirs, keep_max);
    send_block(comm, partner, tag, values, mine);
  }
}

}  // namespace

void max_allreduce(Communicator& comm, std::span<float> values) {
  const int k = comm.size(), rank = comm.rank();
  const MaxBlock all{0, values.size()};
  int p = 1;
  while (p * 2 <= k) p *= 2;
  if (rank >= p) {
    send_block(comm, rank - p, kMaxFoldTag, values, all);
    receive_block(comm, rank - p, kMaxResultTag, values, all, false);
    return;
  }
  if (rank + p < k) receive_block(comm, rank + p, kMaxFoldTag, values, all, true);
  // Reduce-scatter: in the round of `bit` (p/2, p/4, … 1) the lower partner keeps the lower half
  // of the block both are responsible for (they agree on every higher bit, so on the block) and
  // gives the other half away.
  struct Round {
    MaxBlock keep, give;
  };
  std::vector<Round> rounds;
  MaxBlock held = all;
  for (int bit = p / 2; bit >= 1; bit /= 2) {
    const std::size_t mid = held.begin + (held.end - held.begin) / 2;
    const MaxBlock lower{held.begin, mid}, upper{mid, held.end};
    const Round r = (rank & bit) == 0 ? Round{lower, upper} : Round{upper, lower};
    swap_blocks(comm, rank ^ bit, kMaxSwapTag, values, r.give, r.keep, true);
    rounds.push_back(r);
    held = r.keep;
  }
  // Allgather: the rounds in reverse (bit 1, 2, … p/2), each partner sending the final values of
  // the half it kept and receiving those of the half it gave.
  for (int bit = 1; bit < p; bit *= 2) {
    const Round r = rounds.back();
    rounds.pop_back();
    swap_blocks(comm, rank ^ bit, kMaxGatherTag, values, r.keep, r.give, false);
  }
  if (rank + p < k) send_block(comm, rank + p, kMaxResultTag, values, all);
}

}  // namespace softgfx::distribute
