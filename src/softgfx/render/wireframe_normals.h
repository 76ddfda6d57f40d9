// The face normals of a mesh drawn over its wireframe ("Determinarea normalei"): for each face of
// nonzero area, the segment from its vertex centroid along its unit Newell normal (normals.h).
// Invariant: one segment per face with a nonzero normal, in face order, pointing to the face's
// front (counterclockwise seen from there), exactly `length` long.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <softgfx/geometry/mesh.h>
#include <softgfx/render/wireframe.h>

namespace softgfx {

struct NormalSegment {
  std::size_t face = 0;
  Vec3 from, to;  // the face's vertex centroid, and from + length · n
};

// The segments of the faces whose Newell normal is not zero (degenerate faces have none).
std::vector<NormalSegment> face_normal_segments(const Mesh& mesh, double length);

// Each segment as a world segment of the wireframe (clipped and projected like the edges).
void draw_normal_segments(WireframeRenderer& r, std::span<const NormalSegment> segments, Rgba color);

}  // namespace softgfx
