#include <softgfx/render/wireframe.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

#include <softgfx/math/angle.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/raster2d/lines.h>
#include <softgfx/util/error.h>

namespace softgfx {

ProjectionKind parse_projection_kind(std::string_view name, std::string_view what) {
  if (const std::optional<ProjectionKind> k = find_enum(kProjectionKindNames, name)) return *k;
  fail_field(std::string(what),
             "unknown projection '" + std::string(name) + "' (" + enum_choices(kProjectionKindNames, ", ") + ")");
}

const char* to_string(ProjectionKind k) { return enum_c_name(kProjectionKindNames, k); }

Camera frame_points(ProjectionKind kind, std::span<const Vec3> points, int width, int height, const FramingOptions& o) {
  if (points.empty()) fail("wireframe: there is nothing to draw (no vertices)");
  Image::check_size(width, height);
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = min(lo, p);
    hi = max(hi, p);
  }
  const Vec3 c = (lo + hi) * 0.5;
  double r = length(hi - lo) / 2;
  if (!(r > 0)) r = 1;  // a single point: any scale will do
  if (!std::isfinite(r)) fail("wireframe: the model's coordinates are too large");

  // The pose of each view; parallel views stand at 2r, outside the bounding sphere.
  const double far_off = 2 * r;
  CameraPose pose{c + Vec3{0, 0, far_off}, c, {0, 1, 0}, 0};
  Vec3 direction{0, 0, 1};  // parallel projectors in view space
  const bool perspective = kind == ProjectionKind::Perspective;
  const double alpha = radians(o.oblique_angle_deg);
  switch (kind) {
    case ProjectionKind::Perspective:
    case ProjectionKind::Parallel: {
      if (!(length(o.view_from) > 0)) fail("wireframe: the view direction is zero");
      const double dist = perspective ? r / portable_sin(radians(o.fov_y_deg) / 2) : far_off;
      pose = {c + normalize(o.view_from) * dist, c, o.up, o.twist_deg};
      break;
    }
    case ProjectionKind::Front: break;
    case ProjectionKind::Top: pose = {c + Vec3{0, far_off, 0}, c, {0, 0, -1}, 0}; break;
    case ProjectionKind::Side: pose = {c + Vec3{far_off, 0, 0}, c, {0, 1, 0}, 0}; break;
    case ProjectionKind::Isometric: pose = {c + normalize(Vec3{1, 1, 1}) * far_off, c, {0, 1, 0}, 0}; break;
    // The contract's cavalier(α) / cabinet(α) applied to the front view's left-handed coordinates
    // (z_v away from the viewer, as in the notes): projectors along ±(k cos α, k sin α, −1) in view
    // space, so the axis that recedes from the viewer is drawn at α with length k.
    case ProjectionKind::Cavalier: direction = {-portable_cos(alpha), -portable_sin(alpha), 1}; break;
    case ProjectionKind::Cabinet: direction = {-portable_cos(alpha) / 2, -portable_sin(alpha) / 2, 1}; break;
  }

  // A provisional camera gives the view transform; the window then fits the projected points.
  const Camera probe = perspective ? Camera::perspective(pose, 1, {-1, -1, 1, 1}, 1e-3 * r, 10 * r)
                                   : Camera::parallel(pose, {-1, -1, 1, 1}, -1, 1, direction);
  const Mat4& view = probe.view();
  const double d = probe.d();
  const Vec3 dir = probe.direction();
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (const Vec3& p : points) {
    const Vec3 v = apply_affine(view, p);
    const Vec2 w = perspective ? Vec2{v.x * d / v.z, v.y * d / v.z}
                               : Vec2{v.x - dir.x / dir.z * (v.z - d), v.y - dir.y / dir.z * (v.z - d)};
    x0 = std::min(x0, w.x);
    x1 = std::max(x1, w.x);
    y0 = std::min(y0, w.y);
    y1 = std::max(y1, w.y);
    z0 = std::min(z0, v.z);
    z1 = std::max(z1, v.z);
  }
  if (perspective && o.include_vanishing_points)
    for (const auto& vp : principal_vanishing_points(probe.view_plane_projection()).axis)
      if (vp) {
        x0 = std::min(x0, vp->x);
        x1 = std::max(x1, vp->x);
        y0 = std::min(y0, vp->y);
        y1 = std::max(y1, vp->y);
      }
  // Margin, then widen the short side to the raster's aspect so the picture is not stretched.
  const double scale = perspective ? r / (length(pose.target - pose.eye)) : r;
  double m = o.margin * std::max(x1 - x0, y1 - y0);
  if (!(m > 0)) m = 0.1 * scale;
  x0 -= m, x1 += m, y0 -= m, y1 += m;
  const double aspect = static_cast<double>(width) / height;
  double cw = x1 - x0, ch = y1 - y0;
  if (cw < ch * aspect) cw = ch * aspect;
  else ch = cw / aspect;
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const ViewWindow window{cx - cw / 2, cy - ch / 2, cx + cw / 2, cy + ch / 2};
  if (perspective) return Camera::perspective(pose, 1, window, z0 * 0.98, z1 * 1.02 + 1e-9 * r);
  const double pad = 0.02 * (z1 - z0) + 1e-6 * r;
  return Camera::parallel(pose, window, z0 - pad, z1 + pad, direction);
}

