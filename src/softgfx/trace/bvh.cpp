// Binned SAH construction (Wald 2007): per node, the primitive centroids are sorted into
// `bins` equal slabs along each axis, the SAH cost of the planes between slabs is evaluated with
// one sweep from each side, and the cheapest plane over the three axes splits the node's range in
// place.  O(N log N) for N primitives, no sorting.
// The primitives are copied once into contiguous 48-byte records (box, centroid, index) that the
// partition moves, so every pass over a node reads memory sequentially; a box is one AVX register
// (lower corner, negated upper corner), extended by one min.  One pass bins a node, one
// partitions it (and bounds the children's centroids on the way); the sweep visits only the
// planes after non-empty bins, found eight counts at a time; a node of at most four primitives
// finds the same non-empty bins by sorting its primitives by bin.
// Invariant: the tree is the same for any thread count, and the same as the earlier builder's
// (trace/detail/bvh_reference.h; bvh_test checks it node for node).
#include <softgfx/trace/bvh.h>

#if defined(__AVX2__)
#include <immintrin.h>
#else
// Without AVX2 (WebAssembly, a build for generic x86-64) the earlier SSE builder, which gives the
// same tree (bvh_test), builds it on one thread.
#include <softgfx/trace/detail/bvh_reference.h>
#endif

#include <algorithm>
#include <array>
#include <bit>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>

#include <softgfx/util/error.h>
#include <softgfx/util/huge_pages.h>
#include <softgfx/util/parallel.h>

namespace softgfx::trace {
namespace {

#if defined(__AVX2__)
constexpr int kMaxBins = 64;

// A primitive's (or a node's) box in one AVX register: the lower corner in lanes 0–2 and the
// NEGATED upper corner in lanes 4–6, so that extending a box by another is one minimum (max(a, b)
// = −min(−a, −b), and negation is exact: the same floats as a min and a max).  Lanes 3 and 7 are
// unused by the arithmetic (a record keeps its primitive's index in lane 7).
struct Box8 {
  __m256 v = _mm256_setr_ps(kInfinity, kInfinity, kInfinity, kInfinity, kInfinity, kInfinity, kInfinity, kInfinity);
  void extend(const Box8& b) { v = _mm256_min_ps(v, b.v); }
  void extend(const float* record) { v = _mm256_min_ps(v, _mm256_loadu_ps(record)); }
  // ex·ey + ey·ez + ez·ex with e = hi − lo = (−(−hi)) − lo, in registers: the same operations
  // in the same order as on scalars (lane 3 of the upper half, the index's bits, zeroed first so
  // that no denormal enters the arithmetic).
  float half_area() const {
    const __m128 hi = _mm_blend_ps(_mm_xor_ps(_mm256_extractf128_ps(v, 1), _mm_set1_ps(-0.0f)), _mm_setzero_ps(), 8);
    const __m128 e = _mm_sub_ps(hi, _mm256_castps256_ps128(v));
    const __m128 p = _mm_mul_ps(e, _mm_shuffle_ps(e, e, _MM_SHUFFLE(3, 0, 2, 1)));  // ex·ey, ey·ez, ez·ex
    return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(p, _mm_movehdup_ps(p)), _mm_movehl_ps(p, p)));
  }
  Aabb aabb() const {
    alignas(32) float f[8];
    _mm256_store_ps(f, v);
    return {{f[0], f[1], f[2]}, {-f[4], -f[5], -f[6]}};
  }
  // The node {aabb(), index, count} in one register: the upper corner negated back (exact), the
  // lanes moved to BvhNode's layout (lo, hi, index, count).
  BvhNode node(std::uint32_t index, std::uint32_t count) const {
    const __m256 sign = _mm256_setr_ps(0.0f, 0.0f, 0.0f, 0.0f, -0.0f, -0.0f, -0.0f, 0.0f);
    const __m256 corners = _mm256_permutevar8x32_ps(_mm256_xor_ps(v, sign), _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7));
    const __m256i ints = _mm256_setr_epi32(0, 0, 0, 0, 0, 0, static_cast<int>(index), static_cast<int>(count));
    BvhNode out;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(&out), _mm256_blend_epi32(_mm256_castps_si256(corners), ints, 0xc0));
    return out;
  }
};
static_assert(sizeof(BvhNode) == 32 && offsetof(BvhNode, index) == 24 && offsetof(BvhNode, count) == 28);

