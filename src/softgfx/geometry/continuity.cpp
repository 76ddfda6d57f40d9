#include <softgfx/geometry/continuity.h>

#include <algorithm>
#include <cmath>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_atan2.h>

namespace softgfx {
namespace {

bool near(Vec3 a, Vec3 b, double tol) {
  return length(a - b) <= tol * std::max({1.0, length(a), length(b)});
}

}  // namespace

const char* JointContinuity::highest() const {
  if (c2) return "C2";
  if (c1) return "C1";
  if (g1) return "G1";
  if (c0) return "C0";
  return "none";
}

JointContinuity joint_continuity(const CurveEnd& a, const CurveEnd& b, double tol) {
  JointContinuity j;
  j.gap = length(a.point - b.point);
  j.c0 = near(a.point, b.point, tol);
  j.c1 = j.c0 && near(a.d1, b.d1, tol);
  const double la = length(a.d1), lb = length(b.d1);
  if (la > 0 && lb > 0) {
    const Vec3 ua = a.d1 / la, ub = b.d1 / lb;
    // atan2 of |u × v| and u·v keeps small angles accurate.
    j.tangent_angle = degrees(portable_atan2(length(cross(ua, ub)), dot(ua, ub)));
    j.g1 = j.c0 && (j.c1 || length(ua - ub) <= tol);
  } else {
    j.g1 = j.c1;  // a zero tangent has no direction: only equal derivatives join smoothly
  }
  j.c2 = j.c1 && near(a.d2, b.d2, tol);
  return j;
}

CurveEnd curve_start(const BezierCurve& c) { return {c.evaluate(0), c.derivative_at(0, 1), c.derivative_at(0, 2)}; }
CurveEnd curve_end(const BezierCurve& c) { return {c.evaluate(1), c.derivative_at(1, 1), c.derivative_at(1, 2)}; }
CurveEnd curve_start(const HermiteCurve& c) { return {c.evaluate(0), c.derivative(0), c.second_derivative(0)}; }
CurveEnd curve_end(const HermiteCurve& c) { return {c.evaluate(1), c.derivative(1), c.second_derivative(1)}; }

namespace {
CurveEnd bspline_at(const BSplineCurve& c, double t) {
  const BSplineCurve d1 = c.derivative();
  return {c.evaluate(t), d1.evaluate(t), d1.derivative().evaluate(t)};
}
}  // namespace

CurveEnd curve_start(const BSplineCurve& c) { return bspline_at(c, c.domain().first); }
CurveEnd curve_end(const BSplineCurve& c) { return bspline_at(c, c.domain().second); }

}  // namespace softgfx
