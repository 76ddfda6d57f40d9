#include <softgfx/raster2d/path2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <softgfx/math/portable_atan2.h>
#include <softgfx/math/portable_hypot.h>
#include <softgfx/math/portable_tan.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/util/error.h>

namespace softgfx {
namespace {

Vec2 apply(const Mat3& m, Vec2 p) {
  return {m.m[0][0] * p.x + m.m[0][1] * p.y + m.m[0][2], m.m[1][0] * p.x + m.m[1][1] * p.y + m.m[1][2]};
}

// Distance of q from the line through a and b (from a when a = b).
double dist_to_chord(Vec2 a, Vec2 b, Vec2 q) {
  const Vec2 d = b - a, v = q - a;
  const double len = portable_hypot(d.x, d.y);
  if (len == 0) return portable_hypot(v.x, v.y);
  return std::fabs(d.x * v.y - d.y * v.x) / len;
}

constexpr int kMaxDepth = 16;

void flatten_cubic(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tol, int depth, std::vector<Vec2>& out) {
  // Flat enough when both inner control points are within tol of the chord (the curve lies in
  // their convex hull).
  if (depth >= kMaxDepth || std::max(dist_to_chord(p0, p3, p1), dist_to_chord(p0, p3, p2)) <= tol) {
    out.push_back(p3);
    return;
  }
  // de Casteljau at t = 1/2.
  const Vec2 a = (p0 + p1) * 0.5, b = (p1 + p2) * 0.5, c = (p2 + p3) * 0.5;
  const Vec2 d = (a + b) * 0.5, e = (b + c) * 0.5, m = (d + e) * 0.5;
  flatten_cubic(p0, a, d, m, tol, depth + 1, out);
  flatten_cubic(m, e, c, p3, tol, depth + 1, out);
}

void flatten_quad(Vec2 p0, Vec2 p1, Vec2 p2, double tol, int depth, std::vector<Vec2>& out) {
  if (depth >= kMaxDepth || dist_to_chord(p0, p2, p1) <= tol) {
    out.push_back(p2);
    return;
  }
  const Vec2 a = (p0 + p1) * 0.5, b = (p1 + p2) * 0.5, m = (a + b) * 0.5;
  flatten_quad(p0, a, m, tol, depth + 1, out);
  flatten_quad(m, b, p2, tol, depth + 1, out);
}

}  // namespace

void Path2::move_to(Vec2 p) {
  cmds_.push_back({PathCommand::Op::Move, {p, {}, {}}});
  current_ = start_ = p;
  has_current_ = true;
}

void Path2::line_to(Vec2 p) {
  if (!has_current_) move_to(current_);
  cmds_.push_back({PathCommand::Op::Line, {p, {}, {}}});
  current_ = p;
}

void Path2::quad_to(Vec2 c, Vec2 p) {
  if (!has_current_) move_to(current_);
  cmds_.push_back({PathCommand::Op::Quad, {c, p, {}}});
  current_ = p;
}

void Path2::cubic_to(Vec2 c1, Vec2 c2, Vec2 p) {
  if (!has_current_) move_to(current_);
  cmds_.push_back({PathCommand::Op::Cubic, {c1, c2, p}});
  current_ = p;
}

void Path2::close() {
  if (!has_current_) return;
  cmds_.push_back({PathCommand::Op::Close, {}});
  current_ = start_;
}

void Path2::arc_to(double rx, double ry, double phi_deg, bool large_arc, bool sweep, Vec2 p) {
  const Vec2 p0 = current_;
  if (p0 == p) return;  // F.6.2: identical end points omit the arc
  rx = std::fabs(rx);
  ry = std::fabs(ry);
  if (rx == 0 || ry == 0) {
    line_to(p);
    return;
  }
  const double phi = phi_deg * std::numbers::pi / 180;
  const double cph = portable_cos(phi), sph = portable_sin(phi);
  // F.6.5.1: (x1', y1') = R(−φ)·((p0 − p)/2).
  const Vec2 h = (p0 - p) * 0.5;
  const double x1 = cph * h.x + sph * h.y, y1 = -sph * h.x + cph * h.y;
  // F.6.6: scale the radii up when no ellipse of these radii joins the points.
  const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) {
    const double s = std::sqrt(lambda);
    rx *= s;
    ry *= s;
  }
  // F.6.5.2: the centre in the rotated frame.
  const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  double coef = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (large_arc == sweep) coef = -coef;
  const double cxp = coef * rx * y1 / ry, cyp = -coef * ry * x1 / rx;
  // F.6.5.3: the centre, F.6.5.5–6: start angle θ1 and sweep Δθ.
  const Vec2 mid = (p0 + p) * 0.5;
  const Vec2 c{cph * cxp - sph * cyp + mid.x, sph * cxp + cph * cyp + mid.y};
  auto angle = [](double ux, double uy, double vx, double vy) { return portable_atan2(ux * vy - uy * vx, ux * vx + uy * vy); };
  const double ux = (x1 - cxp) / rx, uy = (y1 - cyp) / ry, vx = (-x1 - cxp) / rx, vy = (-y1 - cyp) / ry;
  const double theta1 = angle(1, 0, ux, uy);
  double dtheta = angle(ux, uy, vx, vy);
  if (!sweep && dtheta > 0) dtheta -= 2 * std::numbers::pi;
  if (sweep && dtheta < 0) dtheta += 2 * std::numbers::pi;
  // Cubics of at most 90° each: the control arm length k = 4/3·tan(Δ/4) of a unit circle arc.
  const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(dtheta) / (std::numbers::pi / 2) - 1e-9)));
  const double d = dtheta / n, k = 4.0 / 3.0 * portable_tan(d / 4);
  auto on_ellipse = [&](double t) {
    const double ex = rx * portable_cos(t), ey = ry * portable_sin(t);
    return Vec2{c.x + cph * ex - sph * ey, c.y + sph * ex + cph * ey};
  };
  auto derivative = [&](double t) {
    const double ex = -rx * portable_sin(t), ey = ry * portable_cos(t);
    return Vec2{cph * ex - sph * ey, sph * ex + cph * ey};
  };
  double t = theta1;
  for (int i = 0; i < n; ++i) {
    const double t2 = t + d;
    const Vec2 a = on_ellipse(t), b = i + 1 == n ? p : on_ellipse(t2);
    cubic_to(a + derivative(t) * k, b - derivative(t2) * k, b);
    t = t2;
  }
}

