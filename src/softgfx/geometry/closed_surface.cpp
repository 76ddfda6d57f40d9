// The closed-surface test: weld equal positions, then every directed edge must occur once and
// so must its reverse (watertight, consistently oriented manifold), and the signed volume of the
// faces' fans must be positive (fronts facing out).  No hashing per edge: counting sorts by vertex.
#include <softgfx/geometry/closed_surface.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <vector>

namespace softgfx {
namespace {

// Every face a triangle (face f: corners 3f .. 3f+2): the loops below then need no face spans.
bool faces_are_triangles(const Mesh& m) {
  // (Without an early exit, so that the loop is vectorized: a few instructions per 4 faces.)
  const std::uint32_t* offsets = m.face_offsets.data();
  std::size_t differ = 0;
  for (std::size_t f = 0; f < m.face_count(); ++f) differ |= offsets[f + 1] ^ (3 * (f + 1));
  return differ == 0;
}

// The welded index of every position: the index of the first position equal to it (operator==,
// so 0 and −0 weld; a NaN welds with nothing).  An open-addressing table over the coordinates'
// bits, sized to a power of two at least 1.5 times the positions (load at most 2/3,
// weld_table_size): no allocation per entry.  Each slot is a pair (first position, the high 32
// bits of its hash): a probe that meets another position compares the tags, and reads that
// position (a random access) only when they agree — equal positions have equal hashes.  Into
// remap[0, positions), with `slot` the table (2 entries a slot).
std::size_t weld_table_size(std::size_t positions) { return std::bit_ceil(std::max<std::size_t>(16, positions + positions / 2)); }
void weld_equal_positions(const std::vector<Vec3>& positions, std::uint32_t* slot, std::uint32_t* remap) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x == 0 ? 0.0 : x); };  // −0 hashes as 0
  auto hash = [&](const Vec3& p) {
    std::uint64_t h = bits(p.x) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ bits(p.y)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 32) ^ bits(p.z)) * 0x94D049BB133111EBull;
    return h ^ (h >> 31);
  };
  const std::size_t capacity = weld_table_size(positions.size());
  for (std::size_t s = 0; s < capacity; ++s) slot[2 * s] = kNoIndex;  // a first position, or kNoIndex when free
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    const std::uint64_t h = hash(p);
    const auto tag = static_cast<std::uint32_t>(h >> 32);
    std::size_t s = h & (capacity - 1);
    while (slot[2 * s] != kNoIndex && !(slot[2 * s + 1] == tag && positions[slot[2 * s]] == p)) s = (s + 1) & (capacity - 1);
    if (slot[2 * s] == kNoIndex) {
      slot[2 * s] = static_cast<std::uint32_t>(i);
      slot[2 * s + 1] = tag;
    }
    remap[i] = slot[2 * s];
  }
}

// Every directed edge a → b of the faces over the welded vertices (`remap`, below `vertices`)
// occurs exactly once and so does its reverse b → a.  The edges are bucketed by their start a
// (a counting sort: the targets of a's edges are one run); a repeat is a target met twice in a
// run, and b → a is a search in b's run (by bisection in a long run, sorted).  O(E log valence),
// no hashing.
// (`remap` is taken over: once the edges are placed, its memory holds the marks below.)  `run`
// has room for vertices + 1 entries, `target` for one per corner (at least the edges).
bool edges_pair_up(const Mesh& mesh, std::uint32_t* remap, std::size_t vertices, std::uint32_t* run,
                   std::uint32_t* target) {
  const bool triangles = faces_are_triangles(mesh);
  auto for_each_edge = [&](auto visit) {
    if (triangles) {  // corners 3f, 3f+1, 3f+2: no face spans, no modulo
      const std::uint32_t* pi = mesh.position_indices.data();
      for (std::size_t c = 0; c + 2 < mesh.corner_count(); c += 3) {
        const std::uint32_t a = remap[pi[c]], b = remap[pi[c + 1]], d = remap[pi[c + 2]];
        if (a != b) visit(a, b);
        if (b != d) visit(b, d);
        if (d != a) visit(d, a);
      }
      return;
    }
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const auto face = mesh.face(f);
      for (std::size_t k = 0; k < face.size(); ++k) {
        const std::uint32_t a = remap[face[k]], b = remap[face[(k + 1) % face.size()]];
        if (a != b) visit(a, b);  // a zero-length side is no edge
      }
    }
  };
  std::fill(run, run + vertices + 1, 0u);  // edges leaving a: targets [run[a], run[a+1])
  for_each_edge([&](std::uint32_t a, std::uint32_t) { ++run[a + 1]; });
  for (std::size_t v = 0; v < vertices; ++v) run[v + 1] += run[v];
  const std::uint32_t edges = run[vertices];
  if (edges == 0) return false;
  // Placed through run[a + 1] moved down one to a's start: once a's edges are in, it is a's end,
  // which is a + 1's start, and run is as before.
  std::copy_backward(run, run + vertices, run + vertices + 1);
  run[0] = 0;
  for_each_edge([&](std::uint32_t a, std::uint32_t b) { target[run[a + 1]++] = b; });
  // A short run (the usual valence) is searched as it stands for a reverse edge; a long one is
  // sorted first, and searched by bisection (no quadratic cost at a hub).
  constexpr std::uint32_t kShortRun = 12;
  auto is_short = [&](std::size_t v) { return run[v + 1] - run[v] <= kShortRun; };
  for (std::size_t v = 0; v < vertices; ++v)
    if (!is_short(v)) std::sort(target + run[v], target + run[v + 1]);
  auto in_run = [&](std::uint32_t b, std::uint32_t a) {
    const std::uint32_t* first = target + run[b];
    const std::uint32_t* last = target + run[b + 1];
    if (!is_short(b)) return std::binary_search(first, last, a);
    for (; first != last; ++first)
      if (*first == a) return true;
    return false;
  };
  // Run by run (an open surface usually fails early): no repeat — the targets of a's run are
  // marked with a, one after the other, so a target already marked with a is one (a look per
  // edge, whatever the valence) — and the reverse b → a of each edge going up (a < b) only.
  // That suffices: the steps b − a of all edges sum to 0 (each face is a cycle), the up edges'
  // reverses (distinct down edges, as nothing repeats) cancel the up edges' steps, so the
  // remaining down edges' steps, each negative, sum to 0: there are none.
  std::uint32_t* marked = remap;
  std::fill(marked, marked + vertices, kNoIndex);
  for (std::size_t a = 0; a < vertices; ++a) {
    const auto from = static_cast<std::uint32_t>(a);
    for (std::uint32_t i = run[a]; i < run[a + 1]; ++i) {
      const std::uint32_t b = target[i];
      if (marked[b] == from) return false;
      marked[b] = from;
      if (b > from && !in_run(b, from)) return false;
    }
  }
  return true;
}

