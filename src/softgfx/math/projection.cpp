#include <softgfx/math/projection.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx {

namespace {

// √(x² + y²) in plain IEEE operations (std::hypot rounds differently in glibc and in musl, the
// playground's C library): the direct sum of squares where it cannot overflow or underflow, else
// scaled by the larger magnitude, m·√(1 + (n/m)²).
double projected_axis_length(double x, double y) {
  if (std::isinf(x) || std::isinf(y)) return std::numeric_limits<double>::infinity();  // ∞ even with a NaN
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  if (big >= 1e-150 && big <= 1e150) return std::sqrt(x * x + y * y);
  if (big == 0) return 0;
  const double r = small / big;
  return big * std::sqrt(1 + r * r);
}

}  // namespace

Mat4 perspective(double d) {
  if (!(d != 0)) fail("perspective: d must not be zero");
  Mat4 m = Mat4::identity();
  m.m[2][2] = 0;  // onto the plane z = 0
  m.m[3][2] = 1 / d;
  return m;
}

Mat4 perspective_center(Vec3 c) {
  if (!(c.z != 0)) fail("perspective_center: the centre lies on the projection plane z = 0");
  // x' = x_c − (x − x_c)/(z − z_c)·z_c, multiplied through by −1/z_c so that w = 1 − z/z_c.
  Mat4 m = Mat4::identity();
  m.m[0][2] = -c.x / c.z;
  m.m[1][2] = -c.y / c.z;
  m.m[2][2] = 0;
  m.m[3][2] = -1 / c.z;
  return m;
}

Mat4 view_plane(double d) {
  if (!(d != 0)) fail("view_plane: d must not be zero");
  Mat4 m = Mat4::identity();
  m.m[3][2] = 1 / d;  // w = z/d, so x' = x·d/z and z' = d
  m.m[3][3] = 0;
  return m;
}

Mat4 parallel(Vec3 dir) {
  if (!(dir.z != 0)) fail("parallel: the direction is parallel to the projection plane (c = 0)");
  // The projector through P meets z = 0 at t = −z_p/c: x = x_p − (a/c)·z_p, y = y_p − (b/c)·z_p.
  Mat4 m = Mat4::identity();
  m.m[0][2] = -dir.x / dir.z;
  m.m[1][2] = -dir.y / dir.z;
  m.m[2][2] = 0;
  return m;
}

Mat4 cavalier(double a) { return parallel({portable_cos(radians(a)), portable_sin(radians(a)), -1}); }
Mat4 cabinet(double a) { return parallel({portable_cos(radians(a)) / 2, portable_sin(radians(a)) / 2, -1}); }

Mat4 isometric() {
  const double r2 = 1 / std::sqrt(2.0), r6 = 1 / std::sqrt(6.0);
  Mat4 m{};
  m.m[0][0] = r2;
  m.m[0][2] = -r2;
  m.m[1][0] = -r6;
  m.m[1][1] = 2 * r6;
  m.m[1][2] = -r6;
  m.m[3][3] = 1;
  return m;
}

Mat4 orthographic_front() {  // from +z: (x, y)
  Mat4 m = Mat4::identity();
  m.m[2][2] = 0;
  return m;
}

Mat4 orthographic_top() {  // from +y: (x, −z)
  Mat4 m{};
  m.m[0][0] = 1;
  m.m[1][2] = -1;
  m.m[3][3] = 1;
  return m;
}

Mat4 orthographic_side() {  // from +x: (−z, y)
  Mat4 m{};
  m.m[0][2] = -1;
  m.m[1][1] = 1;
  m.m[3][3] = 1;
  return m;
}


Mat4 orthographic_view(Vec3 toward_viewer, Vec3 up) {
  if (!(length(toward_viewer) > 0)) fail("orthographic_view: the view direction is zero");
  if (!(length(up) > 0)) fail("orthographic_view: the up vector is zero");
  const Vec3 n = normalize(toward_viewer);
  Vec3 side = cross(up, n);
  // Looking along up itself: the picture's up is −z, as orthographic_top() has it.
  if (length(side) <= 1e-12 * length(up)) side = cross(Vec3{0, 0, -1}, n);
  const Vec3 r = normalize(side);
  const Vec3 u = cross(n, r);
  Mat4 m{};
  for (int j = 0; j < 3; ++j) {
    m.m[0][j] = r[j];
    m.m[1][j] = u[j];
  }
  m.m[3][3] = 1;
  return m;
}

