// The geometry stage of the raster pipeline ("etapele algoritmului de rendering" 2–4 in the notes):
// world → view → clip transform of every vertex, back-face culling (cull.h), clipping to the view
// volume in homogeneous clip space (clip.h), the perspective division and the viewport.  Its
// output is the screen-space polygon list every raster visibility method consumes.
// Invariants: the list is the same for any thread count (work is split into fixed chunks of
// triangles whose outputs are kept in triangle order); every vertex of the list lies inside the
// near and far planes and the guard band, so w > 0 and raster coordinates stay within
// ±kMaxRasterCoordinate; a polygon keeps the corner order (winding) of its source triangle.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <softgfx/math/camera.h>
#include <softgfx/math/mat.h>
#include <softgfx/math/vec.h>
#include <softgfx/raster/clip.h>
#include <softgfx/raster/rasterizer.h>
#include <softgfx/raster/zbuffer.h>
#include <softgfx/shading/cull.h>
#include <softgfx/shading/viewer.h>

namespace softgfx {

class ThreadPool;

// The camera as the geometry stage needs it.
struct ViewTransform {
  Mat4 world_to_view = Mat4::identity();  // the contract's viewing frame: R_z(θ)·B·T(−C)
  // view → clip: x_ndc, y_ndc ∈ [−1, 1] across the window (y up), z_ndc ∈ [0, 1] from near to far,
  // w = z_v (perspective) or 1 (parallel): Camera::projection().
  Mat4 view_to_clip = Mat4::identity();
  bool perspective = true;
  double near = 0.1, far = 100;
  Vec3 eye{0, 0, 0};        // world space (perspective: the centre of projection)
  Vec3 direction{0, 0, 1};  // world space, parallel projection: the projectors' direction
  int width = 1, height = 1;

  DepthKey depth_key() const { return {perspective, near, far}; }
  // The viewer the shading stage evaluates the view vector for (shading/viewer.h).
  operator Viewer() const { return {perspective, eye, direction}; }
};

// The geometry stage's view of a camera rendering a width × height image.
ViewTransform view_transform(const Camera& camera, int width, int height);

// One object as the geometry stage reads it: a world-space triangle mesh.
struct GeometryMesh {
  std::span<const Vec3f> positions;
  std::span<const std::array<std::uint32_t, 3>> triangles;  // counterclockwise seen from outside
  bool cull_back_faces = true;  // culls_back_faces(mode, closed)
};

// A vertex after projection.  x, y, depth are meaningful for the vertices of the polygon list
// (all inside the clip volume); a shared vertex outside it keeps only its clip coordinates.
struct ScreenVertex {
  Vec4f clip;          // homogeneous clip coordinates
  float x = 0, y = 0;  // raster coordinates: pixels, x right, y down, pixel centres at i + ½
  float depth = 0;     // the depth key ζ (zbuffer.h); under perspective also 1/w
  std::uint32_t outcode = 0;  // planes of the guard-band volume the vertex is outside
};

struct ScreenPolygon {
  enum Flags : std::uint16_t {
    kBackFacing = 1,  // seen from behind (an open surface kept visible): shade the other side
    kClipped = 2,     // produced by clipping (new vertices)
  };
  std::uint32_t first = 0;     // first corner in the part's `corners`
  std::uint16_t count = 0;     // ≥ 3
  std::uint16_t flags = 0;
  std::uint32_t mesh = 0;      // the input mesh
  std::uint32_t triangle = 0;  // the source triangle in that mesh
};

struct GeometryStats {
  std::size_t triangles = 0;  // input triangles
  std::size_t culled = 0;     // back faces removed
  std::size_t outside = 0;    // wholly outside the view volume (trivially rejected)
  std::size_t clipped = 0;    // crossing a plane (near, far or the guard band) and clipped
  std::size_t polygons = 0;   // in the list
};

// The screen-space polygon list.  A corner index i names a shared vertex (one per input mesh
// vertex, mesh m's vertex v at vertex_base[m] + v) when i < shared_count(), otherwise vertex
// i − shared_count() of the part's own `vertices` (made by clipping).  Every vertex carries
// `attribute_count` floats of attributes (normals, colours, uv, …: whatever the caller's vertex
// program wrote), interpolated linearly in clip space where clipping made new vertices.
// Parts are consecutive runs of input triangles; polygons appear in input order.
struct ScreenPolygonList {
  struct Part {
    std::vector<ScreenPolygon> polygons;
    std::vector<std::uint32_t> corners;
    std::vector<ScreenVertex> vertices;
    std::vector<float> attributes;
    GeometryStats stats;
  };
  int attribute_count = 0;
  std::vector<std::uint32_t> vertex_base;  // per mesh
  std::vector<ScreenVertex> vertices;      // shared
  std::vector<float> attributes;           // shared, attribute_count per vertex
  std::vector<Part> parts;

