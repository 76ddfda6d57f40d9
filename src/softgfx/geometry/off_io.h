// OFF, the Object File Format of Geomview (Phillips, Levy & Munzner, 1993): a keyword line
// `[ST][C][N]OFF`, then `V F E` (E is not used), V vertex lines `x y z` (followed by nx ny nz
// with N, r g b [a] with C, u v with ST, in that order) and F face lines `n i1 .. in` (optionally
// followed by a face colour, which is not read).  '#' starts a comment; tokens may spread over
// lines as Geomview allows.  Vertices are shared by index already, so a closed solid reads as a
// closed mesh.  Not read: the binary form (`OFF BINARY`), 4OFF and nOFF (other dimensions).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <softgfx/geometry/mesh.h>

namespace softgfx {

// Errors name "file:line"; counts are checked against the bytes that follow before anything is
// allocated, and face indices against V.  Vertex colours given as integers above 1 are read as
// 0..255 codes.
Mesh parse_off(std::string_view text, const std::string& name, std::vector<std::string>* warnings = nullptr);
Mesh read_off(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace softgfx
