#include <softgfx/trace/scene_accel.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <memory>
#include <type_traits>
#include <variant>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include <softgfx/geometry/shape_u_directions.h>
#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_inverse_trig.h>
#include <softgfx/scene/scene.h>
#include <softgfx/scene/tessellate.h>
#include <softgfx/trace/box.h>
#include <softgfx/trace/leaf_blocks.h>
#include <softgfx/trace/scene_accel_leaf.h>
#include <softgfx/trace/quad.h>
#include <softgfx/trace/sphere.h>
#include <softgfx/trace/triangle.h>
#include <softgfx/util/error.h>
#include <softgfx/util/huge_pages.h>
#include <softgfx/util/parallel.h>

namespace softgfx::trace {
namespace {

Vec3f geometric_normal_of(Vec3f v0, Vec3f v1, Vec3f v2) { return normalize(cross(v1 - v0, v2 - v0)); }

Mat4 linear_transpose(const Mat4& m) {
  Mat4 r = Mat4::identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r.m[i][j] = m.m[j][i];
  return r;
}

Aabb transformed_box(const Mat4& m, Vec3 lo, Vec3 hi) {
  Aabb b;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
    b.extend(to_float(apply_affine(m, p)));
  }
  return b;
}

// Float boxes of double geometry are widened by a few ULPs so rounding never shrinks them.
Aabb widened(Aabb b) {
  const Vec3f e = b.extent();
  const float pad = 1e-6f * std::max({std::fabs(b.lo.x), std::fabs(b.lo.y), std::fabs(b.lo.z), std::fabs(b.hi.x),
                                      std::fabs(b.hi.y), std::fabs(b.hi.z), e.x, e.y, e.z, 1e-30f});
  b.lo -= Vec3f{pad, pad, pad};
  b.hi += Vec3f{pad, pad, pad};
  return b;
}

// A block of four triangles: q.v[k][a][l] = corner k's coordinate a of lane l's triangle, the
// transpose of the four triangles' nine floats (moved, not computed: the same bits).
// (Tri: SceneGeometry's triangle, three Vec3f corners.)
template <typename Tri>
void pack_triangle4(const Tri* const (&lane)[4], Triangle4& q) {
  static_assert(sizeof(Tri) == 9 * sizeof(float) && sizeof(q.v) == 36 * sizeof(float));
  float* out = &q.v[0][0][0];
#if defined(__AVX2__)
  // The first eight floats of each triangle as rows, transposed in two 4 × 4 halves.
  const __m256 r0 = _mm256_loadu_ps(&lane[0]->v0.x), r1 = _mm256_loadu_ps(&lane[1]->v0.x);
  const __m256 r2 = _mm256_loadu_ps(&lane[2]->v0.x), r3 = _mm256_loadu_ps(&lane[3]->v0.x);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  const __m256 c0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), c1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 c2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), c3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  _mm256_storeu_ps(out, _mm256_permute2f128_ps(c0, c1, 0x20));
  _mm256_storeu_ps(out + 8, _mm256_permute2f128_ps(c2, c3, 0x20));
  _mm256_storeu_ps(out + 16, _mm256_permute2f128_ps(c0, c1, 0x31));
  _mm256_storeu_ps(out + 24, _mm256_permute2f128_ps(c2, c3, 0x31));
  _mm_storeu_ps(out + 32, _mm_setr_ps(lane[0]->v2.z, lane[1]->v2.z, lane[2]->v2.z, lane[3]->v2.z));
#else
  for (int l = 0; l < 4; ++l) {
    float t[9];
    std::memcpy(t, lane[l], sizeof t);
    for (int k = 0; k < 9; ++k) out[4 * k + l] = t[k];
  }
#endif
}

bool is_affine(const Mat4& m) { return m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][2] == 0 && m.m[3][3] == 1; }

}  // namespace

void SceneGeometry::add(PrimKind kind, std::uint32_t index, const Aabb& box, PrimTag tag) {
  if (kinds_.size() >= (1u << 31)) fail("ray tracer: too many primitives");
  kinds_.push_back(kind);
  index_.push_back(index);
  tags_.push_back(tag);
  bounds_.push_back(box);
}

void SceneGeometry::reserve_more_triangles(std::size_t count) {
  auto grow = [count](auto& v) {
    const std::size_t need = v.size() + count;
    if (need > v.capacity()) reserve_huge_pages(v, std::max(need, 2 * v.capacity()));
  };
  grow(kinds_);
  grow(index_);
  grow(tags_);
  grow(bounds_);
  grow(triangles_);
  grow(shading_);
}

