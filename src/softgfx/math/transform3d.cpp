#include <softgfx/math/transform3d.h>

#include <cmath>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/error.h>

namespace softgfx {

Mat4 translate3d(double tx, double ty, double tz) {
  Mat4 m = Mat4::identity();
  m.m[0][3] = tx;
  m.m[1][3] = ty;
  m.m[2][3] = tz;
  return m;
}
Mat4 translate3d(Vec3 t) { return translate3d(t.x, t.y, t.z); }

Mat4 scale3d(double sx, double sy, double sz) {
  Mat4 m = Mat4::identity();
  m.m[0][0] = sx;
  m.m[1][1] = sy;
  m.m[2][2] = sz;
  return m;
}

namespace {
// Elementary rotation given cos and sin directly (the notes compute them from the axis).
Mat4 rot_x_cs(double c, double s) {
  Mat4 m = Mat4::identity();
  m.m[1][1] = c;
  m.m[1][2] = -s;
  m.m[2][1] = s;
  m.m[2][2] = c;
  return m;
}
Mat4 rot_y_cs(double c, double s) {
  Mat4 m = Mat4::identity();
  m.m[0][0] = c;
  m.m[0][2] = s;
  m.m[2][0] = -s;
  m.m[2][2] = c;
  return m;
}
Mat4 rot_z_cs(double c, double s) {
  Mat4 m = Mat4::identity();
  m.m[0][0] = c;
  m.m[0][1] = -s;
  m.m[1][0] = s;
  m.m[1][1] = c;
  return m;
}
}  // namespace

Mat4 rotate_x(double t) { return rot_x_cs(portable_cos(radians(t)), portable_sin(radians(t))); }
Mat4 rotate_y(double t) { return rot_y_cs(portable_cos(radians(t)), portable_sin(radians(t))); }
Mat4 rotate_z(double t) { return rot_z_cs(portable_cos(radians(t)), portable_sin(radians(t))); }

Mat4 align_with_y(Vec3 d) {
  const double r = std::sqrt(d.x * d.x + d.z * d.z);
  const double len = length(d);
  if (!(len > 0)) fail("cannot align a zero vector with an axis");
  // cos α = dx/√(dx²+dz²), sin α = dz/√(dx²+dz²): R_y(α) takes d into the xOy plane (x ≥ 0).
  // An axis already along Oy has no xOz projection; α = 0 then.
  const double ca = r > 0 ? d.x / r : 1.0, sa = r > 0 ? d.z / r : 0.0;
  // cos β = dy/|d|, sin β = √(dx²+dz²)/|d|: R_z(β) takes (r, dy, 0) onto +Oy.
  const double cb = d.y / len, sb = r / len;
  return rot_z_cs(cb, sb) * rot_y_cs(ca, sa);
}

Mat4 rotate_axis(Vec3 a1, Vec3 a2, double theta_deg) {
  const Vec3 d = a2 - a1;
  if (d == Vec3{}) fail("rotate_axis: the two axis points coincide, so they define no axis");
  const Mat4 align = align_with_y(d);
  // T(A1)·R_y(−α)·R_z(−β)·R_y(θ)·R_z(β)·R_y(α)·T(−A1); the inverse of a rotation is its transpose.
  return translate3d(a1) * transpose(align) * rotate_y(theta_deg) * align * translate3d(-a1);
}

Mat4 rotate_axis_rodrigues(Vec3 point, Vec3 axis, double theta_deg) {
  const Vec3 k = normalize(axis);
  const double c = portable_cos(radians(theta_deg)), s = portable_sin(radians(theta_deg));
  Mat4 kx{};  // the cross-product matrix K with K v = k × v
  kx.m[0][1] = -k.z;
  kx.m[0][2] = k.y;
  kx.m[1][0] = k.z;
  kx.m[1][2] = -k.x;
  kx.m[2][0] = -k.y;
  kx.m[2][1] = k.x;
  Mat4 r = Mat4::identity() + kx * s + (kx * kx) * (1 - c);
  r.m[3][3] = 1;
  return translate3d(point) * r * translate3d(-point);
}

Mat4 shear_xy(double shx, double shy) {
  Mat4 m = Mat4::identity();
  m.m[0][2] = shx;
  m.m[1][2] = shy;
  return m;
}
Mat4 shear_yz(double shy, double shz) {
  Mat4 m = Mat4::identity();
  m.m[1][0] = shy;
  m.m[2][0] = shz;
  return m;
}
Mat4 shear_xz(double shx, double shz) {
  Mat4 m = Mat4::identity();
  m.m[0][1] = shx;
  m.m[2][1] = shz;
  return m;
}
Mat4 reflect_xy() { return scale3d(1, 1, -1); }
Mat4 reflect_yz() { return scale3d(-1, 1, 1); }
Mat4 reflect_xz() { return scale3d(1, -1, 1); }

Mat4 reflect_plane(Vec3 p, Vec3 n) {
  if (n == Vec3{}) fail("reflect_plane: the normal is the zero vector");
  const Mat4 align = align_with_y(n);  // the normal onto Oy, so the plane onto xOz
  return translate3d(p) * transpose(align) * reflect_xz() * align * translate3d(-p);
}

Mat4 change_of_frame(Vec3 o, Vec3 x, Vec3 y, Vec3 z) {
  // Columns: B's axes and origin expressed in A; this brings A's axes onto B's.
  Mat4 m = Mat4::identity();
  for (int i = 0; i < 3; ++i) {
    m.m[i][0] = x[i];
    m.m[i][1] = y[i];
    m.m[i][2] = z[i];
    m.m[i][3] = o[i];
  }
  if (std::fabs(determinant(m)) < 1e-300) fail("change_of_frame: the axes are linearly dependent");
  return inverse(m);
}

ViewFrame view_frame(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 dir = target - eye;
  if (!(length(dir) > 0)) fail("look_at: the eye and the target coincide");
  if (!(length(up) > 0)) fail("look_at: the up vector is zero");
  const Vec3 z = normalize(dir);
  const Vec3 side = cross(z, up);
  if (length(side) <= 1e-12 * length(up)) fail("look_at: the view direction is parallel to the up vector");
  const Vec3 x = normalize(side);
  return {x, cross(x, z), z};
}

Mat4 look_at(Vec3 eye, Vec3 target, double twist_deg, Vec3 up) {
  const ViewFrame f = view_frame(eye, target, up);
  Mat4 b = Mat4::identity();
  for (int j = 0; j < 3; ++j) {
    b.m[0][j] = f.x_v[j];
    b.m[1][j] = f.y_v[j];
    b.m[2][j] = f.z_v[j];
  }
  return rotate_z(twist_deg) * b * translate3d(-eye);
}


}  // namespace softgfx