Mat4 axonometric(double fx, double fy, double fz) {
  const Vec3 f{fx, fy, fz};
  for (int i = 0; i < 3; ++i)
    if (!(f[i] >= 0) || !std::isfinite(f[i]))
      fail("axonometric: foreshortening ratios must be finite and not negative");
  const double sum = dot(f, f);
  if (!(sum > 0)) fail("axonometric: the foreshortening ratios are all zero");
  // Orthographic projection along the unit n foreshortens e_i to sqrt(1 − n_i²), and Σ f_i² = 2.
  const double s = std::sqrt(2 / sum);
  Vec3 n;
  for (int i = 0; i < 3; ++i) {
    const double fi = s * f[i];
    if (fi > 1 + 1e-12)
      fail("axonometric: the foreshortening ratios " + format_number(fx) + ":" + format_number(fy) + ":" +
           format_number(fz) + " cannot be realised by an orthographic projection (one axis would be longer than 1)");
    n[i] = std::sqrt(std::max(0.0, 1 - fi * fi));
  }
  return orthographic_view(n);
}

Mat4 dimetric(double ratio) {
  if (!(ratio >= 0) || !(ratio <= std::sqrt(2.0) + 1e-12))
    fail("dimetric: the ratio must lie in [0, sqrt(2)]");
  return axonometric(1, 1, ratio);
}

Vec3 axis_foreshortening(const Mat4& m) {
  Vec3 f;
  for (int i = 0; i < 3; ++i) f[i] = projected_axis_length(m.m[0][i], m.m[1][i]);
  return f;
}

AxonometricKind classify_axonometric(const Mat4& m) {
  const Vec3 f = axis_foreshortening(m);
  constexpr double tol = 1e-9;
  // An axis perpendicular to the plane projects to a point: a multiview (front/top/side) drawing.
  if (f.x <= tol || f.y <= tol || f.z <= tol) return AxonometricKind::NotAxonometric;
  const bool xy = std::fabs(f.x - f.y) <= tol, yz = std::fabs(f.y - f.z) <= tol, xz = std::fabs(f.x - f.z) <= tol;
  if (xy && yz) return AxonometricKind::Isometric;
  if (xy || yz || xz) return AxonometricKind::Dimetric;
  return AxonometricKind::Trimetric;
}

const char* to_string(AxonometricKind k) { return enum_c_name(kAxonometricKindNames, k); }

Mat4 oblique(double alpha_deg, double ratio) {
  if (!(ratio > 0) || !std::isfinite(ratio)) fail("oblique: the ratio must be positive");
  if (!std::isfinite(alpha_deg)) fail("oblique: the angle must be finite");
  return parallel({ratio * portable_cos(radians(alpha_deg)), ratio * portable_sin(radians(alpha_deg)), -1});
}

std::optional<Vec2> vanishing_point(const Mat4& m, Vec3 dir) {
  if (!(length(dir) > 0)) fail("vanishing_point: the direction is zero");
  const Vec4 h = m * homogeneous_direction(dir);
  // w' = 0: the lines stay parallel in the picture (they are parallel to the projection plane,
  // or the projection is parallel); the tolerance is relative to the size of m's last row.
  const double scale = std::sqrt(m.m[3][0] * m.m[3][0] + m.m[3][1] * m.m[3][1] + m.m[3][2] * m.m[3][2]) * length(dir);
  if (!(std::fabs(h.w) > 1e-9 * scale)) return std::nullopt;
  return Vec2{h.x / h.w, h.y / h.w};
}

PrincipalVanishingPoints principal_vanishing_points(const Mat4& m) {
  PrincipalVanishingPoints p;
  p.axis[0] = vanishing_point(m, {1, 0, 0});
  p.axis[1] = vanishing_point(m, {0, 1, 0});
  p.axis[2] = vanishing_point(m, {0, 0, 1});
  return p;
}

}  // namespace softgfx
