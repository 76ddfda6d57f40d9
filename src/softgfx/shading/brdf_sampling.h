// Importance sampling of the BRDF's lobes (brdf.h): for each model a direction l drawn from a
// density close to f(l, v)·(n·l), and that density (per unit solid angle) as a function.
//   Lambert:            cosine-weighted hemisphere (Malley), p(l) = (n·l)/π;
//   Phong:              the lobe about the mirror direction r of v, p(l) = (n+1)/(2π) (r·l)^n;
//   Blinn:              h from (n+1)/(2π) (n·h)^n, then l = 2(v·h)h − v;
//   Cook–Torrance:      h from Beckmann's D(h)(n·h) (Walter et al. 2007, eq. 28–29), l reflected;
//   Ward:               Ward 1992, §5 (φ_h, θ_h as published, the quadrant of φ kept);
//   Ashikhmin–Shirley:  Ashikhmin & Shirley 2000, eq. 9–10.
// A half-vector density becomes a direction density by p(l) = p(h)/(4 (v·h)) (the Jacobian of
// the reflection l = 2(v·h)h − v).  Invariants: sample(u).pdf = pdf(sample(u).l) wherever the
// sample is valid (pdf > 0); a half vector with v·h ≤ 0, or a direction below the surface
// (n·l ≤ 0, where f = 0), gives no sample (pdf 0), so the valid samples' density integrates to at
// most 1 over the hemisphere (and p(l) stays bounded: the 1/(v·h) of l → −v is excluded);
// v unit with n·v > 0.
// The renderers do not sample BRDFs: the ray tracer is Whitted's (mirror and refracted rays,
// lights sampled by area) and radiosity is diffuse; these routines are the interface a path
// tracer would use, tested by chi-square goodness of fit (brdf_sampling_test.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <softgfx/shading/brdf.h>

