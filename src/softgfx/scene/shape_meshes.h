// The generated shapes' polygon meshes in object space, as the tessellation draws them: the UV
// sphere (R = max(S/2, 2) bands of S = max(segments, 3) quads, triangles at the poles, the seam
// column repeated with u = 1) and the parallelogram, each corner with its exact normal and (u, v).
#pragma once

#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/math/vec.h>
#include <softgfx/scene/scene.h>

namespace softgfx {

// The sphere of `s`: vertex (i, j) at polar angle θ = π·i/R from +y and azimuth φ = 2π·j/S.
Mesh sphere_mesh(const SphereShape& s, int segments);

// sphere_mesh's u direction at each of its texture coordinates, in their order.
std::vector<Vec3> sphere_u_directions(int segments);

// The parallelogram corner, corner + edge1, corner + edge1 + edge2, corner + edge2, normal
// edge1 × edge2 normalised, (u, v) from (0, 0) at the corner.
Mesh quad_mesh(const QuadShape& q);

}  // namespace softgfx
