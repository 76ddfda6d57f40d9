// The scene's primitives in one BVH: triangles (meshes, tessellated surfaces), spheres, quads and
// boxes, each tagged with the scene object it belongs to.  The BVH sees only their world-space
// boxes and centroids; the leaf callback here dispatches on the primitive kind with a switch (a
// closed family, no virtual calls).  Spheres and boxes carry the affine map into their own frame,
// where they are the unit sphere and an axis-aligned box (so a scaled sphere is an ellipsoid and a
// rotated box stays a box); an affine map keeps the ray parameter t, so hits compare directly.
// Invariant after build(): the kinds, indices and tags are in BVH slot order; a slot's triangle,
// sphere, box or quad is its kind's array at index_[slot] (those arrays in the order added).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <softgfx/math/mat.h>
#include <softgfx/shading/cull.h>
#include <softgfx/trace/bvh.h>
#include <softgfx/trace/leaf_blocks.h>
#include <softgfx/trace/triangle.h>
#include <softgfx/trace/triangle4.h>
#include <softgfx/trace/wide_bvh.h>
#include <softgfx/util/huge_pages.h>

namespace softgfx {
struct Scene;
struct TriangleMesh;
}

namespace softgfx::trace {

enum class PrimKind : std::uint8_t { Triangle, Sphere, Quad, Box };

// What a primitive belongs to: the scene object (for its material) and whether that object is
// closed (its back faces can be culled for primary rays).
struct PrimTag {
  std::uint32_t object = 0;
  bool closed = false;
  bool tangents = false;  // its material needs the surface's u direction (SurfacePoint::tangent)
};

// Per-vertex shading attributes of a triangle (each set optional).  `radiance` is baked radiance
// (MeshShape::baked_radiance, a radiosity display): the surface shows it unlit.
struct TriangleShading {
  std::array<Vec3f, 3> normals{};  // unit
  std::array<Vec2f, 3> uvs{};
  std::array<Vec3f, 3> radiance{};
  std::array<Vec3f, 3> tangents{};  // the mesh's u directions (zero: none)
  bool has_normals = false;
  bool has_uvs = false;
  bool has_radiance = false;
  bool has_tangents = false;
};

// The primitives of a scene in world space, as the caller adds them.
class SceneGeometry {
 public:
  // A triangle, counterclockwise seen from its front, with optional vertex normals and uvs.
  void add_triangle(Vec3f v0, Vec3f v1, Vec3f v2, PrimTag tag, const TriangleShading& shading = {});
  // Room for `count` more triangles (growing at least geometrically), so that a mesh's triangles
  // are added without reallocating and first-touching the arrays again and again.
  void reserve_more_triangles(std::size_t count);
  // The sphere of `center` and `radius` mapped by the affine `transform` (identity: the sphere).
  void add_sphere(Vec3 center, double radius, const Mat4& transform, PrimTag tag);
  // The parallelogram corner + u·edge1 + v·edge2, its front facing edge1 × edge2; swap_uv reports
  // its texture coordinates as (v, u) (a mirrored quad whose edges were exchanged to keep its front).
  void add_quad(Vec3 corner, Vec3 edge1, Vec3 edge2, PrimTag tag, bool swap_uv = false);
  // The box [lo, hi] mapped by the affine `transform`.
  void add_box(Vec3 lo, Vec3 hi, const Mat4& transform, PrimTag tag);

  std::size_t size() const { return kinds_.size(); }
  std::size_t triangle_count() const { return triangles_.size(); }
  // The triangles of a tessellated mesh (positions, triangles, and the per-vertex normals, uvs
  // and baked radiance it has), each as add_triangle would add it: its vertex attributes are
  // shared by index, not copied per triangle.
  void add_mesh(const TriangleMesh& mesh, PrimTag tag);
  // The same, taking the mesh's vertex attribute arrays over where they are the geometry's first
  // (moved, not copied: no second fresh array of the same size).
  void add_mesh(TriangleMesh&& mesh, PrimTag tag);

 private:
  friend class SceneAccel;
  struct Triangle {
    Vec3f v0, v1, v2;
  };
  // A sphere or a box in its own frame, with the maps between frames.
  struct Analytic {
    Mat4 world_to_object;
    Mat4 object_to_world;
    Mat4 normal_to_world;  // transpose of world_to_object's linear part (normals: inverse transpose)
    Vec3 lo, hi;           // box: its corners in its frame; sphere: unused (the unit sphere)
  };
  struct Quad {
    Vec3 corner, edge1, edge2;
    bool swap_uv;
  };
  void add(PrimKind kind, std::uint32_t index, const Aabb& box, PrimTag tag);
  // A triangle's shading attributes: which it has, and its corners' indices into the vertex
  // attribute arrays below.  Each of those arrays is empty or holds one entry per shading vertex
  // (zeros where a vertex lacks the attribute), so one index serves all three.
  struct ShadingRef {
    std::array<std::uint32_t, 3> vertex{};
    bool has_normals = false, has_uvs = false, has_radiance = false, has_tangents = false;
  };
  // Which vertex attributes a tessellated mesh has (one per position), and its triangles added
  // with those attributes at its vertices numbered from `first`.
  static ShadingRef mesh_attributes(const TriangleMesh& tm);
  void add_mesh_triangles(const TriangleMesh& tm, PrimTag tag, ShadingRef has, std::uint32_t first);
  // Appends `count` shading vertices (the attributes given, null for none) and returns the first.
  std::uint32_t add_shading_vertices(std::size_t count, const Vec3f* normals, const Vec2f* uvs, const Vec3f* radiance,
                                     const Vec3f* tangents);

