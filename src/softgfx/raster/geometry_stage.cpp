#include <softgfx/raster/geometry_stage.h>

#include <algorithm>

#include <softgfx/util/check.h>
#include <softgfx/util/error.h>
#include <softgfx/util/parallel.h>

namespace softgfx {
namespace {

constexpr std::size_t kVertexBlock = 4096;
// Triangles per part: fixed, so the list does not depend on the number of threads.
constexpr std::size_t kTrianglesPerPart = 4096;

// A 4×4 matrix of floats for the per-vertex transform.
struct Mat4f {
  float m[4][4];
  explicit Mat4f(const Mat4& d) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = static_cast<float>(d.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  }
  Vec4f apply_point(Vec3f p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3], m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3], m[3][0] * p.x + m[3][1] * p.y + m[3][2] * p.z + m[3][3]};
  }
};

// The perspective division and the viewport: NDC x, y ∈ [−1, 1] (y up) onto raster coordinates
// (y down), and the depth key.  One function for shared and clipped vertices, so that a vertex
// copied by the clipper projects to bit-identical raster coordinates.
struct Viewport {
  float half_w, half_h;
  bool perspective;
  void project(ScreenVertex& v) const {
    const float inv_w = 1.0f / v.clip.w;
    v.x = (v.clip.x * inv_w + 1.0f) * half_w;
    v.y = (1.0f - v.clip.y * inv_w) * half_h;
    v.depth = perspective ? inv_w : 1.0f - v.clip.z * inv_w;
  }
};

}  // namespace

ClipVolume guard_band_volume(int width, int height, bool guard_band) {
  if (!guard_band) return {};
  // Raster coordinates stay within [−G, W + G] with W + G = kMaxRasterCoordinate / 2.
  const double limit = kMaxRasterCoordinate / 2;
  const double gx = 1 + 2 * (limit - width) / width, gy = 1 + 2 * (limit - height) / height;
  return {static_cast<float>(gx), static_cast<float>(gy)};
}

GeometryStats ScreenPolygonList::stats() const {
  GeometryStats s;
  for (const Part& p : parts) {
    s.triangles += p.stats.triangles;
    s.culled += p.stats.culled;
    s.outside += p.stats.outside;
    s.clipped += p.stats.clipped;
    s.polygons += p.stats.polygons;
  }
  return s;
}

ViewTransform view_transform(const Camera& camera, int width, int height) {
  ViewTransform v;
  v.world_to_view = camera.view();
  v.view_to_clip = camera.projection();
  v.perspective = camera.kind() == CameraProjection::Perspective;
  v.near = camera.near();
  v.far = camera.far();
  v.eye = camera.pose().eye;
  // The projectors' direction: given in view coordinates, back to world by the inverse view.
  v.direction = normalize(apply_direction(camera.view_inverse(), v.perspective ? Vec3{0, 0, 1} : camera.direction()));
  v.width = width;
  v.height = height;
  return v;
}

