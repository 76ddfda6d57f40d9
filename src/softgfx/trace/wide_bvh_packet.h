// Packet traversal of the 4-wide BVH (trace/wide_bvh.h) for coherent rays (Wald, Slusallek,
// Benthin & Wagner 2001, "Interactive Rendering with Coherent Ray Tracing"): up to eight rays go
// down the tree together, one AVX2 operation testing one box against all eight (the rays stored
// axis by axis), a node being entered by the rays whose slab test passes and popped for those whose
// tmax has not shrunk below its entry distance.  Each ray's box test is WideBvh::slabs's (the same
// floats), and the leaves are called with the mask of the rays that entered them, so what a ray
// meets is a superset of what its single-ray traversal meets (order aside): the leaf tests decide.
// Invariant: packet_slabs == packet_slabs_scalar bit for bit (the scalar twin: the same
// operations, min/max with SSE's operand semantics).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

#include <softgfx/trace/wide_bvh.h>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace softgfx::trace {

// Up to eight rays, axis by axis: origin, 1/d (safe_inverse), [tmin, tmax].  Lanes not in use
// hold anything (the traversal's masks leave them out).  Not initialised (set_all fills every
// lane; zeroing it first cost a twentieth of a packet's traversal).
struct alignas(32) RayPacket8 {
  float org[3][8];
  float inv[3][8];
  float tmin[8];
  float tmax[8];
  void set(int k, const Ray& r) {
    const Vec3f inverse = safe_inverse(r.dir);
    for (std::size_t a = 0; a < 3; ++a) {
      org[a][k] = r.org[a];
      inv[a][k] = inverse[a];
    }
    tmin[k] = r.tmin;
    tmax[k] = r.tmax;
  }
  // rays[0..n) into lanes 0..n (n in [1, 8]; the other lanes repeat ray 0): set(k, rays[k]) for
  // each, with AVX2 an 8 × 8 transpose of the rays (a Ray is eight floats) and the eight 1/d at
  // once (a division is correctly rounded in either form, so the floats are set()'s).
  void set_all(const Ray* rays, int n);
};
static_assert(sizeof(Ray) == 8 * sizeof(float), "a ray is eight floats: org, dir, tmin, tmax");

#if defined(__AVX2__)
inline void RayPacket8::set_all(const Ray* rays, int n) {
  __m256 r[8];
  for (int k = 0; k < 8; ++k) r[k] = _mm256_loadu_ps(&rays[k < n ? k : 0].org.x);
  __m256 t[8], u[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm256_unpacklo_ps(r[2 * k], r[2 * k + 1]);
    t[2 * k + 1] = _mm256_unpackhi_ps(r[2 * k], r[2 * k + 1]);
  }
  for (int h = 0; h < 2; ++h) {  // rays 0–3 (h = 0), 4–7 (h = 1)
    u[4 * h + 0] = _mm256_shuffle_ps(t[4 * h], t[4 * h + 2], 0x44);
    u[4 * h + 1] = _mm256_shuffle_ps(t[4 * h], t[4 * h + 2], 0xee);
    u[4 * h + 2] = _mm256_shuffle_ps(t[4 * h + 1], t[4 * h + 3], 0x44);
    u[4 * h + 3] = _mm256_shuffle_ps(t[4 * h + 1], t[4 * h + 3], 0xee);
  }
  // Component c of the eight rays: c < 4 from the low halves, c ≥ 4 from the high ones.
  __m256 col[8];
  for (int c = 0; c < 4; ++c) {
    col[c] = _mm256_permute2f128_ps(u[c], u[4 + c], 0x20);
    col[4 + c] = _mm256_permute2f128_ps(u[c], u[4 + c], 0x31);
  }
  const __m256 sign = _mm256_set1_ps(-0.0f), big = _mm256_set1_ps(std::numeric_limits<float>::max());
  const __m256 inf = _mm256_set1_ps(kInfinity), one = _mm256_set1_ps(1.0f);
  for (int a = 0; a < 3; ++a) {
    _mm256_store_ps(org[a], col[a]);
    // safe_inverse: 1/d, an infinite one replaced by ±FLT_MAX
    const __m256 q = _mm256_div_ps(one, col[3 + a]);
    const __m256 is_inf = _mm256_cmp_ps(_mm256_andnot_ps(sign, q), inf, _CMP_EQ_OQ);
    _mm256_store_ps(inv[a], _mm256_blendv_ps(q, _mm256_or_ps(_mm256_and_ps(q, sign), big), is_inf));
  }
  _mm256_store_ps(tmin, col[6]);
  _mm256_store_ps(tmax, col[7]);
}
#else
inline void RayPacket8::set_all(const Ray* rays, int n) {
  for (int k = 0; k < 8; ++k) set(k, rays[k < n ? k : 0]);
}
#endif

