// Shading: where the reflection model (shading/reflection.h) is evaluated ("metode de shading").
//   flat:    once per face, at its centroid with the face normal — right when the light and the
//            eye are far away and the polygon is not an approximation of a curved surface;
//   Gouraud: at the vertices (normals from the mesh: the mean of the adjacent faces' normals), the
//            intensities interpolated linearly along the edges and then along each span,
//            i_P = i_A + (i_B − i_A)(x_P − x_A)/(x_B − x_A), incrementally;
//   Phong:   the normal vectors interpolated instead, renormalised and the model evaluated at
//            every pixel (costlier, but highlights no longer depend on the mesh);
//   hybrid:  the notes' combined method — Gouraud on the polygons that are flat, Phong on those
//            approximating a curved surface, told apart by the angle between the vertex normals
//            and the face normal (a crease-angle criterion).
// The notes evaluate only the diffuse part at Gouraud's vertices because a specular highlight
// smeared over a coarse mesh misleads; like OpenGL's fixed-function pipeline we evaluate the whole
// model there, so that Gouraud with ks = 0 and Phong agree where the mesh is fine.
// For textures and shadows the model is split per light into a diffuse part D (linear in the
// surface colour O_d, which the texture multiplies) and a specular part S:
//   I = texel·(ka·I_a·O_d + Σ_k vis_k·D_k) + emission + Σ_k vis_k·S_k,
// vis_k ∈ [0, 1] the light's shadow-map visibility; texel = 1 and vis = 1 give reflection.h's shade().
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <softgfx/scene/scene.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/shading/viewer.h>

namespace softgfx {

// The diffuse and specular parts of one light's term (0 where the light is behind the surface).
template <ReflectionModel M>
inline void light_terms(const SurfaceParams<float>& s, const LightSampleT<float>& light, Vec3f n, Vec3f v, Vec3f& diffuse,
                        Vec3f& specular) {
  const float nl = dot(n, light.l);
  if (nl <= 0.0f) {
    diffuse = specular = {};
    return;
  }
  const Brdf<M, float> brdf(s);
  diffuse = light.color * brdf.diffuse_albedo() * nl;
  specular = light.color * brdf.weighted_specular(brdf.frame(n), light.l, v);
}

// The materials and lights of a scene, ready for evaluation in float, and the eye.
class ShadingContext {
 public:
  // shadow_map[l] is the index of light l's shadow map, or −1 (no shadow).
  ShadingContext(const Scene& scene, const Viewer& viewer, std::span<const int> shadow_map = {});

  const SurfaceParams<float>& surface(std::uint32_t material) const { return surfaces_[material]; }
  ReflectionModel model(std::uint32_t material) const { return surfaces_[material].model; }
  std::span<const LightParams<float>> lights() const { return lights_; }
  // Light groups: 0 = ambient, emission and the lights without shadows; 1 … = one shadowed light each.
  int groups() const { return groups_; }
  // The shadow map of group g ≥ 1.
  int group_shadow_map(int g) const { return group_map_[static_cast<std::size_t>(g)]; }

  // Unit vector from p toward the eye (a local viewer; under a parallel projection the reverse of
  // the projectors' direction).
  Vec3f view_vector(Vec3f p) const {
    return perspective_ ? normalize(eye_ - p) : toward_eye_;
  }

  // The material's surface at a point whose mesh gives the u direction `tangent` (zero: none):
  // for an anisotropic model without a "tangent" of its own, a copy in `scratch` with that axis.
  template <ReflectionModel M>
  const SurfaceParams<float>& surface_at(std::uint32_t material, Vec3f tangent, SurfaceParams<float>& scratch) const {
    const SurfaceParams<float>& s = surfaces_[material];
    if constexpr (is_anisotropic(M)) {
      if (tangent != Vec3f{} && s.tangent == Vec3f{}) {
        scratch = s.with_point_tangent(tangent);
        return scratch;
      }
    }
    return s;
  }

