// The construction tables of the curve algorithms as traces (util/trace_table.h): de Casteljau's
// triangle of repeated linear interpolations and de Boor's levels of affine combinations, one row
// per point P_i^r, for front ends to print or draw.  Invariant: the last row is the curve's point.
#pragma once

#include <cstddef>
#include <vector>

#include <softgfx/geometry/bspline.h>
#include <softgfx/math/vec.h>
#include <softgfx/util/trace_table.h>

namespace softgfx {

// Rows: r (level 0..n), i (0..n − r), x, y and, for a 3D curve (`three_d`), z of
// P_i^r = (1 − t) P_i^{r−1} + t P_{i+1}^{r−1}; result t.  `levels` as
// BezierCurve::de_casteljau_levels gives them.
TraceTable de_casteljau_table(const std::vector<std::vector<Vec3>>& levels, double t, bool three_d);

// Rows: r (0..K), i, t_i and t_i+K+1-r (the knots of α) and alpha (none at level 0), x, y (z for a
// 3D curve) of d_i^r = (1 − α) d_{i−1}^{r−1} + α d_i^{r−1}; results t (the knot parameter) and
// span (s with t_s ≤ t < t_{s+1}).
TraceTable de_boor_table(const DeBoorTrace& trace, int degree, bool three_d);

}  // namespace softgfx
