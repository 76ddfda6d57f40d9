// The ray tracer's local model at primary hits, eight at a time (its batched path for frames
// without shadow rays): for materials without a specular lobe (ks ≤ 0, untextured) lit by
// directional and point lights, a lane's pixel is what RayTracer's shade() and its pixel write
// give, bit for bit — the same double operations in the same order:
//   v = −normalize(d); n_g, n turned toward v; n := n_g where n·n_g ≤ 0 (an inward normal);
//   I = (ka·I_a·O_d + emission) + Σ_lights [light reaches n] I_p·f_at·(kd·O_d·(n·l) + 0)
// (a light that does not reach the side n faces, or arrives with no colour, adds +0), the pixel
// (0 + I) rounded to float, alpha 1.  The lights and materials are set once per frame, so the
// loop has no per-hit dispatch on a light's kind or a material's model.
// Invariant: shade8 (AVX2) and shade8_scalar give the same floats in every lane of the mask.
#pragma once

#include <cstdint>
#include <vector>

#include <softgfx/image/image.h>
#include <softgfx/shading/reflection.h>
#include <softgfx/trace/ray.h>
#include <softgfx/trace/scene_accel.h>

namespace softgfx::trace {

class BatchShading {
 public:
  // Whether a light can be shaded here: directional and point lights (one sample, no spot factor).
  static bool supports(const LightParams<double>& light);
  // Whether a surface's local model is its diffuse term alone: no specular lobe (ks ≤ 0), where
  // every reflection model reflects kd·O_d·(n·l).
  static bool supports(const SurfaceParams<double>& surface);

  void add_light(const LightParams<double>& light);  // (supports(light))
  // A material (supports(surface)); returns its index for shade8's `material`.
  std::uint32_t add_material(const SurfaceParams<double>& surface);
  // Whether the lights need the hits' positions (point lights: TriangleSurfaces8::position).
  bool needs_positions() const { return needs_positions_; }

  // The pixels of the hits of `mask` (bit k: rays[k], whose direction is the primary ray's, hit
  // the surface surfaces[k] of material material[k], or of `uniform` for every lane where
  // material is null): {r, g, b, 1} of lanes 0–3 into first[0..3], of lanes 4–7 into second[0..3]
  // (the two rows of a 4 × 2 block, or second = first + 4).  Lanes outside the mask get
  // unspecified values.
  void shade8(const Ray* rays, const TriangleSurfaces8& surfaces, const std::uint32_t* material, std::uint32_t uniform,
              unsigned mask, Rgba* first, Rgba* second) const;
  // The scalar twin: the library's own light_sample and reflect_light, lane by lane (it writes
  // the lanes of the mask only).
  void shade8_scalar(const Ray* rays, const TriangleSurfaces8& surfaces, const std::uint32_t* material,
                     std::uint32_t uniform, unsigned mask, Rgba* first, Rgba* second) const;

 private:
  struct Light {
    LightParams<double> params;
    bool point = false;
    bool dark = false;  // a directional light of colour 0 (reaches nothing)
  };
  // The parts of a material the diffuse model reads, as the AVX2 path gathers them (64 bytes)
  struct Material {
    double diffuse[3];
    double base[3];  // ka·I_a·O_d + emission, summed once (the same sum shade makes per hit)
    double pad[2];
  };
  std::vector<Light> lights_;
  std::vector<Material> materials_;
  std::vector<SurfaceParams<double>> surfaces_;  // (the scalar twin's)
  bool needs_positions_ = false;
};

}  // namespace softgfx::trace
