// Bezier curves of any degree n ("curbe Bezier de grad n"): P(u) = Σ_{i=0..n} P_i B_{i,n}(u),
// 0 ≤ u ≤ 1, with the Bernstein polynomials B_{i,n}(u) = C(n,i) u^i (1 − u)^{n−i}; evaluated by
// de Casteljau's repeated linear interpolation (stable for any degree) or in the Bernstein form.
// Invariants (the notes' properties): P(0) = P_0 and P(1) = P_n; the curve is tangent to the first
// and last legs of the control polygon there (P'(0) = n(P_1 − P_0)); it lies in the convex hull of
// its control points; moving one control point changes the whole curve (global control).
#pragma once

#include <utility>
#include <vector>

#include <softgfx/math/vec.h>

namespace softgfx {

// C(n, k) as a double (exact up to 2^53; finite for n ≤ 1029).
double binomial(int n, int k);
// The notes' Bernstein polynomial B_{i,n}(u) = C(n,i) u^i (1 − u)^{n−i}.
double bernstein(int i, int n, double u);
// All n + 1 values B_{0..n,n}(u) by the recurrence B_{i,n} = (1 − u) B_{i,n−1} + u B_{i−1,n−1}
// (no binomials, so no overflow for high degrees); they sum to 1.
std::vector<double> bernstein_basis(int n, double u);

// Points are Vec3; a 2D curve is a curve in the plane z = 0 (every operation keeps z = 0 exactly).
class BezierCurve {
 public:
  // At least one control point (degree 0 is a single point), all finite.
  explicit BezierCurve(std::vector<Vec3> control_points);

  int degree() const { return static_cast<int>(cp_.size()) - 1; }
  const std::vector<Vec3>& control_points() const { return cp_; }

  // de Casteljau: P_i^r = (1 − u) P_i^{r−1} + u P_{i+1}^{r−1}; P(u) = P_0^n.  O(n²).
  Vec3 evaluate(double u) const;
  // The whole de Casteljau triangle at u: levels[r][i] = P_i^r for r = 0..n, i = 0..n − r (level 0
  // is the control points, levels[n][0] = evaluate(u), computed by the same operations).
  std::vector<std::vector<Vec3>> de_casteljau_levels(double u) const;
  // The Bernstein form Σ P_i B_{i,n}(u), evaluated with bernstein_basis.  O(n²), same value.
  Vec3 evaluate_bernstein(double u) const;
  // The hodograph: degree n − 1 with control points n(P_{i+1} − P_i) (a degree-0 curve's derivative
  // is the zero point).
  BezierCurve derivative() const;
  // The k-th derivative at u (k ≥ 0).
  Vec3 derivative_at(double u, int k = 1) const;
  // Subdivision at u by de Casteljau: the left curve has control points P_0^0, P_0^1, ..., P_0^n,
  // the right P_0^n, P_1^{n−1}, ..., P_n^0; together they trace the same curve.
  std::pair<BezierCurve, BezierCurve> subdivide(double u) const;
  // Degree elevation: the same curve as degree n + 1, Q_i = (i/(n+1)) P_{i−1} + (1 − i/(n+1)) P_i.
  BezierCurve elevated() const;
  // N points at u = i/(N − 1) (N = 1: the point at u = 0).
  std::vector<Vec3> sample(int n) const;

 private:
  std::vector<Vec3> cp_;
};

}  // namespace softgfx
