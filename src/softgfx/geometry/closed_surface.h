// Whether a mesh bounds a solid: what back-face culling and the closed-object rules of the
// renderers rely on.  Equal positions are welded first (files split vertices along seams).
#pragma once

#include <softgfx/geometry/mesh.h>

namespace softgfx {

// Watertight (every edge shared by exactly two faces once equal positions are welded), a
// consistently oriented manifold, and enclosing a positive volume (fronts facing out).
bool is_closed_surface(const Mesh& mesh);

}  // namespace softgfx
