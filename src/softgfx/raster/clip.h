// Clipping to the view volume in homogeneous clip space ("decuparea poligoanelor față de frontiera
// volumului de vizualizare"), Sutherland–Hodgman against one plane at a time, as Blinn & Newell
// (1978) do it before the perspective division: the volume is −g_x·w ≤ x ≤ g_x·w,
// −g_y·w ≤ y ≤ g_y·w, 0 ≤ z ≤ w (z = 0 is the near plane, z = w the far plane).  g = 1 is the view
// volume itself; g > 1 is a guard band, whose outside parts the rasterizer scissors away.
// Invariants: the output is the part of the convex input polygon with every plane distance ≥ 0
// (points on a plane are inside), so after the near plane no vertex has w ≤ 0 under a perspective
// projection: nothing behind the eye reaches the rasterizer.  A new vertex on an edge is always
// computed from the edge's inside end toward its outside end, so the two triangles sharing an edge
// get bit-identical new vertices and the rasterizer's watertightness survives clipping.
#pragma once

#include <cstddef>

#include <softgfx/math/vec.h>

namespace softgfx {

enum ClipPlaneBit : unsigned {
  kClipLeft = 1u << 0,
  kClipRight = 1u << 1,
  kClipBottom = 1u << 2,
  kClipTop = 1u << 3,
  kClipNear = 1u << 4,
  kClipFar = 1u << 5,
  kClipAll = 63u,
};

// A vertex is `stride` floats: clip-space x, y, z, w, then its attributes (interpolated linearly
// in clip space along the clipped edges, which is what perspective-correct interpolation needs).
inline constexpr int kMaxClipVertices = 32;  // input vertices + one per plane
inline constexpr int kMaxClipStride = 4 + 64;

struct ClipVolume {
  float guard_x = 1, guard_y = 1;

  // Signed distance-like value of plane i (0..5, in ClipPlaneBit order) at clip point (x, y, z, w):
  // ≥ 0 inside.
  float distance(int plane, const float* v) const {
    switch (plane) {
      case 0: return v[0] + guard_x * v[3];
      case 1: return guard_x * v[3] - v[0];
      case 2: return v[1] + guard_y * v[3];
      case 3: return guard_y * v[3] - v[1];
      case 4: return v[2];
      default: return v[3] - v[2];
    }
  }
  // Bit i set where the point is outside plane i (Cohen–Sutherland style outcode).
  unsigned outcode(const float* v) const {
    unsigned code = 0;
    for (int i = 0; i < 6; ++i)
      if (distance(i, v) < 0) code |= 1u << i;
    return code;
  }
  unsigned outcode(Vec4f p) const {
    const float v[4] = {p.x, p.y, p.z, p.w};
    return outcode(v);
  }
};

// Clips the convex polygon `in` (n vertices of `stride` floats) against the planes in `planes`
// (ClipPlaneBit mask) and writes the result to `out` (room for kMaxClipVertices vertices).  Returns
// the number of output vertices: 0 when nothing is left, otherwise at least 3.  n ≤ kMaxClipVertices − 6.
int clip_polygon(const float* in, int n, int stride, unsigned planes, const ClipVolume& volume, float* out);

}  // namespace softgfx
