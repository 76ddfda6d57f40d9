// The binned SAH builder as it was before the single-pass builder of bvh.cpp (kept verbatim, for
// the tests, and as the builder of a build without AVX2): the tests check that the builder of
// bvh.cpp produces exactly this tree, node for node and slot for slot, so the ray tracer's images
// cannot change, and compare SAH costs.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <array>
#include <bit>
#include <span>
#include <vector>

#include <softgfx/trace/bvh.h>

namespace softgfx::trace::testing {
namespace reference {

constexpr int kMaxBins = 64;

// A box in SSE registers (lane 3 unused).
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

struct alignas(16) PrimRef {
  Box4 box;
  __m128 center;
  std::uint32_t index() const { return std::bit_cast<std::uint32_t>(_mm_cvtss_f32(_mm_shuffle_ps(box.hi, box.hi, 3))); }
};

struct Bin {
  Box4 box;
  std::uint32_t count = 0;
};

struct Split {
  int axis = -1;
  int bin = 0;  // primitives in bins [0, bin) go left
  float cost = kInfinity;
  Box4 left, right;
};

class Builder {
 public:
  Builder(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config)
      : config_(config), bins_(std::clamp(config.bins, 2, kMaxBins)), bins_buf_(std::size_t(3 * bins_)),
        right_cost_(std::size_t(bins_)), right_box_(std::size_t(bins_)) {
    refs_.resize(bounds.size());
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      const Aabb& b = bounds[i];
      // The primitive's index rides in the unused fourth lane of the box's upper corner (only
      // min/max touch that lane, never arithmetic, so the tiny floats its bits make are harmless).
      alignas(16) const float hi[4] = {b.hi.x, b.hi.y, b.hi.z, std::bit_cast<float>(static_cast<std::uint32_t>(i))};
      refs_[i].box.lo = _mm_setr_ps(b.lo.x, b.lo.y, b.lo.z, 0.0f);
      refs_[i].box.hi = _mm_load_ps(hi);
      refs_[i].center = _mm_setr_ps(centers[i].x, centers[i].y, centers[i].z, 0.0f);
    }
  }

  Bvh build() {
    Bvh bvh;
    const auto n = static_cast<std::uint32_t>(refs_.size());
    if (n == 0) return bvh;
    bvh.nodes.reserve(2 * std::size_t{n});
    Box4 root;
    for (const PrimRef& r : refs_) root.extend(r.box);
    bvh.nodes.push_back({root.aabb(), 0, n});

    struct Task {
      std::uint32_t node, begin, end;
      int depth;
      Box4 box;
    };
    std::vector<Task> tasks{{0, 0, n, 0, root}};
    while (!tasks.empty()) {
      const Task task = tasks.back();
      tasks.pop_back();
      bvh.depth = std::max(bvh.depth, task.depth);
      PrimRef* refs = refs_.data();
      const std::uint32_t count = task.end - task.begin;

      // Compute bound of primitive centroids and choose split plane
      Box4 centroids;
      for (std::uint32_t i = task.begin; i < task.end; ++i) centroids.extend(refs[i].center);
      const float leaf_cost = config_.intersection_cost * static_cast<float>(count);
      const bool may_split = count > 1 && task.depth + 1 < Bvh::kMaxDepth;
      Split split;
      if (may_split) split = best_split(refs + task.begin, count, centroids);
      if (split.axis >= 0) {
        split.cost = config_.traversal_cost +
                     config_.intersection_cost * split.cost / std::max(task.box.half_area(), 1e-30f);
      }
      const bool too_big = count > static_cast<std::uint32_t>(config_.max_leaf_size);
      if (!may_split || (split.cost >= leaf_cost && !too_big)) {
        bvh.nodes[task.node] = {task.box.aabb(), task.begin, count};
        continue;
      }

      // Partition the range; all centroids in one point (no plane separates them) split in the middle
      std::uint32_t mid;
      Box4 left, right;
      if (split.axis >= 0) {
        const BinMap map = bin_map(centroids);
        const int axis = split.axis;
        PrimRef* pivot = std::partition(refs + task.begin, refs + task.end, [&](const PrimRef& r) {
          return map.bins(r.center)[axis] < split.bin;
        });
        mid = static_cast<std::uint32_t>(pivot - refs);
        left = split.left;
        right = split.right;
      } else {
        mid = task.begin + count / 2;
        for (std::uint32_t i = task.begin; i < mid; ++i) left.extend(refs[i].box);
        for (std::uint32_t i = mid; i < task.end; ++i) right.extend(refs[i].box);
      }

      const auto first_child = static_cast<std::uint32_t>(bvh.nodes.size());
      bvh.nodes.push_back({left.aabb(), 0, mid - task.begin});
      bvh.nodes.push_back({right.aabb(), 0, task.end - mid});
      bvh.nodes[task.node] = {task.box.aabb(), first_child, 0};
      // The left child is processed first, so a subtree's nodes lie close together in memory.
      tasks.push_back({first_child + 1, mid, task.end, task.depth + 1, right});
      tasks.push_back({first_child, task.begin, mid, task.depth + 1, left});
    }
    bvh.nodes.shrink_to_fit();
    bvh.prim_indices.resize(n);
    for (std::uint32_t s = 0; s < n; ++s) bvh.prim_indices[s] = refs_[s].index();
    return bvh;
  }