// A box of points (the centroids) in SSE registers (lane 3 unused).
struct Box4 {
  __m128 lo = _mm_set1_ps(kInfinity);
  __m128 hi = _mm_set1_ps(-kInfinity);
  void extend(const Box4& b) {
    lo = _mm_min_ps(lo, b.lo);
    hi = _mm_max_ps(hi, b.hi);
  }
  void extend(__m128 p) {
    lo = _mm_min_ps(lo, p);
    hi = _mm_max_ps(hi, p);
  }
  float half_area() const {
    alignas(16) float l[4], h[4];
    _mm_store_ps(l, lo);
    _mm_store_ps(h, hi);
    const float ex = h[0] - l[0], ey = h[1] - l[1], ez = h[2] - l[2];
    return ex * ey + ey * ez + ez * ex;
  }
  Aabb aabb() const {
    alignas(16) float l[4], h[4];
    _mm_store_ps(l, lo);
    _mm_store_ps(h, hi);
    return {{l[0], l[1], l[2]}, {h[0], h[1], h[2]}};
  }
};

// 48 bytes: the box as Box8 lays it out (unaligned, so that a record is not padded to 64), the
// centroid.
struct alignas(16) PrimRef {
  float box[8];
  __m128 center;
  std::uint32_t index() const { return std::bit_cast<std::uint32_t>(box[7]) ^ kIndexMark; }
  static constexpr std::uint32_t kIndexMark = 0x80000000u;
};

struct Split {
  int axis = -1;
  int bin = 0;  // primitives in bins [0, bin) go left
  float cost = kInfinity;
  Box8 left, right;
};

// A node still to be split: its range of records, its box and the box of its centroids.
struct Task {
  std::uint32_t begin = 0, end = 0;
  int depth = 0;
  Box8 box;
  Box4 centroids;
};

// What one node becomes: a leaf, or two child tasks (left = [begin, mid)).
struct Step {
  bool leaf = true;
  Task left, right;
};

// Per-thread scratch of the split search: per axis and bin its box and, apart (so that eight
// bins' counts are one AVX load), its count; the counts are padded by 8 for the last axis' load.
// The bins are all empty between calls (each call empties the bins it filled), so no node pays
// for clearing bins it does not use.
struct BinSet {
  std::vector<Box8> box;
  std::vector<std::uint32_t> count;
  explicit BinSet(int b) : box(std::size_t(3 * b)), count(std::size_t(3 * b + 8), 0) {}
};

struct Scratch {
  BinSet bins, bins2;  // 3 axes × bins; bins2: second set for large nodes
  std::vector<float> right_cost;
  std::vector<Box8> right_box;
  explicit Scratch(int b) : bins(b), bins2(b), right_cost(std::size_t(b)), right_box(std::size_t(b)) {}
};

// The indices of the non-zero counts among count[0, n), in increasing order, into used; returns
// how many.  Eight counts at a time: a compare, a mask, its set bits.
int bvh_nonzero_bins(const std::uint32_t* count, int n, int* used) {
  int m = 0;
  for (int b0 = 0; b0 < n; b0 += 8) {
    const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(count + b0));
    const auto zero = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(c, _mm256_setzero_si256()))));
    unsigned mask = ~zero & (n - b0 >= 8 ? 0xffu : (1u << (n - b0)) - 1u);
    while (mask != 0) {
      used[m++] = b0 + std::countr_zero(mask);
      mask &= mask - 1;
    }
  }
  return m;
}

// Centroid → bin coordinate on all three axes at once: clamp((c − lo)·scale, 0, bins − 1); its
// integer part is the bin.
struct BinMap {
  __m128 lo, scale, last;
  __m128 coord(__m128 c) const {
    return _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_sub_ps(c, lo), scale), _mm_setzero_ps()), last);
  }
  std::array<int, 4> bins(__m128 c) const {
    alignas(16) std::array<int, 4> b;
    _mm_store_si128(reinterpret_cast<__m128i*>(b.data()), _mm_cvttps_epi32(coord(c)));
    return b;
  }
};