void run_geometry_stage(std::span<const GeometryMesh> meshes, const ViewTransform& view, const GeometryOptions& options,
                        const VertexProgram& vertex_program, ThreadPool& pool, ScreenPolygonList& list) {
  const int k = options.attribute_count;
  // The renderer's attribute layout is sized to fit (raster_renderer.cpp's fits()): no input gets here.
  SOFTGFX_DCHECK(k >= 0 && k <= kMaxClipStride - 4, "geometry stage: vertex attribute count past the clipper's stride");
  const std::size_t K = static_cast<std::size_t>(k);
  const std::size_t stride = 4 + K;
  list.attribute_count = k;

  // Shared vertices: one per mesh vertex.
  list.vertex_base.assign(meshes.size() + 1, 0);
  std::size_t total_vertices = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    list.vertex_base[m] = static_cast<std::uint32_t>(total_vertices);
    total_vertices += meshes[m].positions.size();
  }
  list.vertex_base[meshes.size()] = static_cast<std::uint32_t>(total_vertices);
  if (total_vertices >= 0x7fffffffu) fail("geometry stage: too many vertices");
  list.vertices.resize(total_vertices);
  list.attributes.resize(total_vertices * K);

  const Mat4f world_to_clip(view.view_to_clip * view.world_to_view);
  const ClipVolume volume = guard_band_volume(view.width, view.height, options.guard_band);
  const Viewport viewport{0.5f * static_cast<float>(view.width), 0.5f * static_cast<float>(view.height), view.perspective};

  // Model → world happened when the scene was prepared; here world → view → clip, the outcode
  // against the clip volume, and the division for the vertices inside it.
  struct Block {
    std::size_t mesh, first, count;
  };
  std::vector<Block> blocks;
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t f = 0; f < meshes[m].positions.size(); f += kVertexBlock)
      blocks.push_back({m, f, std::min(kVertexBlock, meshes[m].positions.size() - f)});
  pool.parallel_for(blocks.size(), [&](std::size_t b, int) {
    const Block& blk = blocks[b];
    const GeometryMesh& mesh = meshes[blk.mesh];
    const std::size_t base = list.vertex_base[blk.mesh] + blk.first;
    for (std::size_t i = 0; i < blk.count; ++i) {
      ScreenVertex& v = list.vertices[base + i];
      v.clip = world_to_clip.apply_point(mesh.positions[blk.first + i]);
      v.outcode = volume.outcode(v.clip);
      if (v.outcode == 0) viewport.project(v);
    }
    if (K > 0 && vertex_program) vertex_program(blk.mesh, blk.first, blk.count, list.attributes.data() + base * K);
  });

  // Triangles, in parts of fixed size: cull, trivially reject, clip, emit.
  struct PartRange {
    std::size_t mesh, first, count;
  };
  std::vector<PartRange> ranges;
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (std::size_t f = 0; f < meshes[m].triangles.size(); f += kTrianglesPerPart)
      ranges.push_back({m, f, std::min(kTrianglesPerPart, meshes[m].triangles.size() - f)});
  list.parts.resize(ranges.size());
  const std::uint32_t shared = static_cast<std::uint32_t>(total_vertices);

  pool.parallel_for(ranges.size(), [&](std::size_t p, int) {
    const PartRange& range = ranges[p];
    const GeometryMesh& mesh = meshes[range.mesh];
    ScreenPolygonList::Part& part = list.parts[p];
    part.polygons.clear();
    part.corners.clear();
    part.vertices.clear();
    part.attributes.clear();
    part.stats = {};
    part.stats.triangles = range.count;
    const std::uint32_t base = list.vertex_base[range.mesh];
    float in[3 * kMaxClipStride], out[kMaxClipVertices * kMaxClipStride];

    for (std::size_t t = range.first; t < range.first + range.count; ++t) {
      const auto& tri = mesh.triangles[t];
      const std::uint32_t g[3] = {base + tri[0], base + tri[1], base + tri[2]};
      const unsigned o0 = list.vertices[g[0]].outcode, o1 = list.vertices[g[1]].outcode, o2 = list.vertices[g[2]].outcode;
      // Wholly outside one plane of the volume: nothing of it can be seen.
      if (o0 & o1 & o2) {
        ++part.stats.outside;
        continue;
      }
      // Back-face culling before clipping, as the notes order the steps: their test n·OP > 0,
      // evaluated on the clip coordinates already at hand (cull.h).
      const bool back = is_back_face_clip(list.vertices[g[0]].clip, list.vertices[g[1]].clip, list.vertices[g[2]].clip);
      if (back && mesh.cull_back_faces) {
        ++part.stats.culled;
        continue;
      }
      ScreenPolygon poly;
      poly.mesh = static_cast<std::uint32_t>(range.mesh);
      poly.triangle = static_cast<std::uint32_t>(t);
      poly.flags = back ? ScreenPolygon::kBackFacing : 0;
      poly.first = static_cast<std::uint32_t>(part.corners.size());
      if ((o0 | o1 | o2) == 0) {
        poly.count = 3;
        part.corners.insert(part.corners.end(), g, g + 3);
      } else {
        for (int c = 0; c < 3; ++c) {
          float* v = in + static_cast<std::size_t>(c) * stride;
          const ScreenVertex& sv = list.vertices[g[c]];
          v[0] = sv.clip.x, v[1] = sv.clip.y, v[2] = sv.clip.z, v[3] = sv.clip.w;
          std::copy_n(list.attributes.data() + g[c] * K, K, v + 4);
        }
        // Crosses the near or far plane or leaves the guard band: clip in homogeneous space.
        const int n = clip_polygon(in, 3, static_cast<int>(stride), o0 | o1 | o2, volume, out);
        ++part.stats.clipped;
        if (n < 3) continue;
        poly.flags |= ScreenPolygon::kClipped;
        poly.count = static_cast<std::uint16_t>(n);
        for (int c = 0; c < n; ++c) {
          const float* v = out + static_cast<std::size_t>(c) * stride;
          ScreenVertex sv;
          sv.clip = {v[0], v[1], v[2], v[3]};
          sv.outcode = 0;
          viewport.project(sv);
          part.corners.push_back(shared + static_cast<std::uint32_t>(part.vertices.size()));
          part.vertices.push_back(sv);
          part.attributes.insert(part.attributes.end(), v + 4, v + 4 + K);
        }
      }
      part.polygons.push_back(poly);
      ++part.stats.polygons;
    }
  });
}

Vec4 view_space_plane(const GeometryMesh& mesh, std::uint32_t triangle, const ViewTransform& view) {
  const auto& t = mesh.triangles[triangle];
  const Vec3 w0 = to_double(mesh.positions[t[0]]), w1 = to_double(mesh.positions[t[1]]), w2 = to_double(mesh.positions[t[2]]);
  // The viewing frame is left-handed (its matrix B has determinant −1), so a cross product of
  // view-space edges would point inward: transform the world normal instead (B is orthogonal, its
  // inverse transpose is B itself).
  const Vec3 n = normalize(apply_direction(view.world_to_view, outward_normal(w0, w1, w2)));
  return {n.x, n.y, n.z, -dot(n, apply_affine(view.world_to_view, w0))};
}

}  // namespace softgfx