Path2 Path2::transformed(const Mat3& m) const {
  Path2 r = *this;
  for (PathCommand& c : r.cmds_)
    for (Vec2& q : c.p) q = apply(m, q);
  r.current_ = apply(m, current_);
  r.start_ = apply(m, start_);
  return r;
}

void Path2::transform_into(const Mat3& m, Path2& out) const {
  out.cmds_.resize(cmds_.size());
  for (std::size_t i = 0; i < cmds_.size(); ++i) {
    const PathCommand& c = cmds_[i];
    PathCommand& o = out.cmds_[i];
    o.op = c.op;
    for (int k = 0; k < 3; ++k) o.p[k] = apply(m, c.p[k]);
  }
  out.current_ = apply(m, current_);
  out.start_ = apply(m, start_);
  out.has_current_ = has_current_;
}

namespace {

// Whether the points all lie beyond one side of the view.
bool outside(const FlattenOptions& o, std::initializer_list<Vec2> pts) {
  bool left = true, right = true, below = true, above = true;
  for (const Vec2& p : pts) {
    left = left && p.x < o.view.xmin;
    right = right && p.x > o.view.xmax;
    below = below && p.y < o.view.ymin;
    above = above && p.y > o.view.ymax;
  }
  return left || right || below || above;
}

}  // namespace

