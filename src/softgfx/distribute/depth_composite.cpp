// Binary swap with the fold: rounds bit = 1, 2, … p/2; partners r and r ^ bit split their current
// pixel interval in halves, the lower rank keeping the first; the lower rank sends first (so that
// blocking sends of large pieces cannot deadlock).  Pieces travel as the pixel arrays' slices.
#include <softgfx/distribute/depth_composite.h>

#include <algorithm>
#include <chrono>

#include <softgfx/util/error.h>
#include <softgfx/util/stopwatch.h>

namespace softgfx::distribute {
namespace {

constexpr int kFoldTag = 101, kSwapTag = 102, kGatherTag = 103;

// Pixels [first, first + count) of `layer` as a message.
Bytes pack(const DepthLayer& layer, std::size_t first, std::size_t count) {
  BytesWriter w;
  w.put<std::uint64_t>(first);
  const auto d = static_cast<std::ptrdiff_t>(first);
  w.put_span(std::span<const float>(layer.keys.data() + d, count));
  w.put_span(std::span<const std::uint32_t>(layer.shares.data() + d, count));
  w.put_span(std::span<const Rgba>(layer.color.data() + d, count));
  w.put_span(layer.view_z.empty() ? std::span<const float>() : std::span<const float>(layer.view_z.data() + d, count));
  return w.take();
}

// A message as a piece (its pixels from index 0) and where it starts.
DepthLayer unpack(const Bytes& data, std::size_t& first, bool view_z) {
  BytesReader r(data);
  first = static_cast<std::size_t>(r.get<std::uint64_t>());
  DepthLayer piece;
  piece.keys = r.get_vector<float>();
  piece.shares = r.get_vector<std::uint32_t>();
  piece.color = r.get_vector<Rgba>();
  piece.view_z = r.get_vector<float>();
  const std::size_t n = piece.keys.size();
  if (piece.shares.size() != n || piece.color.size() != n || (view_z ? piece.view_z.size() != n : !piece.view_z.empty()))
    fail("a depth-compositing message from another rank is malformed");
  return piece;
}

void check_piece(const DepthLayer& into, std::size_t first, std::size_t count) {
  if (first > into.pixels() || count > into.pixels() - first)
    fail("a depth-compositing message from another rank lies outside the image");
}

}  // namespace

void merge_pixels(DepthLayer& into, std::size_t first, const DepthLayer& other, std::size_t count) {
  check_piece(into, first, count);
  const bool z = !into.view_z.empty();
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = first + i;
    if (!in_front(other.keys[i], other.shares[i], into.keys[j], into.shares[j])) continue;
    into.keys[j] = other.keys[i];
    into.shares[j] = other.shares[i];
    into.color[j] = other.color[i];
    if (z) into.view_z[j] = other.view_z[i];
  }
}

DepthLayer binary_swap_composite(Communicator& comm, DepthLayer layer, CompositeStats* stats) {
  const SteadyClock::time_point t0 = SteadyClock::now();
  const std::uint64_t sent0 = comm.bytes_sent();
  const int k = comm.size(), rank = comm.rank();
  const std::size_t n = layer.pixels();
  const bool z = !layer.view_z.empty();
  if (layer.keys.size() != n || layer.shares.size() != n || layer.color.size() != n || (z && layer.view_z.size() != n))
    fail("a depth layer's arrays do not match its size");
  int p = 1;
  while (p * 2 <= k) p *= 2;
  CompositeStats st;
  // The time in sends and receives: a large message is sent only once its receiver takes it, so
  // a rank that finished first waits in its first send or receive for its partner's rendering.
  auto timed_send = [&](int to, int tag, const Bytes& data) {
    const SteadyClock::time_point t = SteadyClock::now();
    comm.send(to, tag, data);
    st.wait_ms += ms_since(t);
  };
  auto timed_receive = [&](int from, int tag) {
    const SteadyClock::time_point t = SteadyClock::now();
    Bytes in = comm.receive(from, tag);
    st.wait_ms += ms_since(t);
    return in;
  };
  auto receive_merge = [&](int from, int tag) {
    std::size_t first = 0;
    const DepthLayer piece = unpack(timed_receive(from, tag), first, z);
    merge_pixels(layer, first, piece, piece.keys.size());
  };
  // The fold: ranks p … K − 1 hand their whole frame down and are done.
  if (rank >= p) {
    timed_send(rank - p, kFoldTag, pack(layer, 0, n));
    st.pixels_sent += n;
    layer = DepthLayer{};
  } else {
    if (rank + p < k) receive_merge(rank + p, kFoldTag);
    // The swap: the interval [lo, hi) of pixels this rank is responsible for halves each round.
    std::size_t lo = 0, hi = n;
    for (int bit = 1; bit < p; bit *= 2, ++st.rounds) {
      const int partner = rank ^ bit;
      const std::size_t mid = lo + (hi - lo) / 2;
      const bool lower = (rank & bit) == 0;
      const std::size_t give_first = lower ? mid : lo, give_count = lower ? hi - mid : mid - lo;
      if (lower) {
        timed_send(partner, kSwapTag, pack(layer, give_first, give_count));
        receive_merge(partner, kSwapTag);
        hi = mid;
      } else {
        receive_merge(partner, kSwapTag);
        timed_send(partner, kSwapTag, pack(layer, give_first, give_count));
        lo = mid;
      }
      st.pixels_sent += give_count;
    }
    // The gather: every piece to rank 0, which has its own in place.
    if (rank != 0) {
      timed_send(0, kGatherTag, pack(layer, lo, hi - lo));
      layer = DepthLayer{};
    } else {
      for (int r = 1; r < p; ++r) {
        std::size_t first = 0;
        const DepthLayer piece = unpack(timed_receive(r, kGatherTag), first, z);
        const std::size_t count = piece.keys.size();
        check_piece(layer, first, count);
        const auto d = static_cast<std::ptrdiff_t>(first);
        std::copy_n(piece.keys.begin(), count, layer.keys.begin() + d);
        std::copy_n(piece.shares.begin(), count, layer.shares.begin() + d);
        std::copy_n(piece.color.begin(), count, layer.color.begin() + d);
        if (z) std::copy_n(piece.view_z.begin(), count, layer.view_z.begin() + d);
      }
    }
  }
  st.bytes_sent = comm.bytes_sent() - sent0;
  st.ms = std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
  if (stats) *stats = st;
  return layer;
}

DepthLayer composite_in_order(std::vector<DepthLayer> layers) {
  if (layers.empty()) return {};
  DepthLayer out = std::move(layers.front());
  for (std::size_t i = 1; i < layers.size(); ++i) merge_pixels(out, 0, layers[i], std::min(layers[i].pixels(), out.pixels()));
  return out;
}

}  // namespace softgfx::distribute
