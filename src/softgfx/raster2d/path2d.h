// 2D paths: subpaths of straight segments and quadratic/cubic Bézier curves (the SVG path
// model: M, L, Q, C, Z; arcs and the smooth forms are converted on the way in), their affine
// transformation (a Bézier's control points transform with the curve), and adaptive flattening
// into polylines by de Casteljau subdivision until every curve piece lies within a tolerance of
// its chord.
#pragma once

#include <cstddef>
#include <vector>

#include <softgfx/math/mat.h>
#include <softgfx/math/transform2d.h>
#include <softgfx/math/vec.h>

namespace softgfx {

struct PathCommand {
  enum class Op { Move, Line, Quad, Cubic, Close };
  Op op = Op::Move;
  Vec2 p[3]{};  // Move/Line: p[0]; Quad: control p[0], end p[1]; Cubic: p[0], p[1], end p[2]
};

class Path2 {
 public:
  void move_to(Vec2 p);
  void line_to(Vec2 p);
  void quad_to(Vec2 c, Vec2 p);
  void cubic_to(Vec2 c1, Vec2 c2, Vec2 p);
  // The SVG elliptical arc from the current point to p (radii rx, ry, x-axis rotation φ in
  // degrees, large-arc and sweep flags), as at most four cubics per full turn (W3C SVG 1.1
  // implementation notes F.6.5: endpoint to centre parameterisation, radii scaled up when too
  // small, F.6.6).  Zero radii give a straight line.
  void arc_to(double rx, double ry, double phi_deg, bool large_arc, bool sweep, Vec2 p);
  void close();
  // Room for n commands (a shape whose command count is known allocates once).
  void reserve(std::size_t n) { cmds_.reserve(n); }

  bool empty() const { return cmds_.empty(); }
  std::size_t size() const { return cmds_.size(); }
  const std::vector<PathCommand>& commands() const { return cmds_; }
  // The current point (the end of the last command; the subpath start after a close).
  Vec2 current() const { return current_; }
  bool has_current() const { return has_current_; }

  Path2 transformed(const Mat3& m) const;
  // The same into `out`, reusing its storage (no allocation once it has grown).
  void transform_into(const Mat3& m, Path2& out) const;

 private:
  std::vector<PathCommand> cmds_;
  Vec2 current_{}, start_{};
  bool has_current_ = false;
};

struct Polyline {
  std::vector<Vec2> points;
  bool closed = false;  // ended by a close command
};

struct FlattenOptions {
  double tolerance = 0.2;
  // With a view rectangle, a curve whose control points all lie outside it on one side is replaced
  // by its chord: the area and crossings it adds inside the view are the same.
  bool cull = false;
  Rect2 view{};
  // More points than this over the whole call is an Error (a bound on memory).
  std::size_t max_points = static_cast<std::size_t>(-1);
};

// Flattens every subpath; curves are subdivided until the control points lie within the
// tolerance of the chord (and at most 2^16 pieces per curve).  A lone move-to is no subpath;
// "M p Z" gives a one-point closed polyline (strokes with round or square caps draw it).  Appends
// to `out`.
void flatten(const Path2& path, const FlattenOptions& opt, std::vector<Polyline>& out);
inline void flatten(const Path2& path, double tolerance, std::vector<Polyline>& out) {
  FlattenOptions o;
  o.tolerance = tolerance;
  flatten(path, o, out);
}

// flatten() into the first slots of `pool`, reusing their storage (the pool only grows): returns
// the number of polylines, pool[0 .. n); the slots beyond n hold nothing of this call.  The same
// polylines and errors as flatten(), without an allocation per subpath once the pool has grown.
std::size_t flatten_reuse(const Path2& path, const FlattenOptions& opt, std::vector<Polyline>& pool);

// Largest factor by which the linear part of `m` stretches a length (its largest singular value).
double max_stretch(const Mat3& m);

}  // namespace softgfx
