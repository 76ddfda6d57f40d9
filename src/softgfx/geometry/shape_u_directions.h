// The u directions of the generated shapes' parametrisations: the unit ∂p/∂u that an anisotropic
// surface takes as the x axis of its frame when its material names no tangent (shading/brdf.h),
// in the shape's own (object) space.  Each is the derivative along the u of the texture
// coordinates the shape's tessellation gives (scene/tessellate.h), so a texture's rows and the
// anisotropy's x axis agree; a box, which has no texture coordinates, gets one u axis per face.
// Invariants: unit length (zero only where a patch has no u direction at all), tangent to the surface.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/math/vec.h>

namespace softgfx {

// The UV sphere p = c + r·(sin θ cos φ, cos θ, −sin θ sin φ), u = φ/2π: ∂p/∂φ = r·sin θ·(−sin φ, 0,
// −cos φ), whose direction (ŷ × n away from the poles) is defined at the poles too, as the limit
// along the meridian φ.  (The portable sin and cos: the same tangents natively and in the playground.)
inline Vec3 sphere_u_direction(double phi) { return {-portable_sin(phi), 0, -portable_cos(phi)}; }

// A box face's u axis: seen from outside, to the right with v up on the four sides (u × v = n:
// +z → +x, +x → −z, −z → −x, −x → +z), and +x on the top and bottom (v = ∓z there).
inline Vec3 box_face_u_direction(int axis, double sign) {
  if (axis == 0) return {0, 0, -sign};
  if (axis == 2) return {sign, 0, 0};
  return {1, 0, 0};
}
// The same for the face of outward normal n (its largest component picks the face).
inline Vec3 box_face_u_direction(Vec3 n) {
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  if (ax >= ay && ax >= az) return box_face_u_direction(0, n.x < 0 ? -1.0 : 1.0);
  if (az >= ay) return box_face_u_direction(2, n.z < 0 ? -1.0 : 1.0);
  return box_face_u_direction(1, n.y < 0 ? -1.0 : 1.0);
}

// The patches' unit ∂P/∂u at every texture coordinate of tessellate(patches, options), in the
// order of its texcoords (patch by patch, (u, v) = (i/su, j/sv)).  Where ∂P/∂u vanishes (a side
// collapsed to a point) the direction a little way into the patch, as the normals do there.
std::vector<Vec3> tessellation_u_directions(std::span<const BezierPatch> patches, const TessellationOptions& options = {});

}  // namespace softgfx