Camera wireframe_camera(ProjectionKind kind, std::span<const Vec3> points, int width, int height, const Camera* own,
                        const FramingOptions& framing) {
  if (own && (kind == ProjectionKind::Perspective || points.empty())) return *own;
  return frame_points(kind, points, width, height, framing);
}

std::optional<std::pair<double, double>> clip_segment(const ViewVolume& volume, Vec3 a, Vec3 b) {
  double t0 = 0, t1 = 1;
  for (const Plane& pl : volume.planes) {
    const double da = pl.signed_distance(a), db = pl.signed_distance(b);
    if (da < 0 && db < 0) return std::nullopt;  // wholly on the outside of this face
    // Entering (a outside) raises t0, leaving (b outside) lowers t1, at the crossing da/(da − db).
    if (da < 0) t0 = std::max(t0, da / (da - db));
    else if (db < 0) t1 = std::min(t1, da / (da - db));
    if (t0 > t1) return std::nullopt;
  }
  return std::pair{t0, t1};
}

WireframeRenderer::WireframeRenderer(Image& image, const Camera& camera)
    : image_(image), camera_(camera), projection_(camera.projection()), volume_(camera.view_volume_view()) {
  if (image.empty()) fail("wireframe: the target image is empty");
}

void WireframeRenderer::plot_line(int x0, int y0, int x1, int y1, Rgba color) {
  // The 2D stage's Bresenham (the contract's form, tie rule included); the segment was clipped to
  // the view volume in 3D already, so only the pixels of its rounded ends can fall outside.
  for (const Pixel p : bresenham_line({x0, y0}, {x1, y1}))
    if (image_.contains(p.x, p.y)) image_.at(p.x, p.y) = color;
}

bool WireframeRenderer::draw_segment(Vec3 a, Vec3 b, Rgba color) {
  ++stats_.segments;
  const Mat4& v = camera_.view();
  const Vec3 va = apply_affine(v, a), vb = apply_affine(v, b);  // view space
  const auto t = clip_segment(volume_, va, vb);
  if (!t) {
    ++stats_.rejected;
    return false;
  }
  if (t->first > 0 || t->second < 1) ++stats_.clipped;
  const Vec3 ca = va + (vb - va) * t->first, cb = va + (vb - va) * t->second;
  // View space → clip → NDC → raster (x right, y down).
  const Mat4& p = projection_;
  const int w = image_.width(), h = image_.height();
  auto raster = [&](Vec3 q) {
    const Vec3 n = apply_point(p, q);
    return Vec2{(n.x + 1) / 2 * w, (1 - n.y) / 2 * h};
  };
  // Inside the volume the raster point lies on the image up to round-off: clamp the pixel.
  auto pixel = [](double x, int n) { return std::clamp(static_cast<int>(std::floor(x)), 0, n - 1); };
  const Vec2 ra = raster(ca), rb = raster(cb);
  if (record_) {
    // The geometry stage's depth key: 1/w (w = z_v) under perspective, 1 − z_ndc otherwise.
    const bool persp = camera_.kind() == CameraProjection::Perspective;
    auto key = [&](Vec3 q) { return persp ? 1.0 / q.z : 1.0 - apply_point(p, q).z; };
    record_->push_back({ra, rb, key(ca), key(cb), color});
    return true;
  }
  plot_line(pixel(ra.x, w), pixel(ra.y, h), pixel(rb.x, w), pixel(rb.y, h), color);
  return true;
}

void WireframeRenderer::draw_polyline(std::span<const Vec3> pts, Rgba color, bool closed) {
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) draw_segment(pts[k], pts[k + 1], color);
  if (closed && pts.size() > 2) draw_segment(pts.back(), pts.front(), color);
}

