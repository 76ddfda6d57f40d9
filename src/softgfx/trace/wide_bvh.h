// A 4-wide BVH collapsed from the binary SAH tree (trace/bvh.h): each wide node stands for one
// inner binary node N and holds its grandchildren (a child of N that is a leaf takes both of its
// lanes), its boxes stored axis by axis (SoA) so one AVX2 operation tests all four boxes on an
// axis.  Traversal makes the binary traversal's decisions, in its order, with the same floats:
// the box of a child X of N is the union of the boxes of X's two children (the builder's boxes
// are exact unions), and since rounding is monotonic, X's slab distances are the min / max of
// theirs, so X is tested without its box.  Hence the leaves are visited in exactly the binary
// traversal's sequence and every hit (t, slot, barycentrics, ties included) is the binary one's.
// Invariants: lanes 0–1 hold N's first child X, lanes 2–3 its second Y; a leaf child fills both of
// its lanes with itself; count 0 marks a lane that is a wide node, count > 0 a leaf's slots.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/trace/bvh.h>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace softgfx::trace {

struct alignas(32) WideBvhNode {
  float bounds[3][8];          // axis a: lo of lanes 0..3, then hi of lanes 0..3
  std::uint32_t ref[4];        // leaf lane: first slot; inner lane: index of its wide node
  std::uint32_t count[4];      // leaf lane: number of primitives; inner lane: 0
  // Whether N's child in lanes 0–1 (half 0) or 2–3 (half 1) is an inner binary node whose two
  // children are the two lanes (else a leaf, repeated in both lanes).
  bool expanded(int half) const {
    const int l = 2 * half;
    return ref[l] != ref[l + 1] || count[l] != count[l + 1];
  }
};
static_assert(sizeof(WideBvhNode) == 128, "a wide node fills two cache lines");

// The slab distances of a wide node's boxes for one ray: per lane and per half (the child of N
// that the half stands for).  near: Kay & Kajiya's entry distance, max'ed with tmin (the binary
// slab_entry's t_near); far: the exit distance before it is clipped to tmax and scaled by
// kSlabFarScale (so a box is entered iff near ≤ min(far, tmax)·kSlabFarScale, as in slab_entry).
struct WideSlabs {
  alignas(16) float lane_near[4], lane_far[4];
  alignas(16) float half_near[4], half_far[4];  // entries 0 and 1 (2, 3 repeat them)
};

class WideBvh {
 public:
  WideBvh() = default;
  // Collapses `binary` (which must outlive nothing: the wide tree copies what it needs).
  explicit WideBvh(const Bvh& binary);

  std::vector<WideBvhNode> nodes;  // nodes[0] is the root's (when the root is an inner node)
  Aabb root_bounds;
  std::uint32_t root_leaf_first = 0, root_leaf_count = 0;  // the root when it is a leaf
  bool empty() const { return empty_; }

  // The box test of one node, with AVX2 where the build has it, else slabs_scalar.
  static void slabs(const WideBvhNode& n, Vec3f org, Vec3f inv, float tmin, WideSlabs& out);
  // The scalar twin (the same floats, bit for bit).
  static void slabs_scalar(const WideBvhNode& n, Vec3f org, Vec3f inv, float tmin, WideSlabs& out);

  // Same contracts as Bvh::intersect_nearest / intersect_any.  intersect_nearest calls the leaves
  // in the binary traversal's order; intersect_any visits the same leaves (until one reports a
  // hit) nearest lane first.
  template <typename Leaf>
  bool intersect_nearest(Ray& ray, Leaf&& leaf) const;
  template <typename Leaf>
  bool intersect_any(const Ray& ray, Leaf&& leaf) const;
  // Nearest hit in the wide tree's own order: at each node the entered lanes by increasing entry
  // distance (Embree's ordered traversal), one decision per node instead of the binary tree's
  // three.  The leaves come in another order than the binary traversal's, so a tie between two
  // primitives may be decided otherwise: SceneAccel::intersect detects near ties and then asks
  // the binary order (see there).  leaf(first, count, ray) may shrink ray.tmax; a node entered
  // beyond it is skipped.
  template <typename Leaf>
  void intersect_sorted(Ray& ray, Leaf&& leaf) const;

 private:
  bool empty_ = true;
};

// ---------------------------------------------------------------------------------------------

