// The raster renderer's prepared scene data: the world-space meshes in floats and the layout of
// the per-vertex attributes the geometry stage interpolates for the shading mode.
// Invariants: a layout never exceeds the clipper's stride (kMaxClipStride − 4 floats); the
// side-dependent attributes come first, so a back side's copy is one fixed offset away.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <softgfx/math/vec.h>
#include <softgfx/render/raster_renderer.h>

namespace softgfx {

class ShadingContext;
class ThreadPool;
struct Scene;
struct TessellationLevels;
struct TriangleMesh;

namespace raster_detail {

// Where each kind of vertex attribute sits in a vertex's attribute array (−1: absent).  The
// attributes that depend on the side of the surface (colour, terms, normal) come first; when some
// surface is seen from both sides they are followed by a second copy for the back side (normal
// reversed), at `back` floats further on, and a back-facing polygon reads that copy.
struct Layout {
  int count = 0;
  int color = -1;     // 3: Gouraud colour
  int terms = -1;     // 6 per light group: (D, S), Gouraud with textures or shadows
  int normal = -1;    // 3: Phong / hybrid
  int back = 0;       // offset of the back side's copy (0: one side only)
  int position = -1;  // 3: world position (Phong, shadows)
  int uv = -1;        // 2: texture coordinates
  int tangent = -1;   // 3: a mesh's u direction (Phong: the anisotropy's axis, MeshData::tangents)
  int add(int n) {
    const int at = count;
    count += n;
    return at;
  }
};

// What decides the layout: the shading mode and what the scene has.
struct LayoutNeeds {
  ShadingMode mode = ShadingMode::Phong;
  bool any_texture = false;  // some material is textured
  bool two_sided = false;    // some mesh is seen from both sides (not back-face culled)
  bool uv_tangents = false;  // some mesh has MeshData::tangents
};

// The vertex attributes `needs.mode` interpolates for `groups` light groups (1 + the shadowed lights).
Layout attribute_layout(const LayoutNeeds& needs, int groups);
// Whether `groups` light groups fit the clipper's stride (for flat shading, its per-face terms
// become constant planes: 6 per group, plus position and uv).
bool layout_fits(const LayoutNeeds& needs, int groups);

// A world-space mesh in floats, as the frame loop reads it.
struct MeshData {
  std::vector<Vec3f> positions, normals;
  std::vector<Vec2f> uvs;
  std::vector<Vec3f> colors;  // baked radiance (MeshShape::baked_radiance): Gouraud draws it unshaded
  // The u directions (TriangleMesh::tangents) where the material is anisotropic and names no
  // "tangent" of its own, else empty.
  std::vector<Vec3f> tangents;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Vec3f> face_normals;  // unit outward (zero for degenerate triangles)
  std::vector<std::uint8_t> curved; // hybrid: Phong for this triangle
  std::uint32_t material = 0;
  bool closed = false;
};

// The scene tessellated (at the options' levels) into float meshes with face normals and, for
// hybrid shading, the curved flags (options.hybrid_crease_deg).
std::vector<MeshData> prepare_meshes(const Scene& scene, const RasterOptions& options, ThreadPool& pool);
// One tessellated mesh as MeshData (face normals in double, curved flags for cos_crease, all zero
// without one), with its uv tangents when `uv_tangents` (wants_uv_tangents: an anisotropic
// material without a "tangent" of its own takes the mesh's u direction).
MeshData mesh_data(TriangleMesh&& tess, std::optional<float> cos_crease, bool uv_tangents);
bool wants_uv_tangents(const Scene& scene, std::uint32_t material);
// The options' tessellation levels and the cosine of their hybrid crease angle (none unless the
// shading is hybrid, the only one that reads the curved flags).
TessellationLevels tessellation_levels(const RasterOptions& options);
std::optional<float> crease_cosine(const RasterOptions& options);

// The attributes of vertices first .. first + count − 1 of `md` into out (layout.count floats
// each): the side-dependent ones for the front and, when `both_sides`, for the back (normal −n).
void vertex_attributes(const MeshData& md, const Layout& layout, bool both_sides, const ShadingContext& shading,
                       std::size_t first, std::size_t count, float* out);

}  // namespace raster_detail
}  // namespace softgfx
