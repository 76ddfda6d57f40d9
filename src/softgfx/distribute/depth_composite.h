// Sort-last depth compositing (the notes' image kept with its z-buffer, merged with more
// objects later): binary swap (Ma, Painter, Hansen and Krogh 1994) over the ranks' frames, with
// the usual fold for a rank count K that is no power of two (the K − p ranks above the largest
// power of two p ≤ K first hand their frame to rank r − p), then a gather of the pieces at rank 0.
// Each pixel keeps the z-buffer's key (larger is nearer) and the share that drew it; the nearer
// key wins and a tie goes to the lower share — the triangle earlier in scene order, as one
// z-buffer with the strict test decides — a total order, so the merge is associative and
// commutative and the fold's out-of-order pairs give the same frame.
// Invariant: the composite of any K ≥ 1 frames is the per-pixel lexicographic minimum of
// (−key, share), independent of K's factorisation and of the order of arrival.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/distribute/communicator.h>
#include <softgfx/image/image.h>

namespace softgfx::distribute {

// One rank's frame for compositing (row-major, width × height pixels).
struct DepthLayer {
  int width = 0, height = 0;
  std::vector<float> keys;            // the z-buffer's keys (raster/zbuffer.h: kEmptyDepth = nothing)
  std::vector<std::uint32_t> shares;  // the share that drew each pixel (its rank for a rank's own frame)
  std::vector<Rgba> color;
  std::vector<float> view_z;          // optional (empty: not carried): --depth-out's z_v
  std::size_t pixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

// Whether pixel (key a, share sa) hides pixel (key b, share sb).
constexpr bool in_front(float a, std::uint32_t sa, float b, std::uint32_t sb) { return a > b || (a == b && sa < sb); }

// Merges `other`'s pixels [first, first + count) into `into`'s, where `other` holds them from
// index 0 (a piece received from a partner) — a pixel is replaced where other's is in front.
void merge_pixels(DepthLayer& into, std::size_t first, const DepthLayer& other, std::size_t count);

struct CompositeStats {
  double ms = 0;                  // wall-clock time of the swap rounds and the gather
  double wait_ms = 0;             // of which in sends and receives: a slower partner's rendering, and the transfers
  std::uint64_t bytes_sent = 0;   // by this rank
  std::uint64_t pixels_sent = 0;  // in the swap rounds and the fold (not the gather)
  int rounds = 0;                 // swap rounds (log₂ p)
};

// Every rank calls it with its frame (all of one size, view_z on all or none); rank 0 returns
// the composite of all, the others an empty layer.  Costs per rank (p = the largest power of two
// ≤ K): A·(1 − 1/p) pixels sent over log₂ p rounds, plus A for a folded rank, plus its A/p piece
// in the gather.
DepthLayer binary_swap_composite(Communicator& comm, DepthLayer layer, CompositeStats* stats = nullptr);

// The reference: the frames merged one after another in the given order (for tests and K = 1).
DepthLayer composite_in_order(std::vector<DepthLayer> layers);

}  // namespace softgfx::distribute