#if defined(__AVX2__)
inline void WideBvh::slabs(const WideBvhNode& n, Vec3f org, Vec3f inv, float tmin, WideSlabs& out) {
  __m128 entry[3], exit[3];
  for (std::size_t a = 0; a < 3; ++a) {
    const __m256 t = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[a]), _mm256_set1_ps(org[a])),
                                   _mm256_set1_ps(inv[a]));
    const __m128 t0 = _mm256_castps256_ps128(t), t1 = _mm256_extractf128_ps(t, 1);
    entry[a] = _mm_min_ps(t1, t0);  // std::min(t0, t1), also for t0 == t1 (±0): operands swapped
    exit[a] = _mm_max_ps(t1, t0);
  }
  const __m128 vmin = _mm_set1_ps(tmin);
  _mm_store_ps(out.lane_near, _mm_max_ps(_mm_max_ps(vmin, entry[2]), _mm_max_ps(entry[1], entry[0])));
  _mm_store_ps(out.lane_far, _mm_min_ps(exit[2], _mm_min_ps(exit[1], exit[0])));
  // Halves: lanes (0, 1) and (2, 3) merged; the result lands in lanes (0, 2), gathered to (0, 1).
  __m128 en[3], ex[3];
  for (int a = 0; a < 3; ++a) {
    en[a] = _mm_min_ps(_mm_shuffle_ps(entry[a], entry[a], _MM_SHUFFLE(2, 3, 0, 1)), entry[a]);
    ex[a] = _mm_max_ps(_mm_shuffle_ps(exit[a], exit[a], _MM_SHUFFLE(2, 3, 0, 1)), exit[a]);
  }
  const __m128 hn = _mm_max_ps(_mm_max_ps(vmin, en[2]), _mm_max_ps(en[1], en[0]));
  const __m128 hf = _mm_min_ps(ex[2], _mm_min_ps(ex[1], ex[0]));
  _mm_store_ps(out.half_near, _mm_shuffle_ps(hn, hn, _MM_SHUFFLE(2, 0, 2, 0)));
  _mm_store_ps(out.half_far, _mm_shuffle_ps(hf, hf, _MM_SHUFFLE(2, 0, 2, 0)));
}
#else
inline void WideBvh::slabs(const WideBvhNode& n, Vec3f org, Vec3f inv, float tmin, WideSlabs& out) {
  slabs_scalar(n, org, inv, tmin, out);
}
#endif

namespace wide_detail {
inline bool enters(float near, float far, float tmax) { return near <= std::min(far, tmax) * kSlabFarScale; }
}  // namespace wide_detail

template <typename Leaf>
bool WideBvh::intersect_nearest(Ray& ray, Leaf&& leaf) const {
  using wide_detail::enters;
  if (empty_) return false;
  const Vec3f inv = safe_inverse(ray.dir);
  if (slab_entry(root_bounds, ray.org, inv, ray.tmin, ray.tmax) == kInfinity) return false;
  if (nodes.empty()) return leaf(root_leaf_first, root_leaf_count, ray);
  // A stack entry is a binary node the binary traversal would push: a lane (leaf or wide node),
  // or the child of N in one half of a node, with its two lanes' distances kept for its test.
  struct Entry {
    float t;
    bool pair;
    float near[2], far[2];
    std::uint32_t ref[2], count[2];
  };
  Entry stack[Bvh::kMaxDepth];
  int top = 0;
  bool hit = false;
  WideSlabs s;
  // The current binary node: a lane (ref, count) to enter, or a pair to decide between.
  std::uint32_t ref = 0, count = 0;
  float pn[2], pf[2];
  std::uint32_t pref[2], pcount[2];
  enum class Next { Lane, Pair, Pop } next = Next::Lane;
  for (;;) {
    if (next == Next::Lane) {
      if (count != 0) {
        hit |= leaf(ref, count, ray);
        next = Next::Pop;
      } else {
        // Binary node N: decide between its children X (half 0) and Y (half 1).
        const WideBvhNode& n = nodes[ref];
        slabs(n, ray.org, inv, ray.tmin, s);
        const bool e0 = enters(s.half_near[0], s.half_far[0], ray.tmax);
        const bool e1 = enters(s.half_near[1], s.half_far[1], ray.tmax);
        int go = -1;
        if (e0 && e1) {
          const bool second_first = s.half_near[1] < s.half_near[0];
          const int later = second_first ? 0 : 1;
          go = 1 - later;
          Entry& e = stack[top++];
          e.t = s.half_near[later];
          e.pair = n.expanded(later);
          for (int k = 0; k < 2; ++k) {
            const int l = 2 * later + k;
            e.near[k] = s.lane_near[l];
            e.far[k] = s.lane_far[l];
            e.ref[k] = n.ref[l];
            e.count[k] = n.count[l];
          }
        } else if (e0) {
          go = 0;
        } else if (e1) {
          go = 1;
        }
        if (go < 0) {
          next = Next::Pop;
        } else if (n.expanded(go)) {
          for (int k = 0; k < 2; ++k) {
            const int l = 2 * go + k;
            pn[k] = s.lane_near[l];
            pf[k] = s.lane_far[l];
            pref[k] = n.ref[l];
            pcount[k] = n.count[l];
          }
          next = Next::Pair;
        } else {
          ref = n.ref[2 * go];
          count = n.count[2 * go];
        }
      }
    } else if (next == Next::Pair) {
      // An inner binary node whose children are two lanes, tested against the current tmax.
      const bool e0 = enters(pn[0], pf[0], ray.tmax);
      const bool e1 = enters(pn[1], pf[1], ray.tmax);
      next = Next::Lane;
      if (e0 && e1) {
        const int later = pn[1] < pn[0] ? 0 : 1;
        Entry& e = stack[top++];
        e.t = pn[later];
        e.pair = false;
        e.ref[0] = pref[later];
        e.count[0] = pcount[later];
        ref = pref[1 - later];
        count = pcount[1 - later];
      } else if (e0 || e1) {
        ref = pref[e0 ? 0 : 1];
        count = pcount[e0 ? 0 : 1];
      } else {
        next = Next::Pop;
      }
    } else {
      for (;;) {
        if (top == 0) return hit;
        const Entry& e = stack[--top];
        if (e.t <= ray.tmax) {
          if (e.pair) {
            for (int k = 0; k < 2; ++k) {
              pn[k] = e.near[k];
              pf[k] = e.far[k];
              pref[k] = e.ref[k];
              pcount[k] = e.count[k];
            }
            next = Next::Pair;
          } else {
            ref = e.ref[0];
            count = e.count[0];
            next = Next::Lane;
          }
          break;
        }
      }
    }
  }
}

