// BatchShading: the diffuse local model at eight primary hits, in two AVX2 halves of four double
// lanes, every operation shade()'s in the same order (so each lane's pixel is its bits); the
// scalar twin calls the library's light_sample and reflect_light lane by lane.
#include <softgfx/trace/batch_shading.h>

#include <bit>
#include <cstddef>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace softgfx::trace {

bool BatchShading::supports(const LightParams<double>& light) {
  return light.type == LightType::Directional || light.type == LightType::Point;
}

bool BatchShading::supports(const SurfaceParams<double>& surface) { return !(surface.ks > 0); }

void BatchShading::add_light(const LightParams<double>& light) {
  Light l;
  l.params = light;
  l.point = light.type == LightType::Point;
  l.dark = light.color == Color{};
  needs_positions_ = needs_positions_ || l.point;
  lights_.push_back(l);
}

std::uint32_t BatchShading::add_material(const SurfaceParams<double>& surface) {
  const Color base = surface.ambient + surface.emission;
  Material m{{surface.diffuse.r, surface.diffuse.g, surface.diffuse.b}, {base.r, base.g, base.b}, {0, 0}};
  materials_.push_back(m);
  surfaces_.push_back(surface);
  return static_cast<std::uint32_t>(materials_.size() - 1);
}

void BatchShading::shade8_scalar(const Ray* rays, const TriangleSurfaces8& sf, const std::uint32_t* material,
                                 std::uint32_t uniform, unsigned mask, Rgba* first, Rgba* second) const {
  for (unsigned m = mask & 0xffu; m != 0; m &= m - 1) {
    const int k = std::countr_zero(m);
    const SurfaceParams<double>& s = surfaces_[material ? material[k] : uniform];
    // shade's ShadingPoint: v toward the eye, both normals turned toward it, no inward normal
    const Vec3 d = normalize(to_double(rays[k].dir));
    const Vec3 v = -d;
    Vec3 ng{double(sf.geometric_normal[0][k]), double(sf.geometric_normal[1][k]), double(sf.geometric_normal[2][k])};
    Vec3 n{double(sf.shading_normal[0][k]), double(sf.shading_normal[1][k]), double(sf.shading_normal[2][k])};
    if (dot(ng, v) < 0) {
      ng = -ng;
      n = -n;
    }
    if (dot(n, ng) <= 0) n = ng;
    const Vec3 p = needs_positions_ ? Vec3{double(sf.position[0][k]), double(sf.position[1][k]), double(sf.position[2][k])}
                                    : Vec3{};
    Color sum;
    for (const Light& light : lights_) {
      const LightSample ls = light_sample(light.params, p);
      if (ls.color == Color{} || dot(n, ls.l) <= 0) {
        sum += Color{};
        continue;
      }
      // (without a specular lobe every model's term is the diffuse one)
      sum += reflect_light<ReflectionModel::Phong>(s, ls, n, v);
    }
    const Color local = s.ambient + s.emission + sum;
    Color px;
    px += local;
    (k < 4 ? first : second)[k & 3] = {float(px.r), float(px.g), float(px.b), 1.0f};
  }
}

#if defined(__AVX2__)
namespace {

struct BatchLanes4 {
  __m256d x, y, z;
};

inline __m256d batch_dot4(const BatchLanes4& a, const BatchLanes4& b) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a.x, b.x), _mm256_mul_pd(a.y, b.y)), _mm256_mul_pd(a.z, b.z));
}

inline BatchLanes4 batch_widen4(const float* const (&c)[3], int h) {
  return {_mm256_cvtps_pd(_mm_load_ps(c[0] + 4 * h)), _mm256_cvtps_pd(_mm_load_ps(c[1] + 4 * h)),
          _mm256_cvtps_pd(_mm_load_ps(c[2] + 4 * h))};
}

}  // namespace
#endif

