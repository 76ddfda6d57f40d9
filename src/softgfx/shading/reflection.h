// Local reflection models ("modele de reflexie locale" of the notes) as pure functions of
// (material, light sample, normal n, view v, light direction l, distance d), shared by the
// rasterizer, the ray tracer and the radiosity display, so methods never differ in lighting:
//   I = ka·I_a·O_d + Σ_lights f_at·I_p·(kd·O_d·max(0, n·l) + ks·specular) + emission   (per channel)
// Specular terms: Phong (r·v)^n (Bui Tuong Phong 1975), Blinn (n·h)^n (Blinn 1977), Cook–Torrance
// F·D·G/(π·(n·v)) (Cook & Torrance 1982: Beckmann D, Torrance–Sparrow G, Schlick's F).  Lights:
// attenuation f_at = min(1, 1/(c1 + c2·d + c3·d²)) (1 for directional lights), Warn's spot
// (ŝ·(−l))^exponent inside the cutoff half-angle and 0 outside.
// Invariants: n, v, l are unit vectors; l points from the surface to the light, v to the eye;
// no specular where n·l ≤ 0; every term is ≥ 0 for non-negative inputs.
//
// Two layers: the templates (T = float for per-pixel loops, double elsewhere; the model a
// template parameter, chosen once per object by `with_reflection_model`, so the pixel loop has
// no virtual call and no switch on the model) and the double convenience functions at the end.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <type_traits>

#include <softgfx/color/color.h>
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

// ---- The pieces, each a formula of the notes -------------------------------------------------

// f_at = min(1, 1/(c1 + c2·d + c3·d²)); a non-positive denominator (all c = 0, or d = 0 with
// c1 = 0) means no attenuation: 1.
template <typename T> inline T attenuation_factor(Vec3T<T> c, T d) {
  const T den = c.x + c.y * d + c.z * d * d;
  return den > T(1) ? T(1) / den : T(1);
}

// Warn's spot: (ŝ·(−l))^exponent where the angle between ŝ and −l is at most the cutoff
// (cos_cutoff = cos(cutoff)), 0 outside.  ŝ unit, l unit (surface → light).
template <typename T> inline T warn_spot_factor(Vec3T<T> s_hat, Vec3T<T> l, T exponent, T cos_cutoff) {
  const T c = -dot(s_hat, l);
  if (c < cos_cutoff) return T(0);
  return c > T(0) ? std::pow(c, exponent) : (exponent == T(0) ? T(1) : T(0));
}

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
  return rv > T(0) ? std::pow(rv, shininess) : T(0);
}

