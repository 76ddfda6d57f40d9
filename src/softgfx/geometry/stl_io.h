// STL, the stereolithography format of 3D Systems (1987), ASCII and binary.  A binary file is an
// 80-byte header, a little-endian uint32 triangle count n and n records of 50 bytes (normal,
// three vertices as float32, a 16-bit attribute), so its size is exactly 84 + 50·n; that size,
// not the word "solid" (which many binary exporters put in the header), tells the two apart.
// STL stores every triangle with its own copies of the corners: the reader welds corners with
// identical coordinates into one vertex, so the triangles of a closed solid form a closed mesh.
// The stored facet normals are not read (many exporters write zeros); normals come from the
// counterclockwise winding the format requires.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/mesh.h>

namespace softgfx {

// True when `bytes` has the size of a binary STL (84 + 50·n for the count n at bytes 80..83).
bool is_binary_stl(std::string_view bytes);

// Parses either form.  ASCII: `solid NAME`, then per facet `facet normal nx ny nz`, `outer loop`,
// three (or more: a polygon) `vertex x y z`, `endloop`, `endfacet`, and `endsolid`; several
// solids may follow each other.  Errors name "file:line" (ASCII) or "file: triangle N" (binary);
// a file that is neither form is an Error saying what its size would have to be.
Mesh parse_stl(std::string_view bytes, const std::string& name, std::vector<std::string>* warnings = nullptr);
Mesh read_stl(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace softgfx