// Nodes this large bin into two alternating sets of bins: consecutive primitives of a mesh mostly
// fall into the same bin, and one set would make each update wait for the previous one's store.
constexpr std::uint32_t kTwoBinSets = 128;

// A subtree's nodes, written into a slice of a buffer with room for them (the parallel build's
// subtrees): the operations of std::vector that build_subtree uses.
struct NodeSlice {
  BvhNode* data = nullptr;
  std::size_t n = 0;
  void clear() { n = 0; }
  std::size_t size() const { return n; }
  void push_back(const BvhNode& node) { data[n++] = node; }
  BvhNode& operator[](std::size_t i) { return data[i]; }
  const BvhNode& operator[](std::size_t i) const { return data[i]; }
};

// Memory from allocate_huge_pages, freed on leaving the scope.  (BvhNode is an aggregate, an
// implicit-lifetime type: assigning nodes into the memory is well-defined.)
struct HugeBuffer {
  explicit HugeBuffer(std::size_t b) : data(allocate_huge_pages(b)), bytes(b) {}
  ~HugeBuffer() { free_huge_pages(data, bytes); }
  HugeBuffer(const HugeBuffer&) = delete;
  HugeBuffer& operator=(const HugeBuffer&) = delete;
  void* data;
  std::size_t bytes;
};

class Builder {
 public:
  Builder(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config,
          std::span<std::byte> scratch)
      : config_(config), bins_(std::clamp(config.bins, 2, kMaxBins)), bounds_(bounds), centers_(centers),
        scratch_(scratch) {}

  // The records, then (on a pool) the subtrees' nodes from the next 64-byte boundary.
  static std::size_t records_bytes(std::size_t n) { return (n * sizeof(PrimRef) + 63) / 64 * 64; }
  static std::size_t scratch_bytes(std::size_t n, bool parallel) {
    return records_bytes(n) + (parallel ? 2 * n * sizeof(BvhNode) : 0);
  }

  Bvh build(ThreadPool* pool) {
    Bvh bvh;
    const auto n = static_cast<std::uint32_t>(bounds_.size());
    if (n == 0) return bvh;
    // Whole 2 MiB pages (util/huge_pages.h), first touched by the records themselves (no zeroing
    // pass; PrimRef is an implicit-lifetime type, as BvhNode in HugeBuffer below).
    // (Or the caller's memory, which it reuses after the build: pages faulted in once for both.)
    const bool parallel = pool != nullptr && pool->size() > 1;
    if (scratch_.size() >= scratch_bytes(n, parallel)) {
      refs_ = reinterpret_cast<PrimRef*>(scratch_.data());
    } else {
      scratch_ = {};
      refs_memory_ = std::make_unique<HugeBuffer>(std::size_t{n} * sizeof(PrimRef));
      refs_ = static_cast<PrimRef*>(refs_memory_->data);
    }
    // The records and the root's boxes in one pass, in chunks (in parallel on a pool); boxes merge
    // exactly in any order.
    constexpr std::uint32_t kChunk = 1u << 14;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<Task> parts(chunks);
    auto fill = [&](std::size_t c, int) {
      const auto end = static_cast<std::uint32_t>(std::min<std::size_t>(n, (c + 1) * kChunk));
      for (auto i = static_cast<std::uint32_t>(c * kChunk); i < end; ++i) {
        record(i, refs_[i]);
        parts[c].box.extend(refs_[i].box);
        parts[c].centroids.extend(refs_[i].center);
      }
    };
    if (pool != nullptr) {
      pool->parallel_for(chunks, fill);
    } else {
      for (std::size_t c = 0; c < chunks; ++c) fill(c, 0);
    }
    Task root{0, n, 0, {}, {}};
    for (const Task& p : parts) {
      root.box.extend(p.box);
      root.centroids.extend(p.centroids);
    }
    // At most 2n − 1 nodes; the capacity beyond the nodes written is never touched, so it costs
    // address space only (shrinking would copy the whole array).
    reserve_huge_pages(bvh.nodes, 2 * std::size_t{n});
    if (!parallel) {
      Scratch scratch(bins_);
      bvh.depth = build_subtree(root, bvh.nodes, scratch);
    } else {
      build_parallel(root, bvh, *pool);
    }
    bvh.prim_indices.resize(n);
    for (std::uint32_t s = 0; s < n; ++s) bvh.prim_indices[s] = refs_[s].index();
    return bvh;
  }