  // The per-primitive arrays, in whole huge pages once they are large (util/huge_pages.h): they
  // are filled once, and their first touch is most of their cost.
  template <typename T>
  using PrimArray = std::vector<T, HugePageAllocator<T>>;
  PrimArray<PrimKind> kinds_;
  PrimArray<std::uint32_t> index_;  // into the array of its kind
  PrimArray<PrimTag> tags_;
  PrimArray<Aabb> bounds_;
  PrimArray<Triangle> triangles_;
  PrimArray<ShadingRef> shading_;  // one per triangle, in the order added
  std::size_t shading_vertices_ = 0;
  std::vector<Vec3f> vertex_normals_;
  std::vector<Vec2f> vertex_uvs_;
  std::vector<Vec3f> vertex_radiance_;
  std::vector<Vec3f> vertex_tangents_;  // the meshes' u directions (mesh_tangents.h), when given
  std::vector<Analytic> analytic_;
  std::vector<Quad> quads_;
};

// The scene's objects as primitives, tagged with their index in scene.objects: spheres, quads and
// boxes stay analytic (exact surfaces and normals, under any affine transform), meshes, the
// teapot and Bézier patches become their tessellation (the rasterizer's).  Errors name the object.
SceneGeometry scene_geometry(const Scene& scene);

// A nearest hit: enough to find the surface point afterwards.
struct Hit {
  float t = kInfinity;
  std::uint32_t slot = 0;  // BVH slot of the primitive
  float u = 0, v = 0;      // triangle: barycentric weights of v1 and v2; quad: its parameters
  bool front = true;       // the ray met the side the geometric normal points to
  int box_axis = 0;        // box: the face hit
  float box_sign = 1;
};

// The surface at a hit, in world space.  The geometric normal is the primitive's (triangle:
// (v1 − v0) × (v2 − v0); quad: edge1 × edge2; sphere, box: outward), unit length, NOT flipped
// toward the ray; `shading_normal` is the interpolated vertex normal where the mesh has them
// (else the geometric one), also unflipped.  Texture coordinates: the mesh's, a quad's (u, v),
// a sphere's (φ/2π, 1 − θ/π) with θ from its +y axis (the rasterizer's tessellation agrees).
// `radiance`: a triangle's baked vertex radiance interpolated by the barycentric weights (the
// ray tracer's Gouraud: linear over the world-space triangle, which is what the rasterizer's
// perspective-correct interpolation gives too).
struct SurfacePoint {
  Vec3f position;
  Vec3f geometric_normal;
  Vec3f shading_normal;
  Vec2f uv;
  Vec3f radiance;
  // The object's u direction (∂p/∂u, geometry/shape_u_directions.h; not yet ⊥ the shading normal)
  // where its tag asks for it: a quad's edge1, a box face's u axis, a sphere's ∂p/∂φ, the
  // interpolated vertex tangents of a tessellated surface; else zero (brdf.h's default).
  Vec3f tangent;
  bool has_uv = false;
  bool has_radiance = false;
  PrimTag tag;
  bool front = true;
};

// The surfaces of up to eight triangle hits side by side (SoA, lane k = hits[k]): for each lane
// that SceneAccel::triangle_surfaces8 fills, the position, geometric and shading normal that
// surface() gives for that hit, bit for bit (the ray tracer's batched shading of primary hits).
struct TriangleSurfaces8 {
  alignas(32) float position[3][8];
  alignas(32) float geometric_normal[3][8];
  alignas(32) float shading_normal[3][8];
};

struct AccelStats {
  double build_ms = 0;
  std::size_t nodes = 0, leaves = 0, primitives = 0;
  int depth = 0;
};

class SceneAccel {
 public:
  SceneAccel() = default;
  explicit SceneAccel(SceneGeometry geometry, const BvhConfig& config = {});
  // The same structure (the same tree, node for node), its BVH built on the pool's threads.
  SceneAccel(SceneGeometry geometry, const BvhConfig& config, ThreadPool& pool);

