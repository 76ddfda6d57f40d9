// The positions a mesh's faces use: what a picture of its faces shows, and so what framing it
// fits.  A vertex that no face names (an OBJ `v` line no `f` line uses) is left out.
// Invariant: the result holds each used position once, in index order.
#pragma once

#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/math/vec.h>

namespace softgfx {

// The positions named by at least one face corner, in index order; empty when no face names one.
std::vector<Vec3> face_positions(const Mesh& mesh);

}  // namespace softgfx
