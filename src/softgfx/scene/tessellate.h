// Tessellation of scene objects into world-space triangle meshes with vertex normals: what the
// rasterizer draws.  Spheres become UV spheres with their exact normals (p − c)/r, quads two
// triangles, boxes 12 (one normal per face), Bézier patches and the teapot a grid over (u, v) with
// the exact normals ∂P/∂u × ∂P/∂v, meshes keep their file's normals or get area-weighted vertex
// normals (Gouraud's rule: the mean of the adjacent faces' normals).  Where asked (anisotropic
// materials), each vertex also gets the object's u direction ∂p/∂u, the frame's default x axis.
// Invariants: triangles are counterclockwise seen from their front (the side the normals point
// to), also under mirroring transforms; normals are unit (zero only where a surface has none);
// `closed` is true only for watertight, consistently oriented, outward-facing surfaces, which
// back-face culling may then thin out without opening holes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <softgfx/geometry/closed_surface.h>
#include <softgfx/geometry/mesh.h>
#include <softgfx/math/vec.h>
#include <softgfx/scene/scene.h>

namespace softgfx {

// Single precision, the renderers' working precision (computed in double, stored rounded).
struct TriangleMesh {
  std::vector<Vec3f> positions;  // world space
  std::vector<Vec3f> normals;    // world space, unit, one per position
  std::vector<Vec2f> uvs;        // one per position, or empty (no texture coordinates)
  // The object's u directions (unit ∂p/∂u, world space, ⊥ the normal), one per position, when
  // TessellationLevels::tangents asks for them: a mesh's from its texture coordinates
  // (geometry/mesh_tangents.h; zero where they give none), a generated shape's from its
  // parametrisation (geometry/shape_u_directions.h).  Empty otherwise, and for a mesh without uvs.
  std::vector<Vec3f> tangents;
  std::vector<Vec3f> colors;     // baked radiance per position (MeshShape::baked_radiance), or empty
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into positions
  std::uint32_t material = 0;   // index into Scene::materials
  std::uint32_t object = 0;     // index into Scene::objects
  bool closed = false;          // back faces may be culled (the contract's --cull auto)
};

struct TessellationLevels {
  int sphere_segments = 64;  // around the axis; the sphere gets half as many rings
  int patch_steps = 16;      // per side of each Bézier patch (steps² quads)
  // Make TriangleMesh::tangents.  Only an anisotropic surface's frame needs them (needs_tangents),
  // so the others do not pay for them.
  bool tangents = false;
};

// Whether the object's material is anisotropic (Ward, Ashikhmin–Shirley) without a "tangent" of
// its own, so that its frame's x axis is the object's u direction (TriangleMesh::tangents).
bool needs_tangents(const Scene& scene, const SceneObject& object);
// `levels` with tangents for that object where it needs them.
TessellationLevels object_levels(const Scene& scene, const SceneObject& object, TessellationLevels levels);

TriangleMesh tessellate(const SceneObject& object, const TessellationLevels& options = {});
// Every object of the scene, in order (mesh i comes from object i): prepare_scene(scene,
// options).meshes.
std::vector<TriangleMesh> tessellate(const Scene& scene, const TessellationLevels& options = {});

std::size_t triangle_count(const std::vector<TriangleMesh>& meshes);

// A window on an object's triangle list: triangles [begin, end) of tessellate(object), in order.
struct TriangleWindow {
  std::size_t begin = 0, end = SIZE_MAX;
};
// tessellate(object, levels) restricted to the triangles of `window` — sort-last rendering's
// share of an object — made without making the others: only the vertices those triangles use
// (numbered in first-use order), and each kept triangle and vertex bit for bit as in the whole
// tessellation.  `total` (if given) gets the whole list's count.  A mesh's computed vertex normals
// still read every face around a vertex (they are the whole mesh's); with an empty window they
// are not computed at all.
TriangleMesh tessellate_window(const SceneObject& object, const TessellationLevels& levels, const TriangleWindow& window,
                               std::size_t* total);
// The number of triangles tessellate(object, levels) makes, without making them (a generated
// shape's polygons are made; a mesh's normals are not computed, nor its closedness tested).
std::size_t tessellated_triangle_count(const SceneObject& object, const TessellationLevels& levels = {});

// ---- The one scene preparation of every renderer ----------------------------------------------
// The rasterizer and the ray tracer draw an object's world-space triangles (prepare_object); the
// ray tracer keeps the shapes it intersects exactly (spheres, quads, boxes) as they are; radiosity
// and wireframes work on the polygons before triangulation (world_polygons: a quad stays one
// face, to be cut into a patch grid or drawn without its diagonal).  Materials are shading's
// (shading/materials.h), shared the same way.

// Which objects get triangles: all, or all but the analytic ones (is_analytic), which a renderer
// that intersects them exactly keeps as shapes.
enum class AnalyticShapes { Tessellate, Keep };
// Spheres, quads and boxes: the shapes with an exact ray intersection and normal.
bool is_analytic(const SceneObject& object);

// The object's world-space triangles with vertex normals, texture coordinates and baked radiance,
// its material and closedness (tessellate(object, levels)); with AnalyticShapes::Keep an analytic
// object has no triangles, only its material and closedness (spheres and boxes are closed, quads
// open).
TriangleMesh prepare_object(const SceneObject& object, const TessellationLevels& levels = {},
                            AnalyticShapes analytic = AnalyticShapes::Tessellate);

// The scene prepared for drawing: one mesh per object, in order.
struct PreparedScene {
  std::vector<TriangleMesh> meshes;  // mesh i: object i (TriangleMesh::object == i)
  std::size_t triangle_count() const { return softgfx::triangle_count(meshes); }
};
PreparedScene prepare_scene(const Scene& scene, const TessellationLevels& levels = {},
                            AnalyticShapes analytic = AnalyticShapes::Tessellate);

// The object's polygons before triangulation, in object space (quads of a sphere's bands, of a
// patch grid, a box's six faces, a mesh's own faces), with normals where the shape defines them.
Mesh object_mesh(const SceneObject& object, const TessellationLevels& levels = {});
// The object's polygons in world space (object_mesh under its transform): what radiosity cuts
// into patches.
Mesh world_polygons(const SceneObject& object, const TessellationLevels& levels = {});
// Every object's polygons in world space, positions and faces only: what a wireframe draws.
Mesh world_mesh(const Scene& scene, const TessellationLevels& levels = {});


// A mesh whose faces are split by MTL material into one object each (split_by_mesh_materials),
// prepared once for all of them.  Part k holds the faces of material k, and part
// mesh.materials.size() the faces without one.  Every part of a mesh with M materials and F faces
// would otherwise redo the whole mesh's normals, triangulation and closedness test: O(M·F) work,
// hours for 100 000 usemtl materials.  Built in O(F log F); a part then costs O(its faces).
struct MeshParts {
  std::shared_ptr<const Mesh> mesh;    // the mesh, with vertex normals computed if it had none
  Triangulation triangles;             // of `mesh`, grouped by part, each part's in face order
  std::vector<std::uint32_t> triangle_start;  // part k: triangles [triangle_start[k], triangle_start[k+1])
  std::vector<std::uint32_t> faces;           // face indices grouped by part, in order
  std::vector<std::uint32_t> face_start;      // part k: faces [face_start[k], face_start[k+1])
  bool uvs = false;     // every corner has a texture coordinate
  bool closed = false;  // is_closed_surface of the whole mesh

  // The part of MeshShape::face_material `m` (kNoIndex or out of range: the faces without one).
  std::uint32_t part(std::uint32_t m) const;
};
// `crease_angle_deg` as MeshShape's, for the normals of a mesh that has none.
std::shared_ptr<const MeshParts> make_mesh_parts(std::shared_ptr<const Mesh> mesh, double crease_angle_deg);

}  // namespace softgfx