 private:
  // Centroid → bin index on all three axes at once: clamp(⌊(c − lo)·scale⌋, 0, bins − 1).
  struct BinMap {
    __m128 lo, scale, last;
    std::array<int, 4> bins(__m128 c) const {
      const __m128 f = _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_sub_ps(c, lo), scale), _mm_setzero_ps()), last);
      alignas(16) std::array<int, 4> b;
      _mm_store_si128(reinterpret_cast<__m128i*>(b.data()), _mm_cvttps_epi32(f));
      return b;
    }
  };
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

  // The plane between bins with the lowest Σ area·count (the SAH up to its constant factors).
  Split best_split(const PrimRef* refs, std::uint32_t count, const Box4& centroids) {
    // Scratch arrays of the builder, reset per node for the bins in use only (clearing kMaxBins
    // per node would cost more than the binning itself for the many small nodes).
    std::fill(bins_buf_.begin(), bins_buf_.end(), Bin{});
    Bin* bins[3] = {bins_buf_.data(), bins_buf_.data() + bins_, bins_buf_.data() + 2 * bins_};
    const BinMap map = bin_map(centroids);
    alignas(16) float scale[4];
    _mm_store_ps(scale, map.scale);

    // Sort the centroids into the bins of all three axes in one pass
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::array<int, 4> b = map.bins(refs[i].center);
      for (int a = 0; a < 3; ++a) {
        Bin& bin = bins[a][b[static_cast<std::size_t>(a)]];
        bin.box.extend(refs[i].box);
        ++bin.count;
      }
    }
    Split best;
    for (int a = 0; a < 3; ++a) {
      if (scale[a] == 0.0f) continue;
      // Sweep from the right: cost and box of bins [b, bins)
      Box4 acc;
      std::uint32_t n = 0;
      for (int b = bins_ - 1; b > 0; --b) {
        acc.extend(bins[a][b].box);
        n += bins[a][b].count;
        right_box_[std::size_t(b)] = acc;
        right_cost_[std::size_t(b)] = n ? acc.half_area() * static_cast<float>(n) : 0.0f;
      }
      // Sweep from the left, combining with the right sweep at each plane
      acc = Box4{};
      n = 0;
      for (int b = 1; b < bins_; ++b) {
        acc.extend(bins[a][b - 1].box);
        n += bins[a][b - 1].count;
        if (n == 0 || n == count) continue;  // a plane that leaves one side empty splits nothing
        const float cost = acc.half_area() * static_cast<float>(n) + right_cost_[std::size_t(b)];
        if (cost < best.cost) best = {a, b, cost, acc, right_box_[std::size_t(b)]};
      }
    }
    return best;
  }

  BvhConfig config_;
  int bins_;
  std::vector<PrimRef> refs_;
  std::vector<Bin> bins_buf_;  // 3 axes × bins_
  std::vector<float> right_cost_;
  std::vector<Box4> right_box_;
};

}  // namespace reference

// Today's tree built by the reference builder.
inline Bvh build_bvh_reference(std::span<const Aabb> bounds, std::span<const Vec3f> centers,
                               const BvhConfig& config = {}) {
  return reference::Builder(bounds, centers, config).build();
}

}  // namespace softgfx::trace::testing