namespace softgfx {

// A sampled direction and its density per unit solid angle (0: no sample).
template <typename T> struct DirectionSample {
  Vec3T<T> l;
  T pdf = 0;
};

// Two unit vectors completing the unit vector n to a right-handed orthonormal
// basis (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
template <typename T> inline void orthonormal_basis(Vec3T<T> n, Vec3T<T>& b1, Vec3T<T>& b2) {
  const T sign = std::copysign(T(1), n.z);
  const T a = T(-1) / (sign + n.z);
  const T b = n.x * n.y * a;
  b1 = Vec3T<T>(T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = Vec3T<T>(b, sign + n.y * n.y * a, -n.y);
}

// The direction at polar cosine c and azimuth φ about the unit axis z, (x, y) completing it.
template <typename T> inline Vec3T<T> direction_about(Vec3T<T> x, Vec3T<T> y, Vec3T<T> z, T cos_theta, T phi) {
  const T s = std::sqrt(std::max(T(0), T(1) - cos_theta * cos_theta));
  return x * (s * std::cos(phi)) + y * (s * std::sin(phi)) + z * cos_theta;
}

// ---- Lambert ------------------------------------------------------------------------------------

// Malley's method: a uniform point of the unit disc (r = √u1, φ = 2πu2) lifted to the hemisphere.
template <typename T> inline DirectionSample<T> sample_cosine_hemisphere(const ShadingFrame<T>& fr, Vec2T<T> u) {
  Vec3T<T> x, y;
  orthonormal_basis(fr.n, x, y);
  const T cos_theta = std::sqrt(T(1) - u.x);
  DirectionSample<T> s;
  s.l = direction_about(x, y, fr.n, cos_theta, T(2) * std::numbers::pi_v<T> * u.y);
  s.pdf = cos_theta / std::numbers::pi_v<T>;
  return s;
}
template <typename T> inline T cosine_hemisphere_pdf(const ShadingFrame<T>& fr, Vec3T<T> l) {
  const T c = dot(fr.n, l);
  return c > T(0) ? c / std::numbers::pi_v<T> : T(0);
}

// ---- Half-vector densities p(h) of the microfacet-style lobes -----------------------------------

namespace brdf_detail {

// p(h) for model M at the unit half vector h (n·h > 0), per unit solid angle of h.
template <ReflectionModel M, typename T> inline T half_vector_pdf(const SurfaceParams<T>& s, const ShadingFrame<T>& fr, Vec3T<T> h) {
  const T pi = std::numbers::pi_v<T>;
  const T c = dot(fr.n, h);
  if (!(c > T(0))) return T(0);
  if constexpr (M == ReflectionModel::Blinn) {
    return (s.shininess + T(1)) / (T(2) * pi) * std::pow(c, s.shininess);
  } else if constexpr (M == ReflectionModel::CookTorrance) {
    return beckmann_d(c, s.roughness) / pi * c;  // Beckmann's D normalised (∫D (n·h) dω = 1) is CT's D / π
  } else if constexpr (M == ReflectionModel::Ward) {
    const Vec3T<T> t = fr.tangent(), b = cross(fr.n, t);
    const T xt = dot(h, t) / s.alpha_x, yb = dot(h, b) / s.alpha_y;
    return std::exp(-(xt * xt + yb * yb) / (c * c)) / (pi * s.alpha_x * s.alpha_y * c * c * c);
  } else {  // Ashikhmin–Shirley
    const Vec3T<T> t = fr.tangent(), b = cross(fr.n, t);
    const T ht = dot(h, t), hb = dot(h, b), s2 = ht * ht + hb * hb;
    const T e = s2 > T(0) ? (s.nu * ht * ht + s.nv * hb * hb) / s2 : s.nu;
    return std::sqrt((s.nu + T(1)) * (s.nv + T(1))) / (T(2) * pi) * std::pow(c, e);
  }
}

// A half vector (local polar cosine, azimuth about (t, b, n)) drawn from p(h).
template <ReflectionModel M, typename T> inline Vec3T<T> sample_half_vector(const SurfaceParams<T>& s, const ShadingFrame<T>& fr, Vec2T<T> u) {
  const T two_pi = T(2) * std::numbers::pi_v<T>;
  T cos_theta = 1, phi = two_pi * u.y;
  if constexpr (M == ReflectionModel::Blinn) {
    cos_theta = std::pow(T(1) - u.x, T(1) / (s.shininess + T(1)));
  } else if constexpr (M == ReflectionModel::CookTorrance) {
    const T tan2 = -s.roughness * s.roughness * std::log(T(1) - u.x);  // Walter et al. eq. 28
    cos_theta = T(1) / std::sqrt(T(1) + tan2);
  } else if constexpr (M == ReflectionModel::Ward) {
    // φ_h = atan(αy/αx · tan 2πu2) in 2πu2's quadrant; tan²θ_h = −ln u1 / (cos²φ/αx² + sin²φ/αy²)
    phi = std::atan2(s.alpha_y * std::sin(two_pi * u.y), s.alpha_x * std::cos(two_pi * u.y));
    const T cp = std::cos(phi) / s.alpha_x, sp = std::sin(phi) / s.alpha_y;
    const T tan2 = -std::log(T(1) - u.x) / (cp * cp + sp * sp);
    cos_theta = T(1) / std::sqrt(T(1) + tan2);
  } else {  // Ashikhmin–Shirley: φ = atan(√((nu+1)/(nv+1)) tan ψ), ψ = 2πu2 (its quadrant kept)
    phi = std::atan2(std::sqrt(s.nu + T(1)) * std::sin(two_pi * u.y), std::sqrt(s.nv + T(1)) * std::cos(two_pi * u.y));
    const T cp = std::cos(phi), sp = std::sin(phi);
    cos_theta = std::pow(T(1) - u.x, T(1) / (s.nu * cp * cp + s.nv * sp * sp + T(1)));
  }
  const Vec3T<T> t = fr.tangent(), b = cross(fr.n, t);
  return direction_about(t, b, fr.n, cos_theta, phi);
}

}  // namespace brdf_detail

// ---- The specular lobe of model M ---------------------------------------------------------------

template <ReflectionModel M, typename T>
inline DirectionSample<T> sample_specular(const Brdf<M, T>& brdf, const ShadingFrame<T>& fr, Vec3T<T> v, Vec2T<T> u) {
  const SurfaceParams<T>& s = brdf.params();
  DirectionSample<T> out;
  if constexpr (M == ReflectionModel::Phong) {
    // cos α = u1^(1/(n+1)) about r = 2(n·v)n − v: the density (n+1)/(2π) cos^n α
    const Vec3T<T> r = fr.n * (T(2) * dot(fr.n, v)) - v;
    Vec3T<T> x, y;
    orthonormal_basis(r, x, y);
    const T c = std::pow(T(1) - u.x, T(1) / (s.shininess + T(1)));
    out.l = direction_about(x, y, r, c, T(2) * std::numbers::pi_v<T> * u.y);
    out.pdf = (s.shininess + T(1)) / (T(2) * std::numbers::pi_v<T>) * std::pow(c, s.shininess);
  } else {
    const Vec3T<T> h = brdf_detail::sample_half_vector<M>(s, fr, u);
    const T vh = dot(v, h);
    if (!(vh > T(0))) return out;  // l would be reflected to the far side of h: no sample
    out.l = h * (T(2) * vh) - v;
    out.pdf = brdf_detail::half_vector_pdf<M>(s, fr, h) / (T(4) * vh);
  }
  if (!(dot(fr.n, out.l) > T(0))) return {};  // below the surface, where f = 0: no sample
  return out;
}

template <ReflectionModel M, typename T>
inline T specular_pdf(const Brdf<M, T>& brdf, const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) {
  const SurfaceParams<T>& s = brdf.params();
  if (!(dot(fr.n, l) > T(0))) return T(0);
  if constexpr (M == ReflectionModel::Phong) {
    const Vec3T<T> r = fr.n * (T(2) * dot(fr.n, v)) - v;
    const T c = dot(r, l);
    return c > T(0) ? (s.shininess + T(1)) / (T(2) * std::numbers::pi_v<T>) * std::pow(c, s.shininess) : T(0);
  } else {
    const Vec3T<T> sum = l + v;
    const T len = length(sum);
    if (!(len > T(0))) return T(0);
    const Vec3T<T> h = sum / len;
    const T vh = dot(v, h);
    if (!(vh > T(0))) return T(0);
    return brdf_detail::half_vector_pdf<M>(s, fr, h) / (T(4) * vh);
  }
}

// ---- The whole BRDF: one sample of the mixture of its lobes -----------------------------------

// The probability of choosing the diffuse lobe: its share of mean(ρd) + ks (1 without either).
template <ReflectionModel M, typename T> inline T diffuse_lobe_weight(const Brdf<M, T>& brdf) {
  const Color d = to_color(brdf.diffuse_albedo());
  const T rho = T((d.r + d.g + d.b) / 3), ks = brdf.params().ks;
  return rho + ks > T(0) ? rho / (rho + ks) : T(1);
}

// u.z chooses the lobe, (u.x, u.y) the direction; p = w_d p_d + (1 − w_d) p_s (the one-sample
// model of Veach's multiple importance sampling, with the balance of the lobes' weights).
template <ReflectionModel M, typename T>
inline T brdf_pdf(const Brdf<M, T>& brdf, const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) {
  const T wd = diffuse_lobe_weight(brdf);
  T p = wd > T(0) ? wd * cosine_hemisphere_pdf(fr, l) : T(0);
  if (wd < T(1)) p += (T(1) - wd) * specular_pdf(brdf, fr, l, v);
  return p;
}
template <ReflectionModel M, typename T>
inline DirectionSample<T> sample_brdf(const Brdf<M, T>& brdf, const ShadingFrame<T>& fr, Vec3T<T> v, Vec3T<T> u) {
  const T wd = diffuse_lobe_weight(brdf);
  DirectionSample<T> s = u.z < wd ? sample_cosine_hemisphere(fr, Vec2T<T>(u.x, u.y))
                                   : sample_specular(brdf, fr, v, Vec2T<T>(u.x, u.y));
  if (s.pdf > T(0)) s.pdf = brdf_pdf(brdf, fr, s.l, v);
  return s;
}

}  // namespace softgfx