// Blinn: (n·h)^n with h = normalize(l + v), the bisector of light and view; 0 where n·l ≤ 0.
template <typename T> inline T blinn_specular(Vec3T<T> n, Vec3T<T> v, Vec3T<T> l, T shininess) {
  if (dot(n, l) <= T(0)) return T(0);
  const Vec3T<T> h = normalize(l + v);
  const T nh = dot(n, h);
  return nh > T(0) ? std::pow(nh, shininess) : T(0);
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
  return std::exp(-tan2 / m2) / (m2 * c2 * c2);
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

// The specular term of model M.  The BRDF models (Ward, Ashikhmin–Shirley) enter the sum as
// π·f(l, v)·(n·l), so that with the diffuse term kd·O_d·(n·l) (the Lambertian BRDF kd·O_d/π times π)
// the light sum is π·E-weighted reflectance, the convention of the existing models.
template <ReflectionModel M, typename T>
inline T specular_term(const SurfaceParams<T>& s, Vec3T<T> n, Vec3T<T> v, Vec3T<T> l) {
  if constexpr (M == ReflectionModel::Phong) return phong_specular(n, v, l, s.shininess);
  else if constexpr (M == ReflectionModel::Blinn) return blinn_specular(n, v, l, s.shininess);
  else if constexpr (M == ReflectionModel::Ward) {
    const T nl = dot(n, l);
    if (nl <= T(0)) return T(0);
    return std::numbers::pi_v<T> * ward_brdf(n, surface_tangent(n, s.tangent), l, v, s.alpha_x, s.alpha_y) * nl;
  } else if constexpr (M == ReflectionModel::AshikhminShirley) {
    const T nl = dot(n, l);
    if (nl <= T(0)) return T(0);
    return std::numbers::pi_v<T> * ashikhmin_shirley_brdf(n, surface_tangent(n, s.tangent), l, v, s.nu, s.nv, s.f0) * nl;
  } else return cook_torrance_specular(n, v, l, s.roughness, s.f0);
}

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

// ---- Light arriving at a point -----------------------------------------------------------------

// The light from one source (or one sample point of an area light) at a surface point.
template <typename T> struct LightSampleT {
  Vec3T<T> l;      // unit, from the surface point toward the light
  T distance = 0;  // to the light; +inf for a directional light
  Rgb<T> color;    // I_p · f_at · spot factor: what arrives (0 outside a spot's cone, behind an area light)
};
using LightSample = LightSampleT<double>;

// A light ready for per-pixel evaluation: directions normalised, the cutoff's cosine taken.
// An area light is its centre here (the rasterizer's choice; the ray tracer samples it).
template <typename T> struct LightParams {
  LightType type = LightType::Point;
  Vec3T<T> position;     // point, spot, area (centre)
  Vec3T<T> to_light;     // directional: −normalize(direction)
  Vec3T<T> axis;         // spot: ŝ; area: the emitting side's unit normal
  Rgb<T> color;
  Vec3T<T> attenuation;  // c1, c2, c3
  T exponent = 1;
  T cos_cutoff = 0;
};

template <typename T> LightParams<T> light_params(const Light& light) {
  LightParams<T> p;
  p.type = light.type;
  p.color = to_rgb<T>(light.color);
  p.attenuation = Vec3T<T>(T(light.attenuation.x), T(light.attenuation.y), T(light.attenuation.z));
  p.exponent = T(light.exponent);
  p.cos_cutoff = T(std::cos(light.cutoff_deg * (std::numbers::pi / 180.0)));
  const Vec3 dir = normalize(light.direction);
  switch (light.type) {
    case LightType::Point: p.position = Vec3T<T>(T(light.position.x), T(light.position.y), T(light.position.z)); break;
    case LightType::Directional: p.to_light = Vec3T<T>(T(-dir.x), T(-dir.y), T(-dir.z)); break;
    case LightType::Spot:
      p.position = Vec3T<T>(T(light.position.x), T(light.position.y), T(light.position.z));
      p.axis = Vec3T<T>(T(dir.x), T(dir.y), T(dir.z));
      break;
    case LightType::Area: {
      const Vec3 c = light.area_center();
      const Vec3 nrm = light.area_normal();
      p.position = Vec3T<T>(T(c.x), T(c.y), T(c.z));
      p.axis = Vec3T<T>(T(nrm.x), T(nrm.y), T(nrm.z));
      break;
    }
  }
  return p;
}

// A point light of colour `color` at `light_point` as seen from surface point p, attenuated;
// `facing` (unit, or zero for "both sides") makes it one-sided: nothing reaches points behind it.
template <typename T>
inline LightSampleT<T> point_light_sample(Vec3T<T> light_point, Rgb<T> color, Vec3T<T> attenuation,
                                          Vec3T<T> p, Vec3T<T> facing = {}) {
  LightSampleT<T> s;
  const Vec3T<T> to = light_point - p;
  s.distance = length(to);
  s.l = s.distance > T(0) ? to / s.distance : Vec3T<T>{};
  if (dot(facing, to) > T(0)) {  // p lies behind the emitting side (−to is the direction of travel)
    s.color = {};
    return s;
  }
  s.color = color * attenuation_factor(attenuation, s.distance);
  return s;
}

// The light `light` delivers at surface point p (area lights: from their centre, full colour).
template <typename T> inline LightSampleT<T> light_sample(const LightParams<T>& light, Vec3T<T> p) {
  switch (light.type) {
    case LightType::Directional: {
      LightSampleT<T> s;
      s.l = light.to_light;
      s.distance = std::numeric_limits<T>::infinity();
      s.color = light.color;
      return s;
    }
    case LightType::Spot: {
      LightSampleT<T> s = point_light_sample(light.position, light.color, light.attenuation, p);
      s.color = s.color * warn_spot_factor(light.axis, s.l, light.exponent, light.cos_cutoff);
      return s;
    }
    case LightType::Area:
      return point_light_sample(light.position, light.color, light.attenuation, p, light.axis);
    case LightType::Point:
    default:
      return point_light_sample(light.position, light.color, light.attenuation, p);
  }
}

// ---- The reflection sum ------------------------------------------------------------------------

// One light's term: I_p·f_at·spot·(kd·O_d·max(0, n·l) + ks·specular), per channel.
template <ReflectionModel M, typename T>
inline Rgb<T> reflect_light(const SurfaceParams<T>& s, const LightSampleT<T>& light, Vec3T<T> n, Vec3T<T> v) {
  const T nl = dot(n, light.l);
  if (nl <= T(0)) return {};  // the light is behind the surface: no diffuse, no specular
  const T spec = s.ks > T(0) ? s.ks * specular_term<M>(s, n, v, light.l) : T(0);
  return light.color * (s.diffuse * nl + Rgb<T>(spec, spec, spec));
}

// The whole formula at surface point p with normal n and view v, over `lights` (no shadows: the
// rasterizer's local model).  The ray tracer sums reflect_light over its unshadowed samples instead.
template <ReflectionModel M, typename T>
inline Rgb<T> shade(const SurfaceParams<T>& s, std::span<const LightParams<T>> lights, Vec3T<T> p,
                    Vec3T<T> n, Vec3T<T> v) {
  Rgb<T> sum = s.ambient + s.emission;
  for (const LightParams<T>& light : lights) sum += reflect_light<M>(s, light_sample(light, p), n, v);
  return sum;
}

// An open surface is lit on the side that faces the eye: n flipped toward v.
template <typename T> constexpr Vec3T<T> face_forward(Vec3T<T> n, Vec3T<T> v) {
  return dot(n, v) < T(0) ? -n : n;
}

// ---- Double-precision convenience (tests, ray tracer, radiosity display) ------------------------

// ka·I_a·O_d.
Color ambient_term(const Material& m, Color surface_color, Color ambient_light);
// The specular term of the material's model (without ks).
double specular(const Material& m, Vec3 n, Vec3 v, Vec3 l);
// The light `light` delivers at p (area lights: the centre, full colour).
LightSample light_sample(const Light& light, Vec3 p);
// One of the samples² point lights of an area light (colour / samples²), cell (i, j).
LightSample area_light_sample(const Light& light, int i, int j, Vec3 p);
// One light's term for a surface of colour `surface_color` (the material's colour × texel).
Color reflect_light(const Material& m, Color surface_color, const LightSample& light, Vec3 n, Vec3 v);
// The whole formula: ambient + Σ samples + emission.
Color shade(const Material& m, Color surface_color, Color ambient_light, std::span<const LightSample> lights,
            Vec3 n, Vec3 v);
// The whole formula at p for the scene's lights, unshadowed (area lights at their centre).
Color shade(const Scene& scene, const Material& m, Color surface_color, Vec3 p, Vec3 n, Vec3 v);

}  // namespace softgfx
