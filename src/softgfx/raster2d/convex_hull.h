// The convex hull of a set of points: Andrew's monotone chain with the exact orientation predicate
// (orient2d.h), so collinear points are dropped exactly and the result is strictly convex.
#pragma once

#include <vector>

#include <softgfx/math/vec.h>

namespace softgfx {

// The hull's vertices counterclockwise, no three collinear; empty when fewer than three of the
// points are not collinear.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

}  // namespace softgfx
