// Form factors by ray casting with Malley's method: from a differential area, rays distributed
// with density cos θ / π over the hemisphere (uniform points on the unit disk lifted onto it) hit
// a polygon with probability exactly F_{dA→A}, so the fraction of hits estimates F without bias.
// Samples are stratified and deterministic: Kensler's correlated multi-jittered patterns
// (trace/sampling.h) seeded by the sample point's index, so a result never changes between runs.
// Invariants: rays hit only the front of the target (its back gives 0); the estimate lies in [0, 1].
#pragma once

#include <span>

#include <softgfx/math/vec.h>
#include <softgfx/radiosity/form_factor.h>

namespace softgfx::radiosity {

// Does the ray x + t·d (t > 0) hit the front of convex polygon `poly`?
bool ray_hits_front(Vec3 x, Vec3 d, std::span<const Vec3> poly);

// F from the differential area at x (unit normal n) to `poly` by rays × rays stratified rays;
// `seed` picks the pattern.
double ray_point_form_factor(Vec3 x, Vec3 n, std::span<const Vec3> poly, int rays, unsigned seed);

// F from quad `from` to `to`: rays × rays rays from each of samples × samples jittered points
// spread over `from`, averaged with the cells' areas as weights; with `point`, from the centroid.
double ray_form_factor(const Quad& from, const Quad& to, int rays, int samples, bool point);

}  // namespace softgfx::radiosity
