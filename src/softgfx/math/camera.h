// The camera of the viewing pipeline ("sistemul de vizualizare 3D" of the notes): eye C, target
// F, twist θ about CF, the view plane at distance d from C with a window on it, and the view
// volume between a near and a far plane -- a frustum (perspective: centre of projection C) or a
// parallelepiped (parallel: projectors along one direction, orthographic or oblique).
// View space is the contract's left-handed frame (x_v right, y_v up, z_v from C toward F) and the
// view matrix is look_at(C, F, θ, up).  Raster convention: pixel (i, j), i right, j down, centre
// (i + 0.5, j + 0.5); the window's top-left corner is the raster point (0, 0).
#pragma once

#include <array>
#include <optional>

#include <softgfx/math/mat.h>
#include <softgfx/math/plane.h>
#include <softgfx/math/projection.h>
#include <softgfx/math/ray.h>
#include <softgfx/math/transform3d.h>
#include <softgfx/math/vec.h>

namespace softgfx {

enum class CameraProjection { Perspective, Parallel };

// A rectangle on the view plane z_v = d, in view-plane coordinates (x_v, y_v).
struct ViewWindow {
  double xmin = -1, ymin = -1, xmax = 1, ymax = 1;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

// The six faces of a view volume, each with its inside on the positive side and a unit normal.
struct ViewVolume {
  enum Face { Left, Right, Bottom, Top, Near, Far };
  std::array<Plane, 6> planes;
  // Closed: points on a face are inside.  `slack` widens every face (in distance units).
  bool contains(Vec3 p, double slack = 0) const {
    for (const Plane& pl : planes)
      if (pl.signed_distance(p) < -slack) return false;
    return true;
  }
};

// The primary rays of a width × height raster as affine functions of the raster point (x, y):
// ray_through(x, y) starts at origin + x·origin_dx + y·origin_dy and runs along
// normalize(direction + x·direction_dx + y·direction_dy).  Exact in real arithmetic (the window
// point is affine in (x, y) and the view → world map is linear); in floating point the two
// differ by a few ulps.  Perspective: the origin is the eye (origin_dx = origin_dy = 0);
// parallel: the direction is constant (direction_dx = direction_dy = 0).
struct RasterRayBasis {
  Vec3 origin, origin_dx, origin_dy;
  Vec3 direction, direction_dx, direction_dy;  // not normalised
};

struct CameraPose {
  Vec3 eye{0, 0, 0};
  Vec3 target{0, 0, 1};
  Vec3 up{0, 1, 0};
  double twist_deg = 0;
};

class Camera {
 public:
  // The notes' camera: view plane at distance d > 0 from the eye, window on it, near/far depths
  // along z_v with 0 < near < far.  A degenerate window, d ≤ 0, or bad depths are an Error.
  static Camera perspective(const CameraPose& pose, double d, ViewWindow window, double near, double far);
  // The contract's camera: vertical field of view fov_y (full angle, degrees, in (0, 180)) and
  // aspect width/height; the view plane is taken at d = 1 with a centred window.
  static Camera perspective_fov(const CameraPose& pose, double fov_y_deg, double aspect, double near, double far);
  // Parallel projection along `direction` given in view coordinates (z component > 0; (0, 0, 1)
  // is orthographic, anything else oblique).  The window lies on the view plane z_v = d, which
  // defaults to |F − C| so the target stays where the window puts it.  near < far, any sign.
  static Camera parallel(const CameraPose& pose, ViewWindow window, double near, double far,
                         Vec3 direction = {0, 0, 1}, std::optional<double> d = std::nullopt);
  // Orthographic with a centred window of the given height and aspect width/height.
  static Camera orthographic(const CameraPose& pose, double height, double aspect, double near, double far);

  CameraProjection kind() const { return kind_; }
  const CameraPose& pose() const { return pose_; }
  double d() const { return d_; }
  const ViewWindow& window() const { return window_; }
  double near() const { return near_; }
  double far() const { return far_; }
  Vec3 direction() const { return dir_; }  // parallel projection direction (view space)
  ViewFrame frame() const;                  // x_v, y_v, z_v in world coordinates, twist included

  // world → view: R_z(θ)·B·T(−C).
  const Mat4& view() const { return view_; }
  // view → world (exact: the transpose of the rotation, then the translation back to C).
  const Mat4& view_inverse() const { return view_inverse_; }
  // view → clip: x_ndc, y_ndc ∈ [−1, 1] across the window (y up), z_ndc ∈ [0, 1] from near to far,
  // w_clip = z_v (perspective) or 1 (parallel).  Inside the volume: −w ≤ x, y ≤ w and 0 ≤ z ≤ w.
  Mat4 projection() const;
  Mat4 view_projection() const { return projection() * view_; }
  // world → view plane coordinates (x_v·d/z_v, y_v·d/z_v) for a perspective camera, the
  // parallel projection onto z_v = d otherwise: the map under which vanishing points are defined.
  Mat4 view_plane_projection() const;

  // The view volume's faces in view space and in world space.
  ViewVolume view_volume_view() const;
  ViewVolume view_volume_world() const;

  // View-plane (window) coordinates ↔ continuous raster coordinates of a width × height image.
  Vec2 window_to_raster(Vec2 w, int width, int height) const;
  Vec2 raster_to_window(Vec2 r, int width, int height) const;
  // A world point to continuous raster coordinates (x right, y down) plus its view depth z_v;
  // nullopt when a perspective camera sees it at z_v ≤ 0 (behind or at the eye).
  std::optional<Vec3> world_to_raster(Vec3 p, int width, int height) const;

  // The primary ray through the continuous raster point (x, y): from the eye (perspective) or from
  // the near plane along the projection direction (parallel); unit direction, world space.
  Ray ray_through(double x, double y, int width, int height) const;
  // The contract's primary ray of pixel (i, j): through its centre (i + 0.5, j + 0.5).
  Ray primary_ray(int i, int j, int width, int height) const { return ray_through(i + 0.5, j + 0.5, width, height); }
  // ray_through as an affine function of (x, y), for generating a raster's rays incrementally
  // (no per-pixel matrix work).
  RasterRayBasis ray_basis(int width, int height) const;

  // The principal vanishing points in raster coordinates and their number (1-, 2- or 3-point
  // perspective; 0 for a parallel camera).
  PrincipalVanishingPoints vanishing_points(int width, int height) const;

 private:
  Camera() = default;
  void set_pose(const CameraPose& pose);

  CameraProjection kind_ = CameraProjection::Perspective;
  CameraPose pose_;
  double d_ = 1;
  ViewWindow window_;
  double near_ = 0.1, far_ = 100;
  Vec3 dir_{0, 0, 1};
  Mat4 view_ = Mat4::identity();
  Mat4 view_inverse_ = Mat4::identity();
};

const char* to_string(CameraProjection k);

}  // namespace softgfx
