// SceneAccel's packet queries: up to eight rays traced together through the 4-wide BVH
// (trace/wide_bvh_packet.h), each ray's result the single ray's query's bit for bit (intersect8 is
// intersect, occluded8 is occluded, ray by ray).
#include <softgfx/trace/scene_accel.h>

#include <bit>
#include <memory>
#include <type_traits>

#include <softgfx/trace/scene_accel_leaf.h>
#include <softgfx/trace/wide_bvh_packet.h>
#include <softgfx/util/error.h>

namespace softgfx::trace {
namespace {

// The TriangleRays of a packet's rays, each made when first asked for (no storage is initialised
// before: a packet of rays that reach no leaf makes none).
class PacketShears {
 public:
  PacketShears() {}
  const TriangleRay& of(int k, const Ray& ray) {
    if (!(made_ >> k & 1u)) {
      std::construct_at(&slot_[k].ray, ray.dir);
      made_ |= 1u << k;
    }
    return slot_[k].ray;
  }

 private:
  union Slot {
    Slot() {}
    TriangleRay ray;
  };
  static_assert(std::is_trivially_destructible_v<TriangleRay>);
  Slot slot_[8];
  unsigned made_ = 0;
};

}  // namespace

// A packet is intersect's search for each of its rays, run side by side: each ray keeps its own
// candidates (NearTies) and its tmax (min(limit, best·kTieSearch)), and meets at least every leaf
// its single traversal would enter (the same conservative box test, leaves in another order).  As
// intersect's comment shows, the outcome — the nearest candidate when no other lies within
// kTieMargin of it, else a near tie — does not depend on the order, so each ray's hit is intersect's;
// a near tie goes to intersect_exact_order on the ray alone, as there.
template <bool kScalarBoxes>
unsigned SceneAccel::intersect_packet(Ray* rays, Hit* hits, int n, CullMode cull) const {
  if (n < 0 || n > 8) fail("ray tracer: a packet holds at most 8 rays");
  if (n == 0) return 0;
  RayPacket8 p;
  p.set_all(rays, n);
  // The search runs on rays[k] and hits[k] themselves: a ray's tmax changes only once it has a
  // candidate, and is put back (ties.limit) where intersect would use the ray as it came.
  NearTies ties[8];
  // A ray's TriangleRay is made when it first reaches a leaf (most rays of a frame reach none).
  PacketShears pre;
  for (int k = 0; k < n; ++k) ties[k].limit = rays[k].tmax;
  unsigned found = 0;
  traverse_packet<false, kScalarBoxes>(wide_, p, (1u << n) - 1u, [&](std::uint32_t first, std::uint32_t count, unsigned mask) {
    for (; mask != 0; mask &= mask - 1) {
      const int k = std::countr_zero(mask);
      if (test_leaf<kCandidates>(first, count, rays[k], pre.of(k, rays[k]), hits[k], cull, &ties[k])) found |= 1u << k;
      p.tmax[k] = rays[k].tmax;
    }
    return 0u;
  });
  unsigned result = 0;
  for (int k = 0; k < n; ++k) {
    if (!(found >> k & 1u)) {
      rays[k].tmax = ties[k].limit;
      continue;
    }
    if (ties[k].second <= ties[k].best * accel_leaf::kTieMargin) {
      rays[k].tmax = ties[k].limit;
      if (intersect_exact_order(rays[k], hits[k], cull)) result |= 1u << k;
      continue;
    }
    rays[k].tmax = hits[k].t;
    result |= 1u << k;
  }
  return result;
}

// Any hit does not depend on the order of the leaves, and every leaf that a ray's single
// traversal enters is entered by the packet for it (until the ray is found blocked).
template <bool kScalarBoxes>
unsigned SceneAccel::occluded_packet(const Ray* rays, int n) const {
  if (n < 0 || n > 8) fail("ray tracer: a packet holds at most 8 rays");
  if (n == 0) return 0;
  RayPacket8 p;
  p.set_all(rays, n);
  Ray r[8];
  PacketShears pre;
  for (int k = 0; k < n; ++k) r[k] = rays[k];
  Hit unused;
  return traverse_packet<true, kScalarBoxes>(wide_, p, (1u << n) - 1u, [&](std::uint32_t first, std::uint32_t count, unsigned mask) {
    unsigned blocked = 0;
    for (; mask != 0; mask &= mask - 1) {
      const int k = std::countr_zero(mask);
      if (test_leaf<kAny>(first, count, r[k], pre.of(k, r[k]), unused, CullMode::Off)) blocked |= 1u << k;
    }
    return blocked;
  });
}

unsigned SceneAccel::intersect8(Ray* rays, Hit* hits, int n, CullMode cull) const {
  return intersect_packet<false>(rays, hits, n, cull);
}
unsigned SceneAccel::intersect8_scalar(Ray* rays, Hit* hits, int n, CullMode cull) const {
  return intersect_packet<true>(rays, hits, n, cull);
}
unsigned SceneAccel::occluded8(const Ray* rays, int n) const { return occluded_packet<false>(rays, n); }
unsigned SceneAccel::occluded8_scalar(const Ray* rays, int n) const { return occluded_packet<true>(rays, n); }

}  // namespace softgfx::trace
