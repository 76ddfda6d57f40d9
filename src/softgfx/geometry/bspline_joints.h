// The joints of a B-spline: the distinct interior knots u (t_K < u < t_n), where the polynomial of
// the span ending at u meets the polynomial of the span starting at u.  Each joint's continuity is
// joint_continuity of the two pieces' ends (derivatives in the knot parameter t); with simple knots
// a degree-K B-spline is C^(K−1) there, a knot of multiplicity m lowers that to C^(K−m).
#pragma once

#include <vector>

#include <softgfx/geometry/bspline.h>
#include <softgfx/geometry/continuity.h>

namespace softgfx {

struct BSplineJoint {
  double t = 0;           // the knot value u
  int multiplicity = 0;   // how many knots equal u
  Vec3 point{};           // the left piece's end C(u⁻)
  JointContinuity continuity;
};

// The polynomial piece of span s (t_s ≤ t < t_{s+1}, non-empty) as a B-spline of its own: the
// K + 1 control points P_{s−K}..P_s and the 2K + 2 knots t_{s−K}..t_{s+K+1}; its domain is [t_s, t_{s+1}].
BSplineCurve bspline_piece(const BSplineCurve& c, std::size_t span);

// The joints in increasing u.
std::vector<BSplineJoint> bspline_joints(const BSplineCurve& c, double tol = 1e-9);

}  // namespace softgfx
