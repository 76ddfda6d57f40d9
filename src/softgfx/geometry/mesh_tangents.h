// Tangents from texture coordinates: the unit direction of increasing u (∂p/∂u) at each vertex of
// a triangle mesh, the x axis of an anisotropic surface's frame (shading/brdf.h).  Per triangle
// (Lengyel 2001, "Computing Tangent Space Basis Vectors for an Arbitrary Mesh"): with edges
// e1 = p1 − p0, e2 = p2 − p0 and (Δu1, Δv1), (Δu2, Δv2) their texture-coordinate differences,
//   e1 = Δu1·T + Δv1·B,  e2 = Δu2·T + Δv2·B   ⇒   T = (Δv2·e1 − Δv1·e2) / (Δu1·Δv2 − Δu2·Δv1);
// the T of the triangles around a vertex summed, then made orthogonal to the vertex normal by
// Gram–Schmidt, t = normalize(T − n(n·T)).  Invariants: each tangent is unit and ⊥ its normal, or
// zero where the texture coordinates give no u direction (degenerate triangles, T ∥ n).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <softgfx/math/vec.h>

namespace softgfx {

// One tangent per position (normals and uvs: one per position, normals unit).
std::vector<Vec3f> uv_tangents(std::span<const Vec3f> positions, std::span<const Vec3f> normals,
                               std::span<const Vec2f> uvs, std::span<const std::array<std::uint32_t, 3>> triangles);

}  // namespace softgfx
