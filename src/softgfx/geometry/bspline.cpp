#include <softgfx/geometry/bspline.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <softgfx/util/error.h>

namespace softgfx {
namespace {

void check_sizes(int n, int degree) {
  if (degree < 0) fail("bspline: the degree must not be negative");
  if (n < degree + 1)
    fail("bspline: degree " + std::to_string(degree) + " needs at least " + std::to_string(degree + 1) +
         " control points, got " + std::to_string(n));
}

void check_points(const std::vector<Vec3>& cp) {
  for (std::size_t i = 0; i < cp.size(); ++i)
    if (!std::isfinite(cp[i].x) || !std::isfinite(cp[i].y) || !std::isfinite(cp[i].z))
      fail("bspline: control point " + std::to_string(i + 1) + " is not finite");
}

}  // namespace

std::vector<double> clamped_uniform_knots(int n, int degree) {
  check_sizes(n, degree);
  const int m = n + degree + 1;
  std::vector<double> t(static_cast<std::size_t>(m));
  const int spans = n - degree;  // interior spans of the domain
  for (int i = 0; i < m; ++i)
    t[static_cast<std::size_t>(i)] = i <= degree ? 0.0 : (i >= n ? 1.0 : static_cast<double>(i - degree) / spans);
  return t;
}

std::vector<double> uniform_knots(int n, int degree) {
  check_sizes(n, degree);
  const int m = n + degree + 1;
  std::vector<double> t(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) t[static_cast<std::size_t>(i)] = static_cast<double>(i) / (m - 1);
  return t;
}

void validate_knots(const std::vector<double>& knots, int n, int degree) {
  check_sizes(n, degree);
  const std::size_t want = static_cast<std::size_t>(n) + static_cast<std::size_t>(degree) + 1;
  if (knots.size() != want)
    fail("bspline: " + std::to_string(n) + " control points of degree " + std::to_string(degree) + " need " +
         std::to_string(want) + " knots (n + K + 1), got " + std::to_string(knots.size()));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) fail("bspline: knot " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1])
      fail("bspline: knots must be non-decreasing (knot " + std::to_string(i + 1) + " is smaller than knot " +
           std::to_string(i) + ")");
  }
  if (!(knots[static_cast<std::size_t>(degree)] < knots[static_cast<std::size_t>(n)]))
    fail("bspline: the valid domain [t_K, t_n] is empty (knots " + std::to_string(degree + 1) + " and " +
         std::to_string(n + 1) + " are equal)");
}

BSplineCurve::BSplineCurve(std::vector<Vec3> control_points, int degree)
    : BSplineCurve(control_points, degree, clamped_uniform_knots(static_cast<int>(control_points.size()), degree)) {}

BSplineCurve::BSplineCurve(std::vector<Vec3> control_points, int degree, std::vector<double> knots)
    : cp_(std::move(control_points)), k_(degree), t_(std::move(knots)) {
  validate_knots(t_, static_cast<int>(cp_.size()), k_);
  check_points(cp_);
}

double BSplineCurve::parameter(double T) const {
  const auto [a, b] = domain();
  // T = 1 lands on t_n exactly, not on a rounded neighbour.
  return T >= 1 ? b : a + T * (b - a);
}

std::size_t BSplineCurve::span(double t) const {
  const std::size_t n = cp_.size(), k = static_cast<std::size_t>(k_);
  if (!(t < t_[n])) {
    // The right end belongs to the last span that is not empty.
    std::size_t s = n - 1;
    while (s > k && !(t_[s] < t_[s + 1])) --s;
    return s;
  }
  if (t <= t_[k]) {
    std::size_t s = k;
    while (s + 1 < n && !(t_[s] < t_[s + 1])) ++s;
    return s;
  }
  // The last s in [K, n − 1] with t_s ≤ t (then t < t_{s+1} since t < t_n).
  const auto it = std::upper_bound(t_.begin() + static_cast<std::ptrdiff_t>(k), t_.begin() + static_cast<std::ptrdiff_t>(n), t);
  return static_cast<std::size_t>(it - t_.begin()) - 1;
}

Vec3 BSplineCurve::evaluate(double t) const {
  const auto [a, b] = domain();
  t = std::clamp(t, a, b);
  const std::size_t s = span(t), k = static_cast<std::size_t>(k_);
  // de Boor: d_j = P_{s−K+j}, j = 0..K; at level r, for j = K down to r,
  // α = (t − t_i)/(t_{i+K+1−r} − t_i) with i = s − K + j, and d_j = (1 − α) d_{j−1} + α d_j.
  Vec3 small[16];
  std::vector<Vec3> big;
  Vec3* d = small;
  if (k + 1 > 16) {
    big.resize(k + 1);
    d = big.data();
  }
  for (std::size_t j = 0; j <= k; ++j) d[j] = cp_[s - k + j];
  for (std::size_t r = 1; r <= k; ++r)
    for (std::size_t j = k; j >= r; --j) {
      const std::size_t i = s - k + j;
      const double alpha = (t - t_[i]) / (t_[i + k + 1 - r] - t_[i]);
      d[j] = d[j - 1] * (1 - alpha) + d[j] * alpha;
    }
  return d[k];
}

