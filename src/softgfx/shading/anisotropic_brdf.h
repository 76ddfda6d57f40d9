// Anisotropic reflection: the BRDF of a surface that lacks circular symmetry about its normal
// (the notes' "suprafețe anizotrope", brushed metal), in a tangent frame (t, b, n):
//  - Ward (1992), "Measuring and Modeling Anisotropic Reflection", eq. 5a:
//      f = 1/(4π αx αy √(cosθi cosθr)) · exp(−tan²δ (cos²φ/αx² + sin²φ/αy²)),
//    δ the angle between n and the half vector h, φ the azimuth of h from t;
//  - Ashikhmin & Shirley (2000), "An Anisotropic Phong BRDF Model", eq. 4:
//      f = √((nu+1)(nv+1))/(8π) · (n·h)^((nu (h·t)² + nv (h·b)²)/(1 − (n·h)²)) / ((h·k) max(n·l, n·v)) · F(k·h),
//    F Schlick's Fresnel (k = l or v: h·l = h·v).
// Both are the specular lobe alone (ρs = 1; ks scales it in the lighting sum, where the project's
// convention makes the specular term π·f(l, v)·(n·l)).  Invariants: n, t unit and orthogonal
// (tangent_frame makes them so), l, v unit; f(l, v) = f(v, l); f = 0 where n·l ≤ 0 or n·v ≤ 0.
#pragma once

#include <cmath>
#include <numbers>

#include <softgfx/math/portable_pow.h>
#include <softgfx/math/vec.h>

namespace softgfx {

// The anisotropy's x axis: the direction `hint` projected onto the plane of n; where the hint is
// zero or parallel to n, the u direction of the longitude parameterisation about the y axis
// (ŷ × n, a sphere's ∂p/∂u), and x̂ × n at the poles.
template <typename T> inline Vec3T<T> surface_tangent(Vec3T<T> n, Vec3T<T> hint) {
  Vec3T<T> t = hint - n * dot(n, hint);
  T len = length(t);
  if (!(len > T(1e-6) * (length(hint) > T(0) ? length(hint) : T(1)))) {
    t = cross(Vec3T<T>(0, 1, 0), n);
    len = length(t);
    if (!(len > T(1e-6))) {
      t = cross(Vec3T<T>(1, 0, 0), n);
      len = length(t);
    }
  }
  return t / len;
}

// Ward's anisotropic Gaussian lobe, f(l, v) with unit t ⊥ n; αx along t, αy along b = n × t.
template <typename T>
inline T ward_brdf(Vec3T<T> n, Vec3T<T> t, Vec3T<T> l, Vec3T<T> v, T alpha_x, T alpha_y) {
  const T nl = dot(n, l), nv = dot(n, v);
  if (nl <= T(0) || nv <= T(0)) return T(0);
  const Vec3T<T> b = cross(n, t);
  const Vec3T<T> h = l + v;  // unnormalised: the ratios below do not need its length
  const T hn = dot(h, n), ht = dot(h, t), hb = dot(h, b);
  if (hn <= T(0)) return T(0);
  // tan²δ (cos²φ/αx² + sin²φ/αy²) = ((h·t/αx)² + (h·b/αy)²)/(h·n)²
  const T xt = ht / alpha_x, yb = hb / alpha_y;
  const T exponent = (xt * xt + yb * yb) / (hn * hn);
  return portable_exp(-exponent) / (T(4) * std::numbers::pi_v<T> * alpha_x * alpha_y * std::sqrt(nl * nv));
}

// Ashikhmin–Shirley's anisotropic Phong lobe with Schlick's Fresnel of normal reflectance f0.
template <typename T>
inline T ashikhmin_shirley_brdf(Vec3T<T> n, Vec3T<T> t, Vec3T<T> l, Vec3T<T> v, T nu, T nv_exp, T f0) {
  const T nl = dot(n, l), nv = dot(n, v);
  if (nl <= T(0) || nv <= T(0)) return T(0);
  const Vec3T<T> b = cross(n, t);
  const Vec3T<T> h = normalize(l + v);
  const T hn = dot(h, n), hk = dot(h, l);
  if (hn <= T(0) || hk <= T(0)) return T(0);
  const T ht = dot(h, t), hb = dot(h, b);
  // (nu (h·t)² + nv (h·b)²)/(1 − (h·n)²), with 1 − (h·n)² = (h·t)² + (h·b)² (h is unit): the form
  // that stays finite where h = n (the exponent's limit there does not matter: (h·n)^e = 1).
  const T s2 = ht * ht + hb * hb;
  const T e = s2 > T(0) ? (nu * ht * ht + nv_exp * hb * hb) / s2 : nu;
  const T m = T(1) - hk, m2 = m * m;
  const T fresnel = f0 + (T(1) - f0) * (m2 * m2 * m);
  return std::sqrt((nu + T(1)) * (nv_exp + T(1))) / (T(8) * std::numbers::pi_v<T>) * portable_pow(hn, e) /
         (hk * (nl > nv ? nl : nv)) * fresnel;
}

}  // namespace softgfx
