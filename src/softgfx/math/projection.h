// Planar geometric projections as 4×4 homogeneous matrices (the notes' "transformări de
// proiecție").  Perspective: projectors meet at a centre; parallel: they share a direction.
// Results are compared after the homogeneous division; projections onto the plane z = 0 give
// z' = 0, view_plane(d) gives z' = d.  Also the axonometric family (isometric, dimetric,
// trimetric from the axis foreshortenings), oblique projections at any angle and ratio, and the
// principal vanishing points ("puncte de convergență principale") of a perspective view.
#pragma once

#include <array>
#include <optional>

#include <softgfx/math/mat.h>
#include <softgfx/util/enum_names.h>

namespace softgfx {

// Centre (0, 0, −d), plane z = 0: x' = x·d/(z + d), the notes' M_pr with last row [0, 0, 1/d, 1].
Mat4 perspective(double d);
// Centre C = (xc, yc, zc), plane z = 0: x' = (xc·z − zc·x)/(z − zc); zc = 0 is an error.
Mat4 perspective_center(Vec3 c);
// Centre at the origin, plane z = d: x' = x·d/z (the viewing system's projection).
Mat4 view_plane(double d);
// Along the direction (a, b, c) onto z = 0: x' = x − (a/c)·z; c = 0 is an error.
Mat4 parallel(Vec3 dir);
// Oblique projections at angle α on the plane: cavalier keeps receding lengths, cabinet halves them.
Mat4 cavalier(double alpha_deg);
Mat4 cabinet(double alpha_deg);
// Orthographic view from (1,1,1) with y up: x' = (x − z)/√2, y' = (−x + 2y − z)/√6, z' = 0.
Mat4 isometric();
// Orthographic views onto the principal planes, each seen from the positive axis with the
// picture's x to the right and y up: front (from +z: x, y), top (from +y: x, −z), side (from +x: −z, y).
Mat4 orthographic_front();
Mat4 orthographic_top();
Mat4 orthographic_side();

// --- Axonometric projections (orthographic, the plane perpendicular to no principal axis) ---

// The orthographic view from the direction `toward_viewer` (any length, not zero): the picture's
// x axis is r = normalize(up × n), its y axis u = n × r (n = normalize(toward_viewer)), so
// x' = r·p, y' = u·p, z' = 0.  From (1,1,1) with up (0,1,0) this is exactly isometric().  When n is
// parallel to `up` the picture's up is taken as −z (the convention of orthographic_top()).
Mat4 orthographic_view(Vec3 toward_viewer, Vec3 up = {0, 1, 0});

// Axonometric projection from the foreshortening ratios fx : fy : fz of the three unit axes (their
// projected lengths, up to one common scale).  An orthographic projection foreshortens the axes by
// f_i = sqrt(1 − n_i²) for the unit view direction n, so f_x² + f_y² + f_z² = 2: the ratios are
// scaled to that sum and n_i = sqrt(1 − f_i²) is taken in the positive octant (seen from +x, +y,
// +z, y up).  Equal ratios give the isometric view; two equal, dimetric; none, trimetric.  Ratios
// no projection can realise (a scaled f_i > 1, e.g. 1 : 0.1 : 0.1) are an error.
Mat4 axonometric(double fx, double fy, double fz);
// Dimetric: the x and y axes equally foreshortened, z by `ratio` times as much (0 ≤ ratio ≤ √2);
// ratio 1/2 is the draughtsman's 1 : 1 : 1/2 dimetric.
Mat4 dimetric(double ratio);
inline Mat4 trimetric(double fx, double fy, double fz) { return axonometric(fx, fy, fz); }

// The projected lengths of the unit axes e_x, e_y, e_z under a parallel projection `m` (in the
// picture plane x', y'): 1 for an axis parallel to the plane, √(2/3) for each axis of isometric().
Vec3 axis_foreshortening(const Mat4& m);

enum class AxonometricKind { NotAxonometric, Isometric, Dimetric, Trimetric };
inline constexpr EnumName<AxonometricKind> kAxonometricKindNames[] = {{AxonometricKind::NotAxonometric, "not axonometric"},
                                                               {AxonometricKind::Isometric, "isometric"},
                                                               {AxonometricKind::Dimetric, "dimetric"},
                                                               {AxonometricKind::Trimetric, "trimetric"}};
// Classifies an orthographic projection onto z = 0 by its foreshortenings (tolerance 1e-9):
// NotAxonometric when one axis is perpendicular to the plane (front, top, side views).
AxonometricKind classify_axonometric(const Mat4& m);
const char* to_string(AxonometricKind k);

// --- Oblique projections ---

// Parallel projection onto z = 0 along (ratio·cos α, ratio·sin α, −1): the receding unit axis e_z
// is drawn at angle α to the picture's x axis with length `ratio` (the projectors meet the plane at
// arctan(1/ratio)).  cavalier(α) = oblique(α, 1), cabinet(α) = oblique(α, 1/2).  ratio > 0.
Mat4 oblique(double alpha_deg, double ratio);

// --- Vanishing points ---

// The vanishing point of the lines with direction `dir` under the projective map `m` (3D → a
// plane, read as x', y' after the division): the image of the point at infinity (dir, 0).  Lines
// parallel to the projection plane (w' = 0 within a tolerance relative to m's last row) do not
// converge: nullopt.  Under a parallel projection no direction has a vanishing point.
std::optional<Vec2> vanishing_point(const Mat4& m, Vec3 dir);

// The principal vanishing points (of the world axes x, y, z) and the notes' classification of a
// perspective by their number: 1-, 2- or 3-point perspective; 0 for a parallel projection.
struct PrincipalVanishingPoints {
  std::array<std::optional<Vec2>, 3> axis;  // [0] for lines parallel to Ox, [1] Oy, [2] Oz
  int count() const { return (axis[0] ? 1 : 0) + (axis[1] ? 1 : 0) + (axis[2] ? 1 : 0); }
};
PrincipalVanishingPoints principal_vanishing_points(const Mat4& m);

}  // namespace softgfx