 private:
  // The primitive's index rides in the unused lane 7 (only min touches that lane, never
  // arithmetic, and only in the copies that bins and nodes make, so the floats its bits make are
  // harmless; its top bit is set, as in the negated corner beside it).
  void record(std::uint32_t i, PrimRef& r) const {
    const Aabb& b = bounds_[i];
    _mm256_storeu_ps(r.box, _mm256_setr_ps(b.lo.x, b.lo.y, b.lo.z, 0.0f, -b.hi.x, -b.hi.y, -b.hi.z,
                                           std::bit_cast<float>(i ^ PrimRef::kIndexMark)));
    if (centers_.empty()) {  // the box's centre, (lo + hi)·0.5 as Aabb::center rounds it
      r.center = _mm_mul_ps(_mm_add_ps(_mm_setr_ps(b.lo.x, b.lo.y, b.lo.z, 0.0f), _mm_setr_ps(b.hi.x, b.hi.y, b.hi.z, 0.0f)),
                            _mm_set1_ps(0.5f));
    } else {
      r.center = _mm_setr_ps(centers_[i].x, centers_[i].y, centers_[i].z, 0.0f);
    }
  }

  BinMap bin_map(const Box4& centroids) const {
    alignas(16) float lo[4], hi[4], scale[4];
    _mm_store_ps(lo, centroids.lo);
    _mm_store_ps(hi, centroids.hi);
    for (int a = 0; a < 4; ++a) {
      const float extent = hi[a] - lo[a];
      scale[a] = a < 3 && extent > 0 ? static_cast<float>(bins_) / extent : 0.0f;
    }
    return {centroids.lo, _mm_load_ps(scale), _mm_set1_ps(static_cast<float>(bins_ - 1))};
  }

  static void bin_into(BinSet& bins, int stride, const BinMap& map, const PrimRef& r) {
    const std::array<int, 4> b = map.bins(r.center);
    for (int a = 0; a < 3; ++a) {
      const auto k = static_cast<std::size_t>(a * stride + b[static_cast<std::size_t>(a)]);
      bins.box[k].extend(r.box);
      ++bins.count[k];
    }
  }

  // The sweeps over the m non-empty bins of axis a (box_of(j), count_of(j): the j-th of them in
  // increasing bin order, used[j] its bin), keeping the cheaper plane in best.
  template <typename BoxOf, typename CountOf>
  static void sweep(int a, int m, const int* used, BoxOf box_of, CountOf count_of, Scratch& s, Split& best) {
    // From the right: cost and box of the non-empty bins [j, m)
    Box8 acc;
    std::uint32_t n = 0;
    for (int j = m - 1; j > 0; --j) {
      acc.v = _mm256_min_ps(acc.v, box_of(j));
      n += count_of(j);
      s.right_box[std::size_t(j)] = acc;
      s.right_cost[std::size_t(j)] = acc.half_area() * static_cast<float>(n);
    }
    // From the left, combining with the right sweep at each plane
    acc = Box8{};
    n = 0;
    for (int j = 0; j + 1 < m; ++j) {
      acc.v = _mm256_min_ps(acc.v, box_of(j));
      n += count_of(j);
      const float cost = acc.half_area() * static_cast<float>(n) + s.right_cost[std::size_t(j + 1)];
      if (cost < best.cost) best = {a, used[j] + 1, cost, acc, s.right_box[std::size_t(j + 1)]};
    }
  }

