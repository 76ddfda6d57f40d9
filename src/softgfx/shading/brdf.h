// The BRDF f(l, v, λ) as one interface: every reflection model of the project (Lambert's
// diffuse lobe; the specular lobes of Phong, Blinn, Cook–Torrance, Ward and Ashikhmin–Shirley)
// evaluated through Brdf<M, T>, which the rasterizer, the ray tracer and radiosity all call.
//   f(l, v, λ) = ρd(λ)/π + ks · f_s(l, v, λ),   ρd = kd · O_d,
// l toward the light, v toward the eye, both unit; (t, b, n) the shading frame (t the
// anisotropy's x axis, b = n × t).  The wavelength is a colour channel: Rgb<T> holds R, G, B in an
// RGB render and the values at up to three wavelengths in a spectral one (scene/spectral_scene.h
// fills the channels, and the index of refraction behind F0, at those wavelengths).
// The lighting sum uses each lobe in the form π·f·(n·l) (the notes' kd·O_d·(n·l) + ks·specular):
// the specular() of Phong, Blinn and Cook–Torrance is the model's own term, as published, and
// f_s = specular/(π (n·l)); for Ward and Ashikhmin–Shirley, whose published form is f itself,
// specular = π·f·(n·l).  Invariants: f ≥ 0; f = 0 where n·l ≤ 0; the cosine-weighted forms are
// computed exactly as the renderers always did (images do not change with the interface).
// Powers and exponentials are math/portable_pow.h's (the same bits natively and in the playground).
// Importance sampling of the lobes, with their pdfs: shading/brdf_sampling.h.
#pragma once

#include <cmath>
#include <numbers>
#include <type_traits>

#include <softgfx/color/color.h>
#include <softgfx/math/portable_pow.h>
#include <softgfx/math/vec.h>
#include <softgfx/scene/scene.h>
#include <softgfx/shading/anisotropic_brdf.h>

