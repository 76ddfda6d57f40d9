#include <softgfx/geometry/bezier.h>

#include <cmath>
#include <string>
#include <utility>

#include <softgfx/math/portable_pow.h>
#include <softgfx/util/error.h>

namespace softgfx {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  if (k > n - k) k = n - k;
  // C(n, k) = Π_{j=1..k} (n − k + j)/j, each partial product an integer.
  double c = 1;
  for (int j = 1; j <= k; ++j) c = c * (n - k + j) / j;
  return c;
}

double bernstein(int i, int n, double u) {
  if (i < 0 || i > n) return 0;
  // (The portable pow: the same weights natively and in the playground; for integer powers it is
  // the C library's value but where glibc's FMA variant rounds the last bit otherwise.)
  return binomial(n, i) * portable_pow(u, i) * portable_pow(1 - u, n - i);
}

std::vector<double> bernstein_basis(int n, double u) {
  if (n < 0) fail("bernstein_basis: the degree must not be negative");
  std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
  b.front() = 1;
  const double v = 1 - u;
  for (int m = 1; m <= n; ++m) {
    // Raise the degree in place from the top: B_{i,m} = v·B_{i,m−1} + u·B_{i−1,m−1}.
    for (int i = m; i >= 1; --i) b[i] = v * b[i] + u * b[i - 1];
    b[0] *= v;
  }
  return b;
}

BezierCurve::BezierCurve(std::vector<Vec3> control_points) : cp_(std::move(control_points)) {
  if (cp_.empty()) fail("bezier: at least one control point is needed");
  for (std::size_t i = 0; i < cp_.size(); ++i)
    if (!std::isfinite(cp_[i].x) || !std::isfinite(cp_[i].y) || !std::isfinite(cp_[i].z))
      fail("bezier: control point " + std::to_string(i + 1) + " is not finite");
}

namespace {

// de Casteljau in place over `w` (which it overwrites); returns P_0^n.
Vec3 de_casteljau(std::vector<Vec3>& w, double u) {
  const double v = 1 - u;
  for (std::size_t r = w.size() - 1; r > 0; --r)
    for (std::size_t i = 0; i < r; ++i) w[i] = w[i] * v + w[i + 1] * u;
  return w[0];
}

}  // namespace

Vec3 BezierCurve::evaluate(double u) const {
  std::vector<Vec3> w = cp_;
  return de_casteljau(w, u);
}

std::vector<std::vector<Vec3>> BezierCurve::de_casteljau_levels(double u) const {
  // P_i^r = (1 − u) P_i^{r−1} + u P_{i+1}^{r−1}, written as de_casteljau() computes it.
  const double v = 1 - u;
  std::vector<std::vector<Vec3>> levels{cp_};
  levels.reserve(cp_.size());
  for (std::size_t r = 1; r < cp_.size(); ++r) {
    const std::vector<Vec3>& prev = levels.back();
    std::vector<Vec3> next(prev.size() - 1);
    for (std::size_t i = 0; i < next.size(); ++i) next[i] = prev[i] * v + prev[i + 1] * u;
    levels.push_back(std::move(next));
  }
  return levels;
}

Vec3 BezierCurve::evaluate_bernstein(double u) const {
  const std::vector<double> b = bernstein_basis(degree(), u);
  Vec3 p;
  for (std::size_t i = 0; i < cp_.size(); ++i) p += cp_[i] * b[i];
  return p;
}

BezierCurve BezierCurve::derivative() const {
  if (cp_.size() == 1) return BezierCurve({Vec3{0, 0, 0}});
  const double n = degree();
  std::vector<Vec3> d(cp_.size() - 1);
  for (std::size_t i = 0; i + 1 < cp_.size(); ++i) d[i] = (cp_[i + 1] - cp_[i]) * n;
  return BezierCurve(std::move(d));
}

Vec3 BezierCurve::derivative_at(double u, int k) const {
  if (k < 0) fail("bezier: the derivative order must not be negative");
  if (k > degree()) return {0, 0, 0};
  BezierCurve c = *this;
  for (int j = 0; j < k; ++j) c = c.derivative();
  return c.evaluate(u);
}

std::pair<BezierCurve, BezierCurve> BezierCurve::subdivide(double u) const {
  const std::size_t n = cp_.size();
  std::vector<Vec3> w = cp_, left(n), right(n);
  const double v = 1 - u;
  // Row r of the triangle: its first point goes to the left curve, its last to the right one.
  left[0] = w[0];
  right[n - 1] = w[n - 1];
  for (std::size_t r = 1; r < n; ++r) {
    for (std::size_t i = 0; i + r < n; ++i) w[i] = w[i] * v + w[i + 1] * u;
    left[r] = w[0];
    right[n - 1 - r] = w[n - 1 - r];
  }
  return {BezierCurve(std::move(left)), BezierCurve(std::move(right))};
}

BezierCurve BezierCurve::elevated() const {
  const std::size_t n1 = cp_.size();  // n + 1
  std::vector<Vec3> q;
  q.reserve(n1 + 1);
  q.push_back(cp_.front());
  for (std::size_t i = 1; i < n1; ++i) {
    const double a = static_cast<double>(i) / static_cast<double>(n1);
    q.push_back(cp_[i - 1] * a + cp_[i] * (1 - a));
  }
  q.push_back(cp_.back());
  return BezierCurve(std::move(q));
}

std::vector<Vec3> BezierCurve::sample(int n) const {
  if (n < 1) fail("bezier: at least one sample is needed");
  std::vector<Vec3> out(static_cast<std::size_t>(n));
  std::vector<Vec3> w;
  for (int i = 0; i < n; ++i) {
    w = cp_;
    out[static_cast<std::size_t>(i)] = de_casteljau(w, n == 1 ? 0.0 : static_cast<double>(i) / (n - 1));
  }
  return out;
}

}  // namespace softgfx
