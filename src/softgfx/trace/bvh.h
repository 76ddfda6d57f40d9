// Bounding volume hierarchy over any primitives: built from their boxes and centroids alone with
// the binned surface-area heuristic (Wald, "On fast Construction of SAH-based Bounding Volume
// Hierarchies", 2007; MacDonald & Booth's SAH, 1990), stored as a flat array of nodes, traversed
// with a small stack, nearer child first.  It knows nothing of triangles: a leaf hands its range
// of primitive slots to the caller's callback (the layout of madmann91/bvh v2).
// Invariants: nodes[0] is the root; an inner node's children are nodes[index] and nodes[index+1];
// a leaf owns the slots [index, index + count) of prim_indices; every primitive is in exactly one
// leaf; a node's box contains the boxes of everything below it; depth ≤ kMaxDepth.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <softgfx/trace/aabb.h>

namespace softgfx {
class ThreadPool;
}

namespace softgfx::trace {

/// Options of the binned SAH builder.  Costs are relative: C_t for visiting a node, C_i for one
/// primitive test; a node is split where the SAH cost C_t + C_i·(A_L·N_L + A_R·N_R)/A is lower than
/// keeping it as a leaf (C_i·N), and always when it holds more than max_leaf_size primitives.
struct BvhConfig {
  int bins = 16;
  int max_leaf_size = 8;
  float traversal_cost = 1.0f;
  float intersection_cost = 1.0f;
};

struct BvhNode {
  Aabb bounds;
  std::uint32_t index = 0;  // inner: first child; leaf: first primitive slot
  std::uint32_t count = 0;  // 0 for an inner node, else the number of primitives in the leaf
  bool is_leaf() const { return count != 0; }
};
static_assert(sizeof(BvhNode) == 32, "two sibling nodes fill one 64-byte cache line");

class Bvh {
 public:
  // Traversal keeps a stack of at most one entry per level.
  static constexpr int kMaxDepth = 64;

  std::vector<BvhNode> nodes;
  // Slot → index of the primitive in the spans the BVH was built from.  Callers usually reorder
  // their primitive data by it so that a leaf's slots address that data directly.
  std::vector<std::uint32_t> prim_indices;
  int depth = 0;  // levels below the root of the deepest leaf (0 for a single leaf)

  bool empty() const { return prim_indices.empty(); }
  std::size_t leaf_count() const;

  // Nearest hit.  leaf(first_slot, count, ray) tests the primitives of a leaf, shrinks ray.tmax
  // to the nearest hit it finds and returns whether it found one.  Children are visited nearer
  // entry first and a node entered beyond the current tmax is skipped.
  template <typename Leaf>
  bool intersect_nearest(Ray& ray, Leaf&& leaf) const;
  // Any hit (shadow rays): stops at the first leaf whose callback returns true.
  template <typename Leaf>
  bool intersect_any(const Ray& ray, Leaf&& leaf) const;
};

// Builds the hierarchy of bounds.size() primitives (centers[i] is the point the SAH bins
// primitive i by, normally its box centre).  Empty spans give an empty BVH.
Bvh build_bvh(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config = {});
// The same tree, node for node, built on the pool's threads: the top levels split one level at a
// time (the nodes of a level in parallel), then the subtrees below them are built in parallel and
// laid out where the one-thread build puts them.  Not reentrant on the pool (util/parallel.h).
Bvh build_bvh(std::span<const Aabb> bounds, std::span<const Vec3f> centers, const BvhConfig& config,
              ThreadPool& pool);
// The same with centers[i] = bounds[i].center(), computed as the builder reads the boxes (no
// array of centres to fill and read back).
Bvh build_bvh_at_box_centers(std::span<const Aabb> bounds, const BvhConfig& config = {});
Bvh build_bvh_at_box_centers(std::span<const Aabb> bounds, const BvhConfig& config, ThreadPool& pool);
// The bytes of memory the builder works in for `primitives` primitives (its 48-byte records and,
// when `parallel`, its subtrees' nodes).
std::size_t bvh_build_scratch_bytes(std::size_t primitives, bool parallel);
// The same tree, the builder working in the caller's `scratch` (16-byte aligned, at least
// bvh_build_scratch_bytes(bounds.size(), pool has several threads) bytes, else it allocates its
// own) instead of fresh memory: the caller may reuse it afterwards, its pages already faulted in
// (SceneAccel writes its leaf blocks over the dead records).  pool may be null: one thread.
Bvh build_bvh_at_box_centers(std::span<const Aabb> bounds, const BvhConfig& config, ThreadPool* pool,
                             std::span<std::byte> scratch);

// ---------------------------------------------------------------------------------------------
// Traversal (templates: the leaf callback is inlined into the loop).

template <typename Leaf>
bool Bvh::intersect_nearest(Ray& ray, Leaf&& leaf) const {
  if (nodes.empty()) return false;
  const Vec3f inv = safe_inverse(ray.dir);
  if (slab_entry(nodes[0].bounds, ray.org, inv, ray.tmin, ray.tmax) == kInfinity) return false;
  struct Entry {
    std::uint32_t node;
    float t;
  };
  Entry stack[kMaxDepth];
  int top = 0;
  bool hit = false;
  std::uint32_t current = 0;
  for (;;) {
    const BvhNode& n = nodes[current];
    if (n.is_leaf()) {
      hit |= leaf(n.index, n.count, ray);
    } else {
      // Test both children; descend into the nearer, keep the farther for later.
      const std::uint32_t c = n.index;
      const float t0 = slab_entry(nodes[c].bounds, ray.org, inv, ray.tmin, ray.tmax);
      const float t1 = slab_entry(nodes[c + 1].bounds, ray.org, inv, ray.tmin, ray.tmax);
      if (t0 != kInfinity) {
        if (t1 != kInfinity) {
          if (t1 < t0) {
            stack[top++] = {c, t0};
            current = c + 1;
          } else {
            stack[top++] = {c + 1, t1};
            current = c;
          }
        } else {
          current = c;
        }
        continue;
      }
      if (t1 != kInfinity) {
        current = c + 1;
        continue;
      }
    }
    // Pop the next node that the ray, shortened by the hits so far, still enters.
    for (;;) {
      if (top == 0) return hit;
      const Entry e = stack[--top];
      if (e.t <= ray.tmax) {
        current = e.node;
        break;
      }
    }
  }
}

template <typename Leaf>
bool Bvh::intersect_any(const Ray& ray, Leaf&& leaf) const {
  if (nodes.empty()) return false;
  const Vec3f inv = safe_inverse(ray.dir);
  if (slab_entry(nodes[0].bounds, ray.org, inv, ray.tmin, ray.tmax) == kInfinity) return false;
  std::uint32_t stack[kMaxDepth];
  int top = 0;
  std::uint32_t current = 0;
  for (;;) {
    const BvhNode& n = nodes[current];
    if (n.is_leaf()) {
      if (leaf(n.index, n.count, ray)) return true;
    } else {
      const std::uint32_t c = n.index;
      const bool h0 = slab_entry(nodes[c].bounds, ray.org, inv, ray.tmin, ray.tmax) != kInfinity;
      const bool h1 = slab_entry(nodes[c + 1].bounds, ray.org, inv, ray.tmin, ray.tmax) != kInfinity;
      if (h0 || h1) {
        if (h0 && h1) stack[top++] = c + 1;
        current = h0 ? c : c + 1;
        continue;
      }
    }
    if (top == 0) return false;
    current = stack[--top];
  }
}

}  // namespace softgfx::trace