void flatten(const Path2& path, const FlattenOptions& opt, std::vector<Polyline>& out) {
  const double tol = opt.tolerance;
  std::size_t total = 0;  // points added by this call
  Polyline cur;
  bool open = false;     // a subpath is being built
  bool drawn = false;    // it has a drawing command (a lone move-to is not stroked)
  Vec2 pen{}, start{};
  auto finish = [&]() {
    if (open && drawn) out.push_back(std::move(cur));
    cur = Polyline{};
    open = drawn = false;
  };
  auto begin = [&]() {
    if (!open) {
      cur.points.push_back(pen);
      open = true;
    }
    drawn = true;
  };
  for (const PathCommand& c : path.commands()) {
    const std::size_t before = cur.points.size();
    switch (c.op) {
      case PathCommand::Op::Move:
        finish();
        pen = start = c.p[0];
        cur.points.push_back(pen);
        open = true;
        break;
      case PathCommand::Op::Line:
        begin();
        cur.points.push_back(c.p[0]);
        pen = c.p[0];
        break;
      case PathCommand::Op::Quad:
        begin();
        if (opt.cull && outside(opt, {pen, c.p[0], c.p[1]})) cur.points.push_back(c.p[1]);
        else flatten_quad(pen, c.p[0], c.p[1], tol, 0, cur.points);
        pen = c.p[1];
        break;
      case PathCommand::Op::Cubic:
        begin();
        if (opt.cull && outside(opt, {pen, c.p[0], c.p[1], c.p[2]})) cur.points.push_back(c.p[2]);
        else flatten_cubic(pen, c.p[0], c.p[1], c.p[2], tol, 0, cur.points);
        pen = c.p[2];
        break;
      case PathCommand::Op::Close:
        // "M x,y Z" is a zero-length closed subpath (it gets caps), so a close counts as drawing.
        begin();
        cur.closed = true;
        finish();
        pen = start;  // drawing may continue from the subpath's start without a new move-to
        break;
    }
    total += cur.points.size() > before ? cur.points.size() - before : 0;
    if (total > opt.max_points)
      fail("the drawing flattens to more than " + std::to_string(opt.max_points) + " points");
  }
  finish();
}

std::size_t flatten_reuse(const Path2& path, const FlattenOptions& opt, std::vector<Polyline>& pool) {
  // flatten() step for step, with the polylines written into the pool's slots in turn (each
  // slot's points cleared, keeping its capacity).
  const double tol = opt.tolerance;
  std::size_t total = 0;  // points added by this call
  std::size_t n = 0;      // finished polylines
  auto take = [&]() -> Polyline& {
    if (pool.size() <= n) pool.emplace_back();
    Polyline& l = pool[n];
    l.points.clear();
    l.closed = false;
    return l;
  };
  Polyline* cur = &take();
  bool open = false;
  bool drawn = false;
  Vec2 pen{}, start{};
  auto finish = [&]() {
    if (open && drawn) ++n;
    cur = &take();
    open = drawn = false;
  };
  auto begin = [&]() {
    if (!open) {
      cur->points.push_back(pen);
      open = true;
    }
    drawn = true;
  };
  for (const PathCommand& c : path.commands()) {
    const std::size_t before = cur->points.size();
    switch (c.op) {
      case PathCommand::Op::Move:
        finish();
        pen = start = c.p[0];
        cur->points.push_back(pen);
        open = true;
        break;
      case PathCommand::Op::Line:
        begin();
        cur->points.push_back(c.p[0]);
        pen = c.p[0];
        break;
      case PathCommand::Op::Quad:
        begin();
        if (opt.cull && outside(opt, {pen, c.p[0], c.p[1]})) cur->points.push_back(c.p[1]);
        else flatten_quad(pen, c.p[0], c.p[1], tol, 0, cur->points);
        pen = c.p[1];
        break;
      case PathCommand::Op::Cubic:
        begin();
        if (opt.cull && outside(opt, {pen, c.p[0], c.p[1], c.p[2]})) cur->points.push_back(c.p[2]);
        else flatten_cubic(pen, c.p[0], c.p[1], c.p[2], tol, 0, cur->points);
        pen = c.p[2];
        break;
      case PathCommand::Op::Close:
        begin();
        cur->closed = true;
        finish();
        pen = start;
        break;
    }
    total += cur->points.size() > before ? cur->points.size() - before : 0;
    if (total > opt.max_points)
      fail("the drawing flattens to more than " + std::to_string(opt.max_points) + " points");
  }
  if (open && drawn) ++n;
  return n;
}

double max_stretch(const Mat3& m) {
  // Largest singular value of [[a, b], [c, d]]: sqrt of the largest eigenvalue of AᵀA.
  const double a = m.m[0][0], b = m.m[0][1], c = m.m[1][0], d = m.m[1][1];
  const double p = a * a + c * c, q = a * b + c * d, r = b * b + d * d;
  const double tr = p + r, disc = std::sqrt(std::max(0.0, (p - r) * (p - r) + 4 * q * q));
  return std::sqrt(0.5 * (tr + disc));
}

}  // namespace softgfx
