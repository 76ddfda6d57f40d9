// A share of a mesh file without the whole mesh in memory (sort-last rendering's share of a mesh:
// the faces that hold triangles [first, end) of its triangulation).  The file is streamed in
// passes that each keep O(one line) of text: one that validates it and counts faces, triangles
// (Σ max(n_f − 2, 0)) and positions; one that marks the positions of the share's faces; one that
// marks the positions of the faces around them (the ring: every face with a corner at a share
// vertex); one that keeps the share's faces, the ring's faces and the positions they use.
// Invariants: the share's faces are the whole mesh's faces [first_face, end_face) in order, with
// the whole mesh's positions, texture coordinates and colours at their corners; where the file
// has no normal at every corner, each corner's normal is corner_normals(whole mesh, options)'s
// at that corner bit for bit (a vertex's area- or angle-weighted sum takes every face around it,
// and the ring holds those faces in file order, so the sums add the same terms in the same order).
// A binary PLY file is streamed the same way, its body walked element by element
// (detail/ply_stream.h).  Input the streaming reader does not take (OBJ materials or statements
// other than v, vt, vn, f, o, g, s; an ASCII PLY body; any malformed line or element) is read whole by
// load_mesh and the share cut from it: the same share, and the same one-line errors.  A share
// keeps no materials, objects or groups (MeshFileSummary::materials tells a mesh that has some).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/geometry/normals.h>
#include <softgfx/math/mat.h>

namespace softgfx {

// What the first pass learns about the whole file.
struct MeshFileSummary {
  std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0, corners = 0;
  std::size_t triangles = 0;   // Σ max(n_f − 2, 0): triangulate()'s count
  // The renderer's count (drawn_triangle_count): of those, the ones whose three corners are three
  // vertices (scene/tessellate.h draws no triangle with two corners at one vertex).
  std::size_t drawn_triangles = 0;
  MeshBounds bounds;           // of every position (bounds(whole mesh))
  // Of every position under the reader's transform (world_bounds of an object of the whole mesh
  // with that transform: the camera's fit and the shadow maps' frusta need the whole mesh's).
  MeshBounds world_bounds;
  bool uvs = false;            // every corner has a texture coordinate
  bool own_normals = false;    // every corner has a normal of the file
  bool colors = false;         // some vertex has a colour
  bool materials = false;      // some face has an MTL material (the share keeps none)
  bool streamed = false;       // read by the streaming reader (else read whole)
};

// A share's part of the whole mesh's closedness (is_closed_surface, closed_surface.h), from the
// faces it owns (each face is owned by one share): whether each of their directed edges, over
// equal positions welded, occurs once in the whole mesh and so does its reverse; how many there
// are; the signed volume of their fans.
struct ShareClosure {
  bool edges_paired = true;
  std::uint64_t edges = 0;
  double volume = 0;
};
// is_closed_surface of the whole mesh from every share's part, in share order: every edge paired,
// some edge, a positive volume.  (The volume is summed share by share, not face by face: its
// sign is the whole mesh's unless the volume is within the sum's rounding of zero, a surface that
// encloses nothing.)
bool closed_from_shares(std::span<const ShareClosure> shares);

// What a share's triangle range [first, end) counts: the file's triangulation, Σ max(n_f − 2, 0)
// (MeshFileSummary::triangles), or the triangles the tessellation draws (drawn_triangles: the
// count sort-last rendering deals its shares in).
enum class TriangleCounting { Triangulation, Drawn };

struct MeshShare {
  // The faces [first_face, end_face) of the file over the positions they use (in file order),
  // with one normal per corner: the file's where it has one at every corner, else the whole
  // mesh's computed ones (corners of one vertex with equal normals share an entry).
  Mesh mesh;
  std::vector<std::uint32_t> file_position;  // per position of `mesh`: its index in the file
  std::size_t first_face = 0, end_face = 0;
  std::size_t first_triangle = 0;  // triangles of the faces before first_face (as the range counts them)
  // The faces it owns, [owned_first_face, owned_end_face) ⊆ [first_face, end_face): the shares'
  // are disjoint and cover the mesh (a polygon cut by a boundary is kept by both, owned by one;
  // a share within one polygon owns none: an empty range).
  std::size_t owned_first_face = 0, owned_end_face = 0;
  ShareClosure closure;
  MeshFileSummary whole;
};

// The triangles of triangulate(m) that the tessellation draws (tessellated_triangle_count of a
// MeshShape of m): those whose corners differ pairwise in position, or in texture coordinate where
// every corner has one, or in normal where every corner has a file normal.
std::size_t drawn_triangle_count(const Mesh& m);

// The summary of a mesh file (OBJ and binary PLY streamed; other formats read whole), its
// world_bounds under `transform` (as are a share's).
MeshFileSummary summarize_mesh_file(const std::string& path, const Mat4& transform = Mat4::identity());

// The faces holding triangles [first, end) of the whole triangulation, or with `counting` Drawn of
// the triangles drawn (clamped to the count; an empty range keeps no face), their normals
// computed with `normals` where the file has none.
MeshShare read_mesh_share(const std::string& path, std::size_t first, std::size_t end,
                          const VertexNormalOptions& normals = {NormalWeighting::Area, 180.0},
                          TriangleCounting counting = TriangleCounting::Triangulation,
                          const Mat4& transform = Mat4::identity());

// The same from OBJ text in memory, streamed line by line as from a file (for the tests and the
// fuzzer): `name` starts every error message, as in parse_obj.
MeshShare parse_obj_share(std::string_view text, const std::string& name, std::size_t first, std::size_t end,
                          const VertexNormalOptions& normals = {NormalWeighting::Area, 180.0},
                          TriangleCounting counting = TriangleCounting::Triangulation,
                          const Mat4& transform = Mat4::identity());

// The share cut from a whole mesh: what the streaming reader gives (the reference of the tests).
MeshShare mesh_share_of(const Mesh& whole, std::size_t first, std::size_t end, const VertexNormalOptions& normals,
                        TriangleCounting counting = TriangleCounting::Triangulation,
                        const Mat4& transform = Mat4::identity());

}  // namespace softgfx
