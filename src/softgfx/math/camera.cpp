#include <softgfx/math/camera.h>

#include <cmath>
#include <string>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_tan.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

void check_finite(Vec3 v, const char* what) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    fail(std::string("camera: ") + what + " must be finite");
}

void check_window(const ViewWindow& w) {
  if (!std::isfinite(w.xmin) || !std::isfinite(w.xmax) || !std::isfinite(w.ymin) || !std::isfinite(w.ymax))
    fail("camera: the window must be finite");
  if (!(w.xmax > w.xmin) || !(w.ymax > w.ymin))
    fail("camera: degenerate window (need xmin < xmax and ymin < ymax)");
}

void check_depths(double near, double far) {
  if (!std::isfinite(near) || !std::isfinite(far)) fail("camera: near and far must be finite");
  if (!(far > near)) fail("camera: far must be greater than near");
}

}  // namespace

void Camera::set_pose(const CameraPose& pose) {
  check_finite(pose.eye, "the eye");
  check_finite(pose.target, "the target");
  check_finite(pose.up, "the up vector");
  if (!std::isfinite(pose.twist_deg)) fail("camera: the twist must be finite");
  pose_ = pose;
  view_ = look_at(pose.eye, pose.target, pose.twist_deg, pose.up);
  // V = R·T(−C) with R orthonormal, so V⁻¹ = T(C)·Rᵀ exactly (no elimination round-off).
  Mat4 rt = Mat4::identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) rt.m[i][j] = view_.m[j][i];
  view_inverse_ = translate3d(pose.eye) * rt;
}

Camera Camera::perspective(const CameraPose& pose, double d, ViewWindow window, double near, double far) {
  Camera c;
  c.set_pose(pose);
  if (!(d > 0) || !std::isfinite(d)) fail("camera: the view-plane distance d must be positive");
  check_window(window);
  check_depths(near, far);
  if (!(near > 0)) fail("camera: near must be positive for a perspective camera");
  c.kind_ = CameraProjection::Perspective;
  c.d_ = d;
  c.window_ = window;
  c.near_ = near;
  c.far_ = far;
  return c;
}

Camera Camera::perspective_fov(const CameraPose& pose, double fov_y_deg, double aspect, double near, double far) {
  if (!(fov_y_deg > 0 && fov_y_deg < 180)) fail("camera: fov_y must lie strictly between 0 and 180 degrees");
  if (!(aspect > 0) || !std::isfinite(aspect)) fail("camera: the aspect ratio must be positive");
  // Window half-height at d = 1 is tan(fov_y / 2) (the portable tan: the same projection natively
  // and in the playground, whose C library rounds tan differently for about one angle in thirty).
  const double h = portable_tan(radians(fov_y_deg) / 2);
  return perspective(pose, 1.0, {-h * aspect, -h, h * aspect, h}, near, far);
}

Camera Camera::parallel(const CameraPose& pose, ViewWindow window, double near, double far, Vec3 direction,
                        std::optional<double> d) {
  Camera c;
  c.set_pose(pose);
  check_window(window);
  check_depths(near, far);
  check_finite(direction, "the projection direction");
  if (!(direction.z > 0))
    fail("camera: the parallel projection direction must point away from the eye (z_v > 0)");
  c.kind_ = CameraProjection::Parallel;
  c.window_ = window;
  c.near_ = near;
  c.far_ = far;
  c.dir_ = normalize(direction);
  c.d_ = d ? *d : length(pose.target - pose.eye);
  if (!std::isfinite(c.d_)) fail("camera: the view-plane distance must be finite");
  return c;
}

Camera Camera::orthographic(const CameraPose& pose, double height, double aspect, double near, double far) {
  if (!(height > 0) || !std::isfinite(height)) fail("camera: the orthographic window height must be positive");
  if (!(aspect > 0) || !std::isfinite(aspect)) fail("camera: the aspect ratio must be positive");
  const double hh = height / 2, hw = hh * aspect;
  return parallel(pose, {-hw, -hh, hw, hh}, near, far);
}