namespace {

// Keeps `a` empty or of one entry per shading vertex: `count` entries from `src`, or zeros (where
// another triangle has the attribute and these vertices do not).
template <typename T>
void append_vertex_attribute(std::vector<T>& a, std::size_t before, std::size_t count, const T* src) {
  if (src != nullptr) {
    if (a.size() < before) a.resize(before);
    a.insert(a.end(), src, src + count);
  } else if (!a.empty()) {
    a.resize(before + count);
  }
}

}  // namespace

std::uint32_t SceneGeometry::add_shading_vertices(std::size_t count, const Vec3f* normals, const Vec2f* uvs,
                                                  const Vec3f* radiance, const Vec3f* tangents) {
  const std::size_t before = shading_vertices_;
  if (before + count >= (1u << 31)) fail("ray tracer: too many vertices");
  append_vertex_attribute(vertex_normals_, before, count, normals);
  append_vertex_attribute(vertex_uvs_, before, count, uvs);
  append_vertex_attribute(vertex_radiance_, before, count, radiance);
  append_vertex_attribute(vertex_tangents_, before, count, tangents);
  shading_vertices_ = before + count;
  return static_cast<std::uint32_t>(before);
}

void SceneGeometry::add_triangle(Vec3f v0, Vec3f v1, Vec3f v2, PrimTag tag, const TriangleShading& shading) {
  Aabb b = Aabb::of_point(v0);
  b.extend(v1);
  b.extend(v2);
  add(PrimKind::Triangle, static_cast<std::uint32_t>(triangles_.size()), b, tag);
  triangles_.push_back({v0, v1, v2});
  ShadingRef ref;
  ref.has_normals = shading.has_normals;
  ref.has_uvs = shading.has_uvs;
  ref.has_radiance = shading.has_radiance;
  ref.has_tangents = shading.has_tangents;
  if (ref.has_normals || ref.has_uvs || ref.has_radiance || ref.has_tangents) {
    const std::uint32_t first =
        add_shading_vertices(3, ref.has_normals ? shading.normals.data() : nullptr, ref.has_uvs ? shading.uvs.data() : nullptr,
                             ref.has_radiance ? shading.radiance.data() : nullptr,
                             ref.has_tangents ? shading.tangents.data() : nullptr);
    ref.vertex = {first, first + 1, first + 2};
  }
  shading_.push_back(ref);
}

SceneGeometry::ShadingRef SceneGeometry::mesh_attributes(const TriangleMesh& tm) {
  const std::size_t nv = tm.positions.size();
  ShadingRef ref;
  ref.has_normals = tm.normals.size() == nv;
  ref.has_uvs = tm.uvs.size() == nv;
  ref.has_radiance = tm.colors.size() == nv;
  ref.has_tangents = tm.tangents.size() == nv;
  return ref;
}

void SceneGeometry::add_mesh(const TriangleMesh& tm, PrimTag tag) {
  const std::size_t nv = tm.positions.size();
  const ShadingRef has = mesh_attributes(tm);
  const bool normals = has.has_normals, uvs = has.has_uvs, radiance = has.has_radiance, tangents = has.has_tangents;
  std::uint32_t first = 0;
  if (normals || uvs || radiance || tangents)
    first = add_shading_vertices(nv, normals ? tm.normals.data() : nullptr, uvs ? tm.uvs.data() : nullptr,
                                 radiance ? tm.colors.data() : nullptr, tangents ? tm.tangents.data() : nullptr);
  add_mesh_triangles(tm, tag, has, first);
}

void SceneGeometry::add_mesh(TriangleMesh&& tm, PrimTag tag) {
  const std::size_t nv = tm.positions.size();
  const ShadingRef has = mesh_attributes(tm);
  if (shading_vertices_ != 0 || nv >= (1u << 31) ||
      !(has.has_normals || has.has_uvs || has.has_radiance || has.has_tangents))
    return add_mesh(static_cast<const TriangleMesh&>(tm), tag);
  // The geometry's first shading vertices: every attribute array is still empty, and becomes the
  // mesh's own (what add_shading_vertices would copy, without a second fresh array of its size).
  if (has.has_normals) vertex_normals_ = std::move(tm.normals);
  if (has.has_uvs) vertex_uvs_ = std::move(tm.uvs);
  if (has.has_radiance) vertex_radiance_ = std::move(tm.colors);
  if (has.has_tangents) vertex_tangents_ = std::move(tm.tangents);
  shading_vertices_ = nv;
  add_mesh_triangles(tm, tag, has, 0);
}

