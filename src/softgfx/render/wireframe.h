// Wireframe rendering ("reprezentarea în fir de sârmă"): every edge of a mesh, curve or control
// net is a world-space segment that is clipped against the camera's view volume in 3D (the
// parametric Liang–Barsky / Cyrus–Beck clip against its six planes, in view space), projected
// to the raster, and drawn as a Bresenham line.  Clipping before the projection keeps segments
// that pass behind a perspective eye from wrapping around through infinity.
// Also the framing of a model for each projection the CLI offers (perspective, parallel, the
// multiview front/top/side, isometric, cavalier, cabinet) and the vanishing-point overlay.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <softgfx/geometry/bezier.h>
#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/mesh.h>
#include <softgfx/image/image.h>
#include <softgfx/math/camera.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

// The projections of `softgfx wireframe` / `render --method wireframe`.
enum class ProjectionKind { Perspective, Parallel, Front, Top, Side, Isometric, Cavalier, Cabinet };
inline constexpr EnumName<ProjectionKind> kProjectionKindNames[] = {
    {ProjectionKind::Perspective, "perspective"}, {ProjectionKind::Parallel, "parallel"},
    {ProjectionKind::Front, "front"},             {ProjectionKind::Top, "top"},
    {ProjectionKind::Side, "side"},               {ProjectionKind::Isometric, "isometric"},
    {ProjectionKind::Cavalier, "cavalier"},       {ProjectionKind::Cabinet, "cabinet"},
};
// A name of kProjectionKindNames; anything else is an Error about the field `what` that lists the
// names.
ProjectionKind parse_projection_kind(std::string_view name, std::string_view what = "projection");
const char* to_string(ProjectionKind k);

struct FramingOptions {
  // Perspective and parallel views look from this direction toward the model's centre.
  Vec3 view_from{1.1, 0.75, 2.0};
  Vec3 up{0, 1, 0};
  double twist_deg = 0;
  // Perspective: the eye stands where the bounding sphere fills this vertical angle.
  double fov_y_deg = 40;
  // Cavalier and cabinet: the angle α at which the axis receding from the viewer is drawn.
  double oblique_angle_deg = 45;
  // Empty border around the projected model, as a fraction of its projected size.
  double margin = 0.06;
  // Perspective: widen the window to hold the principal vanishing points too.
  bool include_vanishing_points = false;
};

// A camera that frames `points` (world space, at least one) for the projection kind on a
// width × height raster: the eye is placed outside the bounding sphere, the window on the view
// plane is the projected bounding rectangle plus the margin, widened to the raster's aspect, and
// near/far enclose the points.  Front: from +z (x right, y up); top: from +y (x right, −z up);
// side: from +x (−z right, y up); isometric: from (1, 1, 1) (the contract's isometric term);
// cavalier/cabinet: the contract's cavalier(α) and cabinet(α) applied to the front view's
// left-handed view coordinates (z_v = −z, away from the viewer, as the notes' viewing system has
// it), so the axis receding from the viewer is drawn at α up and to the right, at full length
// (cavalier) or half (cabinet) -- the classic oblique drawing seen from above.
Camera frame_points(ProjectionKind kind, std::span<const Vec3> points, int width, int height,
                    const FramingOptions& options = {});

// The camera of a wireframe: `own` (a scene's camera), when given, for the perspective projection
// or when there are no points; otherwise the camera that frames `points` for `kind`.
Camera wireframe_camera(ProjectionKind kind, std::span<const Vec3> points, int width, int height,
                        const Camera* own = nullptr, const FramingOptions& framing = {});

// The parametric clip of the segment a→b against a convex volume (each plane's inside is its
// positive side): the parameters [t0, t1] ⊆ [0, 1] of the part inside, or nullopt.
std::optional<std::pair<double, double>> clip_segment(const ViewVolume& volume, Vec3 a, Vec3 b);

// A world segment after the wireframe's clip and projection: raster end points (continuous
// coordinates, y down) and their depth keys ζ (zbuffer.h: 1/w under perspective, 1 − z_ndc
// under a parallel projection; affine along the projected segment, as on the rasterizer's planes).
struct ProjectedSegment {
  Vec2 a, b;
  double za = 0, zb = 0;
  Rgba color;
};

class WireframeRenderer {
 public:
  WireframeRenderer(Image& image, const Camera& camera);

  // A world-space segment: clipped to the view volume, projected, drawn.  False when nothing
  // of it is inside.
  bool draw_segment(Vec3 a, Vec3 b, Rgba color);
  void draw_polyline(std::span<const Vec3> points, Rgba color, bool closed = false);
  // Each undirected edge of the mesh once (positions as world space).
  void draw_mesh(const Mesh& mesh, Rgba color);
  // The curve as `segments` chords.
  void draw_curve(const BezierCurve& curve, Rgba color, int segments = 64);
  // The control polygon / control net (rows and columns of the patch's control points).
  void draw_control_polygon(const BezierCurve& curve, Rgba color);
  void draw_control_net(const BezierPatch& patch, Rgba color);
  // A raster-space line (continuous raster coordinates), clipped to the image.
  void draw_raster_line(Vec2 a, Vec2 b, Rgba color);
  // A small cross centred on a raster point (drawn only where it falls on the image).
  void draw_marker(Vec2 p, Rgba color, int radius = 6);

  struct Stats {
    std::size_t segments = 0;  // world segments offered
    std::size_t rejected = 0;  // wholly outside the view volume
    std::size_t clipped = 0;   // partly outside, shortened
  };
  const Stats& stats() const { return stats_; }
  // From now on, world segments (draw_segment and what calls it) are appended to `out` instead
  // of being drawn (nullptr: drawn again).
  void record_segments(std::vector<ProjectedSegment>* out) { record_ = out; }

 private:
  void plot_line(int x0, int y0, int x1, int y1, Rgba color);
  Image& image_;
  Camera camera_;
  Mat4 projection_;    // view → clip
  ViewVolume volume_;  // view space
  Stats stats_;
  std::vector<ProjectedSegment>* record_ = nullptr;
};

// The principal vanishing points of a perspective camera drawn as the notes draw them: the
// edges of the box `lo`–`hi`, those parallel to an axis that has a vanishing point extended in
// the picture until they meet there (one colour per axis: x red, y green, z blue) ...
void draw_vanishing_lines(WireframeRenderer& r, const Camera& camera, int width, int height, Vec3 lo, Vec3 hi);
// ... and a cross on every vanishing point that falls on the image (drawn last, to stay visible).
void draw_vanishing_markers(WireframeRenderer& r, const Camera& camera, int width, int height);

struct WireframeOptions {
  ProjectionKind projection = ProjectionKind::Perspective;  // the camera's (wireframe_camera)
  // --hidden-lines remove: only the parts of edges that no surface hides (render/vector_drawing.h).
  bool hidden_lines = false;
  Rgba background{1, 1, 1, 1};
  Rgba color{0.08f, 0.1f, 0.35f, 1};
};
// The thin call for `render --method wireframe`: a width × height image of the mesh's edges.
Image render_wireframe(const Mesh& mesh, const Camera& camera, int width, int height,
                       const WireframeOptions& options = {});

}  // namespace softgfx