  // A node of at most kSmallNode primitives (most nodes: those just above the leaves, and the
  // leaves of 2–8 that are tested for a split) finds the same split without the bin arrays: per
  // axis its primitives stably sorted by bin, each run of one bin being a non-empty bin, its box
  // extended in the primitives' order as the bin's is; then the same sweeps.  An axis on which the
  // centroids do not spread (scale 0) has every primitive in bin 0: no plane, as in best_split.
  static constexpr std::uint32_t kSmallNode = 4;
  static Split best_split_small(const PrimRef* refs, std::uint32_t count, const BinMap& map, Scratch& s) {
    std::array<int, 4> bin[kSmallNode];
    for (std::uint32_t i = 0; i < count; ++i) bin[i] = map.bins(refs[i].center);
    alignas(16) float scale[4];
    _mm_store_ps(scale, map.scale);
    Split best;
    __m256 box[kSmallNode];
    std::uint32_t in_bin[kSmallNode];
    int used[kSmallNode];
    const int c = static_cast<int>(count);
    for (int a = 0; a < 3; ++a) {
      if (scale[a] == 0.0f) continue;
      const auto axis = static_cast<std::size_t>(a);
      int order[kSmallNode];
      for (int i = 0; i < c; ++i) {  // insertion sort, stable: equal bins keep the records' order
        int j = i;
        for (; j > 0 && bin[order[j - 1]][axis] > bin[i][axis]; --j) order[j] = order[j - 1];
        order[j] = i;
      }
      int m = 0;
      for (int k = 0; k < c; ++k) {
        const int i = order[k];
        const int b = bin[i][axis];
        if (m == 0 || used[m - 1] != b) {
          used[m] = b;
          box[m] = Box8{}.v;
          in_bin[m] = 0;
          ++m;
        }
        box[m - 1] = _mm256_min_ps(box[m - 1], _mm256_loadu_ps(refs[i].box));
        ++in_bin[m - 1];
      }
      sweep(a, m, used, [&](int j) { return box[j]; }, [&](int j) { return in_bin[j]; }, s, best);
    }
    return best;
  }

  // The plane between bins with the lowest Σ area·count (the SAH up to its constant factors).
  // Planes are tried in increasing order and only a strictly cheaper one replaces the best, so of
  // the planes within a run of empty bins (all of the same cost) the first one wins: the plane
  // right after a non-empty bin, the only ones evaluated here.
  Split best_split(const PrimRef* refs, std::uint32_t count, const BinMap& map, Scratch& s) const {
    if (count <= kSmallNode) return best_split_small(refs, count, map, s);
    BinSet& bins = s.bins;
    if (count >= kTwoBinSets) {
      BinSet& other = s.bins2;
      std::uint32_t i = 0;
      for (; i + 1 < count; i += 2) {
        bin_into(bins, bins_, map, refs[i]);
        bin_into(other, bins_, map, refs[i + 1]);
      }
      if (i < count) bin_into(bins, bins_, map, refs[i]);
      // Min/max and counts merge exactly, in any order.
      for (std::size_t b = 0; b < std::size_t(3 * bins_); ++b) {
        bins.box[b].extend(other.box[b]);
        bins.count[b] += other.count[b];
        other.box[b] = Box8{};
        other.count[b] = 0;
      }
    } else {
      for (std::uint32_t i = 0; i < count; ++i) bin_into(bins, bins_, map, refs[i]);
    }
    alignas(16) float scale[4];
    _mm_store_ps(scale, map.scale);
    Split best;
    for (int a = 0; a < 3; ++a) {
      Box8* ab = bins.box.data() + a * bins_;
      std::uint32_t* ac = bins.count.data() + a * bins_;
      int used[kMaxBins];
      const int m = bvh_nonzero_bins(ac, bins_, used);
      if (scale[a] != 0.0f)
        sweep(a, m, used, [&](int j) { return ab[used[j]].v; }, [&](int j) { return ac[used[j]]; }, s, best);
      for (int j = 0; j < m; ++j) {
        ab[used[j]] = Box8{};
        ac[used[j]] = 0;
      }
    }
    return best;
  }

