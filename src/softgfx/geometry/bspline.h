// B-spline curves of any degree K ("curbe spline"): P(t) = Σ_{i=0..n−1} P_i N_{i,K}(t) over a knot
// vector t_0 ≤ … ≤ t_{n+K} (n control points, n + K + 1 knots), valid on [t_K, t_n]; evaluated
// by de Boor's algorithm (C. de Boor, "On calculating with B-splines", 1972), the basis by the
// Cox–de Boor recursion.  Invariants: the basis functions are ≥ 0 and sum to 1 on the domain
// (partition of unity), so the curve lies in the convex hull of its control points; P_i only
// acts on [t_i, t_{i+K+1}) (local control); with clamped knots the curve starts at P_0, ends
// at P_{n−1} and is tangent to the end legs there.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <softgfx/math/vec.h>

namespace softgfx {

// Clamped uniform knots (the contract's default): K + 1 zeros, interior knots (i − K)/(n − K),
// K + 1 ones.  Needs n ≥ K + 1.
std::vector<double> clamped_uniform_knots(int n, int degree);
// Uniform (unclamped, "periodic-style") knots t_i = i / (n + K): the curve does not reach the end
// control points.
std::vector<double> uniform_knots(int n, int degree);
// Throws an Error unless `knots` fits n control points of the given degree: n + K + 1 finite,
// non-decreasing values with t_K < t_n.
void validate_knots(const std::vector<double>& knots, int n, int degree);

// One point of de Boor's construction: d_i^r = (1 − α) d_{i−1}^{r−1} + α d_i^{r−1} with
// α = (t − t_i)/(t_{i+K+1−r} − t_i) (level 0: the control points d_i^0 = P_i, no α).
struct DeBoorPoint {
  int r = 0;
  std::size_t i = 0;
  double alpha = 0;
  double t_lo = 0, t_hi = 0;  // the knots t_i and t_{i+K+1−r} of α (level r ≥ 1)
  Vec3 point{};
};

// de Boor's algorithm step by step at the knot parameter t: the span s (t_s ≤ t < t_{s+1}) and
// the points level by level, r = 0..K, each level in increasing i (s − K + r ≤ i ≤ s); the last
// point is the curve's point.
struct DeBoorTrace {
  double t = 0;
  std::size_t span = 0;
  std::vector<DeBoorPoint> points;
};

// Points are Vec3; a 2D curve lies in z = 0 (kept exactly).
class BSplineCurve {
 public:
  // Degree K ≥ 0, n ≥ K + 1 finite control points; clamped uniform knots.
  BSplineCurve(std::vector<Vec3> control_points, int degree);
  // With a given (validated) knot vector.
  BSplineCurve(std::vector<Vec3> control_points, int degree, std::vector<double> knots);

  int degree() const { return k_; }
  std::size_t size() const { return cp_.size(); }
  const std::vector<Vec3>& control_points() const { return cp_; }
  const std::vector<double>& knots() const { return t_; }
  // The valid parameter range [t_K, t_n].
  std::pair<double, double> domain() const { return {t_[k_], t_[cp_.size()]}; }
  // The contract's normalised parameter: T ∈ [0, 1] ↦ t = t_K + T·(t_n − t_K).
  double parameter(double T) const;

  // The span s with t_s ≤ t < t_{s+1}, K ≤ s ≤ n − 1 (t = t_n: the last non-empty span).  t is
  // clamped to the domain.
  std::size_t span(double t) const;
  // de Boor at the knot-space parameter t (clamped to the domain).
  Vec3 evaluate(double t) const;
  // The same evaluation with every intermediate point recorded (t clamped to the domain); its
  // last point equals evaluate(t).
  DeBoorTrace de_boor_trace(double t) const;
  // At the normalised T ∈ [0, 1].
  Vec3 evaluate_normalized(double T) const { return evaluate(parameter(T)); }
  // N_{i,K}(t) by the Cox–de Boor recursion (independent of de Boor's algorithm); the right end
  // of the domain belongs to the last non-empty span.
  double basis(std::size_t i, double t) const;
  // The derivative curve: degree K − 1 with control points K(P_{i+1} − P_i)/(t_{i+K+1} − t_{i+1})
  // on the knots t_1 … t_{n+K−1} (a degree-0 curve's derivative is zero).
  BSplineCurve derivative() const;
  // N points at T = i/(N − 1) (N = 1: T = 0).
  std::vector<Vec3> sample(int n) const;

 private:
  std::vector<Vec3> cp_;
  int k_;
  std::vector<double> t_;
};

}  // namespace softgfx