template <typename Leaf>
bool WideBvh::intersect_any(const Ray& ray, Leaf&& leaf) const {
  using wide_detail::enters;
  if (empty_) return false;
  const Vec3f inv = safe_inverse(ray.dir);
  if (slab_entry(root_bounds, ray.org, inv, ray.tmin, ray.tmax) == kInfinity) return false;
  if (nodes.empty()) return leaf(root_leaf_first, root_leaf_count, ray);
  // tmax is fixed, so the leaves entered are the binary traversal's (a lane is entered only if
  // its half is: the half's box contains the lane's), and whether one of them holds a hit does
  // not depend on the order: nearest lane first, as a blocker near the origin ends the search soonest.
  struct Lane {
    std::uint32_t ref, count;
  };
  Lane stack[2 * Bvh::kMaxDepth];
  int top = 0;
  WideSlabs s;
  Lane cur{0, 0};
  for (;;) {
    if (cur.count != 0) {
      if (leaf(cur.ref, cur.count, ray)) return true;
    } else {
      const WideBvhNode& n = nodes[cur.ref];
      slabs(n, ray.org, inv, ray.tmin, s);
      // Pushed in reverse of the binary visiting order: Y's lanes, then X's.
      Lane pending[4];
      float near[4];
      int m = 0;
      for (int l = 0; l < 4; ++l) {
        if ((l & 1) && !n.expanded(l >> 1)) continue;
        if (!enters(s.lane_near[l], s.lane_far[l], ray.tmax)) continue;
        int k = m++;
        for (; k > 0 && near[k - 1] > s.lane_near[l]; --k) {
          pending[k] = pending[k - 1];
          near[k] = near[k - 1];
        }
        pending[k] = {n.ref[l], n.count[l]};
        near[k] = s.lane_near[l];
      }
      if (m != 0) {
        for (int k = m - 1; k > 0; --k) stack[top++] = pending[k];  // the nearest on top
        cur = pending[0];
        continue;
      }
    }
    if (top == 0) return false;
    cur = stack[--top];
  }
}

template <typename Leaf>
void WideBvh::intersect_sorted(Ray& ray, Leaf&& leaf) const {
  if (empty_) return;
  const Vec3f inv = safe_inverse(ray.dir);
  if (slab_entry(root_bounds, ray.org, inv, ray.tmin, ray.tmax) == kInfinity) return;
  if (nodes.empty()) {
    leaf(root_leaf_first, root_leaf_count, ray);
    return;
  }
  struct Entry {
    std::uint32_t ref, count;
    float t;
  };
  Entry stack[3 * Bvh::kMaxDepth];
  int top = 0;
  WideSlabs s;
  std::uint32_t ref = 0, count = 0;
  for (;;) {
    if (count != 0) {
      leaf(ref, count, ray);
    } else {
      const WideBvhNode& n = nodes[ref];
      slabs(n, ray.org, inv, ray.tmin, s);
      // The entered lanes (a leaf half counted once), sorted by entry distance, ties by lane.
      int order[4];
      int m = 0;
      for (int l = 0; l < 4; ++l) {
        if ((l & 1) && !n.expanded(l >> 1)) continue;
        if (!wide_detail::enters(s.lane_near[l], s.lane_far[l], ray.tmax)) continue;
        int k = m++;
        for (; k > 0 && s.lane_near[order[k - 1]] > s.lane_near[l]; --k) order[k] = order[k - 1];
        order[k] = l;
      }
      if (m != 0) {
        for (int k = m - 1; k > 0; --k) stack[top++] = {n.ref[order[k]], n.count[order[k]], s.lane_near[order[k]]};
        ref = n.ref[order[0]];
        count = n.count[order[0]];
        continue;
      }
    }
    for (;;) {
      if (top == 0) return;
      const Entry& e = stack[--top];
      if (e.t <= ray.tmax) {
        ref = e.ref;
        count = e.count;
        break;
      }
    }
  }
}

}  // namespace softgfx::trace
