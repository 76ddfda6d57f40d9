// The surface-area-heuristic cost of a built BVH (MacDonald & Booth 1990), the measure of tree
// quality the builder minimises greedily: the expected cost of a ray through the root's box,
//   C = Σ_inner C_t·A(n)/A(root) + Σ_leaf C_i·N(n)·A(n)/A(root),
// with A the surface area and N the number of primitives of a leaf.
#pragma once

#include <softgfx/trace/bvh.h>

namespace softgfx::trace {

// 0 for an empty BVH; C_t, C_i from config (traversal_cost, intersection_cost).  A root of zero
// area (all primitives in one point) gives the plain sum of the costs (every ray meets every box).
double sah_cost(const Bvh& bvh, const BvhConfig& config = {});

}  // namespace softgfx::trace
