// The two steps of uv_tangents (mesh_tangents.h, Lengyel 2001), shared by the whole mesh's tangents
// and a window's (scene/tessellate.cpp): one triangle's T = (Δv2·e1 − Δv1·e2) / (Δu1·Δv2 − Δu2·Δv1),
// and a vertex's summed T made orthogonal to its unit normal and unit, t = normalize(T − n(n·T)).
// Invariant: one code for both, so a window's vertex gets the whole mesh's bits when it sums the
// same triangles' T in the same order.
#pragma once

#include <softgfx/math/vec.h>

namespace softgfx {

// The triangle p0 p1 p2's T from its texture coordinates; false where they give no u direction
// (collinear uvs, or a T that is not finite).  (Compiled once, in mesh_tangents.cpp, not inline:
// the compiler's contraction of a·b − c·d into fused multiply-adds may differ between the places a
// function is inlined, and the bits must not.)
bool triangle_u_tangent(Vec3f p0, Vec3f p1, Vec3f p2, Vec2f uv0, Vec2f uv1, Vec2f uv2, Vec3& out);

// A vertex's tangent from the sum of its triangles' T and its unit normal (zero where none is left).
Vec3f orthonormal_u_tangent(Vec3 sum, Vec3f normal);

}  // namespace softgfx
