// The indexed face set of the notes ("lista de vârfuri partajată"): one shared vertex list and
// polygonal faces that name their vertices by index, stored flat for speed — face f owns the
// corners [face_offsets[f], face_offsets[f+1]) of the per-corner index arrays.
// Invariants: face_offsets starts at 0, is non-decreasing and ends at corner_count(); the
// per-corner texcoord/normal index arrays are either empty or one entry per corner (kNoIndex
// where a corner has none, as OBJ allows); every index that is not kNoIndex is in range
// (validate() checks this; the loaders guarantee it).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <softgfx/math/mat.h>
#include <softgfx/math/vec.h>

namespace softgfx {

// "No attribute here": a corner without a texture coordinate or normal, a face without material.
inline constexpr std::uint32_t kNoIndex = 0xffffffffu;

// A material as an MTL file describes it (the subset the renderer uses).  Colours are linear
// reflectances; `d` is the opacity ("dissolve"), 1 = opaque.
struct MeshMaterial {
  std::string name;
  Vec3 ka{0.0, 0.0, 0.0};  // ambient reflectance
  Vec3 kd{0.8, 0.8, 0.8};  // diffuse reflectance
  Vec3 ks{0.0, 0.0, 0.0};  // specular reflectance
  double ns = 0.0;         // specular exponent (shininess)
  double d = 1.0;          // opacity
  // Diffuse texture path (empty: none): as the MTL file writes it, prefixed by the library's
  // folder when read through an OBJ's mtllib, so that it is relative to the OBJ file.
  std::string map_kd;
};

// A named run of faces (an OBJ `o` object or `g` group): faces [first_face, next run's first_face).
struct FaceRange {
  std::string name;
  std::uint32_t first_face = 0;
};

// An axis-aligned box; `empty()` until a point is added.
struct MeshBounds {
  Vec3 lo{1e300, 1e300, 1e300};
  Vec3 hi{-1e300, -1e300, -1e300};
  bool empty() const { return lo.x > hi.x; }
  void add(Vec3 p) { lo = min(lo, p); hi = max(hi, p); }
  Vec3 center() const { return (lo + hi) * 0.5; }
  Vec3 extent() const { return hi - lo; }
};

struct Mesh {
  // Shared attribute lists (object space).
  std::vector<Vec3> positions;
  std::vector<Vec2> texcoords;
  std::vector<Vec3> normals;
  std::vector<Vec3> colors;  // per position (PLY red/green/blue in [0,1]); empty = none

  // Faces, flat: corners of face f are face_offsets[f] .. face_offsets[f+1]-1.
  std::vector<std::uint32_t> face_offsets{0};
  std::vector<std::uint32_t> position_indices;  // per corner
  std::vector<std::uint32_t> texcoord_indices;  // per corner, or empty
  std::vector<std::uint32_t> normal_indices;    // per corner, or empty

  // Per face material index into `materials` (kNoIndex = none); empty = no face has one.
  std::vector<std::uint32_t> face_materials;
  std::vector<MeshMaterial> materials;
  std::vector<FaceRange> objects;  // OBJ `o`, in face order
  std::vector<FaceRange> groups;   // OBJ `g`, in face order

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::size_t corner_count() const { return position_indices.size(); }
  std::uint32_t face_begin(std::size_t f) const { return face_offsets[f]; }
  std::uint32_t face_size(std::size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
  // The position indices of face f, in order (counterclockwise seen from the front).
  std::span<const std::uint32_t> face(std::size_t f) const {
    return {position_indices.data() + face_offsets[f], face_size(f)};
  }
  Vec3 corner_position(std::size_t corner) const { return positions[position_indices[corner]]; }
  bool has_texcoords() const { return !texcoord_indices.empty(); }
  bool has_normals() const { return !normal_indices.empty(); }
  std::uint32_t face_material(std::size_t f) const {
    return face_materials.empty() ? kNoIndex : face_materials[f];
  }

  // Building: add_vertex returns the new index; add_face appends a polygon by position indices
  // (texcoord/normal indices of the new corners are kNoIndex if those arrays are in use).
  std::uint32_t add_vertex(Vec3 p) {
    positions.push_back(p);
    return static_cast<std::uint32_t>(positions.size() - 1);
  }
  void add_face(std::span<const std::uint32_t> vertices);
  void add_face(std::initializer_list<std::uint32_t> vertices) {
    add_face(std::span<const std::uint32_t>(vertices.begin(), vertices.size()));
  }
  // Appends a polygon with per-corner texcoord and normal indices (either span may be empty;
  // otherwise it has one entry per vertex).
  void add_face(std::span<const std::uint32_t> vertices, std::span<const std::uint32_t> texcoords_idx,
                std::span<const std::uint32_t> normals_idx);
  void reserve(std::size_t vertices, std::size_t faces, std::size_t corners);

  // Throws Error naming the first face/corner whose index is out of range or whose arrays
  // disagree in size.
  void validate() const;
};

MeshBounds bounds(const Mesh& mesh);
std::size_t triangle_count(const Mesh& mesh);  // after triangulation: Σ (n_f − 2) over faces n_f ≥ 3

// Transforms positions as points (affine fast path when the last row is 0 0 0 1, else with the
// homogeneous division) and normals by the inverse transpose of the linear part, renormalised.
// A matrix with a negative determinant mirrors the mesh, so face windings are reversed to keep
// the fronts facing out.  A singular matrix is an Error when the mesh has normals.
void transform(Mesh& mesh, const Mat4& m);
Mesh transformed(Mesh mesh, const Mat4& m);

// Triangulation into corner triples.  A triangle names three CORNERS (indices into
// position_indices / texcoord_indices / normal_indices), so per-corner attributes survive.
//   Convex polygons (and all triangles and quads that are convex): a fan from the first corner.
//   Non-convex polygons: ear clipping in the polygon's Newell plane (the polygon is projected
//   onto the coordinate plane where its Newell normal is largest, winding taken from that
//   normal), which never produces a triangle outside a simple polygon.  A polygon ear clipping
//   cannot finish (self-intersecting) falls back to the fan for the remaining corners.
// Faces with fewer than 3 corners give no triangles.
struct Triangulation {
  std::vector<std::array<std::uint32_t, 3>> corners;  // per triangle: three corner indices
  std::vector<std::uint32_t> faces;                   // per triangle: the face it came from
};
Triangulation triangulate(const Mesh& mesh);
// The same, as a new mesh of triangles (attributes and materials kept).
Mesh triangulated(const Mesh& mesh);

// The unique undirected edges {a, b} (a < b) of all faces, sorted: what a wireframe draws.
std::vector<std::array<std::uint32_t, 2>> unique_edges(const Mesh& mesh);

}  // namespace softgfx
