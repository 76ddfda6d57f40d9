#include <softgfx/math/transform2d.h>

#include <cmath>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/error.h>

namespace softgfx {

Mat3 translate2d(double tx, double ty) {
  Mat3 m = Mat3::identity();
  m.m[0][2] = tx;
  m.m[1][2] = ty;
  return m;
}

Mat3 rotate2d(double theta_deg) {
  const double c = portable_cos(radians(theta_deg)), s = portable_sin(radians(theta_deg));
  Mat3 m = Mat3::identity();
  m.m[0][0] = c;
  m.m[0][1] = -s;
  m.m[1][0] = s;
  m.m[1][1] = c;
  return m;
}

Mat3 rotate2d_about(double theta_deg, double cx, double cy) {
  return translate2d(cx, cy) * rotate2d(theta_deg) * translate2d(-cx, -cy);
}

Mat3 scale2d(double sx, double sy) {
  Mat3 m = Mat3::identity();
  m.m[0][0] = sx;
  m.m[1][1] = sy;
  return m;
}

Mat3 scale2d_about(double sx, double sy, double xf, double yf) {
  return translate2d(xf, yf) * scale2d(sx, sy) * translate2d(-xf, -yf);
}

Mat3 shear_x(double a) {
  Mat3 m = Mat3::identity();
  m.m[0][1] = a;
  return m;
}

Mat3 shear_y(double b) {
  Mat3 m = Mat3::identity();
  m.m[1][0] = b;
  return m;
}

Mat3 reflect_x() { return scale2d(1, -1); }
Mat3 reflect_y() { return scale2d(-1, 1); }
Mat3 reflect_origin() { return scale2d(-1, -1); }

Mat3 reflect_line(double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  if (dx == 0 && dy == 0) fail("reflect_line: the two points coincide, so they define no line");
  const double phi = degrees(portable_atan2(dy, dx));
  // Move the line onto Ox, mirror there, and move it back.
  return translate2d(x0, y0) * rotate2d(phi) * reflect_x() * rotate2d(-phi) * translate2d(-x0, -y0);
}

namespace {
void check_window(Rect2 w) {
  if (!(w.xmax != w.xmin) || !(w.ymax != w.ymin))
    fail("window_viewport: the window is degenerate (zero width or height)");
}
}  // namespace

Mat3 window_viewport(Rect2 w, Rect2 v) {
  check_window(w);
  const double sx = (v.xmax - v.xmin) / (w.xmax - w.xmin);
  const double sy = (v.ymax - v.ymin) / (w.ymax - w.ymin);
  // t_x = −S_x·x_fmin + x_vmin, t_y = −S_y·y_fmin + y_vmin (the notes' form).
  Mat3 m = scale2d(sx, sy);
  m.m[0][2] = -sx * w.xmin + v.xmin;
  m.m[1][2] = -sy * w.ymin + v.ymin;
  return m;
}

Mat3 window_viewport_uniform(Rect2 w, Rect2 v) {
  check_window(w);
  const double sx = (v.xmax - v.xmin) / (w.xmax - w.xmin);
  const double sy = (v.ymax - v.ymin) / (w.ymax - w.ymin);
  const double s = std::fmin(std::fabs(sx), std::fabs(sy));
  const double ux = std::copysign(s, sx), uy = std::copysign(s, sy);
  // The window's centre goes to the viewport's centre.
  const double wcx = 0.5 * (w.xmin + w.xmax), wcy = 0.5 * (w.ymin + w.ymax);
  const double vcx = 0.5 * (v.xmin + v.xmax), vcy = 0.5 * (v.ymin + v.ymax);
  Mat3 m = scale2d(ux, uy);
  m.m[0][2] = vcx - ux * wcx;
  m.m[1][2] = vcy - uy * wcy;
  return m;
}

}  // namespace softgfx
