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
// The models themselves are the BRDF interface of brdf.h (Brdf<M, T>); this file adds the lights
// and the sums.  Two layers: the templates (T = float for per-pixel loops, double elsewhere; the model a
// template parameter, chosen once per object by `with_reflection_model`, so the pixel loop has
// no virtual call and no switch on the model) and the double convenience functions at the end.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <type_traits>

#include <softgfx/color/color.h>
#include <softgfx/math/portable_pow.h>
#include <softgfx/math/portable_trig.h>
#include <softgfx/math/vec.h>
#include <softgfx/scene/scene.h>
#include <softgfx/shading/brdf.h>

namespace softgfx {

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
  return c > T(0) ? portable_pow(c, exponent) : (exponent == T(0) ? T(1) : T(0));
}

// The specular term of model M (without ks): Brdf<M, T>::specular in the frame of n and the
// material's tangent (brdf.h).
template <ReflectionModel M, typename T>
inline T specular_term(const SurfaceParams<T>& s, Vec3T<T> n, Vec3T<T> v, Vec3T<T> l) {
  const Brdf<M, T> brdf(s);
  return brdf.specular(brdf.frame(n), l, v);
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
  p.cos_cutoff = T(portable_cos(light.cutoff_deg * (std::numbers::pi / 180.0)));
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
  // π·f(l, v)·(n·l): 0 where the light is behind the surface (no diffuse, no specular)
  const Brdf<M, T> brdf(s);
  return light.color * brdf.cos_weighted(brdf.frame(n), light.l, v);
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