  // Hoare's partition, exactly as std::partition does it on bidirectional iterators (so the slots
  // come out in the earlier builder's order), bounding each side's centroids as it classifies each
  // record once.  Returns the first record of the right side.
  template <typename Pred>
  static PrimRef* partition(PrimRef* first, PrimRef* last, Pred goes_left, Box4& cl, Box4& cr) {
    for (;;) {
      for (;;) {
        if (first == last) return first;
        if (!goes_left(*first)) break;
        cl.extend(first->center);
        ++first;
      }
      cr.extend(first->center);  // stays on the right: swapped to the back, or at the pivot
      --last;
      for (;;) {
        if (first == last) return first;
        if (goes_left(*last)) break;
        cr.extend(last->center);
        --last;
      }
      cl.extend(last->center);
      std::swap(*first, *last);
      ++first;
    }
  }

  // Decides what `task` becomes and, for a split, partitions its records in place.
  Step step(const Task& task, Scratch& scratch) {
    PrimRef* refs = refs_;
    const std::uint32_t count = task.end - task.begin;
    const float leaf_cost = config_.intersection_cost * static_cast<float>(count);
    const bool may_split = count > 1 && task.depth + 1 < Bvh::kMaxDepth;
    Split split;
    BinMap map{};
    if (may_split) {  // (a leaf of one primitive needs no map: its three divisions saved)
      map = bin_map(task.centroids);
      split = best_split(refs + task.begin, count, map, scratch);
    }
    if (split.axis >= 0) {
      split.cost = config_.traversal_cost +
                   config_.intersection_cost * split.cost / std::max(task.box.half_area(), 1e-30f);
    }
    const bool too_big = count > static_cast<std::uint32_t>(config_.max_leaf_size);
    Step out;
    if (!may_split || (split.cost >= leaf_cost && !too_big)) return out;

    out.leaf = false;
    std::uint32_t mid;
    if (split.axis >= 0) {
      // bin < k ⟺ coordinate < k, the coordinate being ≥ 0
      const __m128 k = _mm_set1_ps(static_cast<float>(split.bin));
      const int axis = split.axis;
      auto goes_left = [&](const PrimRef& r) { return (_mm_movemask_ps(_mm_cmplt_ps(map.coord(r.center), k)) >> axis) & 1; };
      Box4 cl, cr;
      const PrimRef* pivot = partition(refs + task.begin, refs + task.end, goes_left, cl, cr);
      mid = static_cast<std::uint32_t>(pivot - refs);
      out.left.box = split.left;
      out.right.box = split.right;
      out.left.centroids = cl;
      out.right.centroids = cr;
    } else {
      // All centroids in one point (no plane separates them): split in the middle
      mid = task.begin + count / 2;
      for (std::uint32_t i = task.begin; i < mid; ++i) {
        out.left.box.extend(refs[i].box);
        out.left.centroids.extend(refs[i].center);
      }
      for (std::uint32_t i = mid; i < task.end; ++i) {
        out.right.box.extend(refs[i].box);
        out.right.centroids.extend(refs[i].center);
      }
    }
    out.left.begin = task.begin;
    out.left.end = mid;
    out.right.begin = mid;
    out.right.end = task.end;
    out.left.depth = out.right.depth = task.depth + 1;
    return out;
  }

  // The subtree of `root` into `out` (cleared): out[0] is root's node, its children from out[1],
  // each node's children allocated when it is split and its left subtree laid out before its right
  // one.  Returns the depth of its deepest node (root.depth counted).
  template <typename Nodes>
  int build_subtree(const Task& root, Nodes& out, Scratch& scratch) {
    out.clear();
    out.push_back({});
    struct Entry {
      std::uint32_t node;
      Task task;
    };
    std::vector<Entry> stack{{0, root}};
    int depth = root.depth;
    while (!stack.empty()) {
      const Entry e = stack.back();
      stack.pop_back();
      depth = std::max(depth, e.task.depth);
      const Step s = step(e.task, scratch);
      if (s.leaf) {
        out[e.node] = e.task.box.node(e.task.begin, e.task.end - e.task.begin);
        continue;
      }
      const auto first_child = static_cast<std::uint32_t>(out.size());
      out.push_back({});
      out.push_back({});
      out[e.node] = e.task.box.node(first_child, 0);
      // The left child is processed first, so a subtree's nodes lie close together in memory.
      stack.push_back({first_child + 1, s.right});
      stack.push_back({first_child, s.left});
    }
    return depth;
  }