ViewFrame Camera::frame() const {
  ViewFrame f;
  for (std::size_t j = 0; j < 3; ++j) {
    f.x_v[j] = view_.m[0][j];
    f.y_v[j] = view_.m[1][j];
    f.z_v[j] = view_.m[2][j];
  }
  return f;
}

Mat4 Camera::projection() const {
  const ViewWindow& w = window_;
  const double sx = 2 / w.width(), sy = 2 / w.height();
  const double cx = w.xmax + w.xmin, cy = w.ymax + w.ymin;
  Mat4 m{};
  if (kind_ == CameraProjection::Perspective) {
    // x_ndc = (2·x_v·d/z_v − (xmax + xmin))/(xmax − xmin), times w = z_v; depth f(z − n)/((f − n) z).
    m.m[0][0] = sx * d_;
    m.m[0][2] = -cx / w.width();
    m.m[1][1] = sy * d_;
    m.m[1][2] = -cy / w.height();
    m.m[2][2] = far_ / (far_ - near_);
    m.m[2][3] = -far_ * near_ / (far_ - near_);
    m.m[3][2] = 1;
  } else {
    // Project along dir onto z_v = d: x_s = x_v − (dx/dz)(z_v − d), then the window → [−1, 1].
    const double kx = dir_.x / dir_.z, ky = dir_.y / dir_.z;
    m.m[0][0] = sx;
    m.m[0][2] = -sx * kx;
    m.m[0][3] = sx * kx * d_ - cx / w.width();
    m.m[1][1] = sy;
    m.m[1][2] = -sy * ky;
    m.m[1][3] = sy * ky * d_ - cy / w.height();
    m.m[2][2] = 1 / (far_ - near_);
    m.m[2][3] = -near_ / (far_ - near_);
    m.m[3][3] = 1;
  }
  return m;
}

Mat4 Camera::view_plane_projection() const {
  if (kind_ == CameraProjection::Perspective) return view_plane(d_) * view_;
  // x' = x_v − (dx/dz)(z_v − d), y' likewise, z' = d.
  Mat4 p = Mat4::identity();
  p.m[0][2] = -dir_.x / dir_.z;
  p.m[0][3] = dir_.x / dir_.z * d_;
  p.m[1][2] = -dir_.y / dir_.z;
  p.m[1][3] = dir_.y / dir_.z * d_;
  p.m[2][2] = 0;
  p.m[2][3] = d_;
  return p * view_;
}

ViewVolume Camera::view_volume_view() const {
  const ViewWindow& w = window_;
  ViewVolume v;
  if (kind_ == CameraProjection::Perspective) {
    // Each side face holds the eye and one window edge: e.g. left is d·x − xmin·z = 0.
    v.planes[ViewVolume::Left] = Plane::from_coefficients(d_, 0, -w.xmin, 0);
    v.planes[ViewVolume::Right] = Plane::from_coefficients(-d_, 0, w.xmax, 0);
    v.planes[ViewVolume::Bottom] = Plane::from_coefficients(0, d_, -w.ymin, 0);
    v.planes[ViewVolume::Top] = Plane::from_coefficients(0, -d_, w.ymax, 0);
  } else {
    // The side faces are parallel to the projection direction: x_s = x − kx·(z − d) = xmin, ...
    const double kx = dir_.x / dir_.z, ky = dir_.y / dir_.z;
    v.planes[ViewVolume::Left] = Plane::from_coefficients(1, 0, -kx, kx * d_ - w.xmin);
    v.planes[ViewVolume::Right] = Plane::from_coefficients(-1, 0, kx, -kx * d_ + w.xmax);
    v.planes[ViewVolume::Bottom] = Plane::from_coefficients(0, 1, -ky, ky * d_ - w.ymin);
    v.planes[ViewVolume::Top] = Plane::from_coefficients(0, -1, ky, -ky * d_ + w.ymax);
  }
  v.planes[ViewVolume::Near] = Plane{{0, 0, 1}, -near_};
  v.planes[ViewVolume::Far] = Plane{{0, 0, -1}, far_};
  return v;
}