void SceneGeometry::add_mesh_triangles(const TriangleMesh& tm, PrimTag tag, ShadingRef has, std::uint32_t first) {
  const bool any = has.has_normals || has.has_uvs || has.has_radiance || has.has_tangents;
  // add() and the appends inlined, into the room reserved for them (no call per triangle).
  const std::size_t n = tm.triangles.size();
  if (kinds_.size() + n > (std::size_t{1} << 31)) fail("ray tracer: too many primitives");
  reserve_more_triangles(n);
  for (const auto& t : tm.triangles) {
    const Vec3f v0 = tm.positions[t[0]], v1 = tm.positions[t[1]], v2 = tm.positions[t[2]];
    Aabb b = Aabb::of_point(v0);
    b.extend(v1);
    b.extend(v2);
    kinds_.push_back(PrimKind::Triangle);
    index_.push_back(static_cast<std::uint32_t>(triangles_.size()));
    tags_.push_back(tag);
    bounds_.push_back(b);
    triangles_.push_back({v0, v1, v2});
    ShadingRef ref = has;
    if (any) ref.vertex = {first + t[0], first + t[1], first + t[2]};
    shading_.push_back(ref);
  }
}

void SceneGeometry::add_sphere(Vec3 center, double radius, const Mat4& transform, PrimTag tag) {
  if (!(radius > 0)) fail("sphere radius must be positive");
  if (!is_affine(transform)) fail("a sphere's transform must be affine");
  // The unit sphere → the sphere (scale by r, move to the centre) → the world by `transform`.
  const Mat4 object_to_world = transform * Mat4{{{{radius, 0, 0, center.x},
                                                  {0, radius, 0, center.y},
                                                  {0, 0, radius, center.z},
                                                  {0, 0, 0, 1}}}};
  const Mat4 world_to_object = inverse(object_to_world);
  add(PrimKind::Sphere, static_cast<std::uint32_t>(analytic_.size()),
      widened(transformed_box(object_to_world, {-1, -1, -1}, {1, 1, 1})), tag);
  analytic_.push_back({world_to_object, object_to_world, linear_transpose(world_to_object), {-1, -1, -1}, {1, 1, 1}});
}

void SceneGeometry::add_quad(Vec3 corner, Vec3 edge1, Vec3 edge2, PrimTag tag, bool swap_uv) {
  Aabb b = Aabb::of_point(to_float(corner));
  for (Vec3 p : {corner + edge1, corner + edge2, corner + edge1 + edge2}) b.extend(to_float(p));
  add(PrimKind::Quad, static_cast<std::uint32_t>(quads_.size()), widened(b), tag);
  quads_.push_back({corner, edge1, edge2, swap_uv});
}

void SceneGeometry::add_box(Vec3 lo, Vec3 hi, const Mat4& transform, PrimTag tag) {
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) fail("a box needs min < max on every axis");
  if (!is_affine(transform)) fail("a box's transform must be affine");
  const Mat4 world_to_object = inverse(transform);
  add(PrimKind::Box, static_cast<std::uint32_t>(analytic_.size()), widened(transformed_box(transform, lo, hi)), tag);
  analytic_.push_back({world_to_object, transform, linear_transpose(world_to_object), lo, hi});
}

SceneGeometry scene_geometry(const Scene& scene) {
  SceneGeometry geo;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& obj = scene.objects[i];
    const auto id = static_cast<std::uint32_t>(i);
    const Mat4& m = obj.transform;
    try {
      // Every renderer's preparation (scene/tessellate.h), the analytic shapes kept exact.
      const TessellationLevels levels = object_levels(scene, obj, {});
      TriangleMesh tm = prepare_object(obj, levels, AnalyticShapes::Keep);
      const PrimTag tag{id, tm.closed, levels.tangents};
      if (const auto* s = std::get_if<SphereShape>(&obj.shape)) {
        geo.add_sphere(s->center, s->radius, m, tag);
      } else if (const auto* q = std::get_if<QuadShape>(&obj.shape)) {
        // A mirroring transform turns edge1 × edge2 against the image of the front; exchanging
        // the edges keeps the front where the tessellation (which reverses the winding) has it.
        const Vec3 e1 = apply_direction(m, q->edge1), e2 = apply_direction(m, q->edge2);
        const bool mirrored = determinant(m) < 0;
        geo.add_quad(apply_affine(m, q->corner), mirrored ? e2 : e1, mirrored ? e1 : e2, tag, mirrored);
      } else if (const auto* b = std::get_if<BoxShape>(&obj.shape)) {
        geo.add_box(b->min, b->max, m, tag);
      } else {
        geo.add_mesh(std::move(tm), tag);
      }
    } catch (const Error& e) {
      fail(obj.name + ": " + e.what());
    }
  }
  return geo;
}