// The box test of one wide node for a packet: near[l][k] is ray k's entry distance into lane l
// (max'ed with its tmin, as in WideBvh::slabs), bit k of mask[l] whether ray k (of `active`)
// enters it: near ≤ min(far, tmax)·kSlabFarScale.  The repeated lane of a leaf half has mask 0.
struct PacketSlabs {
  alignas(32) float near[4][8];
  unsigned mask[4];
};

namespace packet_detail {
// _mm_min_ps / _mm_max_ps in scalar form (the second operand when either is NaN).
inline float sse_min(float a, float b) { return a < b ? a : b; }
inline float sse_max(float a, float b) { return a > b ? a : b; }
}  // namespace packet_detail

inline void packet_slabs_scalar(const WideBvhNode& n, const RayPacket8& p, unsigned active, PacketSlabs& out) {
  using packet_detail::sse_max;
  using packet_detail::sse_min;
  for (int l = 0; l < 4; ++l) {
    out.mask[l] = 0;
    if ((l & 1) && !n.expanded(l >> 1)) continue;
    for (int k = 0; k < 8; ++k) {
      float entry[3], exit[3];
      for (std::size_t a = 0; a < 3; ++a) {
        const float t0 = (n.bounds[a][l] - p.org[a][k]) * p.inv[a][k];
        const float t1 = (n.bounds[a][4 + l] - p.org[a][k]) * p.inv[a][k];
        entry[a] = sse_min(t1, t0);
        exit[a] = sse_max(t1, t0);
      }
      const float near = sse_max(sse_max(p.tmin[k], entry[2]), sse_max(entry[1], entry[0]));
      const float far = sse_min(exit[2], sse_min(exit[1], exit[0]));
      out.near[l][k] = near;
      if (near <= sse_min(p.tmax[k], far) * kSlabFarScale) out.mask[l] |= 1u << k;
    }
    out.mask[l] &= active;
  }
}

#if defined(__AVX2__)
inline void packet_slabs(const WideBvhNode& n, const RayPacket8& p, unsigned active, PacketSlabs& out) {
  const __m256 ox = _mm256_load_ps(p.org[0]), oy = _mm256_load_ps(p.org[1]), oz = _mm256_load_ps(p.org[2]);
  const __m256 ix = _mm256_load_ps(p.inv[0]), iy = _mm256_load_ps(p.inv[1]), iz = _mm256_load_ps(p.inv[2]);
  const __m256 tmin = _mm256_load_ps(p.tmin), tmax = _mm256_load_ps(p.tmax);
  const __m256 scale = _mm256_set1_ps(kSlabFarScale);
  for (int l = 0; l < 4; ++l) {
    out.mask[l] = 0;
    if ((l & 1) && !n.expanded(l >> 1)) continue;
    auto axis = [&](int a, __m256 o, __m256 inv, __m256& entry, __m256& exit) {
      const __m256 t0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds[a][l]), o), inv);
      const __m256 t1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds[a][4 + l]), o), inv);
      entry = _mm256_min_ps(t1, t0);
      exit = _mm256_max_ps(t1, t0);
    };
    __m256 ex, fx, ey, fy, ez, fz;
    axis(0, ox, ix, ex, fx);
    axis(1, oy, iy, ey, fy);
    axis(2, oz, iz, ez, fz);
    const __m256 near = _mm256_max_ps(_mm256_max_ps(tmin, ez), _mm256_max_ps(ey, ex));
    const __m256 far = _mm256_min_ps(fz, _mm256_min_ps(fy, fx));
    _mm256_store_ps(out.near[l], near);
    const __m256 in = _mm256_cmp_ps(near, _mm256_mul_ps(_mm256_min_ps(tmax, far), scale), _CMP_LE_OQ);
    out.mask[l] = static_cast<unsigned>(_mm256_movemask_ps(in)) & active;
  }
}