  // The whole model at p with unit normal n, no shadows, untextured.
  template <ReflectionModel M>
  Vec3f color(std::uint32_t material, Vec3f p, Vec3f n, Vec3f tangent = {}) const {
    SurfaceParams<float> scratch;
    return shade<M, float>(surface_at<M>(material, tangent, scratch), lights_, p, n, view_vector(p));
  }

  // (D_g, S_g) for every group g into out[6g .. 6g + 5]; D_0 includes ka·I_a·O_d and S_0 the emission.
  template <ReflectionModel M>
  void terms(std::uint32_t material, Vec3f p, Vec3f n, float* out, Vec3f tangent = {}) const {
    SurfaceParams<float> scratch;
    const SurfaceParams<float>& s = surface_at<M>(material, tangent, scratch);
    const Vec3f v = view_vector(p);
    for (int g = 0; g < groups_; ++g) std::fill(out + 6 * g, out + 6 * g + 6, 0.0f);
    add(out, 0, s.ambient);
    add(out, 3, s.emission);
    for (std::size_t l = 0; l < lights_.size(); ++l) {
      Vec3f d, sp;
      light_terms<M>(s, light_sample(lights_[l], p), n, v, d, sp);
      const int g = light_group_[l];
      add(out, 6 * g, d);
      add(out, 6 * g + 3, sp);
    }
  }

  // texel·Σ_g vis_g·D_g + Σ_g vis_g·S_g with vis_0 = 1 and vis_g = visibility[g − 1].
  Vec3f combine(const float* terms, Vec3f texel, const float* visibility) const {
    Vec3f d{terms[0], terms[1], terms[2]}, s{terms[3], terms[4], terms[5]};
    for (int g = 1; g < groups_; ++g) {
      const float w = visibility[g - 1];
      const float* t = terms + 6 * g;
      d += Vec3f{t[0], t[1], t[2]} * w;
      s += Vec3f{t[3], t[4], t[5]} * w;
    }
    return texel * d + s;
  }

  // The whole model at one pixel: texture colour and shadow-map visibilities (per group ≥ 1) applied.
  template <ReflectionModel M>
  Vec3f pixel(std::uint32_t material, Vec3f p, Vec3f n, Vec3f texel, const float* visibility,
              Vec3f tangent = {}) const {
    SurfaceParams<float> scratch;
    const SurfaceParams<float>& s = surface_at<M>(material, tangent, scratch);
    const Vec3f v = view_vector(p);
    Vec3f d = s.ambient, sp = s.emission;
    for (std::size_t l = 0; l < lights_.size(); ++l) {
      const int g = light_group_[l];
      const float w = g == 0 ? 1.0f : visibility[g - 1];
      if (w <= 0.0f) continue;
      Vec3f dl, sl;
      light_terms<M>(s, light_sample(lights_[l], p), n, v, dl, sl);
      d += dl * w;
      sp += sl * w;
    }
    return texel * d + sp;
  }

 private:
  static void add(float* out, int at, Vec3f c) {
    out[at] += c.x;
    out[at + 1] += c.y;
    out[at + 2] += c.z;
  }
  std::vector<SurfaceParams<float>> surfaces_;
  std::vector<LightParams<float>> lights_;
  std::vector<int> light_group_;  // per light
  std::vector<int> group_map_;    // per group: its shadow map (−1 for group 0)
  int groups_ = 1;
  bool perspective_ = true;
  Vec3f eye_, toward_eye_;
};

// The hybrid criterion: is the triangle part of a curved surface?  True when a vertex normal makes
// an angle larger than the crease angle (cos_crease = its cosine) with the unit face normal.
inline bool is_curved(Vec3f face_normal, Vec3f n0, Vec3f n1, Vec3f n2, float cos_crease) {
  return dot(face_normal, n0) < cos_crease || dot(face_normal, n1) < cos_crease || dot(face_normal, n2) < cos_crease;
}

}  // namespace softgfx