  // The top of the tree as a queue of nodes that the workers take, largest first, in ONE
  // parallel_for (on a loaded machine every join waits for the last worker's next time slice):
  // a node above `cutoff` primitives is split by the same step() as in build_subtree and its
  // children queued, a smaller one is built whole as a subtree.  The layout below
  // follows the links from the root, not the order in which the nodes were taken, so the tree does
  // not depend on the thread count, on the timing or on the cutoff.
  void build_parallel(const Task& root, Bvh& bvh, ThreadPool& pool) {
    struct Top {
      explicit Top(const Task& t) : task(t) {}
      Task task;
      int kind = 0;  // 0: leaf, 1: split into top nodes left, right; 2: subtree in `nodes`
      std::uint32_t left = 0, right = 0;
      NodeSlice nodes;
      int depth = 0;
    };
    const std::uint32_t cutoff =
        std::max<std::uint32_t>(256, (root.end - root.begin) / (8 * static_cast<std::uint32_t>(pool.size())));
    std::vector<Scratch> scratch(static_cast<std::size_t>(pool.size()), Scratch(bins_));
    // Subtree nodes in the slice of one buffer from 2·begin (at most 2·count − 1 of them; the
    // ranges are disjoint), huge pages touched only where written: no allocation, regrowth or
    // small-page faults per subtree.
    // (In the caller's scratch after the records when it lent one.)
    const std::size_t n = root.end - root.begin;
    std::unique_ptr<HugeBuffer> own;
    if (scratch_.empty()) own = std::make_unique<HugeBuffer>(2 * n * sizeof(BvhNode));
    auto* const sub_nodes =
        reinterpret_cast<BvhNode*>(scratch_.empty() ? static_cast<std::byte*>(own->data) : scratch_.data() + records_bytes(n));
    std::deque<Top> top;  // references stay valid as it grows
    top.emplace_back(root);
    std::vector<std::uint32_t> queue;
    auto split_into = [&](std::uint32_t t, const Step& s) {  // under the lock
      if (s.leaf) return;
      const auto left = static_cast<std::uint32_t>(top.size());
      top[t].kind = 1;
      top[t].left = left;
      top[t].right = left + 1;
      top.emplace_back(s.left);
      top.emplace_back(s.right);
      queue.push_back(left);
      queue.push_back(left + 1);
    };
    queue.push_back(0);
    std::mutex mutex;
    std::condition_variable more;
    std::size_t outstanding = queue.size();  // queued or being worked on
    bool failed = false;
    pool.parallel_for(static_cast<std::size_t>(pool.size()), [&](std::size_t, int w) {
      Scratch& mine = scratch[static_cast<std::size_t>(w)];
      std::unique_lock lock(mutex);
      for (;;) {
        more.wait(lock, [&] { return !queue.empty() || outstanding == 0 || failed; });
        if (queue.empty() || failed) return;
        auto largest = queue.begin();
        for (auto q = queue.begin(); q != queue.end(); ++q) {
          if (top[*q].task.end - top[*q].task.begin > top[*largest].task.end - top[*largest].task.begin) largest = q;
        }
        const std::uint32_t t = *largest;
        queue.erase(largest);
        Top& node = top[t];
        lock.unlock();
        try {
          if (node.task.end - node.task.begin <= cutoff) {
            node.kind = 2;
            node.nodes.data = sub_nodes + 2 * std::size_t{node.task.begin};
            node.depth = build_subtree(node.task, node.nodes, mine);
            lock.lock();
          } else {
            node.depth = node.task.depth;
            const Step s = step(node.task, mine);
            lock.lock();
            split_into(t, s);
            outstanding += s.leaf ? 0 : 2;
          }
        } catch (...) {
          lock.lock();
          failed = true;
          more.notify_all();
          throw;
        }
        --outstanding;
        more.notify_all();
      }
    });
    int depth = 0;
    for (const Top& t : top) depth = std::max({depth, t.depth, t.task.depth});
    bvh.depth = depth;

    // Layout: node `at` is top node t.  A split allocates its two children at the end of the
    // array, then lays out the left subtree, then the right one; a subtree built separately has
    // its descendants contiguous, its local child indices (from 1) shifted to the array's end.
    std::vector<BvhNode>& nodes = bvh.nodes;
    nodes.push_back({});
    struct Pending {
      std::uint32_t top, at;
    };
    std::vector<Pending> stack{{0, 0}};
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const Top& t = top[p.top];
      if (t.kind == 0) {
        nodes[p.at] = t.task.box.node(t.task.begin, t.task.end - t.task.begin);
      } else if (t.kind == 1) {
        const auto first_child = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back({});
        nodes.push_back({});
        nodes[p.at] = t.task.box.node(first_child, 0);
        stack.push_back({t.right, first_child + 1});
        stack.push_back({t.left, first_child});
      } else {
        const NodeSlice& local = t.nodes;
        const auto shift = static_cast<std::uint32_t>(nodes.size()) - 1;
        auto placed = [&](BvhNode node) {
          if (!node.is_leaf()) node.index += shift;
          return node;
        };
        nodes[p.at] = placed(local[0]);
        for (std::size_t k = 1; k < local.size(); ++k) nodes.push_back(placed(local[k]));
      }
    }
  }

  BvhConfig config_;
  int bins_;
  std::span<const Aabb> bounds_;
  std::span<const Vec3f> centers_;
  std::span<std::byte> scratch_;  // the caller's memory, empty when the builder allocates its own
  // (A unique_ptr rather than std::optional: g++ 12 at -O1 warns that an optional's members
  // "may be used uninitialized" in its destructor.)
  std::unique_ptr<HugeBuffer> refs_memory_;
  PrimRef* refs_ = nullptr;  // n records in refs_memory_ or at the start of scratch_
};

