// Form factors between planar convex polygons ("factorul de formă" of the notes' radiosity
// chapter): F_ij = (1/A_i) ∫_{A_i} ∫_{A_j} cos θ_i cos θ_j / (π r²) dA_j dA_i, the fraction of the
// energy leaving patch i that reaches patch j.  The differential-area-to-polygon factor is
// Lambert's contour formula (Nusselt's analogue in closed form, Baum et al. 1989):
//   F_{dA→A} = 1/(2π) Σ_k β_k · n · (R_k × R_{k+1}) / |R_k × R_{k+1}|,
// R_k the vectors from the point to the polygon's vertices, β_k the angle between R_k and R_{k+1};
// exact for a polygon wholly in front of the point's tangent plane, so the polygon is clipped to
// that half-space first.  Area to area integrates it over the source with tanh-sinh quadrature
// (Takahasi & Mori 1974), which keeps its accuracy at the source's edges, where the integrand has
// the logarithmic singularity of patches sharing an edge.
// Invariants: polygons are counterclockwise seen from their front (normal by the right-hand rule);
// a receiver seen from behind, or a source point behind the receiver's plane, gives 0.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include <softgfx/math/vec.h>

namespace softgfx::radiosity {

// A quadrilateral patch, counterclockwise seen from its front (the contract's QUAD).
using Quad = std::array<Vec3, 4>;

// Newell's normal (unit; zero for a degenerate polygon), area and area centroid of a planar polygon.
Vec3 polygon_normal(std::span<const Vec3> poly);
double polygon_area(std::span<const Vec3> poly);
Vec3 polygon_centroid(std::span<const Vec3> poly);

// Checks that `quad` is a usable patch: coordinates within ±10^6, no two vertices equal, planar
// (every vertex within 10^-6 of the polygon's size from its mean plane), strictly convex
// (counterclockwise about its Newell normal, no reflex or straight corner) and of nonzero area.
// Throws an Error naming `what` ("--from") and the failed condition.
void check_quad(const Quad& quad, std::string_view what);

// The part of convex `poly` with (p − origin)·normal ≥ 0 (Sutherland–Hodgman, one plane).
std::vector<Vec3> clip_to_half_space(std::span<const Vec3> poly, Vec3 origin, Vec3 normal);

// F from the differential area at `x` with unit normal `n` to the convex polygon `poly`: Lambert's
// contour formula over the part of `poly` in front of the tangent plane.  0 when x is not in
// front of poly's own plane (its back is turned to x).
double point_polygon_form_factor(Vec3 x, Vec3 n, std::span<const Vec3> poly);

// F from the differential area at the centroid of `from` (normal of `from`) to `to`.
double point_form_factor(std::span<const Vec3> from, std::span<const Vec3> to);

// F from polygon `from` to polygon `to`, area to area: the contour formula integrated over the
// part of `from` in front of `to`'s plane (the rest sees only `to`'s back), by tanh-sinh quadrature
// refined until two levels agree to about 1e-13.
double analytic_form_factor(std::span<const Vec3> from, std::span<const Vec3> to);

// Points spread over a convex polygon for the sampled methods: an s × s grid of cells of the
// bilinear map of its first four vertices (a triangle repeats its last vertex), one point per
// cell (at its centre, or jittered within it by `jitter` ∈ [0,1)² pairs), each weighted by the
// area of its cell.  The weights sum to the polygon's area.
struct SamplePoint {
  Vec3 position;
  double weight = 0;
};
std::vector<SamplePoint> quad_sample_points(const Quad& quad, int s, std::span<const Vec2> jitter = {});

}  // namespace softgfx::radiosity