namespace softgfx {

// The colour type of each precision: Color in double, a Vec3f (r, g, b in x, y, z) in the float
// fast path.  Both have the operations the formulas use (+, component-wise ·, · scalar).
template <typename T> struct RgbOf { using type = Vec3T<T>; };
template <> struct RgbOf<double> { using type = Color; };
template <typename T> using Rgb = typename RgbOf<T>::type;

template <typename T> constexpr Rgb<T> to_rgb(Color c) {
  if constexpr (std::is_same_v<T, double>) return c;
  else return {T(c.r), T(c.g), T(c.b)};
}
constexpr Color to_color(Color c) { return c; }
constexpr Color to_color(Vec3f c) { return {double(c.x), double(c.y), double(c.z)}; }

// Lambert: max(0, n·l).
template <typename T> inline T lambert(Vec3T<T> n, Vec3T<T> l) {
  const T nl = dot(n, l);
  return nl > T(0) ? nl : T(0);
}

// Phong: (r·v)^n with r = 2(n·l)n − l the mirror direction of l; 0 where n·l ≤ 0 or r·v ≤ 0.
template <typename T> inline T phong_specular(Vec3T<T> n, Vec3T<T> v, Vec3T<T> l, T shininess) {
  const T nl = dot(n, l);
  if (nl <= T(0)) return T(0);
  const Vec3T<T> r = n * (T(2) * nl) - l;
  const T rv = dot(r, v);
  return rv > T(0) ? portable_pow(rv, shininess) : T(0);
}

// Blinn: (n·h)^n with h = normalize(l + v), the bisector of light and view; 0 where n·l ≤ 0.
template <typename T> inline T blinn_specular(Vec3T<T> n, Vec3T<T> v, Vec3T<T> l, T shininess) {
  if (dot(n, l) <= T(0)) return T(0);
  const Vec3T<T> h = normalize(l + v);
  const T nh = dot(n, h);
  return nh > T(0) ? portable_pow(nh, shininess) : T(0);
}

// Schlick's Fresnel approximation F = F0 + (1 − F0)(1 − cos θ)^5, cos θ = v·h.
template <typename T> inline T schlick_fresnel(T f0, T cos_theta) {
  const T m = T(1) - cos_theta;
  const T m2 = m * m;
  return f0 + (T(1) - f0) * (m2 * m2 * m);
}
// F0 = ((ior − 1)/(ior + 1))², the reflectance at normal incidence from air.
template <typename T> constexpr T fresnel_f0(T ior) {
  const T r = (ior - T(1)) / (ior + T(1));
  return r * r;
}
// Beckmann's facet-slope distribution as Cook & Torrance write it:
//   D = exp(−tan²α / m²) / (m²·cos⁴α),  cos α = n·h, m = roughness (RMS slope).
template <typename T> inline T beckmann_d(T cos_alpha, T m) {
  const T c2 = cos_alpha * cos_alpha;
  const T m2 = m * m;
  const T tan2 = (T(1) - c2) / c2;
  return portable_exp(-tan2 / m2) / (m2 * c2 * c2);
}
// Torrance–Sparrow geometric attenuation (masking and shadowing by V-grooves):
//   G = min(1, 2(n·h)(n·v)/(v·h), 2(n·h)(n·l)/(v·h)).
template <typename T> inline T torrance_sparrow_g(T nh, T nv, T nl, T vh) {
  const T g1 = T(2) * nh * nv / vh;
  const T g2 = T(2) * nh * nl / vh;
  T g = T(1);
  if (g1 < g) g = g1;
  if (g2 < g) g = g2;
  return g;
}
// Cook–Torrance: F·D·G / (π·(n·v)); 0 where n·l ≤ 0 or n·v ≤ 0 (the eye below the surface).
template <typename T> inline T cook_torrance_specular(Vec3T<T> n, Vec3T<T> v, Vec3T<T> l, T roughness, T f0) {
  const T nl = dot(n, l);
  const T nv = dot(n, v);
  if (nl <= T(0) || nv <= T(0)) return T(0);
  const Vec3T<T> h = normalize(l + v);
  const T nh = dot(n, h);
  const T vh = dot(v, h);
  if (nh <= T(0) || vh <= T(0)) return T(0);
  const T f = schlick_fresnel(f0, vh);
  const T d = beckmann_d(nh, roughness);
  const T g = torrance_sparrow_g(nh, nv, nl, vh);
  return f * d * g / (std::numbers::pi_v<T> * nv);
}

// ---- A material ready for shading --------------------------------------------------------------

// What the reflection model needs of a material, precomputed once per material (and scene
// ambient): the sums of the formula are then a few multiply-adds per light.
template <typename T> struct SurfaceParams {
  Rgb<T> ambient;   // ka · I_a · O_d
  Rgb<T> diffuse;   // kd · O_d
  Rgb<T> emission;
  T ks = 0;
  T shininess = 32;
  T roughness = T(0.3);
  T f0 = T(0.04);
  T alpha_x = T(0.1), alpha_y = T(0.1);  // Ward
  T nu = 100, nv = 100;                  // Ashikhmin–Shirley
  Vec3T<T> tangent;                      // anisotropy's x axis hint (world; zero: ŷ × n)
  ReflectionModel model = ReflectionModel::Phong;

  // The same surface with its colour O_d multiplied by a texel (ambient and diffuse are linear in O_d).
  SurfaceParams textured(Rgb<T> texel) const {
    SurfaceParams s = *this;
    s.ambient = ambient * texel;
    s.diffuse = diffuse * texel;
    return s;
  }
  // The same surface with the anisotropy's x axis `t` at this point (a mesh's u direction,
  // mesh_tangents.h) where the material names no tangent of its own.
  SurfaceParams with_point_tangent(Vec3T<T> t) const {
    SurfaceParams s = *this;
    if (tangent == Vec3T<T>{}) s.tangent = t;
    return s;
  }
};

template <typename T> SurfaceParams<T> surface_params(const Material& m, Color ambient_light) {
  SurfaceParams<T> s;
  s.ambient = to_rgb<T>(ambient_light * m.color * m.ka);
  s.diffuse = to_rgb<T>(m.color * m.kd);
  s.emission = to_rgb<T>(m.emission);
  s.ks = T(m.ks);
  s.shininess = T(m.shininess);
  s.roughness = T(m.roughness);
  s.f0 = fresnel_f0(T(m.ior));
  s.alpha_x = T(m.alpha_x);
  s.alpha_y = T(m.alpha_y);
  s.nu = T(m.nu);
  s.nv = T(m.nv);
  s.tangent = Vec3T<T>(T(m.tangent.x), T(m.tangent.y), T(m.tangent.z));
  s.model = m.model;
  return s;
}

// ρd = kd·O_d of a material: all of its BRDF that a diffuse radiosity solution carries (the
// patches' reflectance, radiosity/patches.h); the specular lobes are the display's (ray tracer).
inline Color diffuse_albedo(const Material& m) { return surface_params<double>(m, Color{}).diffuse; }

// ---- The shading frame -------------------------------------------------------------------------

// The frame a BRDF is evaluated in: the unit normal n and the anisotropy's x axis, given as a hint
// (the material's "tangent", or the mesh's u direction at the point; zero: the default of
// surface_tangent).  The tangent is only computed for the anisotropic models, which need it.
template <typename T> struct ShadingFrame {
  Vec3T<T> n;
  Vec3T<T> tangent_hint;
  Vec3T<T> tangent() const { return surface_tangent(n, tangent_hint); }
  Vec3T<T> bitangent() const { return cross(n, tangent()); }
  // Local (x, y, z) along (t, b, n) to world.
  Vec3T<T> to_world(Vec3T<T> local) const {
    const Vec3T<T> t = tangent(), b = cross(n, t);
    return t * local.x + b * local.y + n * local.z;
  }
};

// Whether model M's lobe lacks circular symmetry about n (needs the tangent).
constexpr bool is_anisotropic(ReflectionModel m) {
  return m == ReflectionModel::Ward || m == ReflectionModel::AshikhminShirley;
}

// ---- The BRDF ----------------------------------------------------------------------------------

// The BRDF of one surface, model M chosen at compile time (the pixel loops have no switch and no
// virtual call; with_reflection_model picks M once per object).  A view: `s` must outlive it.
template <ReflectionModel M, typename T> class Brdf {
 public:
  explicit Brdf(const SurfaceParams<T>& s) : s_(&s) {}
  const SurfaceParams<T>& params() const { return *s_; }
  ShadingFrame<T> frame(Vec3T<T> n) const { return {n, s_->tangent}; }

  // ρd = kd·O_d per channel: the diffuse lobe's directional-hemispherical reflectance, π·f_d.
  Rgb<T> diffuse_albedo() const { return s_->diffuse; }

  // The specular lobe's term of the lighting sum for ks = 1: π·f_s(l, v)·(n·l).
  T specular(const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) const {
    const Vec3T<T> n = fr.n;
    const SurfaceParams<T>& s = *s_;
    if constexpr (M == ReflectionModel::Phong) return phong_specular(n, v, l, s.shininess);
    else if constexpr (M == ReflectionModel::Blinn) return blinn_specular(n, v, l, s.shininess);
    else if constexpr (M == ReflectionModel::Ward) {
      const T nl = dot(n, l);
      if (nl <= T(0)) return T(0);
      return std::numbers::pi_v<T> * ward_brdf(n, fr.tangent(), l, v, s.alpha_x, s.alpha_y) * nl;
    } else if constexpr (M == ReflectionModel::AshikhminShirley) {
      const T nl = dot(n, l);
      if (nl <= T(0)) return T(0);
      return std::numbers::pi_v<T> * ashikhmin_shirley_brdf(n, fr.tangent(), l, v, s.nu, s.nv, s.f0) * nl;
    } else return cook_torrance_specular(n, v, l, s.roughness, s.f0);
  }
  // ks·specular, 0 without a specular lobe (ks = 0 costs no evaluation).
  T weighted_specular(const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) const {
    return s_->ks > T(0) ? s_->ks * specular(fr, l, v) : T(0);
  }
  // π·f(l, v)·(n·l) per channel: what a light of unit colour from l reflects toward v.
  Rgb<T> cos_weighted(const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) const {
    const T nl = dot(fr.n, l);
    if (nl <= T(0)) return {};
    const T spec = weighted_specular(fr, l, v);
    return s_->diffuse * nl + Rgb<T>(spec, spec, spec);
  }
  // f(l, v, λ) itself, per channel (sr⁻¹).
  Rgb<T> f(const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) const {
    const T nl = dot(fr.n, l);
    if (nl <= T(0)) return {};
    const T inv_pi = T(1) / std::numbers::pi_v<T>;
    const T fs = weighted_specular(fr, l, v) * inv_pi / nl;
    return s_->diffuse * inv_pi + Rgb<T>(fs, fs, fs);
  }
  // The specular lobe alone as a BRDF, f_s(l, v) for ks = 1.
  T specular_f(const ShadingFrame<T>& fr, Vec3T<T> l, Vec3T<T> v) const {
    const T nl = dot(fr.n, l);
    return nl > T(0) ? specular(fr, l, v) / (std::numbers::pi_v<T> * nl) : T(0);
  }

 private:
  const SurfaceParams<T>* s_;
};

// Calls f(std::integral_constant<ReflectionModel, M>{}) for the runtime model: the one switch,
// placed outside the pixel loop.   with_reflection_model(s.model, [&](auto m) { loop<m.value>(); });
template <typename F> decltype(auto) with_reflection_model(ReflectionModel model, F&& f) {
  switch (model) {
    case ReflectionModel::Blinn:
      return f(std::integral_constant<ReflectionModel, ReflectionModel::Blinn>{});
    case ReflectionModel::CookTorrance:
      return f(std::integral_constant<ReflectionModel, ReflectionModel::CookTorrance>{});
    case ReflectionModel::Ward:
      return f(std::integral_constant<ReflectionModel, ReflectionModel::Ward>{});
    case ReflectionModel::AshikhminShirley:
      return f(std::integral_constant<ReflectionModel, ReflectionModel::AshikhminShirley>{});
    case ReflectionModel::Phong:
    default:
      return f(std::integral_constant<ReflectionModel, ReflectionModel::Phong>{});
  }
}

}  // namespace softgfx