// The rays of `mask` whose entry distance `near` is within their current tmax (·kSlabFarScale).
inline unsigned packet_within(const float* near, const RayPacket8& p, unsigned mask) {
  const __m256 lim = _mm256_mul_ps(_mm256_load_ps(p.tmax), _mm256_set1_ps(kSlabFarScale));
  return mask & static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(_mm256_load_ps(near), lim, _CMP_LE_OQ)));
}
#else
inline void packet_slabs(const WideBvhNode& n, const RayPacket8& p, unsigned active, PacketSlabs& out) {
  packet_slabs_scalar(n, p, active, out);
}
inline unsigned packet_within(const float* near, const RayPacket8& p, unsigned mask) {
  unsigned m = 0;
  for (int k = 0; k < 8; ++k)
    if (near[k] <= p.tmax[k] * kSlabFarScale) m |= 1u << k;
  return mask & m;
}
#endif

// Traverses the wide tree with the rays of `active`, calling leaf(first, count, mask) with the
// rays that entered each leaf.  kAnyHit: leaf returns the rays it found blocked, which leave the
// packet; otherwise it returns nothing of use and may shrink p.tmax (a nearest-hit search), and a
// stacked node is entered only by the rays still reaching it.  At each node the entered lanes go
// nearest first, by the entry distance of their first ray.  kScalarBoxes: packet_slabs_scalar.
// Returns the rays a leaf reported blocked (kAnyHit), else 0.
template <bool kAnyHit, bool kScalarBoxes = false, typename Leaf>
unsigned traverse_packet(const WideBvh& bvh, RayPacket8& p, unsigned active, Leaf&& leaf) {
  if (bvh.empty() || active == 0) return 0;
  unsigned blocked = 0;
  if (bvh.nodes.empty()) {
    if constexpr (kAnyHit) return leaf(bvh.root_leaf_first, bvh.root_leaf_count, active) & active;
    leaf(bvh.root_leaf_first, bvh.root_leaf_count, active);
    return 0;
  }
  struct alignas(32) Entry {
    float near[8];
    std::uint32_t ref, count;
    unsigned mask;
  };
  Entry stack[3 * Bvh::kMaxDepth];
  int top = 0;
  PacketSlabs s;
  std::uint32_t ref = 0, count = 0;
  unsigned mask = active;
  for (;;) {
    if (count != 0) {
      if constexpr (kAnyHit) {
        blocked |= leaf(ref, count, mask) & mask;
        if (blocked == active) return blocked;
      } else {
        leaf(ref, count, mask);
      }
    } else {
      const WideBvhNode& n = bvh.nodes[ref];
      if constexpr (kScalarBoxes) packet_slabs_scalar(n, p, mask, s);
      else packet_slabs(n, p, mask, s);
      int order[4];
      float key[4];
      int m = 0;
      for (int l = 0; l < 4; ++l) {
        if (s.mask[l] == 0) continue;
        const float t = s.near[l][std::countr_zero(s.mask[l])];
        int k = m++;
        for (; k > 0 && key[k - 1] > t; --k) {
          order[k] = order[k - 1];
          key[k] = key[k - 1];
        }
        order[k] = l;
        key[k] = t;
      }
      if (m != 0) {
        for (int k = m - 1; k > 0; --k) {
          Entry& e = stack[top++];
          const int l = order[k];
          std::memcpy(e.near, s.near[l], sizeof e.near);
          e.ref = n.ref[l];
          e.count = n.count[l];
          e.mask = s.mask[l];
        }
        ref = n.ref[order[0]];
        count = n.count[order[0]];
        mask = s.mask[order[0]];
        continue;
      }
    }
    for (;;) {
      if (top == 0) return blocked;
      const Entry& e = stack[--top];
      unsigned m = e.mask & ~blocked;
      if constexpr (!kAnyHit) m = packet_within(e.near, p, m);
      if (m != 0) {
        ref = e.ref;
        count = e.count;
        mask = m;
        break;
      }
    }
  }
}

}  // namespace softgfx::trace
