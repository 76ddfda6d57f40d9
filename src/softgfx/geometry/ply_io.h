// Stanford PLY (Turk, "The PLY Polygon File Format", 1994): ASCII, binary little-endian and
// binary big-endian bodies; element `vertex` (x y z, optional nx ny nz, u v / s t / texture_u
// texture_v, red green blue) and element `face` with a list property vertex_indices (or
// vertex_index) and optionally a per-corner `texcoord` list; other elements and properties are
// read past and ignored.  Errors name "file:line" in the header and ASCII body and
// "file: element 'face' N, byte offset B" in a binary body.  Counts in the header are checked
// against the bytes that follow before anything is allocated.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/mesh.h>

namespace softgfx {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

// Header lines of no PLY keyword (Blender 2.4x writes "Created by Blender3D ...") are skipped
// with one warning appended to `warnings`; malformed known lines, an element or a property
// declared twice, and face indices outside the 'vertex' element are errors naming file:line.
Mesh parse_ply(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings = nullptr);
Mesh read_ply(const std::string& path, std::vector<std::string>* warnings = nullptr);

// PLY bytes for a mesh: vertex x y z as double, and nx ny nz / u v / red green blue (uchar)
// when the mesh has one normal / texture coordinate per vertex (PLY has no per-corner indices;
// per-corner attributes that differ at a vertex are left out) or per-vertex colours; faces as
// a list (uchar count when every face has at most 255 corners, else int).
std::string format_ply(const Mesh& mesh, PlyFormat format);
void write_ply(const Mesh& mesh, const std::string& path, PlyFormat format);

}  // namespace softgfx