DeBoorTrace BSplineCurve::de_boor_trace(double t) const {
  const auto [a, b] = domain();
  DeBoorTrace tr;
  tr.t = t = std::clamp(t, a, b);
  const std::size_t s = span(t), k = static_cast<std::size_t>(k_);
  tr.span = s;
  // The same recurrence as evaluate(), d[j] = d_{s−K+j}; level r is written from j = K down to r,
  // so d[j − 1] still holds level r − 1 when d[j] is computed.  Each level is recorded, then
  // appended in increasing i.
  std::vector<Vec3> d(k + 1);
  for (std::size_t j = 0; j <= k; ++j) {
    d[j] = cp_[s - k + j];
    tr.points.push_back({0, s - k + j, 0, 0, 0, d[j]});
  }
  std::vector<DeBoorPoint> level;
  for (std::size_t r = 1; r <= k; ++r) {
    level.clear();
    for (std::size_t j = k; j >= r; --j) {
      const std::size_t i = s - k + j;
      const double alpha = (t - t_[i]) / (t_[i + k + 1 - r] - t_[i]);
      d[j] = d[j - 1] * (1 - alpha) + d[j] * alpha;
      level.push_back({static_cast<int>(r), i, alpha, t_[i], t_[i + k + 1 - r], d[j]});
    }
    tr.points.insert(tr.points.end(), level.rbegin(), level.rend());
  }
  return tr;
}

double BSplineCurve::basis(std::size_t i, double t) const {
  const std::size_t k = static_cast<std::size_t>(k_);
  if (i >= cp_.size()) return 0;
  const std::size_t last = span(t_[cp_.size()]);
  // Degree 0 over the knots i..i+K+1 (half-open intervals; the domain's right end closes the
  // last non-empty span), then N_{j,r} = (t − t_j)/(t_{j+r} − t_j) N_{j,r−1}
  //                                    + (t_{j+r+1} − t)/(t_{j+r+1} − t_{j+1}) N_{j+1,r−1}, 0/0 = 0.
  std::vector<double> nb(k + 1);
  for (std::size_t j = 0; j <= k; ++j) {
    const std::size_t q = i + j;
    const bool in = t == t_[cp_.size()] ? q == last : (t_[q] <= t && t < t_[q + 1]);
    nb[j] = in ? 1.0 : 0.0;
  }
  for (std::size_t r = 1; r <= k; ++r)
    for (std::size_t j = 0; j + r <= k; ++j) {
      const std::size_t q = i + j;
      double v = 0;
      const double d1 = t_[q + r] - t_[q], d2 = t_[q + r + 1] - t_[q + 1];
      if (d1 > 0) v += (t - t_[q]) / d1 * nb[j];
      if (d2 > 0) v += (t_[q + r + 1] - t) / d2 * nb[j + 1];
      nb[j] = v;
    }
  return nb[0];
}

BSplineCurve BSplineCurve::derivative() const {
  const std::size_t n = cp_.size(), k = static_cast<std::size_t>(k_);
  if (k == 0) {
    // Piecewise constant: zero derivative, kept on a degree-0 curve over the same domain.
    return BSplineCurve(std::vector<Vec3>(n, Vec3{0, 0, 0}), 0, t_);
  }
  std::vector<Vec3> q(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double den = t_[i + k + 1] - t_[i + 1];
    // A zero-length support means N_{i+1,K−1} ≡ 0: its coefficient does not matter.
    q[i] = den > 0 ? (cp_[i + 1] - cp_[i]) * (static_cast<double>(k) / den) : Vec3{0, 0, 0};
  }
  std::vector<double> knots(t_.begin() + 1, t_.end() - 1);
  return BSplineCurve(std::move(q), k_ - 1, std::move(knots));
}

std::vector<Vec3> BSplineCurve::sample(int n) const {
  if (n < 1) fail("bspline: at least one sample is needed");
  std::vector<Vec3> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    out[static_cast<std::size_t>(i)] = evaluate_normalized(n == 1 ? 0.0 : static_cast<double>(i) / (n - 1));
  return out;
}

}  // namespace softgfx
