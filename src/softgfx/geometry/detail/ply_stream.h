// A binary PLY file's body walked element by element from 1 MiB chunks, without the file or the
// mesh in memory: what the share reader (mesh_share.h) streams a PLY file with.  The header is
// parse_ply's own (its checks of the counts against the file's size included), and the walk makes
// the checks parse_ply's body reader makes, so a file it walks through is one parse_ply accepts.
// Invariant: the vertices and faces visited are parse_ply's, in its order; an ASCII body, a header
// longer than a chunk or any malformed part is an Error (the caller then reads the file whole).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include <softgfx/math/vec.h>

namespace softgfx::ply_detail {

// What the elements hold.
struct PlyBodyLayout {
  std::uint64_t vertices = 0, faces = 0;
  bool normals = false;       // nx ny nz per vertex
  bool vertex_uvs = false;    // u v per vertex
  bool face_uvs = false;      // a texcoord list per face (two values per corner; takes precedence)
  bool colors = false;        // red green blue per vertex
};

struct PlyVertex {
  Vec3 position, normal;
  Vec2 uv;
  Vec3 color{1, 1, 1};
};

using PlyVertexVisit = std::function<void(std::size_t, const PlyVertex&)>;
// Face f's vertex indices and its texcoord list (two per corner; empty without one).
using PlyFaceVisit = std::function<void(std::size_t, std::span<const std::uint32_t>, std::span<const double>)>;

// The layout of a binary PLY file (an Error where the header is not one parse_ply takes, or the
// body is ASCII).
PlyBodyLayout ply_body_layout(const std::string& path);
// One walk over the body, visiting the vertices (when on_vertex is set) and the faces (when on_face
// is), each in file order.
void walk_ply_body(const std::string& path, const PlyVertexVisit* on_vertex, const PlyFaceVisit* on_face);

}  // namespace softgfx::ply_detail