// Uninitialised room for `count` indices (std::allocator: no zeroing, unlike a vector).
struct ClosedTestScratch {
  explicit ClosedTestScratch(std::size_t n) : count(n), data(std::allocator<std::uint32_t>().allocate(n)) {}
  ~ClosedTestScratch() { std::allocator<std::uint32_t>().deallocate(data, count); }
  ClosedTestScratch(const ClosedTestScratch&) = delete;
  ClosedTestScratch& operator=(const ClosedTestScratch&) = delete;
  std::size_t count;
  std::uint32_t* data;
};

}  // namespace

bool is_closed_surface(const Mesh& mesh) {
  // Weld equal positions (files often split vertices along texture seams).
  // Watertight and consistently oriented ⇔ every directed edge a → b occurs exactly once and so
  // does its reverse b → a (each edge has two faces that traverse it in opposite directions).
  // Scratch in one block: remap [0, n) (the welded indices, then the marks), run [n, 2n + 1) (the
  // edge runs), then the welding table, whose room the edge targets take once it is dead.  Fresh
  // memory costs a page fault per 4 KiB page (~2.3 µs on a virtual machine: 0.5 ms for the 0.8 MB
  // of a 70k-triangle mesh's edges); one block fits where the tessellation's freed arrays were.
  // (Whole 2 MiB pages were tried: one fault, but a fresh huge page cost the process more kernel
  // time than the reused memory.)  Not zeroed: every part is filled before it is read.
  const std::size_t n = mesh.positions.size();
  const std::size_t count = 2 * n + 1 + std::max(2 * weld_table_size(n), mesh.corner_count());
  const ClosedTestScratch scratch(count);
  std::uint32_t* remap = scratch.data;
  std::uint32_t* run = remap + n;
  std::uint32_t* rest = run + n + 1;
  weld_equal_positions(mesh.positions, rest, remap);
  if (!edges_pair_up(mesh, remap, n, run, rest)) return false;
  // Outward: the signed volume Σ a·(b × c)/6 over a fan of every face is positive.
  // (At the positions themselves, not their welded ones: a welded position equals its own but
  // for the sign of a zero coordinate, which changes no nonzero term or sum, so not the sign of
  // the volume.)
  double volume = 0;
  auto at = [&](std::uint32_t v) { return mesh.positions[v]; };
  if (faces_are_triangles(mesh)) {  // the same sum, term by term, without the face spans
    const std::uint32_t* pi = mesh.position_indices.data();
    for (std::size_t c = 0; c + 2 < mesh.corner_count(); c += 3) volume += dot(at(pi[c]), cross(at(pi[c + 1]), at(pi[c + 2])));
    return volume > 0;
  }
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const Vec3 a = at(face[0]);
    for (std::size_t k = 1; k + 1 < face.size(); ++k) volume += dot(a, cross(at(face[k]), at(face[k + 1])));
  }
  return volume > 0;
}

}  // namespace softgfx
