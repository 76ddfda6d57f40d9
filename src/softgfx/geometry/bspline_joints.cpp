#include <softgfx/geometry/bspline_joints.h>

namespace softgfx {

BSplineCurve bspline_piece(const BSplineCurve& c, std::size_t span) {
  const std::size_t k = static_cast<std::size_t>(c.degree());
  const auto& p = c.control_points();
  const auto& t = c.knots();
  std::vector<Vec3> pts(p.begin() + static_cast<std::ptrdiff_t>(span - k), p.begin() + static_cast<std::ptrdiff_t>(span + 1));
  std::vector<double> knots(t.begin() + static_cast<std::ptrdiff_t>(span - k), t.begin() + static_cast<std::ptrdiff_t>(span + k + 2));
  return BSplineCurve(std::move(pts), c.degree(), std::move(knots));
}

std::vector<BSplineJoint> bspline_joints(const BSplineCurve& c, double tol) {
  const std::size_t k = static_cast<std::size_t>(c.degree()), n = c.size();
  const auto& t = c.knots();
  std::vector<BSplineJoint> out;
  // Walk the non-empty spans s = K..n−1 of the domain; a joint lies between each one and the next.
  std::size_t left = n;  // the last non-empty span seen
  for (std::size_t s = k; s < n; ++s) {
    if (!(t[s] < t[s + 1])) continue;
    if (left != n) {
      const double u = t[s];
      int m = 0;
      for (double v : t) m += v == u ? 1 : 0;
      const CurveEnd a = curve_end(bspline_piece(c, left)), b = curve_start(bspline_piece(c, s));
      out.push_back({u, m, a.point, joint_continuity(a, b, tol)});
    }
    left = s;
  }
  return out;
}

}  // namespace softgfx