  // The nearest hit in [ray.tmin, ray.tmax] (shrinks ray.tmax to it).  Back faces that `cull`
  // removes (shading/cull.h: Auto = of closed objects, On = all) are ignored: the back-face culling
  // of primary rays.
  bool intersect(Ray& ray, Hit& hit, CullMode cull = CullMode::Off) const;
  // Whether anything lies on the ray within [tmin, tmax] (shadow rays).
  bool occluded(const Ray& ray) const;
  // intersect and occluded traverse the 4-wide BVH collapsed from the binary one and give the
  // binary traversal's results exactly; these traverse the binary BVH itself (benchmarks and
  // tests compare them).
  bool intersect_binary(Ray& ray, Hit& hit, CullMode cull = CullMode::Off) const;
  // The same through the wide tree in the binary traversal's exact order (intersect's fallback).
  bool intersect_exact_order(Ray& ray, Hit& hit, CullMode cull = CullMode::Off) const;
  bool occluded_binary(const Ray& ray) const;
  // Packets of n ≤ 8 coherent rays (a tile's primary rays, shadow rays towards one light) traced
  // together through the wide BVH (trace/wide_bvh_packet.h): bit k of the result, rays[k].tmax
  // and hits[k] are exactly what intersect / occluded give for rays[k] alone (see there).
  unsigned intersect8(Ray* rays, Hit* hits, int n, CullMode cull = CullMode::Off) const;
  unsigned occluded8(const Ray* rays, int n) const;
  // The same with the scalar twin of the packets' box test (packet_slabs_scalar).
  unsigned intersect8_scalar(Ray* rays, Hit* hits, int n, CullMode cull = CullMode::Off) const;
  unsigned occluded8_scalar(const Ray* rays, int n) const;

  SurfacePoint surface(const Ray& ray, const Hit& hit) const;
  // The hits of `mask` (bit k: hits[k]) whose primitive is a triangle without baked radiance, and
  // their surfaces in `out` (positions only with_position): surface()'s position and normals for
  // each, eight lanes at a time with AVX2 where the build has it.  The other lanes of `out` are
  // left unspecified.
  unsigned triangle_surfaces8(const Hit* hits, unsigned mask, bool with_position, TriangleSurfaces8& out) const;
  // The scalar twin (the same floats, one lane at a time).
  unsigned triangle_surfaces8_scalar(const Hit* hits, unsigned mask, bool with_position, TriangleSurfaces8& out) const;
  // The scene object of a hit's primitive (PrimTag::object).
  std::uint32_t object_of(const Hit& hit) const { return geo_.tags_[hit.slot].object; }

  // Leaves of triangles are tested four triangles at a time (trace/triangle4.h, the same hits);
  // off, one at a time as before (the reference that tests and benchmarks compare against).
  void use_four_wide_leaves(bool on) { four_wide_leaves_ = on; }

  const Bvh& bvh() const { return bvh_; }
  const WideBvh& wide_bvh() const { return wide_; }
  const AccelStats& stats() const { return stats_; }
  std::size_t size() const { return geo_.size(); }

 private:
  void build(SceneGeometry geometry, const BvhConfig& config, ThreadPool* pool);
  // The two nearest candidate distances met by a traversal in the wide tree's order (see
  // intersect), and the ray's own tmax.
  struct NearTies {
    float best = kInfinity, second = kInfinity, limit = kInfinity;
  };
  enum LeafMode { kNearest, kAny, kCandidates };
  template <int kMode>
  bool test_leaf(std::uint32_t first, std::uint32_t count, Ray& ray, const TriangleRay& pre, Hit& hit,
                 CullMode cull, NearTies* ties = nullptr) const;
  // The same for a leaf of triangles only, four at a time (its blocks from leaf_block_[first]).
  template <int kMode>
  bool test_leaf4(std::uint32_t first, std::uint32_t count, std::uint32_t block, Ray& ray, const TriangleRay& pre,
                  Hit& hit, CullMode cull, NearTies* ties) const;
  // Whether every primitive is a triangle and none has baked radiance (no lane test needed).
  bool plain_triangles() const;
  template <bool kSimd>
  unsigned surfaces8(const Hit* hits, unsigned mask, bool with_position, TriangleSurfaces8& out) const;
  template <bool kScalarBoxes>
  unsigned intersect_packet(Ray* rays, Hit* hits, int n, CullMode cull) const;
  template <bool kScalarBoxes>
  unsigned occluded_packet(const Ray* rays, int n) const;
  // The candidate primitive `h` of slot s found by a leaf test: what the scalar loop does with it.
  template <int kMode>
  bool accept(std::uint32_t s, Hit& h, Ray& ray, Hit& hit, NearTies* ties) const;

  SceneGeometry geo_;  // kinds_, index_, tags_ in slot order (see the invariant above)
  // The triangles of each leaf that holds triangles only, in blocks of four (SoA) in slot order;
  // leaf_block_[first slot of such a leaf] is its first block, kNoBlock for every other slot.
  static constexpr std::uint32_t kNoBlock = ~0u;
  LeafBlocks tri4_;  // in the memory the BVH builder worked in (trace/leaf_blocks.h)
  SceneGeometry::PrimArray<std::uint32_t> leaf_block_;
  bool four_wide_leaves_ = true;
  Bvh bvh_;
  WideBvh wide_;
  AccelStats stats_;
};

}  // namespace softgfx::trace
