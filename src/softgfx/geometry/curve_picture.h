// Teaching pictures of the curves and surfaces of this folder, drawn with raster2d's Diagram: the
// curve, its control polygon and control points, and for a parameter the construction that
// evaluates it (de Casteljau's levels, de Boor's levels) with the point it gives.  A 2D curve (every
// z = 0) is drawn in its plane; anything 3D through the fixed isometric view from (1, 1, 1) with z
// up, x' = (y − x)/√2, y' = (2z − x − y)/√6.  Invariant: only what the library computes is drawn
// (the construction's points are BezierCurve::de_casteljau_levels / BSplineCurve::de_boor_trace).
#pragma once

#include <optional>
#include <utility>

#include <softgfx/geometry/bezier.h>
#include <softgfx/geometry/bezier_surface.h>
#include <softgfx/geometry/bspline.h>
#include <softgfx/geometry/hermite.h>
#include <softgfx/geometry/lagrange.h>
#include <softgfx/math/vec.h>
#include <softgfx/raster2d/canvas.h>
#include <softgfx/raster2d/diagram.h>

namespace softgfx {

// Evaluations a picture makes (for front ends that bound the work of a request): a curve is drawn
// through this many points, a patch as 2·kPatchPictureLines iso-parameter lines of
// kPatchPictureSamples points each (a B-spline: one polyline per non-empty knot span, so up to
// 2 more points per span).
inline constexpr int kCurvePictureSamples = 401;
inline constexpr int kPatchPictureLines = 9;
inline constexpr int kPatchPictureSamples = 49;

// The picture plane's point of p: (x, y) when `planar`, else the isometric view (z up) above.
Vec2 picture_point(Vec3 p, bool planar);

// Each picture is drawn on a Diagram (raster2d/diagram.h), whose canvas is the raster form and whose
// display list (Diagram::picture(), svg()) the vector form of the same drawing; the *_picture
// functions give the canvas alone.  Every item carries its SVG class: "curve" (each polyline a
// chain of <line> segments), "control-polygon" ("control-net" for a patch), "control-point" (one
// <circle> each), "point" (P(at)), "level-r" (construction level r), "knot", "handle",
// "iso-line".
Diagram bezier_diagram(const BezierCurve& curve, std::optional<double> at, int side = 512);
Diagram bspline_diagram(const BSplineCurve& curve, std::optional<double> at, int side = 512);
Diagram hermite_diagram(const HermiteCurve& curve, std::optional<double> at, int side = 512);
Diagram lagrange_diagram(const LagrangePolynomial& poly, std::optional<double> at, int side = 512);
Diagram bezier_patch_diagram(const BezierPatch& patch, std::optional<std::pair<double, double>> at, int side = 512);

// The curve (blue), control polygon (grey), control points (red); with `at`, de Casteljau's levels
// r = 1..n − 1 (one colour per level) and P(at) (black).
Canvas bezier_picture(const BezierCurve& curve, std::optional<double> at, int side = 512);
// The same for a B-spline, with the points C(t_i) of its distinct knots in the domain marked
// (teal); `at` is the normalised T ∈ [0, 1] and the construction de Boor's levels r = 1..K − 1.
// Each span is drawn on its own, so a discontinuity (a knot of multiplicity K + 1) is not bridged.
Canvas bspline_picture(const BSplineCurve& curve, std::optional<double> at, int side = 512);
// The segment, its end points and its tangents drawn at a third of their length (the handles
// P0 + T0/3 and P1 − T1/3 of the equivalent cubic Bezier curve), and P(at).
Canvas hermite_picture(const HermiteCurve& curve, std::optional<double> at, int side = 512);
// y(x) over [min x_i, max x_i] (widened to include `at`), the nodes, and the point (at, y(at)).
Canvas lagrange_picture(const LagrangePolynomial& poly, std::optional<double> at, int side = 512);
// The patch as iso-parameter lines u = i/8 and v = j/8 (blue), the control net (grey), the control
// points (red) and, with `at` = (u, v), P(u, v) (black), always in the isometric view.
Canvas bezier_patch_picture(const BezierPatch& patch, std::optional<std::pair<double, double>> at, int side = 512);

}  // namespace softgfx