void BatchShading::shade8(const Ray* rays, const TriangleSurfaces8& sf, const std::uint32_t* material,
                          std::uint32_t uniform, unsigned mask, Rgba* first, Rgba* second) const {
#if defined(__AVX2__)
  mask &= 0xffu;
  if (mask == 0) return;
  static_assert(sizeof(Ray) == 8 * sizeof(float) && offsetof(Ray, dir) == 3 * sizeof(float));
  static_assert(sizeof(Material) == 8 * sizeof(double));
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256 active = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(mask)), bit), bit));
  const __m256i ray_lane = _mm256_setr_epi32(0, 8, 16, 24, 32, 40, 48, 56);
  const float* rf = &rays[0].org.x;
  alignas(32) float dir[3][8];
  for (int a = 0; a < 3; ++a)
    _mm256_store_ps(dir[a], _mm256_mask_i32gather_ps(_mm256_setzero_ps(), rf + 3 + a, ray_lane, active, 4));
  // One material for all lanes: broadcast; else gathered per lane (lanes outside the mask: the first's)
  alignas(16) std::int32_t mat_index[8];
  if (material) {
    const std::uint32_t lead = material[std::countr_zero(mask)];
    for (int k = 0; k < 8; ++k) mat_index[k] = static_cast<std::int32_t>(mask >> k & 1u ? material[k] : lead) * 8;
  }
  const double* mat_base = materials_.data()->diffuse;
  const double* uniform_base = material ? mat_base : mat_base + std::size_t(uniform) * 8;
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), sign = _mm256_set1_pd(-0.0);
  const float* const dir_c[3] = {dir[0], dir[1], dir[2]};
  const float* const ng_c[3] = {sf.geometric_normal[0], sf.geometric_normal[1], sf.geometric_normal[2]};
  const float* const ns_c[3] = {sf.shading_normal[0], sf.shading_normal[1], sf.shading_normal[2]};
  const float* const p_c[3] = {sf.position[0], sf.position[1], sf.position[2]};
  __m128 result[3][2];
  for (int h = 0; h < 2; ++h) {
    __m256d diffuse[3], base[3];
    if (!material) {
      for (int c = 0; c < 3; ++c) {
        diffuse[c] = _mm256_broadcast_sd(uniform_base + c);
        base[c] = _mm256_broadcast_sd(uniform_base + 3 + c);
      }
    } else {
      const __m128i mi = _mm_load_si128(reinterpret_cast<const __m128i*>(mat_index + 4 * h));
      const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
      for (int c = 0; c < 3; ++c) {
        diffuse[c] = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), mat_base + c, mi, all, 8);
        base[c] = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), mat_base + 3 + c, mi, all, 8);
      }
    }
    // d = normalize(dir): dir / |dir| where |dir| > 0;  v = −d
    const BatchLanes4 dd = batch_widen4(dir_c, h);
    const __m256d len = _mm256_sqrt_pd(batch_dot4(dd, dd));
    const __m256d pos = _mm256_cmp_pd(len, zero, _CMP_GT_OQ);
    const BatchLanes4 v{_mm256_xor_pd(_mm256_blendv_pd(dd.x, _mm256_div_pd(dd.x, len), pos), sign),
                 _mm256_xor_pd(_mm256_blendv_pd(dd.y, _mm256_div_pd(dd.y, len), pos), sign),
                 _mm256_xor_pd(_mm256_blendv_pd(dd.z, _mm256_div_pd(dd.z, len), pos), sign)};
    BatchLanes4 ng = batch_widen4(ng_c, h), n = batch_widen4(ns_c, h);
    // Both turned toward v where n_g·v < 0
    const __m256d flip = _mm256_and_pd(_mm256_cmp_pd(batch_dot4(ng, v), zero, _CMP_LT_OQ), sign);
    ng = {_mm256_xor_pd(ng.x, flip), _mm256_xor_pd(ng.y, flip), _mm256_xor_pd(ng.z, flip)};
    n = {_mm256_xor_pd(n.x, flip), _mm256_xor_pd(n.y, flip), _mm256_xor_pd(n.z, flip)};
    const __m256d inward = _mm256_cmp_pd(batch_dot4(n, ng), zero, _CMP_LE_OQ);
    n = {_mm256_blendv_pd(n.x, ng.x, inward), _mm256_blendv_pd(n.y, ng.y, inward), _mm256_blendv_pd(n.z, ng.z, inward)};
    BatchLanes4 p{zero, zero, zero};
    if (needs_positions_) p = batch_widen4(p_c, h);
    __m256d sum[3] = {zero, zero, zero};
    for (const Light& light : lights_) {
      const LightParams<double>& lp = light.params;
      BatchLanes4 l;
      __m256d color[3];
      __m256d dark;
      if (!light.point) {
        l = {_mm256_set1_pd(lp.to_light.x), _mm256_set1_pd(lp.to_light.y), _mm256_set1_pd(lp.to_light.z)};
        color[0] = _mm256_set1_pd(lp.color.r);
        color[1] = _mm256_set1_pd(lp.color.g);
        color[2] = _mm256_set1_pd(lp.color.b);
        dark = light.dark ? _mm256_castsi256_pd(_mm256_set1_epi64x(-1)) : zero;
      } else {
        // point_light_sample: to = P − p, l = to / |to| (0 where |to| = 0), colour · f_at(|to|)
        const BatchLanes4 to{_mm256_sub_pd(_mm256_set1_pd(lp.position.x), p.x), _mm256_sub_pd(_mm256_set1_pd(lp.position.y), p.y),
                      _mm256_sub_pd(_mm256_set1_pd(lp.position.z), p.z)};
        const __m256d dist = _mm256_sqrt_pd(batch_dot4(to, to));
        const __m256d far = _mm256_cmp_pd(dist, zero, _CMP_GT_OQ);
        l = {_mm256_and_pd(_mm256_div_pd(to.x, dist), far), _mm256_and_pd(_mm256_div_pd(to.y, dist), far),
             _mm256_and_pd(_mm256_div_pd(to.z, dist), far)};
        // f_at = min(1, 1/(c1 + c2·d + c3·d²)) as attenuation_factor: 1/den where den > 1, else 1
        const __m256d den = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(lp.attenuation.x), _mm256_mul_pd(_mm256_set1_pd(lp.attenuation.y), dist)),
                                          _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(lp.attenuation.z), dist), dist));
        const __m256d f = _mm256_blendv_pd(one, _mm256_div_pd(one, den), _mm256_cmp_pd(den, one, _CMP_GT_OQ));
        color[0] = _mm256_mul_pd(_mm256_set1_pd(lp.color.r), f);
        color[1] = _mm256_mul_pd(_mm256_set1_pd(lp.color.g), f);
        color[2] = _mm256_mul_pd(_mm256_set1_pd(lp.color.b), f);
        dark = _mm256_and_pd(_mm256_cmp_pd(color[0], zero, _CMP_EQ_OQ),
                             _mm256_and_pd(_mm256_cmp_pd(color[1], zero, _CMP_EQ_OQ), _mm256_cmp_pd(color[2], zero, _CMP_EQ_OQ)));
      }
      // Reaches: !(colour = 0 ∨ n·l ≤ 0); its term I_p·(kd·O_d·(n·l) + 0), else +0
      const __m256d nl = batch_dot4(n, l);
      const __m256d reach = _mm256_andnot_pd(dark, _mm256_cmp_pd(nl, zero, _CMP_NLE_UQ));
      for (int c = 0; c < 3; ++c) {
        const __m256d term = _mm256_mul_pd(color[c], _mm256_add_pd(_mm256_mul_pd(diffuse[c], nl), zero));
        sum[c] = _mm256_add_pd(sum[c], _mm256_and_pd(term, reach));
      }
    }
    // The pixel: 0 + ((ka·I_a·O_d + emission) + Σ), rounded to float
    for (int c = 0; c < 3; ++c) result[c][h] = _mm256_cvtpd_ps(_mm256_add_pd(zero, _mm256_add_pd(base[c], sum[c])));
  }
  // r, g, b, 1 of lanes 0–7 into eight Rgba: a 4 × 4 transpose in each 128-bit half
  const __m256 r = _mm256_insertf128_ps(_mm256_castps128_ps256(result[0][0]), result[0][1], 1);
  const __m256 g = _mm256_insertf128_ps(_mm256_castps128_ps256(result[1][0]), result[1][1], 1);
  const __m256 b = _mm256_insertf128_ps(_mm256_castps128_ps256(result[2][0]), result[2][1], 1);
  const __m256 a = _mm256_set1_ps(1.0f);
  const __m256 t0 = _mm256_unpacklo_ps(r, g), t1 = _mm256_unpackhi_ps(r, g);
  const __m256 t2 = _mm256_unpacklo_ps(b, a), t3 = _mm256_unpackhi_ps(b, a);
  const __m256 q0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), q1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 q2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), q3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  static_assert(sizeof(Rgba) == 4 * sizeof(float));
  float* o = &first[0].r;
  float* o2 = &second[0].r;
  _mm256_storeu_ps(o, _mm256_permute2f128_ps(q0, q1, 0x20));
  _mm256_storeu_ps(o + 8, _mm256_permute2f128_ps(q2, q3, 0x20));
  _mm256_storeu_ps(o2, _mm256_permute2f128_ps(q0, q1, 0x31));
  _mm256_storeu_ps(o2 + 8, _mm256_permute2f128_ps(q2, q3, 0x31));
#else
  shade8_scalar(rays, sf, material, uniform, mask, first, second);
#endif
}

}  // namespace softgfx::trace