  std::size_t shared_count() const { return vertices.size(); }
  const ScreenVertex& vertex(const Part& part, std::uint32_t i) const {
    return i < vertices.size() ? vertices[i] : part.vertices[i - vertices.size()];
  }
  const float* attributes_of(const Part& part, std::uint32_t i) const {
    const std::size_t k = static_cast<std::size_t>(attribute_count);
    return i < vertices.size() ? attributes.data() + i * k : part.attributes.data() + (i - vertices.size()) * k;
  }
  GeometryStats stats() const;
};

// Writes the attributes of vertices [first, first + count) of mesh `mesh` to out (attribute_count
// floats each).  Called from several threads at once, for disjoint ranges.
using VertexProgram = std::function<void(std::size_t mesh, std::size_t first, std::size_t count, float* out)>;

struct GeometryOptions {
  int attribute_count = 0;  // ≤ kMaxClipStride − 4
  // Side planes of the clip volume at ±guard·w: triangles crossing them are clipped only when
  // they leave the guard band; the rasterizer scissors the rest.  Computed from the viewport so that
  // raster coordinates stay well inside ±kMaxRasterCoordinate.  1 clips exactly to the view volume.
  bool guard_band = true;
};

// Runs the geometry stage over `meshes` into `list` (its storage is reused from frame to frame).
void run_geometry_stage(std::span<const GeometryMesh> meshes, const ViewTransform& view, const GeometryOptions& options,
                        const VertexProgram& vertex_program, ThreadPool& pool, ScreenPolygonList& list);

// Fans polygon `poly` of `part` into triangles (corner 0, k, k + 1), sets each up for the
// rasterizer within `viewport` and calls fn(triangle, corners) for those that may cover a pixel
// (corners: the three corner indices, for list.vertex() and list.attributes_of()).
template <typename Fn>
void for_each_fan_triangle(const ScreenPolygonList& list, const ScreenPolygonList::Part& part, const ScreenPolygon& poly,
                           const ScreenRect& viewport, Fn&& fn) {
  const std::uint32_t* c = part.corners.data() + poly.first;
  const ScreenVertex& v0 = list.vertex(part, c[0]);
  for (int k = 1; k + 1 < poly.count; ++k) {
    const ScreenVertex& v1 = list.vertex(part, c[k]);
    const ScreenVertex& v2 = list.vertex(part, c[k + 1]);
    const Vec2f xy[3] = {{v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}};
    const float z[3] = {v0.depth, v1.depth, v2.depth};
    RasterTriangle t;
    if (!setup_triangle(xy, z, viewport, t)) continue;
    const std::uint32_t corners[3] = {c[0], c[k], c[k + 1]};
    fn(static_cast<const RasterTriangle&>(t), corners);
  }
}

// The guard band factor used for a viewport (side planes at ±g·w).
ClipVolume guard_band_volume(int width, int height, bool guard_band);

// The plane a·x + b·y + c·z + d = 0 of a polygon's source triangle in view space, (a, b, c) its
// outward unit normal (zero for a degenerate triangle): what painter's and BSP compare.
Vec4 view_space_plane(const GeometryMesh& mesh, std::uint32_t triangle, const ViewTransform& view);

}  // namespace softgfx