#endif  // __AVX2__

// centers empty: the boxes' centres.
Bvh build(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config, ThreadPool* pool,
          bool at_box_centers = false, std::span<std::byte> scratch = {}) {
  if (!at_box_centers && bounds.size() != centers.size()) fail("build_bvh: " + std::to_string(bounds.size()) + " boxes but " +
                                            std::to_string(centers.size()) + " centres");
  if (bounds.size() >= 0x7fffffffu) fail("build_bvh: too many primitives");
#if defined(__AVX2__)
  return Builder(bounds, at_box_centers ? std::span<const Vec3f>{} : centers, config, scratch).build(pool);
#else
  (void)pool;
  (void)scratch;
  if (!at_box_centers) return testing::build_bvh_reference(bounds, centers, config);
  std::vector<Vec3f> box_centers(bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i) box_centers[i] = bounds[i].center();
  return testing::build_bvh_reference(bounds, box_centers, config);
#endif
}

}  // namespace

std::size_t Bvh::leaf_count() const {
  return static_cast<std::size_t>(std::count_if(nodes.begin(), nodes.end(), [](const BvhNode& n) { return n.is_leaf(); }));
}

Bvh build_bvh(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config) {
  return build(bounds, centers, config, nullptr);
}

Bvh build_bvh(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config,
              ThreadPool& pool) {
  return build(bounds, centers, config, &pool);
}

Bvh build_bvh_at_box_centers(std::span<const Aabb> bounds, const BvhConfig& config) {
  return build(bounds, {}, config, nullptr, true);
}

Bvh build_bvh_at_box_centers(std::span<const Aabb> bounds, const BvhConfig& config, ThreadPool& pool) {
  return build(bounds, {}, config, &pool, true);
}

std::size_t bvh_build_scratch_bytes(std::size_t primitives, bool parallel) {
#if defined(__AVX2__)
  return Builder::scratch_bytes(primitives, parallel);
#else
  (void)primitives;
  (void)parallel;
  return 0;  // the reference builder allocates its own
#endif
}

Bvh build_bvh_at_box_centers(std::span<const Aabb> bounds, const BvhConfig& config, ThreadPool* pool,
                             std::span<std::byte> scratch) {
  return build(bounds, {}, config, pool, true, scratch);
}

}  // namespace softgfx::trace
