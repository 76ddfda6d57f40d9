// SceneAccel's leaf tests: the nearest hit, any hit and the candidate search of the wide
// traversal (the two nearest candidates, NearTies) over one leaf's slots, four triangles at a time
// where the leaf holds triangles only.  Invariant: the hits are the one-primitive loop's, bit for bit.
// Shared by the single-ray queries (scene_accel.cpp) and the packets (scene_accel_packet.cpp).
#pragma once

#include <algorithm>
#include <bit>

#include <softgfx/trace/box.h>
#include <softgfx/trace/quad.h>
#include <softgfx/trace/scene_accel.h>
#include <softgfx/trace/sphere.h>
#include <softgfx/trace/triangle.h>

namespace softgfx::trace {
namespace accel_leaf {

// Near ties: two candidates within kTieMargin (relative) are traced in the binary order; the
// search margin is wider, so that every candidate within kTieMargin of the nearest is met.
// Both far exceed the few ULPs that separate a hit's t from its acceptance threshold.
inline constexpr float kTieMargin = 1.0f + 4e-6f;
inline constexpr float kTieSearch = 1.0f + 1.6e-5f;

// The ray carried into a primitive's own frame by an affine map (t is unchanged).
inline Ray to_object(const Mat4& m, const Ray& ray) {
  Ray r = ray;
  r.org = to_float(apply_affine(m, to_double(ray.org)));
  r.dir = to_float(apply_direction(m, to_double(ray.dir)));
  return r;
}

}  // namespace accel_leaf

template <int kMode>
bool SceneAccel::accept(std::uint32_t s, Hit& h, Ray& ray, Hit& hit, NearTies* ties) const {
  h.slot = s;
  if constexpr (kMode == kCandidates) {
    // Every hit within the ray's interval is a candidate; the nearest is kept, and the ray is
    // shortened only to a margin beyond it, so that a second candidate that close is met too.
    if (h.t < ties->best) {
      ties->second = ties->best;
      ties->best = h.t;
      hit = h;
      ray.tmax = std::min(ties->limit, ties->best * accel_leaf::kTieSearch);
      return true;
    }
    ties->second = std::min(ties->second, h.t);
    ray.tmax = std::min(ties->limit, ties->best * accel_leaf::kTieSearch);
    return false;
  } else {
    hit = h;
    ray.tmax = h.t;
    return true;
  }
}

// The scalar loop below, four triangles at a time: a lane that the 4-wide test rejects against
// the leaf's starting interval is rejected by the scalar test too (tmax only shrinks, and t·det
// against tmax·det is monotonic in tmax), and the lanes it accepts are taken in slot order, each
// tested again against the interval as the lanes before it left it.
template <int kMode>
bool SceneAccel::test_leaf4(std::uint32_t first, std::uint32_t count, std::uint32_t block, Ray& ray,
                            const TriangleRay& pre, Hit& hit, CullMode cull, NearTies* ties) const {
  bool found = false;
  for (std::uint32_t base = 0; base < count; base += 4, ++block) {
    const unsigned lanes = count - base >= 4 ? 0xfu : (1u << (count - base)) - 1u;
    Triangle4Hits th;
    unsigned mask = intersect4(ray, pre, tri4_[block], lanes, th);
    while (mask != 0) {
      const int k = std::countr_zero(mask);
      mask &= mask - 1;
      const TriangleEdges e = th.lane(k);
      if (!triangle_in_interval(e.t_scaled, e.det, ray.tmin, ray.tmax)) continue;
      const std::uint32_t s = first + base + static_cast<std::uint32_t>(k);
      TriangleHit t;
      triangle_hit(e, t);
      if (!t.front && cull != CullMode::Off && culls_back_faces(cull, geo_.tags_[s].closed)) continue;
      if constexpr (kMode == kAny) return true;
      Hit h;
      h.t = t.t;
      h.u = t.b1;
      h.v = t.b2;
      h.front = t.front;
      found |= accept<kMode>(s, h, ray, hit, ties);
    }
  }
  return found;
}

template <int kMode>
bool SceneAccel::test_leaf(std::uint32_t first, std::uint32_t count, Ray& ray, const TriangleRay& pre, Hit& hit,
                           CullMode cull, NearTies* ties) const {
  if (const std::uint32_t block = leaf_block_[first]; block != kNoBlock && four_wide_leaves_)
    return test_leaf4<kMode>(first, count, block, ray, pre, hit, cull, ties);
  bool found = false;
  for (std::uint32_t s = first; s < first + count; ++s) {
    bool ok = false;
    Hit h;
    switch (geo_.kinds_[s]) {
      case PrimKind::Triangle: {
        const auto& tri = geo_.triangles_[geo_.index_[s]];
        TriangleHit th;
        ok = intersect_triangle(ray, pre, tri.v0, tri.v1, tri.v2, th);
        if (ok) {
          h.t = th.t;
          h.u = th.b1;
          h.v = th.b2;
          h.front = th.front;
        }
        break;
      }
      case PrimKind::Sphere: {
        const auto& a = geo_.analytic_[geo_.index_[s]];
        SphereHit sh;
        ok = intersect_sphere(accel_leaf::to_object(a.world_to_object, ray), {0, 0, 0}, 1.0, sh);
        if (ok) {
          h.t = sh.t;
          h.front = sh.front;
        }
        break;
      }
      case PrimKind::Quad: {
        const auto& q = geo_.quads_[geo_.index_[s]];
        QuadHit qh;
        ok = intersect_quad(ray, q.corner, q.edge1, q.edge2, qh);
        if (ok) {
          h.t = qh.t;
          h.u = qh.u;
          h.v = qh.v;
          h.front = qh.front;
        }
        break;
      }
      case PrimKind::Box: {
        const auto& a = geo_.analytic_[geo_.index_[s]];
        BoxHit bh;
        ok = intersect_box(accel_leaf::to_object(a.world_to_object, ray), a.lo, a.hi, bh);
        if (ok) {
          h.t = bh.t;
          h.front = bh.front;
          h.box_axis = bh.axis;
          h.box_sign = bh.sign;
        }
        break;
      }
    }
    if (!ok) continue;
    if (!h.front && cull != CullMode::Off && culls_back_faces(cull, geo_.tags_[s].closed)) continue;
    if constexpr (kMode == kAny) return true;
    found |= accept<kMode>(s, h, ray, hit, ties);
  }
  return found;
}

}  // namespace softgfx::trace