SceneAccel::SceneAccel(SceneGeometry geometry, const BvhConfig& config) { build(std::move(geometry), config, nullptr); }

SceneAccel::SceneAccel(SceneGeometry geometry, const BvhConfig& config, ThreadPool& pool) {
  build(std::move(geometry), config, &pool);
}

void SceneAccel::build(SceneGeometry geometry, const BvhConfig& config, ThreadPool* pool) {
  const auto start = std::chrono::steady_clock::now();
  const bool parallel = pool != nullptr && pool->size() > 1;
  // One allocation for the builder's records and then the leaf blocks written over them
  // (trace/leaf_blocks.h): room for the larger of the two, at most one block per primitive (only
  // the pages written are ever touched).  A builder that takes no memory (scratch 0: the
  // reference builder without AVX2) gets none, and the blocks are allocated at their exact size.
  const std::size_t scratch = bvh_build_scratch_bytes(geometry.size(), parallel);
  LeafBlocks memory;
  if (scratch != 0) {
    memory = LeafBlocks(scratch, geometry.size());
    memory.advise(scratch);
  }
  // The centroids are the boxes' centres, made as the builder reads the boxes.
  bvh_ = build_bvh_at_box_centers(geometry.bounds_, config, pool, memory.memory());

  // Reorder the per-primitive arrays that traversal reads per slot into slot order.  The
  // triangles stay in the order they were added (a slot's triangle is triangles_[index_[slot]]):
  // the hot loop reads the leaves' blocks of four below, made from them here, and the triangle
  // itself is read once per hit or by the one-at-a-time reference loop.  So are the shading
  // attributes (~100 bytes a triangle): shading_[index_[slot]].
  const std::size_t n = geometry.size();
  const std::vector<std::uint32_t>& from = bvh_.prim_indices;
  if (geometry.triangles_.size() == n) {
    // Only triangles (the meshes' case): primitive p is triangle p, so index_ is the slot order;
    // the tags are gathered into it (new[s] = old[from[s]]: independent loads that the processor
    // overlaps), written once, in order, without zeroing them first (huge pages: few faults).
    geo_ = std::move(geometry);
    geo_.bounds_ = {};  // the BVH holds them now
    geo_.index_.assign(from.begin(), from.end());
    SceneGeometry::PrimArray<PrimTag> tags;
    reserve_huge_pages(tags, n);
    for (std::size_t s = 0; s < n; ++s) tags.push_back(geo_.tags_[from[s]]);
    geo_.tags_ = std::move(tags);
  } else {
    geo_.kinds_.resize(n);
    geo_.index_.resize(n);
    geo_.tags_.resize(n);
    geo_.triangles_ = std::move(geometry.triangles_);
    geo_.shading_ = std::move(geometry.shading_);
    geo_.shading_vertices_ = geometry.shading_vertices_;
    geo_.vertex_normals_ = std::move(geometry.vertex_normals_);
    geo_.vertex_uvs_ = std::move(geometry.vertex_uvs_);
    geo_.vertex_radiance_ = std::move(geometry.vertex_radiance_);
    geo_.vertex_tangents_ = std::move(geometry.vertex_tangents_);
    geo_.analytic_ = std::move(geometry.analytic_);
    geo_.quads_ = std::move(geometry.quads_);
    for (std::size_t s = 0; s < n; ++s) {
      const std::uint32_t p = from[s];
      geo_.kinds_[s] = geometry.kinds_[p];
      geo_.index_[s] = geometry.index_[p];
      geo_.tags_[s] = geometry.tags_[p];
    }
  }
  // The leaves of triangles in blocks of four for the 4-wide test, read from the triangles in
  // the order added through index_ (the leaf's slots in order; its last triangle repeated into
  // the unused lanes of its last block), in the leaves' order in the nodes: first each such leaf's
  // first block (which sizes the exact allocation where the builder took no memory), then the
  // blocks.  One thread: packing them in chunks on a pool beside the 4-wide collapse was tried
  // and showed no gain on the loaded machine (the bunny's 2-thread build at 1.06–1.18× its
  // one-thread time with it, 0.93–1.09× before; docs/raytrace-bench.md), for one more join.
  wide_ = WideBvh(bvh_);
  leaf_block_.assign(n, kNoBlock);
  const bool only_triangles = geo_.triangles_.size() == n;
  std::size_t blocks = 0;
  for (const BvhNode& node : bvh_.nodes) {
    if (node.count == 0) continue;
    if (!only_triangles) {
      bool triangles = true;
      for (std::uint32_t s = node.index; s < node.index + node.count; ++s) triangles &= geo_.kinds_[s] == PrimKind::Triangle;
      if (!triangles) continue;
    }
    leaf_block_[node.index] = static_cast<std::uint32_t>(blocks);
    blocks += (node.count + 3) / 4;
  }
  if (scratch == 0) memory = LeafBlocks(0, blocks);
  memory.advise(blocks * sizeof(Triangle4));
  const SceneGeometry::Triangle* tris = geo_.triangles_.data();
  const std::uint32_t* index = geo_.index_.data();
  Triangle4* out = memory.blocks();
  for (const BvhNode& node : bvh_.nodes) {
    if (node.count == 0 || leaf_block_[node.index] == kNoBlock) continue;
    for (std::uint32_t base = 0; base < node.count; base += 4) {
      const SceneGeometry::Triangle* lane[4];
      for (std::uint32_t l = 0; l < 4; ++l) lane[l] = &tris[index[node.index + std::min(base + l, node.count - 1)]];
      pack_triangle4(lane, *out++);
    }
  }
  memory.set_size(blocks);
  tri4_ = std::move(memory);
  stats_.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stats_.nodes = bvh_.nodes.size();
  stats_.leaves = bvh_.leaf_count();
  stats_.primitives = n;
  stats_.depth = bvh_.depth;
}