ViewVolume Camera::view_volume_world() const {
  ViewVolume v = view_volume_view();
  for (Plane& p : v.planes) p = transform_plane(p, view_);  // world point p is inside iff V·p is
  return v;
}

Vec2 Camera::window_to_raster(Vec2 p, int width, int height) const {
  return {(p.x - window_.xmin) / window_.width() * width, (window_.ymax - p.y) / window_.height() * height};
}

Vec2 Camera::raster_to_window(Vec2 r, int width, int height) const {
  return {window_.xmin + r.x / width * window_.width(), window_.ymax - r.y / height * window_.height()};
}

std::optional<Vec3> Camera::world_to_raster(Vec3 p, int width, int height) const {
  const Vec3 v = apply_affine(view_, p);
  Vec2 w;
  if (kind_ == CameraProjection::Perspective) {
    if (!(v.z > 0)) return std::nullopt;
    w = {v.x * d_ / v.z, v.y * d_ / v.z};
  } else {
    w = {v.x - dir_.x / dir_.z * (v.z - d_), v.y - dir_.y / dir_.z * (v.z - d_)};
  }
  const Vec2 r = window_to_raster(w, width, height);
  return Vec3{r.x, r.y, v.z};
}

Ray Camera::ray_through(double x, double y, int width, int height) const {
  const Vec2 w = raster_to_window({x, y}, width, height);
  if (kind_ == CameraProjection::Perspective) {
    // Through the window point (x_w, y_w, d) of the view plane.
    const Vec3 dir_view{w.x, w.y, d_};
    return {pose_.eye, normalize(apply_direction(view_inverse_, dir_view))};
  }
  // The projector that meets the view plane at (x_w, y_w, d), started on the near plane.
  const double t = near_ - d_;
  const Vec3 origin_view{w.x + dir_.x / dir_.z * t, w.y + dir_.y / dir_.z * t, near_};
  return {apply_affine(view_inverse_, origin_view), normalize(apply_direction(view_inverse_, dir_))};
}

RasterRayBasis Camera::ray_basis(int width, int height) const {
  // raster_to_window: x_w = xmin + x·(W/width), y_w = ymax − y·(H/height), affine in (x, y)
  const double sx = window_.width() / width, sy = -window_.height() / height;
  RasterRayBasis b;
  if (kind_ == CameraProjection::Perspective) {
    // direction = V⁻¹·(x_w, y_w, d): the window corner plus x, y times the images of the steps
    b.origin = pose_.eye;
    b.direction = apply_direction(view_inverse_, {window_.xmin, window_.ymax, d_});
    b.direction_dx = apply_direction(view_inverse_, {sx, 0, 0});
    b.direction_dy = apply_direction(view_inverse_, {0, sy, 0});
    return b;
  }
  // origin = V⁻¹·(x_w + kx·t, y_w + ky·t, near) with t = near − d, the projector's start
  const double t = near_ - d_;
  b.origin = apply_affine(view_inverse_, {window_.xmin + dir_.x / dir_.z * t, window_.ymax + dir_.y / dir_.z * t, near_});
  b.origin_dx = apply_direction(view_inverse_, {sx, 0, 0});
  b.origin_dy = apply_direction(view_inverse_, {0, sy, 0});
  b.direction = apply_direction(view_inverse_, dir_);
  return b;
}

PrincipalVanishingPoints Camera::vanishing_points(int width, int height) const {
  PrincipalVanishingPoints p = principal_vanishing_points(view_plane_projection());
  for (auto& a : p.axis)
    if (a) a = window_to_raster(*a, width, height);
  return p;
}

const char* to_string(CameraProjection k) { return k == CameraProjection::Perspective ? "perspective" : "parallel"; }

}  // namespace softgfx