void WireframeRenderer::draw_mesh(const Mesh& mesh, Rgba color) {
  for (const auto& e : unique_edges(mesh)) draw_segment(mesh.positions[e[0]], mesh.positions[e[1]], color);
}

void WireframeRenderer::draw_curve(const BezierCurve& curve, Rgba color, int segments) {
  const std::vector<Vec3> pts = curve.sample(std::max(segments, 1) + 1);
  draw_polyline(pts, color);
}

void WireframeRenderer::draw_control_polygon(const BezierCurve& curve, Rgba color) {
  draw_polyline(curve.control_points(), color);
}

void WireframeRenderer::draw_control_net(const BezierPatch& p, Rgba color) {
  for (int i = 0; i <= p.degree_u(); ++i)
    for (int j = 0; j <= p.degree_v(); ++j) {
      if (i < p.degree_u()) draw_segment(p.control(i, j), p.control(i + 1, j), color);
      if (j < p.degree_v()) draw_segment(p.control(i, j), p.control(i, j + 1), color);
    }
}

void WireframeRenderer::draw_raster_line(Vec2 a, Vec2 b, Rgba color) {
  // Liang–Barsky against the image rectangle [0, w) × [0, h) in continuous raster coordinates.
  const double w = image_.width(), h = image_.height();
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x, w - a.x, a.y, h - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return;
  }
  if (!std::isfinite(t0) || !std::isfinite(t1)) return;
  auto pixel = [](double x, int n) { return std::clamp(static_cast<int>(std::floor(x)), 0, n - 1); };
  const Vec2 ca{a.x + dx * t0, a.y + dy * t0}, cb{a.x + dx * t1, a.y + dy * t1};
  plot_line(pixel(ca.x, image_.width()), pixel(ca.y, image_.height()), pixel(cb.x, image_.width()),
            pixel(cb.y, image_.height()), color);
}

void WireframeRenderer::draw_marker(Vec2 p, Rgba color, int radius) {
  const double rr = radius;
  draw_raster_line({p.x - rr, p.y - rr}, {p.x + rr, p.y + rr}, color);
  draw_raster_line({p.x - rr, p.y + rr}, {p.x + rr, p.y - rr}, color);
}

namespace {
constexpr Rgba kAxisColor[3] = {{0.85f, 0.1f, 0.1f, 1}, {0.1f, 0.6f, 0.1f, 1}, {0.1f, 0.25f, 0.9f, 1}};
}  // namespace

void draw_vanishing_lines(WireframeRenderer& r, const Camera& camera, int width, int height, Vec3 lo, Vec3 hi) {
  const PrincipalVanishingPoints vp = camera.vanishing_points(width, height);
  const Rgba box{0.55f, 0.55f, 0.55f, 1};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int k = 0; k < 4; ++k) {
      // The four box edges parallel to axis a.
      Vec3 p = lo;
      p[static_cast<std::size_t>(b)] = (k & 1) ? hi[static_cast<std::size_t>(b)] : lo[static_cast<std::size_t>(b)];
      p[static_cast<std::size_t>(c)] = (k & 2) ? hi[static_cast<std::size_t>(c)] : lo[static_cast<std::size_t>(c)];
      Vec3 q = p;
      q[static_cast<std::size_t>(a)] = hi[static_cast<std::size_t>(a)];
      r.draw_segment(p, q, box);
      if (!vp.axis[static_cast<std::size_t>(a)]) continue;
      // In the picture the edge's line runs through the vanishing point: extend it there from
      // the end farther away.
      const auto rp = camera.world_to_raster(p, width, height), rq = camera.world_to_raster(q, width, height);
      if (!rp || !rq) continue;
      const Vec2 v = *vp.axis[static_cast<std::size_t>(a)];
      const Vec2 pp{rp->x, rp->y}, qq{rq->x, rq->y};
      r.draw_raster_line(length(pp - v) > length(qq - v) ? pp : qq, v, kAxisColor[a]);
    }
  }
}

void draw_vanishing_markers(WireframeRenderer& r, const Camera& camera, int width, int height) {
  const PrincipalVanishingPoints vp = camera.vanishing_points(width, height);
  for (int a = 0; a < 3; ++a)
    if (vp.axis[static_cast<std::size_t>(a)]) r.draw_marker(*vp.axis[static_cast<std::size_t>(a)], kAxisColor[a], 8);
}

Image render_wireframe(const Mesh& mesh, const Camera& camera, int width, int height, const WireframeOptions& o) {
  Image img(width, height, o.background);
  WireframeRenderer r(img, camera);
  r.draw_mesh(mesh, o.color);
  return img;
}

}  // namespace softgfx