// The binary traversal's nearest hit is the last primitive it accepts; when two candidates lie
// within rounding of each other, which one that is depends on the order of the leaves.  Otherwise
// (one candidate nearest by more than kTieMargin relative) every order ends with the same one:
// it is accepted whenever it is met (the ray is then longer than its t by the margin, and its
// boxes are entered: the slab test is conservative), and every other is rejected after it.  So the
// wide tree's order is used, with the two nearest candidates tracked; a near tie (rare: coplanar
// overlaps, a ray exactly through an edge) is traced again in the binary order.
bool SceneAccel::intersect(Ray& ray, Hit& hit, CullMode cull) const {
  const TriangleRay pre(ray.dir);
  NearTies ties;
  ties.limit = ray.tmax;
  Hit h;
  Ray r = ray;
  bool found = false;
  wide_.intersect_sorted(r, [&](std::uint32_t first, std::uint32_t count, Ray& rr) {
    found |= test_leaf<kCandidates>(first, count, rr, pre, h, cull, &ties);
    return false;
  });
  if (!found) return false;
  if (ties.second <= ties.best * accel_leaf::kTieMargin) return intersect_exact_order(ray, hit, cull);
  hit = h;
  ray.tmax = h.t;
  return true;
}

bool SceneAccel::intersect_exact_order(Ray& ray, Hit& hit, CullMode cull) const {
  const TriangleRay pre(ray.dir);
  return wide_.intersect_nearest(ray, [&](std::uint32_t first, std::uint32_t count, Ray& r) {
    return test_leaf<kNearest>(first, count, r, pre, hit, cull);
  });
}

bool SceneAccel::occluded(const Ray& ray) const {
  const TriangleRay pre(ray.dir);
  Hit unused;
  Ray copy = ray;
  return wide_.intersect_any(ray, [&](std::uint32_t first, std::uint32_t count, const Ray&) {
    return test_leaf<kAny>(first, count, copy, pre, unused, CullMode::Off);
  });
}

bool SceneAccel::intersect_binary(Ray& ray, Hit& hit, CullMode cull) const {
  const TriangleRay pre(ray.dir);
  return bvh_.intersect_nearest(ray, [&](std::uint32_t first, std::uint32_t count, Ray& r) {
    return test_leaf<kNearest>(first, count, r, pre, hit, cull);
  });
}

bool SceneAccel::occluded_binary(const Ray& ray) const {
  const TriangleRay pre(ray.dir);
  Hit unused;
  Ray copy = ray;
  return bvh_.intersect_any(ray, [&](std::uint32_t first, std::uint32_t count, const Ray&) {
    return test_leaf<kAny>(first, count, copy, pre, unused, CullMode::Off);
  });
}

