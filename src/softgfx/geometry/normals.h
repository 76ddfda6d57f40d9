// Normals of polygons and meshes ("Determinarea normalei" in the notes).
//   - cross_product_normal: P1P2 × P1P3 for three vertices that are not collinear (the notes'
//     rule: if the product is null, choose other vertices).  P1 is an extreme vertex (the
//     lexicographically smallest), which is a convex corner of a planar simple polygon, so the
//     normal's sign follows the winding even for non-convex polygons.
//   - newell_normal: for polygons whose vertices are not exactly coplanar, the plane's A, B, C
//     are the signed areas of the polygon's projections onto yOz, xOz, xOy (Newell's method,
//     Sutherland, Sproull & Schumacker 1974):  A = Σ (y_i − y_j)(z_i + z_j), B = Σ (z_i − z_j)(x_i + x_j),
//     C = Σ (x_i − x_j)(y_i + y_j), j = i + 1 (mod n).  |(A,B,C)| is twice the area of a planar polygon.
//   - plane_equation: Ax + By + Cz + D = 0 with (A,B,C) the unit Newell normal and D placing the
//     plane through the vertex centroid (the least-squares choice of D for that normal).
//   - vertex normals: the weighted mean of the normals of the faces around a vertex, by area
//     or by corner angle, with a crease angle beyond which faces do not share a normal.
// All normals follow the right-hand rule: a polygon counterclockwise seen from the front has
// its normal pointing to the viewer.  A polygon with no area has the zero normal.
#pragma once

#include <span>
#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/math/vec.h>

namespace softgfx {

// Unit normal by the cross product of two edges from a convex vertex; zero if all vertices
// are collinear (or fewer than three).
Vec3 cross_product_normal(std::span<const Vec3> polygon);
// Newell's (A, B, C), not normalised: its length is twice the (projected) area.
Vec3 newell_vector(std::span<const Vec3> polygon);
// Unit Newell normal; zero for a polygon of zero area.
Vec3 newell_normal(std::span<const Vec3> polygon);

// The plane Ax + By + Cz + D = 0 of a face with unit (A, B, C); `normal` zero when the polygon has
// no area.  (The front of the face is the positive side.)
struct PlaneEquation {
  Vec3 normal;  // (A, B, C)
  double d = 0; // D
  // Signed distance of p from the plane (positive on the side the normal points to).
  double distance(Vec3 p) const { return dot(normal, p) + d; }
};
PlaneEquation plane_equation(std::span<const Vec3> polygon);

// The positions of face f (copied into `scratch`, which is returned as a span).
std::span<const Vec3> face_positions(const Mesh& mesh, std::size_t f, std::vector<Vec3>& scratch);
// Per face: the unit Newell normal (zero for degenerate faces).
std::vector<Vec3> face_normals(const Mesh& mesh);

enum class NormalWeighting {
  Area,   // each face counts by its area (the sum of the unnormalised Newell vectors)
  Angle,  // each face counts by the angle of its corner at the vertex (Thürmer & Wüthrich 1998)
};

struct VertexNormalOptions {
  NormalWeighting weighting = NormalWeighting::Angle;
  // Faces around a vertex whose normals differ by more than this (degrees) from a corner's face
  // normal are left out of that corner's normal: a crease.  180 = always smooth.
  double crease_angle_deg = 180.0;
};

// One normal per position, smooth everywhere (the crease angle is not applied): zero for a
// vertex used by no face of nonzero area.
std::vector<Vec3> vertex_normals(const Mesh& mesh, NormalWeighting weighting = NormalWeighting::Angle);

// Replaces mesh.normals and mesh.normal_indices by per-corner normals: corner c of face f gets
// the weighted mean of the normals of the faces around its vertex that lie within the crease
// angle of f's normal.  Corners of a vertex that end up with the same normal share one entry,
// so a smooth mesh gets one normal per vertex and a creased vertex one per smooth sheet.
void compute_vertex_normals(Mesh& mesh, const VertexNormalOptions& options = {});
// The same normals without touching the mesh: what compute_vertex_normals stores, for callers
// that only read them (no copy of the mesh).
// Where no vertex has a crease (every corner of a vertex gets the same normal) the indices are
// given per position, not per corner: a mesh's worth of corner indices less to write.
struct CornerNormals {
  std::vector<Vec3> normals;
  std::vector<std::uint32_t> normal_indices;    // per corner, or empty when position_normal is used
  std::vector<std::uint32_t> position_normal;   // per position (kNoIndex: used by no face), or empty
  // The normal index of `corner` of `mesh` (the mesh these normals were computed for).
  std::uint32_t index(const Mesh& mesh, std::size_t corner) const {
    return normal_indices.empty() ? position_normal[mesh.position_indices[corner]] : normal_indices[corner];
  }
};
CornerNormals corner_normals(const Mesh& mesh, const VertexNormalOptions& options = {});

// corner_normals at some vertices only (sort-last rendering's share of a mesh): each corner at
// `vertices` (positions, ascending, no repeats) gets the normal corner_normals(mesh, options)
// gives it, bit for bit, and corners of one vertex with equal normals one index, as there.  A
// vertex's sum still takes every face around it in the whole mesh, in corner order.  The memory
// is that of those vertices (with a crease angle, of their corners) and 4 bytes per position (a
// vertex's entry, for lookups without a search): not a whole mesh's worth of normals.
struct SomeCornerNormals {
  std::vector<Vec3> normals;
  std::vector<std::uint32_t> slot;           // per position of the mesh: its entry in `vertices`, or kNoIndex
  std::vector<std::uint32_t> vertex_normal;  // per entry of `vertices`: its one normal, or kNoIndex
  // The corners of the other vertices, vertex s's at [corner_start[s], corner_start[s + 1]) in
  // corner order, and the normal of each.
  std::vector<std::uint32_t> corner_start, corners, corner_normal;
  // The normal index of `corner` of `mesh`, a corner at one of the vertices.
  std::uint32_t index_of(const Mesh& mesh, std::uint32_t corner) const;
  // Every vertex has one normal (as in a smooth mesh): the index is a function of the position.
  bool per_vertex() const { return corners.empty(); }
};
SomeCornerNormals corner_normals_of(const Mesh& mesh, std::span<const std::uint32_t> vertices,
                                    const VertexNormalOptions& options = {});

}  // namespace softgfx
