// Back-face culling ("eliminarea fețelor auto-obturate", the notes' step 3 of the pipeline): the
// faces of a polyhedron are listed counterclockwise seen from outside, so the cross product of two
// of their edges, n = (P1 − P0) × (P2 − P0), is the outward normal; in the observer's frame a face
// is a back face when the dot product of n with the vector OP from the eye O to a point P of the face
// is positive.  Under a parallel projection every projector has the same direction d, and OP is d.
// Works in object space, before clipping; only faces of closed objects may be removed (an open
// surface is visible from both sides).
#pragma once

#include <softgfx/math/vec.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

// Which objects lose their back faces: Auto = closed ones (spheres, boxes, closed meshes), On =
// every object, Off = none (the contract's --cull auto|on|off).
enum class CullMode { Auto, On, Off };
inline constexpr EnumName<CullMode> kCullModeNames[] = {{CullMode::Auto, "auto"}, {CullMode::On, "on"}, {CullMode::Off, "off"}};

constexpr bool culls_back_faces(CullMode mode, bool closed) {
  return mode == CullMode::On || (mode == CullMode::Auto && closed);
}

// The outward normal of the counterclockwise triangle p0 p1 p2 (not normalised).
template <typename T>
constexpr Vec3T<T> outward_normal(Vec3T<T> p0, Vec3T<T> p1, Vec3T<T> p2) {
  return cross(p1 - p0, p2 - p0);
}

// n · (P − O) > 0: the face turns its back to the eye O (perspective projection).
template <typename T>
constexpr bool is_back_face(Vec3T<T> p0, Vec3T<T> p1, Vec3T<T> p2, Vec3T<T> eye) {
  return dot(outward_normal(p0, p1, p2), p0 - eye) > 0;
}

// n · d > 0 for the projection direction d (parallel projection; d points from the eye into the scene).
template <typename T>
constexpr bool is_back_face_parallel(Vec3T<T> p0, Vec3T<T> p1, Vec3T<T> p2, Vec3T<T> direction) {
  return dot(outward_normal(p0, p1, p2), direction) > 0;
}

// The same test on the clip-space vertices, which the geometry stage has at hand: (x, y, w) are
// linear in the view coordinates, (x, y, w)ᵀ = K·p_v with det K > 0 (perspective; the eye is the
// origin of view space), so det[c0; c1; c2] of the rows (x, y, w) = det K · p0·(p1 × p2) in view
// coordinates = −det K · n·(P0 − O) in the right-handed world (the viewing frame is left-handed).
// Under a parallel projection w = 1 and the determinant is twice the signed screen area, whose sign
// is that of −n·d.  So the face is a back face exactly when the determinant is negative; unlike the
// screen-space area this holds for vertices behind the eye too (Olano & Greer 1997).
inline bool is_back_face_clip(Vec4f c0, Vec4f c1, Vec4f c2) {
  const double x0 = c0.x, y0 = c0.y, w0 = c0.w, x1 = c1.x, y1 = c1.y, w1 = c1.w, x2 = c2.x, y2 = c2.y, w2 = c2.w;
  const double det = x0 * (y1 * w2 - w1 * y2) - y0 * (x1 * w2 - w1 * x2) + w0 * (x1 * y2 - y1 * x2);
  return det < 0;
}

}  // namespace softgfx