SurfacePoint SceneAccel::surface(const Ray& ray, const Hit& hit) const {
  const std::uint32_t s = hit.slot;
  SurfacePoint sp;
  sp.tag = geo_.tags_[s];
  sp.front = hit.front;
  switch (geo_.kinds_[s]) {
    case PrimKind::Triangle: {
      // The point from the barycentric weights, not from org + t·dir: its error is that of
      // the vertices, independent of the ray's length.
      const auto& tri = geo_.triangles_[geo_.index_[s]];
      const float b0 = 1.0f - hit.u - hit.v;
      sp.position = tri.v0 * b0 + tri.v1 * hit.u + tri.v2 * hit.v;
      sp.geometric_normal = geometric_normal_of(tri.v0, tri.v1, tri.v2);
      const SceneGeometry::ShadingRef& sh = geo_.shading_[geo_.index_[s]];
      const auto& [i0, i1, i2] = sh.vertex;
      sp.shading_normal = sp.geometric_normal;
      if (sh.has_normals) {
        const Vec3f* nv = geo_.vertex_normals_.data();
        const Vec3f n = nv[i0] * b0 + nv[i1] * hit.u + nv[i2] * hit.v;
        if (length_squared(n) > 0) sp.shading_normal = normalize(n);
      }
      if (sh.has_uvs) {
        const Vec2f* uv = geo_.vertex_uvs_.data();
        sp.uv = uv[i0] * b0 + uv[i1] * hit.u + uv[i2] * hit.v;
        sp.has_uv = true;
      }
      if (sh.has_tangents) {  // (a hint)
        const Vec3f* tv = geo_.vertex_tangents_.data();
        sp.tangent = tv[i0] * b0 + tv[i1] * hit.u + tv[i2] * hit.v;
      }
      if (sh.has_radiance) {
        const Vec3f* rv = geo_.vertex_radiance_.data();
        sp.radiance = rv[i0] * b0 + rv[i1] * hit.u + rv[i2] * hit.v;
        sp.has_radiance = true;
      }
      break;
    }
    case PrimKind::Quad: {
      const auto& q = geo_.quads_[geo_.index_[s]];
      sp.position = to_float(q.corner + q.edge1 * double(hit.u) + q.edge2 * double(hit.v));
      sp.geometric_normal = to_float(normalize(cross(q.edge1, q.edge2)));
      sp.shading_normal = sp.geometric_normal;
      sp.uv = q.swap_uv ? Vec2f{hit.v, hit.u} : Vec2f{hit.u, hit.v};
      sp.has_uv = true;
      if (sp.tag.tangents) sp.tangent = to_float(normalize(q.swap_uv ? q.edge2 : q.edge1));  // u's edge
      break;
    }
    case PrimKind::Sphere:
    case PrimKind::Box: {
      const auto& a = geo_.analytic_[geo_.index_[s]];
      const Ray obj = accel_leaf::to_object(a.world_to_object, ray);
      Vec3 p = to_double(obj.at(hit.t));
      Vec3 n;
      if (geo_.kinds_[s] == PrimKind::Sphere) {
        p = normalize(p);  // back onto the unit sphere: removes the error of org + t·dir
        n = p;
        // p = (sin θ cos φ, cos θ, −sin θ sin φ), as the tessellation's UV sphere (the portable
        // atan2 and acos: the same texture coordinates natively and in the playground)
        double phi = portable_atan2(-p.z, p.x);
        if (phi < 0) phi += 2 * std::numbers::pi;
        sp.uv = {static_cast<float>(phi / (2 * std::numbers::pi)),
                 static_cast<float>(1 - portable_acos(std::clamp(p.y, -1.0, 1.0)) / std::numbers::pi)};
        sp.has_uv = true;
        if (sp.tag.tangents) sp.tangent = to_float(normalize(apply_direction(a.object_to_world, sphere_u_direction(phi))));
      } else {
        const auto axis = static_cast<std::size_t>(hit.box_axis);
        p[axis] = hit.box_sign > 0 ? a.hi[axis] : a.lo[axis];  // exactly onto the face plane
        n[axis] = hit.box_sign;
        if (sp.tag.tangents)
          sp.tangent = to_float(normalize(apply_direction(a.object_to_world, box_face_u_direction(hit.box_axis, hit.box_sign))));
      }
      sp.position = to_float(apply_affine(a.object_to_world, p));
      sp.geometric_normal = to_float(normalize(apply_direction(a.normal_to_world, n)));
      sp.shading_normal = sp.geometric_normal;
      break;
    }
  }
  return sp;
}

}  // namespace softgfx::trace
