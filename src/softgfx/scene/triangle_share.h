// Sort-last rendering's share of a scene, dealt from the objects' triangle counts alone: share s of
// K holds triangles [⌊sT/K⌋, ⌊(s+1)T/K⌋) of the scene's T, counted object by object in scene
// order, so it can be dealt before any mesh is read (a mesh file's count from the share reader's
// first pass, MeshFileSummary::drawn_triangles; a generated shape's from tessellated_triangle_count).
// Invariant: over s = 0 … K − 1 each object's windows are disjoint, in order, and cover [0, count).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <softgfx/scene/tessellate.h>

namespace softgfx {

struct SceneTriangleShare {
  std::size_t total = 0;                // T
  std::size_t first = 0, end = 0;       // the share, of the scene's triangles
  std::vector<TriangleWindow> windows;  // per object: its triangles in the share (empty: none)
};

// Share `share` of `shares` of the objects' `counts` (an Error unless 0 ≤ share < shares).
SceneTriangleShare scene_triangle_share(std::span<const std::size_t> counts, int share, int shares);

}  // namespace softgfx
